// Tests of aero/linearize.h and aero/classical_model.h: the central-difference
// Jacobian of the nonlinear model against the textbook form of thesis 4.1
// built directly from the derivatives, with the known, closed-form
// differences of the classical kinematics at theta_s != 0.
#include "aero/linearize.h"

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <cmath>

#include "aero/aircraft_loader.h"
#include "aero/classical_model.h"
#include "aero/coefficient_model.h"
#include "aero/perturbation_model.h"
#include "aero/atmosphere.h"
#include "aero/derivative_normalization.h"
#include "aero/trim.h"
#include "test_paths.h"

namespace {

struct Linearized {
  aero::Aircraft ac;
  aero::LinearModel full;
  aero::ClassicalModel classical;
};

Linearized linearize_file(const std::string& file, bool coefficient) {
  Linearized r{aero::load_aircraft(source_path(file)), {}, {}};
  aero::SixDofParams p;
  p.mass = r.ac.mass;
  std::unique_ptr<aero::AeroModel> model;
  if (coefficient) {
    model = std::make_unique<aero::CoefficientModel>(r.ac);
  } else {
    model = std::make_unique<aero::PerturbationModel>(r.ac, p.g_m_s2);
  }
  const aero::TrimResult t = aero::trim(r.ac, *model, p, aero::reference_trim_request(r.ac));
  EXPECT_TRUE(t.converged) << t.message;
  r.full = aero::linearize(*model, aero::RigidBodyConstants(p), t.point);
  r.classical = aero::classical_model(r.ac, p.g_m_s2);
  return r;
}

void expect_matrix_near(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b, double rel, const char* what) {
  ASSERT_EQ(a.rows(), b.rows());
  ASSERT_EQ(a.cols(), b.cols());
  for (Eigen::Index i = 0; i < a.rows(); ++i) {
    for (Eigen::Index j = 0; j < a.cols(); ++j) {
      EXPECT_NEAR(a(i, j), b(i, j), rel * std::max(1.0, std::abs(b(i, j)))) << what << " (" << i << "," << j << ")";
    }
  }
}

TEST(Linearize, F4cLongitudinalJacobianEqualsTheClassicalForm) {
  const Linearized r = linearize_file("worlds/aircraft/f4c.yaml", false);
  const aero::LinearModel lon = aero::longitudinal(r.full);
  EXPECT_EQ(lon.states, (std::vector<std::string>{"u", "w", "q", "theta"}));
  expect_matrix_near(lon.A, r.classical.longitudinal.A, 1e-6, "A_lon");
  expect_matrix_near(lon.B, r.classical.longitudinal.B, 1e-6, "B_lon");
}

// Exact kinematics (2.22) linearized at phi = 0, theta = theta_s: phi' = p + r tan th_s,
// psi' = r / cos th_s; gravity in B does not depend on psi. The classical form drops these.
TEST(Linearize, F4cLateralJacobianDiffersFromClassicalOnlyInTheKinematics) {
  const Linearized r = linearize_file("worlds/aircraft/f4c.yaml", false);
  const aero::LinearModel lat = aero::lateral(r.full);
  const double th = r.ac.reference.theta_rad();
  Eigen::MatrixXd expected = r.classical.lateral.A;
  expected(0, 4) = 0.0;                   // v' does not depend on psi
  expected(3, 2) = std::tan(th);          // phi' = p + r tan th
  expected(4, 2) = 1.0 / std::cos(th);    // psi' = r / cos th
  expect_matrix_near(lat.A, expected, 1e-6, "A_lat");
  expect_matrix_near(lat.B, r.classical.lateral.B, 1e-6, "B_lat");
  EXPECT_GT(std::abs(expected(3, 2)), 0.1);  // the difference is real at theta_s = 0.164 rad
}

// The separation of thesis 3.4 holds exactly for a symmetric aircraft in straight flight:
// the longitudinal-lateral coupling blocks of the full Jacobian vanish.
TEST(Linearize, StraightFlightDecouplesLongitudinalFromLateral) {
  const Linearized r = linearize_file("worlds/aircraft/f4c.yaml", false);
  const std::vector<std::string> lon = {"u", "w", "q", "theta"}, lat = {"v", "p", "r", "phi", "psi"};
  for (const auto& i : lon) {
    for (const auto& j : lat) {
      EXPECT_NEAR(r.full.A(r.full.state_index(i), r.full.state_index(j)), 0.0, 1e-7) << i << "/" << j;
      EXPECT_NEAR(r.full.A(r.full.state_index(j), r.full.state_index(i)), 0.0, 1e-7) << j << "/" << i;
    }
  }
}

// Linearizing the global coefficient model (ii) at a trim reproduces the perturbation
// model (i) built from the closed-form dimensional derivatives of the coefficients at that
// trim (aero/derivative_normalization.h), through the classical form of thesis 4.1 (with
// the exact-kinematics corrections above, and the u_dot terms of alpha_dot = (u w' - w u')/V^2
// at alpha_trim != 0 in the mass matrix).
TEST(Linearize, NavionCoefficientModelReproducesItsDimensionalDerivatives) {
  const Linearized r = linearize_file("worlds/aircraft/navion.yaml", true);
  aero::Aircraft at_trim = r.ac;
  aero::SixDofParams p;
  p.mass = r.ac.mass;
  const aero::CoefficientModel model(r.ac);
  const aero::TrimResult t = aero::trim(r.ac, model, p, aero::reference_trim_request(r.ac));
  ASSERT_TRUE(t.converged);
  at_trim.reference.alpha_rad = t.alpha_rad;
  at_trim.reference.gamma_rad = 0.0;
  at_trim.reference.density_kg_m3 = aero::isa1976(r.ac.reference.altitude_m).rho_kg_m3;
  at_trim.derivatives = aero::dimensional_from_coefficients(*r.ac.coefficients, r.ac.geometry, at_trim.reference,
                                                            r.ac.thrust, t.controls);
  const aero::ClassicalModel cl = aero::classical_model(at_trim, p.g_m_s2);
  expect_matrix_near(aero::longitudinal(r.full).A, cl.longitudinal.A, 1e-6, "A_lon");
  expect_matrix_near(aero::longitudinal(r.full).B, cl.longitudinal.B, 1e-6, "B_lon");
  Eigen::MatrixXd lat = cl.lateral.A;
  const double th = at_trim.reference.theta_rad();
  lat(0, 4) = 0.0;
  lat(3, 2) = std::tan(th);
  lat(4, 2) = 1.0 / std::cos(th);
  expect_matrix_near(aero::lateral(r.full).A, lat, 1e-6, "A_lat");
  expect_matrix_near(aero::lateral(r.full).B, cl.lateral.B, 1e-6, "B_lat");
}

TEST(Linearize, UnknownStateNameListsTheValidOnes) {
  const Linearized r = linearize_file("worlds/aircraft/f4c.yaml", false);
  try {
    r.full.state_index("alpha");
    FAIL();
  } catch (const std::out_of_range& e) {
    EXPECT_NE(std::string(e.what()).find("theta"), std::string::npos);
  }
}

}  // namespace

