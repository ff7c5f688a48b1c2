// Tests of the LQ tracker in the per-step chain (control/tracking_controller.h):
// the reference schedule, the linear engine against the discrete closed loop of
// the design model, and the nonlinear F-4C following a bank reference.
#include "control/tracking_controller.h"
#include "tests/test_constants.h"

#include <gtest/gtest.h>

#include <cmath>

#include "control/controller_factory.h"
#include "control/discretize.h"
#include "control/linear_engine.h"
#include "control/native_engine.h"
#include "tests/control/f4c_fixture.h"

namespace {

using test_f4c::context;
using test_f4c::f4c;

aero::ControllerSpec attitude_tracker() {
  aero::ControllerSpec s;
  s.kind = aero::ControllerKind::LqTracker;
  s.where = "t.yaml:9: field 'aircraft[0].controllers[0]'";
  s.states = {"u", "v", "w", "p", "q", "r", "theta", "phi"};
  s.inputs = {"delta_e", "delta_a", "delta_r", "thrust"};
  // Bryson's rule: 5 m/s, 0.2 rad/s, 2 deg (theta), 5 deg (phi), 10 deg surfaces, 20 kN thrust.
  s.Q_diag = {{"u", 0.04}, {"v", 0.04}, {"w", 0.04}, {"p", 25}, {"q", 25}, {"r", 25},
              {"theta", 1.0 / std::pow(2 * kDeg, 2)}, {"phi", 1.0 / std::pow(5 * kDeg, 2)}};
  s.R_diag = {{"delta_e", 1.0 / std::pow(10 * kDeg, 2)}, {"delta_a", 1.0 / std::pow(10 * kDeg, 2)},
              {"delta_r", 1.0 / std::pow(10 * kDeg, 2)}, {"thrust", 1.0 / 4e8}};
  s.reference = {{1.0, {{"phi", 10 * kDeg}}}, {20.0, {{"phi", 10 * kDeg}, {"theta", 1 * kDeg}}}};
  return s;
}

// Closed form of the schedule: zero before the first step, then the latest step's offsets.
TEST(TrackingController, ReferenceScheduleIsPiecewiseConstant) {
  const std::vector<aero::ReferenceStep> s = {{1.0, {{"phi", 0.2}}}, {3.0, {{"theta", 0.1}}}};
  const std::vector<std::string> states = {"theta", "phi"};
  EXPECT_EQ(control::reference_offsets(s, states, 0.5), Eigen::Vector2d(0, 0));
  EXPECT_EQ(control::reference_offsets(s, states, 1.0), Eigen::Vector2d(0, 0.2));
  EXPECT_EQ(control::reference_offsets(s, states, 3.5), Eigen::Vector2d(0.1, 0));
  EXPECT_THROW(control::reference_offsets({{0.0, {{"psi", 1.0}}}}, states, 1.0), std::invalid_argument);
}

// Two methods: the linear engine with the tracker in the chain equals the discrete
// closed loop of the design model, x+ = (Ad - Bd W) x + Bd H xbar(t) (the attitude
// model drops psi and the positions, on which no other state depends: exact).
TEST(TrackingController, LinearEngineEqualsTheDiscreteClosedLoop) {
  const double T = 0.02;
  const aero::ControllerSpec spec = attitude_tracker();
  const control::TrackingController design(spec, f4c().full, f4c().trim.point, T);
  const aero::Controls u0 = f4c().trim.controls;
  aero::Aircraft ideal = f4c().ac;
  for (aero::SurfaceLimits* l : {&ideal.limits.elevator, &ideal.limits.aileron, &ideal.limits.rudder}) *l = {-1, 1, 1e12};
  ideal.thrust.min_N = -1e9;
  ideal.thrust.max_N = 1e9;
  control::AircraftChain chain(f4c().model, f4c().params, aero::ActuatorSet(ideal, {}, u0),
                               control::make_command_source([u0](double) { return u0; },
                                                            control::make_controllers({spec}, context(T)),
                                                            f4c().params.wind_N_m_s));
  control::RunOptions o;
  o.dt_s = T;
  o.steps = 2000;
  const control::FlightLog log = control::run_linear("f4c", chain, f4c().trim.point, o);
  ASSERT_TRUE(log.status.ok) << log.status.reason;
  const aero::LinearModel m = f4c().full.select(spec.states, spec.inputs);
  const control::ZohMatrices d = control::zoh_matrices(m.A, m.B, T);
  const control::SteadyStateLqTracker& t = design.steady_state();
  Eigen::VectorXd x = Eigen::VectorXd::Zero(8);
  const Eigen::Matrix<double, 12, 1> x_trim = aero::euler_state_of(f4c().trim.point.state);
  double err = 0;
  for (std::size_t k = 0; k < log.samples.size(); ++k) {
    const Eigen::Matrix<double, 12, 1> xs = aero::euler_state_of(log.samples[k].state) - x_trim;
    err = std::max(err, (xs.head<8>() - x).cwiseAbs().maxCoeff());
    const Eigen::VectorXd xbar = control::reference_offsets(spec.reference, spec.states, static_cast<double>(k) * T);
    x = d.Ad * x + d.Bd * t.control(x, xbar);
  }
  EXPECT_LT(err, 1e-9);
  EXPECT_NEAR(x(7), 10 * kDeg, 0.1 * kDeg) << "bank reference held";
}

// The nonlinear aircraft (native RK4, the file's actuator limits): the bank reference of
// 10 deg is reached within 0.2 deg by t = 15 s and held; measured on this design.
TEST(TrackingController, NativeF4cFollowsTheBankReference) {
  const double T = 0.02;
  const aero::Controls u0 = f4c().trim.controls;
  control::AircraftChain chain(f4c().model, f4c().params, aero::ActuatorSet(f4c().ac, {}, u0),
                               control::make_command_source([u0](double) { return u0; },
                                                            control::make_controllers({attitude_tracker()}, context(T)),
                                                            f4c().params.wind_N_m_s));
  control::NativeOptions o;
  o.dt_s = T;
  o.steps = 1000;
  o.log_every = 25;
  const control::FlightLog log = control::run_native("f4c", chain, f4c().trim.point.state, o);
  ASSERT_TRUE(log.status.ok) << log.status.reason;
  for (const auto& s : log.samples) {
    if (s.t_s >= 15.0) {
      EXPECT_NEAR(aero::euler_state_of(s.state)(7), 10 * kDeg, 0.2 * kDeg) << "t " << s.t_s;
    }
  }
}

TEST(TrackingController, FiniteHorizonAndBadDesigns) {
  aero::ControllerSpec s = attitude_tracker();
  s.horizon_s = 10.0;
  const control::TrackingController fh(s, f4c().full, f4c().trim.point, 0.05);
  EXPECT_TRUE(fh.finite_horizon());
  EXPECT_EQ(fh.finite().K.size(), 200u);
  // The paper's 12 states with the three moment controls: not stabilizable (north and
  // down integrate the longitudinal motion, delta_e is its only input) -> steady state fails.
  aero::ControllerSpec p = attitude_tracker();
  p.states = {"u", "v", "w", "p", "q", "r", "theta", "phi", "psi", "north", "east", "down"};
  p.inputs = {"delta_e", "delta_a", "delta_r"};
  p.R_diag.pop_back();
  try {
    control::TrackingController bad(p, f4c().full, f4c().trim.point, 0.02);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("t.yaml:9"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("stabilizable"), std::string::npos) << e.what();
  }
  p.horizon_s = 5.0;  // the finite horizon always has a solution
  EXPECT_NO_THROW(control::TrackingController(p, f4c().full, f4c().trim.point, 0.05));
}

}  // namespace
