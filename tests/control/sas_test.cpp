// Tests of the SAS loops (control/sas.h), the sampled controller and the
// command composition (control/controller.h), and the controller factory
// (control/controller_factory.h), on the F-4C of worlds/aircraft/f4c.yaml.
#include "control/sas.h"
#include "tests/test_constants.h"

#include <gtest/gtest.h>

#include <cmath>

#include "aero/modes.h"
#include "control/controller_factory.h"
#include "control/discretize.h"
#include "control/feedback.h"
#include "control/linear_engine.h"
#include "control/native_engine.h"
#include "control/state_space.h"
#include "tests/control/f4c_fixture.h"

namespace {

using test_f4c::f4c;

control::SignalFrame frame_with(control::Signal s, double value) {
  control::SignalFrame f;
  f.x.setZero();
  if (static_cast<int>(s) < 12) f.x(static_cast<int>(s)) = value;
  return f;
}

// Closed form: a step e held from k = 0 through the ZOH-exact washout gives
// z_f[k] = e a^k, a = exp(-T / tau) (z_lp[k] = e (1 - a^k)).
TEST(Sas, WashoutOfAHeldStepDecaysAsTheClosedForm) {
  const double T = 0.02, tau = 1.5, K = 0.7, e = 0.1;
  control::SasController c({control::yaw_damper_loop(K, tau)}, T);
  const control::SignalFrame z = frame_with(control::Signal::R, e);
  for (int k = 0; k < 200; ++k) {
    const double du = c.update(k * T, z, aero::Controls{}).delta_r_rad;
    EXPECT_NEAR(du, -K * e * std::pow(std::exp(-T / tau), k), 1e-15) << "k = " << k;
  }
}

// u = xi - K (z - z_ref) on the channel of the loop only; heading differences wrap
// (359 deg against 1 deg is -2 deg: the short way round).
TEST(Sas, LoopActsOnItsChannelAndHeadingWraps) {
  control::SasController c({control::heading_hold_loop(2.0, 1.0 * kDeg)}, 0.01);
  aero::Controls xi{0.01, 0.02, 0.03, 1000.0};
  const aero::Controls u = c.update(0.0, frame_with(control::Signal::Psi, 359.0 * kDeg), xi);
  EXPECT_NEAR(u.delta_a_rad, 0.02 - 2.0 * (-2.0 * kDeg), 1e-14);
  EXPECT_EQ(u.delta_e_rad, 0.01);
  EXPECT_EQ(u.delta_r_rad, 0.03);
  EXPECT_EQ(u.thrust_N, 1000.0);
}

TEST(Sas, BadLoopsAreClearErrors) {
  EXPECT_THROW(control::SasController({}, 0.01), std::invalid_argument);
  EXPECT_THROW(control::SasController({control::pitch_damper_loop(NAN)}, 0.01), std::invalid_argument);
  EXPECT_THROW(control::SasController({control::yaw_damper_loop(1.0, -1.0)}, 0.01), std::invalid_argument);
  EXPECT_THROW(control::SasController({control::pitch_damper_loop(1.0)}, 0.0), std::invalid_argument);
}

// A controller that counts its samples.
class Counter final : public control::Controller {
 public:
  explicit Counter(double T) : T_(T) {}
  aero::Controls update(double t, const control::SignalFrame&, const aero::Controls& xi) override {
    times.push_back(t);
    aero::Controls u = xi;
    u.delta_e_rad += static_cast<double>(times.size());
    return u;
  }
  double period_s() const override { return T_; }
  std::string describe() const override { return "counter"; }
  std::vector<double> times;