namespace {

// Nelson, Flight Stability and Automatic Control (2nd ed.), Navion examples: longitudinal
// roots -2.51 +- 2.59i (short period), -0.017 +- 0.213i (phugoid); lateral roots -8.435
// (roll), -0.0088 (spiral), -0.487 +- 2.335i (dutch roll). Nelson uses stability-axis
// small-perturbation equations with rounded data; we allow 4 %.
TEST(Linearize, NavionRootsMatchNelsonsPublishedEigenvalues) {
  const Linearized r = linearize_file("worlds/aircraft/navion.yaml", true);
  const Eigen::VectorXcd lon = aero::longitudinal(r.full).A.eigenvalues();
  const Eigen::VectorXcd lat = aero::lateral(r.full).A.eigenvalues();
  auto has_root = [](const Eigen::VectorXcd& ev, std::complex<double> expected) {
    for (Eigen::Index i = 0; i < ev.size(); ++i) {
      if (std::abs(ev(i) - expected) <= 0.04 * std::abs(expected)) return true;
    }
    return false;
  };
  EXPECT_TRUE(has_root(lon, {-2.51, 2.59}));
  EXPECT_TRUE(has_root(lon, {-0.017, 0.213}));
  EXPECT_TRUE(has_root(lat, {-8.435, 0.0}));
  EXPECT_TRUE(has_root(lat, {-0.0088, 0.0}) || has_root(lat, {-0.0085, 0.0}));
  EXPECT_TRUE(has_root(lat, {-0.487, 2.335}));
}

// In a steady turn the blocks couple, and the split is a wrong model (a
// review: at 45 deg of bank the Navion's split phugoid period is 50 % off
// the coupled model's). Second method for the coupled model: its own central
// differences of euler_state_derivative over the nine states (a step 3x the
// library's, so different truncation and round-off), whose eigenvalues the
// coupled model's must match.
TEST(Linearize, ATurnCouplesTheBlocksAndTheCoupledModelKeepsTheirModes) {
  const aero::Aircraft ac = aero::load_aircraft(source_path("worlds/aircraft/navion.yaml"));
  const aero::CoefficientModel model(ac);
  aero::SixDofParams p;
  p.mass = ac.mass;
  const aero::RigidBodyConstants k(p);
  aero::TrimRequest level = aero::reference_trim_request(ac), turn = level;
  turn.mode = aero::TrimMode::Turn;
  turn.turn_by_bank = true;
  turn.bank_rad = 45.0 * M_PI / 180.0;
  const aero::TrimResult t_level = aero::trim(ac, model, p, level), t_turn = aero::trim(ac, model, p, turn);
  ASSERT_TRUE(t_level.converged && t_turn.converged) << t_level.message << t_turn.message;
  const aero::LinearModel straight = aero::linearize(model, k, t_level.point);
  const aero::LinearModel banked = aero::linearize(model, k, t_turn.point);
  EXPECT_LT(aero::lon_lat_coupling(straight), 1e-20);
  EXPECT_TRUE(aero::separable(straight));
  EXPECT_GT(aero::lon_lat_coupling(banked), 0.05);
  EXPECT_FALSE(aero::separable(banked));

  const aero::LinearModel c = aero::coupled(banked);
  ASSERT_EQ(c.states, (std::vector<std::string>{"u", "w", "q", "theta", "v", "p", "r", "phi", "psi"}));
  const int idx[9] = {0, 2, 4, 6, 1, 3, 5, 7, 8};  // those states in the Euler state x
  const Eigen::Matrix<double, 12, 1> x0 = aero::euler_state_of(t_turn.point.state);
  Eigen::MatrixXd A(9, 9);
  for (int j = 0; j < 9; ++j) {
    const double h = 1.8e-5 * std::max(std::abs(x0(idx[j])), j < 2 || j == 4 ? 50.0 : 1.0);
    Eigen::Matrix<double, 12, 1> xp = x0, xm = x0;
    xp(idx[j]) += h;
    xm(idx[j]) -= h;
    const Eigen::Matrix<double, 12, 1> d = (aero::euler_state_derivative(xp, t_turn.point.controls, model, k) -
                                            aero::euler_state_derivative(xm, t_turn.point.controls, model, k)) /
                                           (2 * h);
    for (int i = 0; i < 9; ++i) A(i, j) = d(idx[i]);
  }
  const Eigen::VectorXcd mine = A.eigenvalues(), lib = c.A.eigenvalues();
  for (Eigen::Index i = 0; i < lib.size(); ++i) {
    double nearest = 1e300;
    for (Eigen::Index j = 0; j < mine.size(); ++j) nearest = std::min(nearest, std::abs(lib(i) - mine(j)));
    EXPECT_LT(nearest, 1e-6) << "coupled eigenvalue " << lib(i);
  }
  // The phugoid (the slowest oscillation): the split's period against the coupled model's.
  const auto slowest_oscillation = [](const Eigen::VectorXcd& ev) {
    double w = 1e300;
    for (Eigen::Index i = 0; i < ev.size(); ++i)
      if (ev(i).imag() > 1e-6) w = std::min(w, ev(i).imag());
    return w;
  };
  const double w_split = slowest_oscillation(aero::longitudinal(banked).A.eigenvalues());
  const double w_coupled = slowest_oscillation(lib);
  EXPECT_GT(std::abs(w_split / w_coupled - 1.0), 0.2) << "split " << w_split << " vs coupled " << w_coupled;
}

}  // namespace
