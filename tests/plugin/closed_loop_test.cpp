// Closed loops on every engine (plugin/scenario_runner.h with the scenario's
// controllers): the shipped controller scenarios fly the same on Bullet, the
// native integrator and the linear model, up to integration (Bullet first
// order) and linearization error, and the controllers do what their comments say.
#include <gtest/gtest.h>

#include <cmath>

#include "aero/linearize.h"
#include "tests/test_constants.h"
#include "aero/scenario_loader.h"
#include "plugin/scenario_runner.h"

namespace {


control::FlightLog fly_closed_loop(const std::string& world, aero::EngineKind engine) {
  const aero::Scenario s = aero::load_scenario(AEROBULLET_SOURCE_DIR "/worlds/" + world);
  plugin::RunOverrides o;
  o.engine = engine;
  control::FlightLog log = plugin::run_scenario(s, o).front();
  EXPECT_TRUE(log.status.ok) << log.status.reason;
  return log;
}

double max_angle_diff(const control::FlightLog& a, const control::FlightLog& b, int index) {
  double m = 0;
  EXPECT_EQ(a.samples.size(), b.samples.size());
  for (std::size_t k = 0; k < std::min(a.samples.size(), b.samples.size()); ++k) {
    m = std::max(m, std::abs(aero::euler_state_of(a.samples[k].state)(index) -
                             aero::euler_state_of(b.samples[k].state)(index)));
  }
  return m;
}

// The LQR upset recovery (worlds/f4c_lqr_upset.yaml, 20 deg bank): Bullet against
// the native RK4 (second method) within 0.1 deg of bank (measured 0.034 deg), the
// linear model within 0.5 deg (measured 0.22 deg: 20 deg is not small), and the
// bank recovered to under 1 deg within 5 s on every engine.
TEST(ClosedLoop, LqrUpsetRecoveryAgreesAcrossEngines) {
  const control::FlightLog bullet = fly_closed_loop("f4c_lqr_upset.yaml", aero::EngineKind::Bullet);
  const control::FlightLog native = fly_closed_loop("f4c_lqr_upset.yaml", aero::EngineKind::Native);
  const control::FlightLog linear = fly_closed_loop("f4c_lqr_upset.yaml", aero::EngineKind::Linear);
  EXPECT_LT(max_angle_diff(bullet, native, 7), 0.1 * kDeg);
  EXPECT_LT(max_angle_diff(linear, native, 7), 0.5 * kDeg);
  for (const control::FlightLog* log : {&bullet, &native, &linear}) {
    EXPECT_NEAR(aero::euler_state_of(log->samples.front().state)(7), 20.0 * kDeg, 1e-9) << log->engine;
    for (const auto& s : log->samples) {
      if (s.t_s >= 5.0) {
        ASSERT_LT(std::abs(aero::euler_state_of(s.state)(7)), 1.0 * kDeg) << log->engine << " t " << s.t_s;
      }
    }
  }
}

// The thesis's pitch-attitude SAS (worlds/f4c_pitch_sas.yaml) against the same pulse
// open loop (worlds/f4c_step_and_recovery.yaml): from t = 15 s on the open loop's
// phugoid swings theta 1.13 deg from the trim, with the SAS theta stays within
// 0.39 deg (a slow real speed mode left by the loop; measured), so under 0.5 deg
// and 2.5x less; Bullet and native agree within 0.02 deg.
TEST(ClosedLoop, PitchAttitudeSasDampsThePhugoidInBullet) {
  const control::FlightLog sas = fly_closed_loop("f4c_pitch_sas.yaml", aero::EngineKind::Bullet);
  const control::FlightLog open = fly_closed_loop("f4c_step_and_recovery.yaml", aero::EngineKind::Bullet);
  const control::FlightLog native = fly_closed_loop("f4c_pitch_sas.yaml", aero::EngineKind::Native);
  const double theta0 = aero::euler_state_of(sas.samples.front().state)(6);
  const auto late = [&](const control::FlightLog& l) {
    double m = 0;
    for (const auto& s : l.samples) {
      if (s.t_s >= 15.0) m = std::max(m, std::abs(aero::euler_state_of(s.state)(6) - theta0));
    }
    return m;
  };
  EXPECT_LT(late(sas), 0.5 * kDeg);
  EXPECT_GT(late(open), 2.5 * late(sas)) << "open " << late(open) << " sas " << late(sas);
  EXPECT_LT(max_angle_diff(sas, native, 6), 0.02 * kDeg);
}

// The LQ tracker (worlds/f4c_lq_tracker.yaml): the bank reference of 10 deg is held
// within 0.1 deg from 5 s to 40 s and the aircraft is wings level again by 45 s, on
// Bullet and native; the engines agree within 0.02 deg of bank (measured 0.004).
TEST(ClosedLoop, LqTrackerFollowsTheBankReferenceInBullet) {
  const control::FlightLog bullet = fly_closed_loop("f4c_lq_tracker.yaml", aero::EngineKind::Bullet);
  const control::FlightLog native = fly_closed_loop("f4c_lq_tracker.yaml", aero::EngineKind::Native);
  EXPECT_LT(max_angle_diff(bullet, native, 7), 0.02 * kDeg);
  for (const auto& s : bullet.samples) {
    const double phi = aero::euler_state_of(s.state)(7);
    if (s.t_s >= 5.0 && s.t_s < 40.0) {
      ASSERT_NEAR(phi, 10.0 * kDeg, 0.1 * kDeg) << "t " << s.t_s;
    }
    if (s.t_s >= 45.0) {
      ASSERT_NEAR(phi, 0.0, 0.1 * kDeg) << "t " << s.t_s;
    }
  }
}

}  // namespace
