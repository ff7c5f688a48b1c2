// The runtime guards (control/run_guards.h) on every engine: each guard stops
// the run at a time computed independently of the guard (a closed form, or the
// same flight logged without the guard: the first logged sample beyond the
// limit), the status names what, the aircraft and the value vs the limit, and
// the log keeps every sample up to that moment.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <memory>
#include <string>

#include "aero/aero_model_factory.h"
#include "tests/test_constants.h"
#include "aero/aircraft_loader.h"
#include "aero/scenario_loader.h"
#include "aero/trim.h"
#include "control/linear_engine.h"
#include "control/native_engine.h"
#include "plugin/bullet_engine.h"
#include "plugin/scenario_runner.h"

namespace {

const aero::EngineKind kEngines[] = {aero::EngineKind::Bullet, aero::EngineKind::Native, aero::EngineKind::Linear};

// A Navion scenario (coefficient model: alpha in [-10, 15] deg, |beta| <= 20 deg).
std::string navion(const std::string& trim, const std::string& inputs, double duration_s, const std::string& guards,
                   const std::string& ground = "") {
  return "aircraft:\n  - name: navion\n    file: aircraft/navion.yaml\n    model: coefficient\n"
         "    initial:\n      trim: " + trim + "\n    inputs:\n" + inputs +
         "simulation:\n  duration_s: " + std::to_string(duration_s) + "\n  dt_s: 0.01\n" +
         (guards.empty() ? "" : "  guards: " + guards + "\n") +
         (ground.empty() ? "" : "  world:\n    ground: " + ground + "\n");
}

control::FlightLog fly_guarded(const std::string& text, aero::EngineKind engine) {
  const aero::Scenario s = aero::load_scenario_from_string(text, kWorlds + "/guard_test.yaml", kWorlds);
  plugin::RunOverrides o;
  o.engine = engine;
  return plugin::run_scenario(s, o).front();
}

// First logged time at which pred(sample) holds; NaN if never.
template <class Pred>
double first_time(const control::FlightLog& log, Pred pred) {
  for (const auto& s : log.samples) {
    if (pred(s)) return s.t_s;
  }
  return std::nan("");
}

void expect_stopped(const control::FlightLog& log, double t_s, const std::string& what) {
  EXPECT_FALSE(log.status.ok) << log.engine;
  EXPECT_NEAR(log.status.t_s, t_s, 1e-9) << log.engine << ": " << log.status.reason;
  EXPECT_NE(log.status.reason.find("navion: "), std::string::npos) << log.status.reason;  // which aircraft
  EXPECT_NE(log.status.reason.find(what), std::string::npos) << log.status.reason;
  ASSERT_FALSE(log.samples.empty());
  // The log is kept up to the moment: one sample per step before t_s.
  EXPECT_NEAR(log.samples.back().t_s, t_s - 0.01, 1e-9) << log.engine;
}

// Alpha beyond the model's stated validity (alpha_max 15 deg): a 15 deg
// nose-up elevator step (steady Delta alpha = -Cmde / Cma * 15 deg = 20 deg).
// Expected time: the same flight with on_validity warn, first sample whose
// logged alpha exceeds 15 deg, on the same engine; and Bullet within 0.05 s of
// the native run (first-order integrator), the linear model within 0.3 s.
TEST(RunGuards, AlphaBeyondValidityStopsEveryEngine) {
  const std::string trim = "{mode: level, speed_m_s: 53.6, altitude_m: 1000}";
  const std::string in = "      - {channel: delta_e, type: step, amplitude_deg: -15, t_start_s: 0.5}\n";
  double t_native = 0;
  for (aero::EngineKind e : {aero::EngineKind::Native, aero::EngineKind::Bullet, aero::EngineKind::Linear}) {
    const control::FlightLog warn = fly_guarded(navion(trim, in, 4.0, "{on_validity: warn}"), e);
    ASSERT_TRUE(warn.status.ok) << warn.status.reason;
    const double t = first_time(warn, [](const control::FlightSample& s) { return s.air.alpha_rad > 15 * kDeg; });
    ASSERT_TRUE(std::isfinite(t)) << warn.engine << ": alpha never crossed";
    ASSERT_EQ(warn.warnings.size(), 1u) << warn.engine;  // the first crossing only
    EXPECT_NE(warn.warnings[0].find("alpha"), std::string::npos) << warn.warnings[0];
    EXPECT_NE(warn.warnings[0].find("above the model's validity alpha_max 15 deg"), std::string::npos)
        << warn.warnings[0];
    const control::FlightLog stop = fly_guarded(navion(trim, in, 4.0, ""), e);  // on_validity: stop is the default
    expect_stopped(stop, t, "above the model's validity alpha_max 15 deg");
    if (e == aero::EngineKind::Native) t_native = t;
    if (e == aero::EngineKind::Bullet) {
      EXPECT_NEAR(t, t_native, 0.05);
    }
    if (e == aero::EngineKind::Linear) {
      EXPECT_NEAR(t, t_native, 0.3);
    }
  }
}

// |beta| beyond beta_max 20 deg: a 28 deg rudder step (steady beta ~ -Cndr / Cnb * 28 deg = 28 deg).
TEST(RunGuards, BetaBeyondValidityStopsEveryEngine) {
  const std::string trim = "{mode: level, speed_m_s: 53.6, altitude_m: 1000}";
  const std::string in = "      - {channel: delta_r, type: step, amplitude_deg: 28, t_start_s: 0.2}\n";
  for (aero::EngineKind e : kEngines) {
    const control::FlightLog warn = fly_guarded(navion(trim, in, 6.0, "{on_validity: warn}"), e);
    ASSERT_TRUE(warn.status.ok) << warn.status.reason;
    const double t = first_time(warn, [](const control::FlightSample& s) { return std::abs(s.air.beta_rad) > 20 * kDeg; });
    ASSERT_TRUE(std::isfinite(t)) << warn.engine << ": beta never crossed";
    expect_stopped(fly_guarded(navion(trim, in, 6.0, ""), e), t, "beyond the model's validity beta_max 20 deg");
  }
}

// The airspeed floor: trimmed at 53.6 m/s, thrust cut to zero (-339 lb), the
// floor at 50 m/s. Expected: first logged airspeed below 50 m/s of the run
// with the floor off (min_airspeed_m_s: 0).
TEST(RunGuards, AirspeedFloorStopsEveryEngine) {
  const std::string trim = "{mode: level, speed_m_s: 53.6, altitude_m: 1000}";
  const std::string in = "      - {channel: thrust, type: step, amplitude_lb: -339, t_start_s: 0}\n";
  double t_native = 0;
  for (aero::EngineKind e : {aero::EngineKind::Native, aero::EngineKind::Bullet, aero::EngineKind::Linear}) {
    const control::FlightLog free = fly_guarded(navion(trim, in, 20.0, "{min_airspeed_m_s: 0}"), e);
    ASSERT_TRUE(free.status.ok) << free.status.reason;
    const double t = first_time(free, [](const control::FlightSample& s) { return s.air.V_m_s < 50.0; });
    ASSERT_TRUE(std::isfinite(t)) << free.engine;
    expect_stopped(fly_guarded(navion(trim, in, 20.0, "{min_airspeed_m_s: 50}"), e), t, "below the floor min_airspeed_m_s = 50");
    if (e == aero::EngineKind::Native) t_native = t;
    if (e != aero::EngineKind::Native) {
      EXPECT_NEAR(t, t_native, 0.5) << free.engine;
    }
  }
}

// Ground contact: a trimmed straight descent, gamma = -3 deg at 53.6 m/s from
// 20 m to a ground at 0 m: the CG reaches the ground at t* = 20 / (53.6 sin 3 deg)
// = 7.13 s (closed form: the trim holds the path). The linear engine stops at
// the first step at or after t*, the native one within 0.1 s; Bullet's box (the Navion's equivalent box)
// touches before the CG gets there: within [t* - 1 s, t* + dt].
TEST(RunGuards, GroundContactStopsEveryEngine) {
  const double t_star = 20.0 / (53.6 * std::sin(3 * kDeg));
  const std::string trim = "{mode: climb, speed_m_s: 53.6, altitude_m: 20, gamma_deg: -3}";
  for (aero::EngineKind e : kEngines) {
    const control::FlightLog log = fly_guarded(navion(trim, "      []\n", 10.0, "", "{enabled: true, altitude_m: 0}"), e);
    EXPECT_FALSE(log.status.ok);
    EXPECT_NE(log.status.reason.find("ground"), std::string::npos) << log.status.reason;
    EXPECT_NE(log.status.reason.find("navion: "), std::string::npos) << log.status.reason;
    if (e == aero::EngineKind::Bullet) {
      EXPECT_GT(log.status.t_s, t_star - 1.0);
      EXPECT_LE(log.status.t_s, t_star + 0.01 + 1e-9);
    } else if (e == aero::EngineKind::Linear) {
      // x*(t) = x* + f* t exactly: the first step at or after t*.
      EXPECT_NEAR(log.status.t_s, std::ceil(t_star / 0.01) * 0.01, 1e-9) << log.engine;
    } else {
      // The nonlinear path leaves the trim slowly as the air thickens on the way
      // down (ISA density +0.2 % over 20 m): measured 7.17 s, within 0.1 s of t*.
      EXPECT_NEAR(log.status.t_s, t_star, 0.1) << log.engine;
      EXPECT_GE(log.status.t_s, t_star - 1e-9) << log.engine;
    }
    EXPECT_LT(log.samples.back().t_s, log.status.t_s);
  }
}

// Saturation: an elevator command of -40 deg (limit -25 deg) from t = 0.5 s,
// max_saturation_s 1: the command has been beyond the limit for exactly 1 s at
// t = 1.5 s, and the step that starts there would exceed it: stop at 1.5 s on
// every engine (closed form: t_start + max_saturation_s).
TEST(RunGuards, SaturationLongerThanAllowedStopsEveryEngine) {
  const std::string trim = "{mode: level, speed_m_s: 53.6, altitude_m: 1000}";
  const std::string in = "      - {channel: delta_e, type: step, amplitude_deg: -40, t_start_s: 0.5}\n";
  for (aero::EngineKind e : kEngines) {
    const control::FlightLog log = fly_guarded(navion(trim, in, 3.0, "{max_saturation_s: 1, on_validity: warn}"), e);
    EXPECT_FALSE(log.status.ok) << log.engine;
    EXPECT_NEAR(log.status.t_s, 1.5, 1e-9) << log.engine << ": " << log.status.reason;
    for (const char* part : {"navion: ", "saturated", "delta_e", "beyond the min -25 deg", "since t = 0.5 s",
                             "max_saturation_s = 1 s"}) {
      EXPECT_NE(log.status.reason.find(part), std::string::npos) << part << " not in: " << log.status.reason;
    }
    // Native, linear: the last sample is the step before; Bullet logs the failing
    // step's first substep (its state is the one before the step) before it sees the status.
    EXPECT_NEAR(log.samples.back().t_s, e == aero::EngineKind::Bullet ? 1.5 : 1.49, 1e-9) << log.engine;
  }
}

// ---- guards fed by the chain directly (no scenario can write a NaN) ----

struct NavionChain {
  aero::Aircraft aircraft = aero::load_aircraft(kWorlds + "/aircraft/navion.yaml");
  std::shared_ptr<const aero::AeroModel> model = aero::make_aero_model(aircraft, aero::AeroModelKind::Coefficient, 9.80665);
  aero::SixDofParams params;
  aero::TrimResult trim;
  NavionChain() {
    params.mass = aircraft.mass;
    aero::TrimRequest r = aero::reference_trim_request(aircraft);
    r.altitude_m = 1000;
    trim = aero::trim(aircraft, *model, params, r);
  }
  // command: the trim controls, NaN on delta_a from t >= t_nan_command; gust NaN from call n_nan_gust on.
  std::unique_ptr<control::AircraftChain> make(double t_nan_command, int n_nan_gust) {
    const aero::Controls u0 = trim.controls;
    auto calls = std::make_shared<int>(0);
    control::GustSource gust = [calls, n_nan_gust](double, double, double) {
      return ++*calls >= n_nan_gust ? Eigen::Vector3d(std::nan(""), 0, 0) : Eigen::Vector3d::Zero();
    };
    return std::make_unique<control::AircraftChain>(
        model, params, aero::ActuatorSet(aircraft, {}, u0),
        [u0, t_nan_command](double t, const aero::RigidBodyState&) {
          aero::Controls u = u0;
          if (t >= t_nan_command) u.delta_a_rad = std::nan("");
          return u;
        },
        gust);
  }
};

std::vector<control::FlightLog> run_on(aero::EngineKind e, NavionChain& n, control::AircraftChain& chain) {
  control::RunOptions o;
  o.dt_s = 0.01;
  o.steps = 100;
  if (e == aero::EngineKind::Native) {
    control::NativeOptions no;
    static_cast<control::RunOptions&>(no) = o;
    return {control::run_native("navion", chain, n.trim.point.state, no)};
  }
  if (e == aero::EngineKind::Linear) return {control::run_linear("navion", chain, n.trim.point, o)};
  plugin::BulletOptions bo;
  static_cast<control::RunOptions&>(bo) = o;
  return plugin::run_bullet({{"navion", &chain, n.trim.point.state}}, bo);
}

// A controller output that goes NaN at t = 0.3 s stops every engine at 0.3 s,
// naming the channel, before the NaN reaches the actuators or the state.
TEST(RunGuards, NonFiniteControllerOutputStopsEveryEngine) {
  NavionChain n;
  ASSERT_TRUE(n.trim.converged) << n.trim.message;
  for (aero::EngineKind e : kEngines) {
    auto chain = n.make(0.3, std::numeric_limits<int>::max());
    const control::FlightLog log = run_on(e, n, *chain).front();
    EXPECT_FALSE(log.status.ok);
    EXPECT_NEAR(log.status.t_s, 0.3, 1e-9) << log.status.reason;
    EXPECT_NE(log.status.reason.find("navion: "), std::string::npos) << log.status.reason;
    EXPECT_NE(log.status.reason.find("controller output not finite: command delta_a = nan"), std::string::npos)
        << log.status.reason;
    for (const auto& s : log.samples) ASSERT_TRUE(s.state.pack().allFinite());
    EXPECT_NEAR(log.samples.back().t_s, e == aero::EngineKind::Bullet ? 0.3 : 0.29, 1e-9) << log.engine;
  }
}

// A non-finite air mass (a gust source that returns NaN from its 31st call, the
// step that starts at t = 0.3 s): the nonlinear engines refuse to evaluate the
// 6-DOF equations with it at 0.3 s (native: the integrator's first stage;
// Bullet: inside the provider, so the wrench never reaches the body); the
// linear model integrates it into the state and stops at the next step, 0.31 s,
// with "state is not finite".
TEST(RunGuards, NonFiniteStateStopsEveryEngine) {
  NavionChain n;
  for (aero::EngineKind e : kEngines) {
    auto chain = n.make(1e9, 31);
    const control::FlightLog log = run_on(e, n, *chain).front();
    EXPECT_FALSE(log.status.ok);
    EXPECT_NE(log.status.reason.find("navion: "), std::string::npos) << log.status.reason;
    if (e != aero::EngineKind::Linear) {
      EXPECT_NEAR(log.status.t_s, 0.3, 1e-9) << log.status.reason;
      EXPECT_NE(log.status.reason.find("air-relative velocity not finite"), std::string::npos) << log.status.reason;
    } else {
      EXPECT_NEAR(log.status.t_s, 0.31, 1e-9) << log.status.reason;
      EXPECT_NE(log.status.reason.find("state is not finite"), std::string::npos) << log.status.reason;
    }
    for (const auto& s : log.samples) ASSERT_TRUE(s.state.pack().allFinite());
  }
}

}  // namespace
