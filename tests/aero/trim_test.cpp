// Tests of aero/trim.h. Expected values come from closed forms (the file's
// reference is a trim by construction), from a second method (1-D bisection on
// the wind-axis force balance), and from Newton's law in the inertial frame.
#include "aero/trim.h"
#include "tests/test_constants.h"

#include <gtest/gtest.h>

#include <cmath>

#include "aero/aircraft_loader.h"
#include "aero/atmosphere.h"
#include "aero/coefficient_model.h"
#include "aero/perturbation_model.h"
#include "aero/rotation.h"
#include "test_paths.h"

namespace {


aero::SixDofParams params_of(const aero::Aircraft& ac) {
  aero::SixDofParams p;
  p.mass = ac.mass;
  return p;
}

TEST(Trim, F4cReferenceIsItsOwnTrim) {
  const aero::Aircraft ac = aero::load_aircraft(source_path("worlds/aircraft/f4c.yaml"));
  const aero::PerturbationModel model(ac, 9.80665);
  const aero::TrimResult t = aero::trim(ac, model, params_of(ac), aero::reference_trim_request(ac));
  ASSERT_TRUE(t.converged) << t.message;
  EXPECT_NEAR(t.alpha_rad, ac.reference.alpha_rad, 1e-8);
  EXPECT_NEAR(t.theta_rad, ac.reference.theta_rad(), 1e-8);
  EXPECT_NEAR(t.controls.delta_e_rad, 0.0, 1e-8);
  EXPECT_NEAR(t.controls.thrust_N, ac.thrust.reference_N, 1e-3);
  EXPECT_NEAR(t.phi_rad, 0.0, 1e-9);
  EXPECT_LT(t.residual, 1e-9);
}

// The F-4C's perturbation model at 20 m/s (its reference is 178 m/s): the
// solver's only zero of the residual has theta = 177.6 deg, the attitude of an
// aircraft on the opposite heading (an adversarial audit found it reported
// as converged). cos(theta) > 0 in every steady flight: it must be refused.
TEST(Trim, AnEquilibriumWithTheNoseBeyondTheVerticalIsNoTrim) {
  const aero::Aircraft ac = aero::load_aircraft(source_path("worlds/aircraft/f4c.yaml"));
  const aero::PerturbationModel model(ac, 9.80665);
  aero::TrimRequest req = aero::reference_trim_request(ac);
  req.V_m_s = 20.0;
  const aero::TrimResult t = aero::trim(ac, model, params_of(ac), req);
  EXPECT_FALSE(t.converged);
  EXPECT_LE(std::cos(t.theta_rad), 0.0);  // the solution the check refuses (not some other failure)
  EXPECT_NE(t.message.find("beyond the vertical"), std::string::npos) << t.message;
  // and the reference speed still trims (the check does not refuse normal solutions)
  EXPECT_TRUE(aero::trim(ac, model, params_of(ac), aero::reference_trim_request(ac)).converged);
}

// The perturbation model has no density and its steady wrench is the
// reference weight m g (thesis 3.2.1): a trim elsewhere was "converged" at
// exactly the reference's alpha and thrust, labelled with the altitude asked
// for (a review: "at altitude 0 m", alpha 9.3965 deg, 3.2 times the density
// ignored). Refused, naming the reason; the reference and a gravity within
// 1 % of the Earth's (9.81) still trim.
TEST(Trim, ThePerturbationModelTrimsOnlyAtItsReferenceAltitudeAndTheEarthsGravity) {
  const aero::Aircraft ac = aero::load_aircraft(source_path("worlds/aircraft/f4c.yaml"));
  aero::TrimRequest low = aero::reference_trim_request(ac);
  low.altitude_m = 0.0;
  const aero::PerturbationModel model(ac, 9.80665);
  try {
    aero::trim(ac, model, params_of(ac), low);
    ADD_FAILURE() << "a trim at sea level was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("reference altitude"), std::string::npos) << e.what();
  }
  aero::SixDofParams moon = params_of(ac);
  moon.g_m_s2 = 1.62;
  EXPECT_THROW(aero::trim(ac, aero::PerturbationModel(ac, 1.62), moon, aero::reference_trim_request(ac)),
               std::invalid_argument);
  EXPECT_THROW(aero::trim(ac, model, moon, aero::reference_trim_request(ac)), std::invalid_argument)
      << "a model built for one g, flown at another";
  aero::SixDofParams g981 = params_of(ac);
  g981.g_m_s2 = 9.81;
  EXPECT_TRUE(aero::trim(ac, aero::PerturbationModel(ac, 9.81), g981, aero::reference_trim_request(ac)).converged);
}

class NavionTrim : public ::testing::Test {
 protected:
  NavionTrim() : ac(aero::load_aircraft(source_path("worlds/aircraft/navion.yaml"))), model(ac) {}
  aero::Aircraft ac;
  aero::CoefficientModel model;
};

// Second method for level and climbing flight of the coefficient model: with q = 0,
// beta = 0, C_m = 0 gives delta_e(alpha) in closed form; the wind-axis balance
//   T cos a - D = W sin g,   L + T sin a = W cos g       (thrust along x_B)
// eliminates T: (W sin g + D) tan a + L - W cos g = 0, solved for alpha by bisection.
TEST_F(NavionTrim, LevelAndClimbMatchBisectionOfTheForceBalance) {
  for (double gamma_deg : {0.0, 1.5, -3.0}) {
    aero::TrimRequest r;
    r.mode = gamma_deg == 0 ? aero::TrimMode::Level : aero::TrimMode::Climb;
    r.V_m_s = 55.0;
    r.altitude_m = 1000.0;
    r.gamma_rad = gamma_deg * kDeg;
    const aero::TrimResult t = aero::trim(ac, model, params_of(ac), r);
    ASSERT_TRUE(t.converged) << t.message;

    const auto& c = *ac.coefficients;
    const double qS = 0.5 * aero::isa1976(1000.0).rho_kg_m3 * 55.0 * 55.0 * ac.geometry.S_m2;
    const double W = ac.mass.mass_kg * 9.80665;
    auto balance = [&](double a) {
      const double de = -(c.Cm0 + c.Cma * a) / c.Cmde;
      const double L = qS * (c.CL0 + c.CLa * a + c.CLde * de);
      const double D = qS * (c.CD0 + c.CDa * a + c.CDa2 * a * a + c.CDde * de);
      return (W * std::sin(r.gamma_rad) + D) * std::tan(a) + L - W * std::cos(r.gamma_rad);
    };
    double lo = -0.2, hi = 0.3;
    ASSERT_LT(balance(lo) * balance(hi), 0);
    for (int i = 0; i < 200; ++i) {
      const double mid = 0.5 * (lo + hi);
      (balance(lo) * balance(mid) <= 0 ? hi : lo) = mid;
    }
    const double a = 0.5 * (lo + hi);
    EXPECT_NEAR(t.alpha_rad, a, 1e-8) << "gamma " << gamma_deg;
    EXPECT_NEAR(t.controls.delta_e_rad, -(c.Cm0 + c.Cma * a) / c.Cmde, 1e-8);
    EXPECT_NEAR(t.theta_rad, a + r.gamma_rad, 1e-8);
    EXPECT_NEAR(t.gamma_rad, r.gamma_rad, 1e-9);
  }
}

// A steady coordinated turn: in N the velocity turns at psi_dot about z_N, so Newton's law
// in the inertial frame requires (F + m g)_N = m (0, 0, psi_dot) x v_N.
TEST_F(NavionTrim, CoordinatedTurnSatisfiesNewtonInTheInertialFrame) {
  for (const bool by_bank : {true, false}) {
    aero::TrimRequest r;
    r.mode = aero::TrimMode::Turn;
    r.V_m_s = 60.0;
    r.altitude_m = 500.0;
    r.turn_by_bank = by_bank;
    r.bank_rad = 30 * kDeg;
    r.turn_rate_rad_s = 6 * kDeg;
    const aero::SixDofParams p = params_of(ac);
    const aero::TrimResult t = aero::trim(ac, model, p, r);
    ASSERT_TRUE(t.converged) << t.message;
    if (by_bank) {
      EXPECT_NEAR(t.phi_rad, 30 * kDeg, 1e-9);
    } else {
      EXPECT_NEAR(t.psi_dot_rad_s, 6 * kDeg, 1e-9);
    }
    EXPECT_NEAR(t.beta_rad, 0.0, 1e-9);

    const aero::RigidBodyConstants k(p);
    const aero::SixDofEvaluation ev = aero::evaluate_six_dof(t.point.state, t.controls, model, k);
    const Eigen::Matrix3d R_NB = t.point.state.q_NB.toRotationMatrix();
    const Eigen::Vector3d v_N = R_NB * t.point.state.v_B_m_s;
    const Eigen::Vector3d lhs = R_NB * ev.F_B_N + Eigen::Vector3d(0, 0, p.mass.mass_kg * p.g_m_s2);
    const Eigen::Vector3d rhs = p.mass.mass_kg * Eigen::Vector3d(0, 0, t.psi_dot_rad_s).cross(v_N);
    EXPECT_LT((lhs - rhs).norm() / (p.mass.mass_kg * p.g_m_s2), 1e-8);
    // Level turn: the load factor of a coordinated turn is close to 1/cos(bank).
    EXPECT_NEAR(-ev.F_B_N.z() / (p.mass.mass_kg * p.g_m_s2) * std::cos(t.phi_rad), 1.0, 0.02);
  }
}

// 5 deg climb at 60 m/s needs W sin 5 deg + D ~ 2.8 kN, beyond the file's 2.05 kN maximum thrust.
TEST_F(NavionTrim, SteepClimbNamesTheThrustLimit) {
  aero::TrimRequest r;
  r.mode = aero::TrimMode::Climb;
  r.V_m_s = 60.0;
  r.altitude_m = 1000.0;
  r.gamma_rad = 5 * kDeg;
  const aero::TrimResult t = aero::trim(ac, model, params_of(ac), r);
  EXPECT_FALSE(t.converged);
  EXPECT_NE(t.message.find("thrust at max"), std::string::npos) << t.message;
}

TEST_F(NavionTrim, TooSlowNamesTheBindingLimit) {
  aero::TrimRequest r;
  r.V_m_s = 15.0;
  r.altitude_m = 0.0;
  const aero::TrimResult t = aero::trim(ac, model, params_of(ac), r);
  EXPECT_FALSE(t.converged);
  EXPECT_GT(t.residual, 1e-3);
  ASSERT_FALSE(t.binding_limits.empty()) << t.message;
  EXPECT_NE(t.message.find("binding limit"), std::string::npos) << t.message;
  EXPECT_NE(t.message.find("best residual"), std::string::npos) << t.message;
}

TEST_F(NavionTrim, MalformedRequestsThrow) {
  aero::TrimRequest r;
  r.V_m_s = 0.0;
  EXPECT_THROW(aero::trim(ac, model, params_of(ac), r), std::invalid_argument);
  r.V_m_s = std::nan("");
  EXPECT_THROW(aero::trim(ac, model, params_of(ac), r), std::invalid_argument);
  r.V_m_s = 50;
  r.mode = aero::TrimMode::Turn;
  r.turn_by_bank = true;
  r.bank_rad = 95 * kDeg;
  EXPECT_THROW(aero::trim(ac, model, params_of(ac), r), std::invalid_argument);
  EXPECT_THROW(aero::parse_trim_mode("loop"), std::invalid_argument);
}

// A steady wind is a Galilean shift (Stevens & Lewis 3.6): the trim in wind is
// the calm-air trim of the air mass, with the wind added to v_B. Expected
// values: the calm trim (second run of the solver, no wind); the model must see
// V, alpha and beta = 0 as requested; straight flight is a ground-frame
// equilibrium (x_dot of v_B and w_B zero), a turn only in the air mass.
// Before, trim put the airspeed into v_B as the ground velocity: in a 20 m/s
// crosswind the F-4C "trimmed" at beta -6.4 deg and rolled off at once.
TEST_F(NavionTrim, ASteadyWindShiftsTheCalmTrimIntoTheAirMass) {
  for (const bool turn : {false, true}) {
    aero::TrimRequest r;
    r.mode = turn ? aero::TrimMode::Turn : aero::TrimMode::Level;
    r.turn_by_bank = turn;
    r.bank_rad = turn ? 20 * kDeg : 0.0;
    r.V_m_s = 55.0;
    r.altitude_m = 1000.0;
    r.heading_rad = 30 * kDeg;
    const aero::TrimResult calm = aero::trim(ac, model, params_of(ac), r);
    ASSERT_TRUE(calm.converged) << calm.message;
    for (const Eigen::Vector3d& wind_N : {Eigen::Vector3d(0, 20, 0), Eigen::Vector3d(-12, 7, 3)}) {
      aero::SixDofParams p = params_of(ac);
      p.wind_N_m_s = wind_N;
      const aero::TrimResult t = aero::trim(ac, model, p, r);
      ASSERT_TRUE(t.converged) << t.message;
      EXPECT_NEAR(t.alpha_rad, calm.alpha_rad, 1e-9);
      EXPECT_NEAR(t.theta_rad, calm.theta_rad, 1e-9);
      EXPECT_NEAR(t.phi_rad, calm.phi_rad, 1e-9);
      EXPECT_NEAR(t.psi_dot_rad_s, calm.psi_dot_rad_s, 1e-9);
      EXPECT_NEAR(t.controls.delta_e_rad, calm.controls.delta_e_rad, 1e-9);
      EXPECT_NEAR(t.controls.delta_r_rad, calm.controls.delta_r_rad, 1e-9);
      EXPECT_NEAR(t.controls.thrust_N, calm.controls.thrust_N, 1e-6);
      const aero::RigidBodyConstants k(p);
      const aero::SixDofEvaluation ev = aero::evaluate_six_dof(t.point.state, t.point.controls, model, k);
      EXPECT_NEAR(ev.aero_inputs.air.V_m_s, 55.0, 1e-9);
      EXPECT_NEAR(ev.aero_inputs.air.beta_rad, 0.0, 1e-9);
      EXPECT_NEAR(ev.aero_inputs.air.alpha_rad, calm.alpha_rad, 1e-9);
      const Eigen::Vector3d wind_B = t.point.state.q_NB.conjugate() * wind_N;
      EXPECT_LT((t.point.state.v_B_m_s - wind_B - calm.point.state.v_B_m_s).norm(), 1e-9);
      // v_B' + w_B x wind_B = 0 (the air-relative acceleration); straight: v_B' = 0 itself.
      const Eigen::Vector3d v_dot = ev.x_dot.segment<3>(7), w_dot = ev.x_dot.segment<3>(10);
      EXPECT_LT((v_dot + t.point.state.w_B_rad_s.cross(wind_B)).norm(), 1e-7);
      EXPECT_LT(w_dot.norm(), 1e-8);
      if (!turn) {
        EXPECT_LT(v_dot.norm(), 1e-7);
      }
    }
  }
}

// The residuals are in g and a trim balances the weight: no gravity, no trim
// (it gave a NaN residual reported as "infeasible").
TEST_F(NavionTrim, ZeroOrNonFiniteGravityThrowsNamingGravity) {
  aero::TrimRequest r;
  r.V_m_s = 50;
  for (const double g : {0.0, -9.8, std::nan("")}) {
    aero::SixDofParams p = params_of(ac);
    p.g_m_s2 = g;
    try {
      aero::trim(ac, model, p, r);
      ADD_FAILURE() << "g = " << g << " trimmed";
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find("gravity"), std::string::npos) << e.what();
    }
  }
}

}  // namespace
