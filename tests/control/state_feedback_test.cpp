// Tests of state feedback and the LQR designed at the trim (control/state_feedback.h),
// flown through the per-step chain on the linear and native engines (F-4C).
#include "control/state_feedback.h"
#include "tests/test_constants.h"

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <cmath>

#include "control/controller_factory.h"
#include "control/discretize.h"
#include "control/linear_engine.h"
#include "control/native_engine.h"
#include "tests/control/f4c_fixture.h"

namespace {

using test_f4c::context;
using test_f4c::f4c;

aero::ControllerSpec longitudinal_lqr() {
  aero::ControllerSpec s;
  s.kind = aero::ControllerKind::Lqr;
  s.type = "lqr";
  s.where = "test.yaml:7: field 'aircraft[0].controllers[0]'";
  s.states = {"u", "w", "q", "theta"};
  s.inputs = {"delta_e"};
  s.Q_diag = {{"u", 1e-3}, {"w", 1e-3}, {"q", 1.0}, {"theta", 10.0}};
  s.R_diag = {{"delta_e", 1.0}};
  return s;
}

// Closed form: u = xi - K (x - x_ref) on the listed inputs; psi differences wrap.
TEST(StateFeedback, LawIsXiMinusKTimesTheDeviation) {
  control::StateFeedbackLaw law;
  law.states = {control::Signal::Theta, control::Signal::Psi};
  law.inputs = {aero::InputChannel::DeltaE, aero::InputChannel::DeltaA};
  law.K.resize(2, 2);
  law.K << 1.0, 2.0, 3.0, 4.0;
  law.x_ref = Eigen::Vector2d(0.1, 179.0 * kDeg);
  control::StateFeedbackController c(law, 0.01);
  control::SignalFrame z;
  z.x.setZero();
  z.x(6) = 0.15;
  z.x(8) = -179.0 * kDeg;  // 2 deg past the reference, across the +-180 deg seam
  const aero::Controls u = c.update(0, z, aero::Controls{0.01, 0.02, 0.03, 5.0});
  const double dth = 0.05, dpsi = 2.0 * kDeg;
  EXPECT_NEAR(u.delta_e_rad, 0.01 - (1.0 * dth + 2.0 * dpsi), 1e-14);
  EXPECT_NEAR(u.delta_a_rad, 0.02 - (3.0 * dth + 4.0 * dpsi), 1e-14);
  EXPECT_EQ(u.delta_r_rad, 0.03);
  EXPECT_EQ(u.thrust_N, 5.0);
}

TEST(StateFeedback, BadLawsAreClearErrors) {
  control::StateFeedbackLaw law;
  law.states = {control::Signal::Theta};
  law.inputs = {aero::InputChannel::DeltaE};
  law.K = Eigen::MatrixXd::Ones(1, 2);
  law.x_ref = Eigen::VectorXd::Zero(1);
  EXPECT_THROW(control::StateFeedbackController(law, 0.01), std::invalid_argument);  // K 1 x 2 for 1 state
  law.K = Eigen::MatrixXd::Constant(1, 1, NAN);
  EXPECT_THROW(control::StateFeedbackController(law, 0.01), std::invalid_argument);
}

// The discrete LQR's closed loop on its own model is stable, and the gain
// satisfies the DARE's optimality condition K = (R + Bd' S Bd)^-1 Bd' S Ad (second
// check of the design against the textbook formula, Franklin-Powell-Workman 9.2).
TEST(StateFeedback, LqrDesignAtTheTrimIsStableAndOptimal) {
  const double T = 0.02;
  const control::LqrDesign d = control::design_lqr(longitudinal_lqr(), f4c().full, f4c().trim.point, T);
  const control::ZohMatrices z = control::zoh_matrices(d.model.A, d.model.B, T);
  const Eigen::MatrixXd Kf =
      (Eigen::MatrixXd::Identity(1, 1) + z.Bd.transpose() * d.lqr.S * z.Bd).ldlt().solve(z.Bd.transpose() * d.lqr.S * z.Ad);
  EXPECT_LT((Kf - d.law.K).cwiseAbs().maxCoeff(), 1e-9 * d.law.K.cwiseAbs().maxCoeff());
  const Eigen::VectorXcd poles = (z.Ad - z.Bd * d.law.K).eigenvalues();
  for (Eigen::Index i = 0; i < poles.size(); ++i) EXPECT_LT(std::abs(poles(i)), 1.0);
  EXPECT_NEAR(d.law.x_ref(3), aero::euler_state_of(f4c().trim.point.state)(6), 1e-15);
}

// Unknown names, a missing weight and an unstabilizable choice (psi alone with the
// elevator: the longitudinal control cannot move the heading's zero root) name the
// scenario field.
TEST(StateFeedback, IllPosedDesignsNameTheField) {
  aero::ControllerSpec s = longitudinal_lqr();
  s.states = {"u", "w", "q", "thetta"};
  EXPECT_THROW(control::design_lqr(s, f4c().full, f4c().trim.point, 0.02), std::invalid_argument);
  s = longitudinal_lqr();
  s.states = {"psi"};
  s.Q_diag = {{"psi", 1.0}};
  try {
    control::design_lqr(s, f4c().full, f4c().trim.point, 0.02);
    FAIL() << "expected an error";
  } catch (const std::exception& e) {
    EXPECT_NE(std::string(e.what()).find("test.yaml:7"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("stabiliz"), std::string::npos) << e.what();
  }
  control::ControllerContext cc = context(0.02);
  cc.trimmed = false;
  EXPECT_THROW(control::make_controller(longitudinal_lqr(), cc), std::invalid_argument);
}

// Two methods: the linear engine with the LQR in the chain equals the discrete
// closed loop (Ad - Bd K) of the design model, after an elevator pulse (the f4c
// file has constant density: the longitudinal states evolve on their own).
TEST(StateFeedback, LinearEngineWithLqrEqualsTheDiscreteClosedLoop) {
  const double T = 0.02, pulse = -1.0 * kDeg;
  const control::LqrDesign d = control::design_lqr(longitudinal_lqr(), f4c().full, f4c().trim.point, T);
  const aero::Controls u0 = f4c().trim.controls;
  aero::Aircraft ideal = f4c().ac;
  ideal.limits.elevator = {-1.0, 1.0, 1e12};
  control::AircraftChain chain(f4c().model, f4c().params, aero::ActuatorSet(ideal, {}, u0),
                               control::make_command_source(
                                   [u0, pulse](double t) {
                                     aero::Controls u = u0;
                                     if (t >= 0.5 && t < 1.5) u.delta_e_rad += pulse;
                                     return u;
                                   },
                                   control::make_controllers({longitudinal_lqr()}, context(T)),
                                   f4c().params.wind_N_m_s));
  control::RunOptions o;
  o.dt_s = T;
  o.steps = 1500;
  const control::FlightLog log = control::run_linear("f4c", chain, f4c().trim.point, o);
  ASSERT_TRUE(log.status.ok) << log.status.reason;
  const control::ZohMatrices z = control::zoh_matrices(d.model.A, d.model.B, T);
  const Eigen::MatrixXd Acl = z.Ad - z.Bd * d.law.K;
  Eigen::VectorXd x = Eigen::VectorXd::Zero(4);
  const Eigen::Matrix<double, 12, 1> x_trim = aero::euler_state_of(f4c().trim.point.state);
  double err = 0, peak = 0;
  for (std::size_t k = 0; k < log.samples.size(); ++k) {
    const Eigen::Matrix<double, 12, 1> xs = aero::euler_state_of(log.samples[k].state) - x_trim;
    const Eigen::Vector4d xe(xs(0), xs(2), xs(4), xs(6));
    err = std::max(err, (xe - x).cwiseAbs().maxCoeff());
    peak = std::max(peak, std::abs(x(3)));
    const double t = static_cast<double>(k) * T;
    x = Acl * x + z.Bd * ((t >= 0.5 && t < 1.5) ? pulse : 0.0);
  }
  EXPECT_GT(peak, 1e-3);
  EXPECT_LT(err, 1e-9);
  EXPECT_LT(std::abs(x(3)), 0.05 * peak) << "regulated back toward the trim (the lightly weighted speed mode is slow)";
}

// The nonlinear aircraft: a lateral LQR with a heading setpoint of +10 deg turns
// the F-4C onto the new heading and rolls it level again (a non-trim start of the
// regulator: psi 10 deg off is an equilibrium of the straight flight). Measured:
// heading within 0.1 deg of the setpoint and bank within 0.1 deg after 60 s.
TEST(StateFeedback, NativeLateralLqrTurnsToAHeadingSetpoint) {
  aero::ControllerSpec s;
  s.kind = aero::ControllerKind::Lqr;
  s.states = {"v", "p", "r", "phi", "psi"};
  s.inputs = {"delta_a", "delta_r"};
  s.Q_diag = {{"v", 1e-3}, {"p", 1.0}, {"r", 1.0}, {"phi", 1.0}, {"psi", 4.0}};
  s.R_diag = {{"delta_a", 10.0}, {"delta_r", 10.0}};
  s.setpoint = {{"psi", 10.0 * kDeg}};
  const double T = 0.02;
  const aero::Controls u0 = f4c().trim.controls;
  control::AircraftChain chain(f4c().model, f4c().params, aero::ActuatorSet(f4c().ac, {}, u0),
                               control::make_command_source([u0](double) { return u0; },
                                                            control::make_controllers({s}, context(T)),
                                                            f4c().params.wind_N_m_s));
  control::NativeOptions o;
  o.dt_s = T;
  o.steps = 3000;
  o.log_every = 50;
  const control::FlightLog log = control::run_native("f4c", chain, f4c().trim.point.state, o);
  ASSERT_TRUE(log.status.ok) << log.status.reason;
  const Eigen::Matrix<double, 12, 1> x = aero::euler_state_of(log.samples.back().state);
  double max_bank = 0;
  for (const auto& smp : log.samples) max_bank = std::max(max_bank, std::abs(aero::euler_state_of(smp.state)(7)));
  EXPECT_NEAR(x(8), 10.0 * kDeg, 0.1 * kDeg);
  EXPECT_NEAR(x(7), 0.0, 0.1 * kDeg);
  EXPECT_GT(max_bank, 2.0 * kDeg) << "it turned by banking";
}

}  // namespace
