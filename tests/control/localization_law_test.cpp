// Tests of control/localization/localization_law.h (seed 001, section 3) on a
// test plant written here, of exactly the paper's structure (11)-(12):
//
//   x'' = f(x, x') + B(x) delta,   B(x) = 1/2 rho u^2 T_omega(theta, phi) J^-1 M,
//
// x = [theta, phi, psi], with a known nonlinear f, a coupled M (S L B1, body
// axes) and J with Ixz. T_omega is built here from aero::euler_rates (the
// thesis's (2.22)), independently of euler_kinematics.h. Checks:
//  - the matching (16): u^-2 B K0 = 1/2 rho I exactly when the model is exact (K~ of (39));
//  - the ideal law (exact derivatives, (18)) is the fixed point of (13) with x'' = f + B delta;
//  - limit (19): with exact derivatives the closed loop reproduces the desired
//    response (15) with an error ~ 1/k (k = 1e2, 1e3, 1e4);
//  - with the filters (37) and the paper's mu, d of (41)-(42), the sampled loop is
//    stable and follows (15) when k~_ii > 0, and diverges when the matching
//    is wrong so that k~_11 k_theta < -1 (the fast subsystem of section 3.9 has
//    a positive real root) — the paper's stability condition;
//  - saturation (43)-(44), heading wrap, the realizability report (20)-(22),
//    and the dynamic-pressure scheduling (loop gain independent of rho and speed).
#include "control/localization/localization_law.h"

#include <gtest/gtest.h>

#include <Eigen/LU>
#include <cmath>
#include <functional>
#include <iostream>
#include <algorithm>
#include <stdexcept>

#include "aero/rotation.h"