 private:
  double T_;
};

// Sampling by time: called every Bullet substep (5 ms) with a 50 ms period, the
// controller runs at 0, 50, 100 ms and its action is held in between, while
// the incoming command xi still passes through.
TEST(SampledController, SamplesByTimeAndHoldsItsAction) {
  auto owned = std::make_unique<Counter>(0.05);
  Counter* counter = owned.get();
  control::SampledController s(std::move(owned));
  const control::SignalFrame z = frame_with(control::Signal::U, 0.0);
  for (int k = 0; k <= 30; ++k) {
    const double t = k * 0.005;
    const aero::Controls u = s.step(t, z, aero::Controls{0.5 * t, 0, 0, 0});
    const double held = std::floor(t / 0.05 + 1e-9) + 1.0;  // samples so far
    EXPECT_NEAR(u.delta_e_rad, 0.5 * t + held, 1e-12) << "t = " << t;
  }
  ASSERT_EQ(counter->times.size(), 4u);
  for (int i = 0; i < 4; ++i) EXPECT_NEAR(counter->times[static_cast<std::size_t>(i)], 0.05 * i, 1e-12);
}

TEST(ControllerFactory, SamplePeriodMustBeAWholeNumberOfSteps) {
  aero::ControllerSpec spec;
  spec.where = "s.yaml:3: field 'aircraft[0].controllers[0]'";
  spec.sample_rate_hz = 30.0;
  try {
    control::sample_period_s(spec, 0.01);
    FAIL() << "expected an error";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("s.yaml:3"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("whole multiple"), std::string::npos) << e.what();
  }
  spec.sample_rate_hz = 25.0;
  EXPECT_NEAR(control::sample_period_s(spec, 0.01), 0.04, 1e-15);
  spec.sample_rate_hz = 0.0;
  EXPECT_EQ(control::sample_period_s(spec, 0.01), 0.01);
}

// Which sign stabilizes each F-4C loop (u = xi - K z, Cook's signs in the file):
// the closed-loop modes of the linearized aircraft with the loop closed
// (feedback.h), against the open loop.
double zeta_of(const aero::LinearModel& m, const std::vector<control::SingleLoop>& loops, const std::string& mode) {
  const control::StateSpace sys = control::make_state_space(m.A, m.B, m.states, m.inputs);
  const control::StateSpace cl = control::close_loops(sys, loops);
  return aero::find_mode(aero::modal_analysis(cl.A, cl.state_names, 178.0), mode)->zeta;
}

TEST(Sas, F4cLoopSignsThatStabilize) {
  const aero::LinearModel lon = aero::longitudinal(f4c().full), lat = aero::lateral(f4c().full);
  const double zp0 = zeta_of(lon, {}, "phugoid"), zs0 = zeta_of(lon, {}, "short_period");
  // Pitch attitude (thesis 5.3 with its K_theta = 0.1 magnitude): negative K damps the phugoid.
  EXPECT_GT(zeta_of(lon, {{"theta", "delta_e", -0.1}}, "phugoid"), 3.0 * zp0);
  EXPECT_LT(zeta_of(lon, {{"theta", "delta_e", +0.1}}, "phugoid"), zp0);
  // Pitch damper: negative K on q raises the short-period damping.
  EXPECT_GT(zeta_of(lon, {{"q", "delta_e", -0.2}}, "short_period"), zs0 + 0.1);
  EXPECT_LT(zeta_of(lon, {{"q", "delta_e", +0.2}}, "short_period"), zs0);
  // Yaw damper (no washout here): the sign of N_delta_r decides.
  const double zd0 = zeta_of(lat, {}, "dutch_roll");
  const double N_dr = f4c().full.B(f4c().full.state_index("r"), f4c().full.input_index("delta_r"));
  const double K_r = N_dr < 0 ? -1.0 : 1.0;
  EXPECT_GT(zeta_of(lat, {{"r", "delta_r", K_r}}, "dutch_roll"), zd0 + 0.1) << "N_delta_r = " << N_dr;
}

// Two methods: the linear engine flying the chain with a pitch-attitude SAS
// (controller sampled each step, input held: discrete feedback) equals the
// discrete closed loop x_{k+1} = (Ad - Bd K c) x_k + Bd xi_k of the longitudinal
// model (exact ZOH, discretize.h): the f4c file has constant density, so the
// longitudinal states evolve on their own.
TEST(Sas, LinearEngineClosedLoopEqualsTheDiscreteClosedLoopModel) {
  const double dt = 0.02, K = -0.1, step = -1.0 * kDeg;
  aero::ControllerSpec spec;
  spec.type = "pitch_attitude";
  spec.loops = {{"theta", aero::InputChannel::DeltaE, K, 0.0, 0.0}};
  control::ControllerContext cc;
  cc.model = f4c().model.get();
  cc.params = f4c().params;
  cc.trim = f4c().trim.point;
  cc.engine_dt_s = dt;
  const aero::Controls u0 = f4c().trim.controls;
  aero::Aircraft ideal = f4c().ac;
  ideal.limits.elevator.rate_rad_s = 1e12;
  ideal.limits.elevator.max_rad = 1.0;
  ideal.limits.elevator.min_rad = -1.0;
  control::AircraftChain chain(
      f4c().model, f4c().params, aero::ActuatorSet(ideal, {}, u0),
      control::make_command_source(
          [u0, step](double t) {
            aero::Controls u = u0;
            if (t >= 0.5) u.delta_e_rad += step;
            return u;
          },
          control::make_controllers({spec}, cc), f4c().params.wind_N_m_s));
  control::RunOptions o;
  o.dt_s = dt;
  o.steps = 1000;
  const control::FlightLog log = control::run_linear("f4c", chain, f4c().trim.point, o);
  ASSERT_TRUE(log.status.ok) << log.status.reason;

  const aero::LinearModel lon = aero::longitudinal(f4c().full);
  const control::ZohMatrices d = control::zoh_matrices(lon.A, lon.B.col(0), dt);
  Eigen::RowVector4d c(0, 0, 0, 1);
  const Eigen::Matrix4d Acl = d.Ad - d.Bd * K * c;
  Eigen::Vector4d x = Eigen::Vector4d::Zero();
  const Eigen::Matrix<double, 12, 1> x_trim = aero::euler_state_of(f4c().trim.point.state);
  double max_err = 0, max_theta = 0;
  for (std::size_t k = 0; k < log.samples.size(); ++k) {
    const Eigen::Matrix<double, 12, 1> xs = aero::euler_state_of(log.samples[k].state) - x_trim;
    const Eigen::Vector4d x_engine(xs(0), xs(2), xs(4), xs(6));
    max_err = std::max(max_err, (x_engine - x).cwiseAbs().maxCoeff());
    max_theta = std::max(max_theta, std::abs(x(3)));
    const double xi = (static_cast<double>(k) * dt >= 0.5) ? step : 0.0;
    x = Acl * x + d.Bd * xi;
  }
  EXPECT_GT(max_theta, 0.005);
  EXPECT_LT(max_err, 1e-9) << "largest difference of u, w, q, theta";
}

// The nonlinear aircraft (native RK4) with the same SAS, small input: close to
// the linear closed loop (thesis figs. 16-17 logic, now closed loop), and the
// SAS holds the attitude: theta settles near its trim value while the open
// loop's phugoid is still swinging.
TEST(Sas, NativeClosedLoopFollowsTheLinearOneForASmallInput) {
  const double dt = 0.01;
  aero::ControllerSpec spec;
  spec.loops = {{"theta", aero::InputChannel::DeltaE, -0.1, 0.0, 0.0}};
  control::ControllerContext cc;
  cc.model = f4c().model.get();
  cc.params = f4c().params;
  cc.trim = f4c().trim.point;
  cc.engine_dt_s = dt;
  const aero::Controls u0 = f4c().trim.controls;
  const auto run = [&](bool linear, bool sas) {
    control::AircraftChain chain(
        f4c().model, f4c().params, aero::ActuatorSet(f4c().ac, {}, u0),
        control::make_command_source(
            [u0](double t) {
              aero::Controls u = u0;
              if (t >= 1.0 && t < 3.0) u.delta_e_rad -= 0.2 * kDeg;
              return u;
            },
            sas ? control::make_controllers({spec}, cc) : std::vector<std::shared_ptr<control::SampledController>>{},
            f4c().params.wind_N_m_s));
    control::NativeOptions o;
    o.dt_s = dt;
    o.steps = 6000;
    o.log_every = 10;
    return linear ? control::run_linear("f4c", chain, f4c().trim.point, o)
                  : control::run_native("f4c", chain, f4c().trim.point.state, o);
  };
  const control::FlightLog lin = run(true, true), non = run(false, true), open = run(false, false);
  const double theta0 = aero::euler_state_of(f4c().trim.point.state)(6);
  double peak = 0, diff = 0;
  for (std::size_t k = 0; k < non.samples.size(); ++k) {
    const double a = aero::euler_state_of(non.samples[k].state)(6) - theta0;
    const double b = aero::euler_state_of(lin.samples[k].state)(6) - theta0;
    peak = std::max(peak, std::abs(a));
    diff = std::max(diff, std::abs(a - b));
  }
  EXPECT_LT(diff, 0.05 * peak) << "peak " << peak;
  // Largest theta excursion over 20..60 s, after the pulse: the lightly damped open-loop
  // phugoid (zeta 0.09, period 82 s) swings to 3.8 mrad at 35 s; with the SAS the
  // phugoid becomes a slow real (speed) mode and theta stays within 1.3 mrad (measured).
  const auto late_excursion = [&](const control::FlightLog& l) {
    double m = 0;
    for (const auto& s : l.samples) {
      if (s.t_s >= 20.0) m = std::max(m, std::abs(aero::euler_state_of(s.state)(6) - theta0));
    }
    return m;
  };
  EXPECT_LT(late_excursion(non), 0.5 * late_excursion(open))
      << "closed " << late_excursion(non) << " open " << late_excursion(open);
}

}  // namespace
