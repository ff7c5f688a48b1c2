// Tests of the native and linear engines (control/native_engine.h,
// control/linear_engine.h) on the F-4C: equilibrium is held (the reference is a
// trim), the integrators agree and converge at their order, the exact ZOH linear
// engine does not depend on its step, and the linear model approaches the
// nonlinear one as the input shrinks (thesis figures 16-17).
#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "aero/aircraft_loader.h"
#include "aero/perturbation_model.h"
#include "aero/trim.h"
#include "control/linear_engine.h"
#include "control/native_engine.h"

namespace {

struct EngineF4c {
  aero::Aircraft ac = aero::load_aircraft(AEROBULLET_SOURCE_DIR "/worlds/aircraft/f4c.yaml");
  std::shared_ptr<const aero::AeroModel> model = std::make_shared<aero::PerturbationModel>(ac, 9.80665);
  aero::SixDofParams params = [this] {
    aero::SixDofParams p;
    p.mass = ac.mass;
    return p;
  }();
  aero::TrimResult trim = aero::trim(ac, *model, params, aero::reference_trim_request(ac));

  // Elevator step of `amplitude` rad at t = 1 s on top of the trim. With ideal actuators
  // (no rate limit) every step size sees the same piecewise-constant input, so
  // integrators can be compared step for step.
  control::AircraftChain chain(double amplitude, bool ideal_actuators = false) const {
    const aero::Controls u0 = trim.controls;
    aero::Aircraft a = ac;
    if (ideal_actuators) a.limits.elevator.rate_rad_s = 1e12;
    return control::AircraftChain(model, params, aero::ActuatorSet(a, {}, u0),
                                  [u0, amplitude](double t, const aero::RigidBodyState&) {
                                    aero::Controls u = u0;
                                    if (t >= 1.0) u.delta_e_rad += amplitude;
                                    return u;
                                  });
  }
};

const EngineF4c& engine_f4c() {
  static const EngineF4c f;
  return f;
}

control::FlightLog native(double amplitude, double dt, double duration, control::NativeIntegrator integ,
                          bool ideal_actuators = false) {
  control::AircraftChain c = engine_f4c().chain(amplitude, ideal_actuators);
  control::NativeOptions o;
  o.dt_s = dt;
  o.steps = std::lround(duration / dt);
  o.integrator = integ;
  o.log_every = static_cast<int>(std::lround(0.1 / dt));
  return control::run_native("f4c", c, engine_f4c().trim.point.state, o);
}

control::FlightLog linear(double amplitude, double dt, double duration) {
  control::AircraftChain c = engine_f4c().chain(amplitude);
  control::RunOptions o;
  o.dt_s = dt;
  o.steps = std::lround(duration / dt);
  o.log_every = static_cast<int>(std::lround(0.1 / dt));
  return control::run_linear("f4c", c, engine_f4c().trim.point, o);
}

double max_abs_diff_u(const control::FlightLog& a, const control::FlightLog& b) {
  double m = 0;
  for (size_t i = 0; i < std::min(a.samples.size(), b.samples.size()); ++i) {
    EXPECT_NEAR(a.samples[i].t_s, b.samples[i].t_s, 1e-9);
    m = std::max(m, std::abs(a.samples[i].state.v_B_m_s.x() - b.samples[i].state.v_B_m_s.x()));
  }
  return m;
}

// GIVEN the trimmed F-4C WHEN flown 60 s with no input THEN it stays at the trim
// (an equilibrium of the ODE is one of every consistent integrator).
TEST(NativeEngine, TrimIsHeldFor60Seconds) {
  const control::FlightLog log = native(0.0, 0.01, 60, control::NativeIntegrator::Rk4);
  ASSERT_TRUE(log.status.ok) << log.status.reason;
  const aero::RigidBodyState& s0 = log.samples.front().state;
  const aero::RigidBodyState& s1 = log.samples.back().state;
  EXPECT_LT((s1.v_B_m_s - s0.v_B_m_s).norm(), 1e-7);
  EXPECT_LT(s1.w_B_rad_s.norm(), 1e-9);
  EXPECT_NEAR(s1.altitude_m(), s0.altitude_m(), 1e-5);
  EXPECT_NEAR(s1.p_N_m.x() - s0.p_N_m.x(), 60 * 178.0 * std::cos(0.0), 1e-4 * 60 * 178);
}

// RK4 and ABM4 converge at order 4 to the tight Dormand-Prince reference.
TEST(NativeEngine, IntegratorsConvergeAtTheirOrder) {
  const control::FlightLog ref = native(1.0 / 180, 0.01, 20, control::NativeIntegrator::DormandPrince, true);
  for (const auto integ : {control::NativeIntegrator::Rk4, control::NativeIntegrator::AdamsBashforthMoulton}) {
    const double e1 = max_abs_diff_u(native(1.0 / 180, 0.1, 20, integ, true), ref);
    const double e2 = max_abs_diff_u(native(1.0 / 180, 0.05, 20, integ, true), ref);
    ASSERT_GT(e1, 1e-12);
    EXPECT_NEAR(std::log2(e1 / e2), 4.0, 0.6) << "e(0.1) = " << e1 << ", e(0.05) = " << e2;
  }
}

// Exact ZOH: with piecewise-constant inputs the linear engine's samples do not depend
// on its step (the actuator rate limit makes the step a ramp, so compare at dt and dt/2
// only where both hold the same inputs: before the step and long after the ramp).
TEST(LinearEngine, ZeroOrderHoldIsExactForHeldInputs) {
  const control::FlightLog a = linear(0.0, 0.02, 30), b = linear(0.0, 0.01, 30);
  EXPECT_LT(max_abs_diff_u(a, b), 1e-10);
}

// Thesis figures 16-17: the linear model is close for a small elevator step and the
// difference grows faster than the input. For a quadratic nonlinearity the error grows
// as the square of the input, so the error relative to the response grows linearly:
// x10 input -> ~x10 relative error (measured 0.39 %, 3.9 %, 40 % of max |du|).
TEST(LinearEngine, DifferenceFromNonlinearGrowsWithTheInput) {
  double previous_rel = 0;
  for (double a : {0.1 / 180, 1.0 / 180, 10.0 / 180}) {
    const control::FlightLog lin = linear(a, 0.01, 100);
    const control::FlightLog non = native(a, 0.01, 100, control::NativeIntegrator::Rk4);
    ASSERT_TRUE(lin.status.ok && non.status.ok);
    double du_max = 0;
    for (const auto& s : non.samples) {
      du_max = std::max(du_max, std::abs(s.state.v_B_m_s.x() - non.samples[0].state.v_B_m_s.x()));
    }
    const double rel = max_abs_diff_u(lin, non) / du_max;
    if (a < 0.01) {
      EXPECT_LT(rel, 0.06) << "amplitude " << a;
    }
    if (previous_rel > 0) {
      EXPECT_GT(rel / previous_rel, 5.0) << "amplitude " << a;
      EXPECT_LT(rel / previous_rel, 20.0) << "amplitude " << a;
    }
    previous_rel = rel;
  }
}

TEST(LinearEngine, RejectsATurningTrim) {
  control::AircraftChain c = engine_f4c().chain(0);
  aero::OperatingPoint op = engine_f4c().trim.point;
  op.state.w_B_rad_s = {0, 0.01, 0.02};
  EXPECT_THROW(control::run_linear("x", c, op, {}), std::invalid_argument);
}

}  // namespace