namespace {

using namespace control::localization;

constexpr double kRho = 1.2, kU = 60.0;

Eigen::Matrix3d plant_T(double theta, double phi) {
  // columns: T_omega e_j from the thesis's (2.22), rows reordered to [theta, phi, psi]
  aero::EulerAngles e;
  e.theta_rad = theta;
  e.phi_rad = phi;
  Eigen::Matrix3d T;
  for (int j = 0; j < 3; ++j) {
    const Eigen::Vector3d r = aero::euler_rates(e, Eigen::Vector3d::Unit(j));  // [phi', theta', psi']
    T.col(j) = Eigen::Vector3d(r(1), r(0), r(2));
  }
  return T;
}

struct Plant {
  Eigen::Matrix3d M, J;
  Eigen::Vector3d sign = Eigen::Vector3d::Ones();  ///< row signs of B (a mis-signed plant when -1)
  Plant() {
    M << 0.02, 1.1, 0.15,    // roll:  small elevator, ailerons, some rudder   (m^3 / rad)
         -2.0, 0.05, 0.0,    // pitch: elevator
         0.0, -0.08, -0.9;   // yaw:   adverse aileron yaw, rudder
    J << 1500, 0, -120, 0, 4000, 0, -120, 0, 5000;
  }
  Eigen::Matrix3d B(const Eigen::Vector3d& x) const {
    return 0.5 * kRho * kU * kU * sign.asDiagonal() * plant_T(x(0), x(1)) * J.inverse() * M;
  }
  static Eigen::Vector3d f(const Eigen::Vector3d& x, const Eigen::Vector3d& xd) {
    return {-0.8 * xd(0) + 0.3 * std::sin(x(1)) * xd(2) - 0.4 * (x(0) - 0.05) + 0.02,
            -1.5 * xd(1) + 0.2 * xd(0) * xd(2) - 0.3 * std::sin(x(1)) - 0.01,
            -0.6 * xd(2) + 0.1 * std::sin(x(0)) + 0.05 * x(1)};
  }
};

LocalizationLawConfig config_for(const Plant& p, double k) {
  LocalizationLawConfig c;
  c.SLB1 = p.M;
  c.J_B = p.J;
  c.k = k;
  c.kbar = Eigen::Vector3d(0.8, 4.4, 3.6);
  c.desired.theta = {5.0, 0.7};
  c.desired.phi = {5.0, 0.7};
  c.desired.psi = {5.0, 0.7};
  c.limits.elevator = {-10, 10, 1};
  c.limits.aileron = {-10, 10, 1};
  c.limits.rudder = {-10, 10, 1};
  return c;
}

LawInputs inputs(const Eigen::Vector3d& x, const Eigen::Vector3d& xd, const Eigen::Vector3d& x0) {
  LawInputs in;
  in.angles_rad = x;
  in.rates_rad_s = xd;
  in.setpoints_rad = x0;
  in.u_m_s = kU;
  in.V_m_s = kU;
  in.rho_kg_m3 = kRho;
  return in;
}

TEST(LocalizationLaw, MatchingMakesKTildeHalfRhoTimesIdentity) {
  const Plant p;
  const LocalizationLaw law(config_for(p, 100));
  for (const Eigen::Vector3d& x : {Eigen::Vector3d(0.1, 0.5, 1.0), Eigen::Vector3d(-0.9, -2.5, 3.0)}) {
    const Eigen::Matrix3d Kt = p.B(x) * law.K0(x(0), x(1), 0, 0) / (kU * kU);
    EXPECT_LT((Kt - 0.5 * kRho * Eigen::Matrix3d::Identity()).norm(), 1e-12) << x.transpose();
  }
}

TEST(LocalizationLaw, IdealLawIsTheFixedPointOfThirteen) {
  const Plant p;
  const LocalizationLaw law(config_for(p, 100));
  const Eigen::Vector3d x(0.1, 0.3, -0.2), xd(0.02, -0.05, 0.01), x0(0.15, 0.0, 0.1);
  const LawOutput ideal = law.evaluate_ideal(inputs(x, xd, x0), Plant::f(x, xd), p.B(x));
  LawInputs in = inputs(x, xd, x0);
  in.accelerations_rad_s2 = Plant::f(x, xd) + p.B(x) * ideal.delta_rad;
  const LawOutput direct = law.evaluate(in);
  EXPECT_LT((direct.delta_rad - ideal.delta_rad).norm(), 1e-13);
  // (18) in closed form: x'' = F + k^-1 (k^-1 I + K~ Kbar)^-1 (f - F), K~ = 1/2 rho I
  const Eigen::Vector3d F = ideal.F;
  const Eigen::Vector3d kbar = law.config().kbar;
  for (int i = 0; i < 3; ++i) {
    const double expected = F(i) + (Plant::f(x, xd)(i) - F(i)) / (1.0 + 100.0 * 0.5 * kRho * kbar(i));
    EXPECT_NEAR(in.accelerations_rad_s2(i), expected, 1e-12);
  }
}

using Deriv = std::function<Eigen::Matrix<double, 6, 1>(const Eigen::Matrix<double, 6, 1>&)>;

Eigen::Matrix<double, 6, 1> rk4(const Deriv& f, const Eigen::Matrix<double, 6, 1>& y, double h) {
  const auto k1 = f(y), k2 = f(y + h / 2 * k1), k3 = f(y + h / 2 * k2), k4 = f(y + h * k3);
  return y + h / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
}

// max over t in [0, 20 s] of |x(t) - x_desired(t)|, ideal law, steps of the setpoints from rest at x = 0.
double ideal_tracking_error(double k) {
  const Plant p;
  const LocalizationLaw law(config_for(p, k));
  const Eigen::Vector3d x0(0.1, 0.2, -0.15);
  const Deriv rhs = [&](const Eigen::Matrix<double, 6, 1>& y) {
    const Eigen::Vector3d x = y.head<3>(), xd = y.tail<3>();
    const LawOutput o = law.evaluate_ideal(inputs(x, xd, x0), Plant::f(x, xd), p.B(x));
    Eigen::Matrix<double, 6, 1> dy;
    dy << xd, Plant::f(x, xd) + p.B(x) * o.delta_rad;
    return dy;
  };
  Eigen::Matrix<double, 6, 1> y = Eigen::Matrix<double, 6, 1>::Zero();
  const double h = 2e-3;
  double err = 0;
  for (int n = 1; n <= 10000; ++n) {
    y = rk4(rhs, y, h);
    for (int i = 0; i < 3; ++i) {
      const double xd = desired_step_response(law.config().desired[i], x0(i), n * h)(0);
      err = std::max(err, std::abs(y(i) - xd));
    }
  }
  return err;
}

TEST(LocalizationLaw, ExactDerivativesReproduceTheDesiredDynamicsWithErrorOneOverK) {
  const double e2 = ideal_tracking_error(1e2), e3 = ideal_tracking_error(1e3), e4 = ideal_tracking_error(1e4);
  std::cout << "ideal-law tracking error: k=1e2 " << e2 << ", 1e3 " << e3 << ", 1e4 " << e4 << "\n";
  // (18): x'' - F = (f - F) / (1 + k k~ kbar) -> error ~ 1/k for large k
  EXPECT_LT(e4, 1e-3 * 0.2);  // 0.1 % of the largest step at k = 1e4
  EXPECT_NEAR(e3 / e4, 10.0, 1.5);
  EXPECT_NEAR(e2 / e3, 10.0, 3.0);
}

// Sampled loop with the filters: zero-order hold of delta over dt, the plant by RK4.
// Returns max |x - x_desired| over [0, T] (and sets diverged when |x| > 1 rad).
// reference(i, step, t): the response compared with (default: the configured (15)).
using Reference = std::function<double(int, double, double)>;
double filtered_tracking_error(const LocalizationLawConfig& cfg, const Plant& p, double dt, double T, bool& diverged,
                               FilteredSignals signals = FilteredSignals::Paper, Reference reference = {}) {
  const double mu = 0.5;
  Eigen::Vector3d d;
  for (int i = 0; i < 3; ++i) d(i) = 0.2 * std::sqrt(1 + 0.5 * kRho * cfg.k * cfg.kbar(i));  // (42)
  LocalizationController ctl(cfg, Eigen::Vector3d::Constant(mu), d, dt, FilterHold::Linear, signals);
  const Reference ref = reference ? reference : [&](int i, double A, double t) {
    return desired_step_response(cfg.desired[i], A, t)(0);
  };
  const Eigen::Vector3d x0(0.1, 0.2, -0.15);
  Eigen::Matrix<double, 6, 1> y = Eigen::Matrix<double, 6, 1>::Zero();
  ctl.reset(y.head<3>());
  double err = 0;
  diverged = false;
  const int n = static_cast<int>(std::round(T / dt));
  for (int k = 0; k < n; ++k) {
    LocalizationController::StepInputs in;
    in.angles_rad = y.head<3>();
    in.setpoints_rad = x0;
    in.u_m_s = kU;
    const Eigen::Vector3d delta = ctl.step(dt, in).delta_rad;
    const Deriv rhs = [&](const Eigen::Matrix<double, 6, 1>& s) {
      Eigen::Matrix<double, 6, 1> ds;
      ds << s.tail<3>(), Plant::f(s.head<3>(), s.tail<3>()) + p.B(s.head<3>()) * delta;
      return ds;
    };
    for (int j = 0; j < 10; ++j) y = rk4(rhs, y, dt / 10);
    if (!y.allFinite() || y.head<3>().cwiseAbs().maxCoeff() > 1.0) {
      diverged = true;
      return 1e9;
    }
    for (int i = 0; i < 3; ++i) {
      const double xd = ref(i, x0(i), (k + 1) * dt);
      err = std::max(err, std::abs(y(i) - xd));
    }
  }
  return err;
}

// The paper's filtered law (44) in the high-gain limit is theta/theta0 =
// P(s) / ((tau^2 + mu^2) s^2 + (2 a tau + 2 d mu) s + 1), P = mu^2 s^2 + 2 d mu s + 1
// (derivation in localization_law.h, FilteredSignals): its step response is
// y0 + 2 d mu y0' + mu^2 y0'', y0 the response of (15) with tau_eff = (tau^2 + mu^2)^1/2,
// a_eff = (a tau + d mu) / tau_eff. The consistent variant's limit is (15) itself.
// Both differ from their limits by the finite-k error, measured here by the ideal
// law at the same k (ideal_tracking_error(100)).
TEST(LocalizationLaw, FilteredLoopIsStableAndFollowsTheDesiredDynamicsWhenKTildeIsPositive) {
  const Plant p;
  const LocalizationLawConfig cfg = config_for(p, 100);
  const double mu = 0.5;
  const Reference paper_limit = [&](int i, double A, double t) {
    const double d = 0.2 * std::sqrt(1 + 0.5 * kRho * cfg.k * cfg.kbar(i));
    const double tau = cfg.desired[i].tau_s, a = cfg.desired[i].a;
    DesiredDynamics eff;
    eff.tau_s = std::sqrt(tau * tau + mu * mu);
    eff.a = (a * tau + d * mu) / eff.tau_s;
    const Eigen::Vector3d y0 = desired_step_response(eff, A, t);
    return y0(0) + 2 * d * mu * y0(1) + mu * mu * y0(2);
  };
  bool diverged = true;
  const double err_nominal = filtered_tracking_error(cfg, p, 0.01, 30.0, diverged);
  EXPECT_FALSE(diverged);
  const double err_limit = filtered_tracking_error(cfg, p, 0.01, 30.0, diverged, FilteredSignals::Paper, paper_limit);
  EXPECT_FALSE(diverged);
  const double err_consistent = filtered_tracking_error(cfg, p, 0.01, 30.0, diverged, FilteredSignals::Consistent);
  EXPECT_FALSE(diverged);
  const double err_ideal = ideal_tracking_error(100);
  std::cout << "filtered loop, max |x - x_ref|, steps up to 0.2 rad, k = 100: paper law vs (15) " << err_nominal
            << ", paper law vs its high-gain limit " << err_limit << ", consistent law vs (15) " << err_consistent
            << ", ideal law vs (15) " << err_ideal << "\n";
  EXPECT_LT(err_limit, 1.5 * err_ideal);
  EXPECT_LT(err_consistent, 1.5 * err_ideal);
  EXPECT_GT(err_nominal, 3 * err_ideal);  // the paper's filtered law really departs from (15)
}

TEST(LocalizationLaw, FilteredLoopDivergesWhenKTildeIsNegative) {
  Plant p;
  p.sign(0) = -1.0;  // the plant's pitch response is reversed w.r.t. the model: K~ = diag(-1, 1, 1) 1/2 rho
  const LocalizationLawConfig cfg = config_for(p, 100);
  const LocalizationLaw law(cfg);
  const Eigen::Vector3d x(0.1, 0.2, 0.0);
  const Eigen::Matrix3d Kt = p.B(x) * law.K0(x(0), x(1), 0, 0) / (kU * kU);
  ASSERT_NEAR(Kt(0, 0), -0.5 * kRho, 1e-12);
  ASSERT_LT(Kt(0, 0) * cfg.k * cfg.kbar(0), -1.0);  // fast subsystem: mu^2 p^2 + 2 d mu p + 1 + k~ k has a root p > 0
  bool diverged = false;
  filtered_tracking_error(cfg, p, 0.01, 30.0, diverged);
  EXPECT_TRUE(diverged);
  // and the same plant with the right sign does not diverge (previous test): the sign is the cause
  p.sign(0) = 1.0;
  filtered_tracking_error(cfg, p, 0.01, 30.0, diverged);
  EXPECT_FALSE(diverged);
}

TEST(LocalizationLaw, SaturatesPerSurfaceLimits) {
  const Plant p;
  LocalizationLawConfig cfg = config_for(p, 100);
  cfg.limits.elevator = {-0.1, 0.05, 1};
  cfg.limits.aileron = {-0.02, 0.02, 1};
  const LocalizationLaw law(cfg);
  LawInputs in = inputs(Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(), Eigen::Vector3d(-0.5, 0.5, 0.0));
  const LawOutput o = law.evaluate(in);
  for (int j = 0; j < 2; ++j) {
    const aero::SurfaceLimits& l = j == 0 ? cfg.limits.elevator : cfg.limits.aileron;
    EXPECT_EQ(o.delta_rad(j), std::clamp(o.delta_unsaturated_rad(j), l.min_rad, l.max_rad));
  }
  EXPECT_TRUE(o.saturated[0] || o.saturated[1]);
  EXPECT_EQ(o.controls.delta_e_rad, o.delta_rad(0));
  EXPECT_EQ(o.controls.delta_a_rad, o.delta_rad(1));
  EXPECT_EQ(o.controls.delta_r_rad, o.delta_rad(2));
}

TEST(LocalizationLaw, HeadingErrorTakesTheShortWayRound) {
  const Plant p;
  const LocalizationLaw law(config_for(p, 100));
  const double deg = M_PI / 180;
  const LawOutput o = law.evaluate(inputs(Eigen::Vector3d(0, 0, -179 * deg), Eigen::Vector3d::Zero(),
                                          Eigen::Vector3d(0, 0, 179 * deg)));
  EXPECT_NEAR(o.error_rad(2), -2 * deg, 1e-12);
  EXPECT_NEAR(o.F(2), -2 * deg / 25.0, 1e-12);  // (15): tau^-2 e
}

TEST(LocalizationLaw, RealizabilityReportSolvesTwentyAndFlagsLimits) {
  const Plant p;
  const Eigen::Vector3d x(0.1, 0.2, 0.0), F(0.01, -0.02, 0.0), f = Plant::f(x, Eigen::Vector3d::Zero());
  aero::ControlLimits lim;
  lim.elevator = {-0.5, 0.5, 1};
  lim.aileron = {-0.5, 0.5, 1};
  lim.rudder = {-0.5, 0.5, 1};
  const RealizabilityReport r = check_realizability(F, f, p.B(x), lim);
  EXPECT_LT((p.B(x) * r.delta_a_rad - (F - f)).norm(), 1e-14);
  EXPECT_TRUE(r.realizable) << r.text;
  lim.rudder = {-1e-6, 1e-6, 1};
  EXPECT_FALSE(check_realizability(F, f, p.B(x), lim).realizable);
}

TEST(LocalizationLaw, DynamicPressureSchedulingKeepsTheLoopGainAcrossConditions) {
  const Plant p;
  LocalizationLawConfig cfg = config_for(p, 100);
  cfg.scheduling = GainScheduling::DynamicPressure;
  cfg.rho_design_kg_m3 = kRho;
  const LocalizationLaw sched(cfg);
  const LocalizationLaw paper(config_for(p, 100));
  const Eigen::Vector3d x(0.1, 0.3, 0.2);
  // at the design condition (rho = rho_d, V = u) the two forms agree
  const LawInputs in = inputs(x, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero());
  EXPECT_LT((sched.evaluate(in).K1_diag - paper.evaluate(in).K1_diag).norm(), 1e-15);
  // at another density and speed, B K0 K1 = 1/2 rho_d k kbar (B scales with the actual 1/2 rho V^2)
  LawInputs in2 = in;
  in2.rho_kg_m3 = 0.4;
  in2.V_m_s = 90;
  in2.u_m_s = 89;
  const LawOutput o = sched.evaluate(in2);
  const Eigen::Matrix3d B2 = p.B(x) * (0.4 * 90 * 90) / (kRho * kU * kU);
  const Eigen::Matrix3d loop = B2 * o.K0 * o.K1_diag.asDiagonal();
  const Eigen::Matrix3d expected = 0.5 * kRho * 100 * cfg.kbar.asDiagonal().toDenseMatrix();
  EXPECT_LT((loop - expected).norm(), 1e-12 * expected.norm());
}

TEST(LocalizationLaw, RejectsBadInput) {
  const Plant p;
  LocalizationLawConfig cfg = config_for(p, 100);
  cfg.SLB1.col(2).setZero();
  EXPECT_THROW(LocalizationLaw{cfg}, std::invalid_argument);
  cfg = config_for(p, 100);
  cfg.kbar(1) = 0;
  EXPECT_THROW(LocalizationLaw{cfg}, std::invalid_argument);
  const LocalizationLaw law(config_for(p, 100));
  LawInputs in = inputs(Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero());
  in.u_m_s = 0;
  EXPECT_THROW(law.evaluate(in), std::domain_error);
}

}  // namespace
