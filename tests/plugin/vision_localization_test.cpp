// The localization controller (seed 001, section 3: law (44), filters (37))
// fed by the camera (worlds/f4c_vision_localization_hold.yaml: 30 Hz, 50 ms,
// rate-aided between frames, control/vision/rate_blended_attitude.h) against its
// truth-fed twin (f4c_vision_localization_hold_truth.yaml, the same gusts), on
// the Bullet engine. Checked against:
//  - the controller's own setpoints (LocalizationFlightController::setpoints_at,
//    here the trim angles: checked equal to the trim of prepare_run): the
//    issue's targets, roll and pitch RMS <= 0.5 deg, heading <= 1 deg over the
//    samples whose estimate has landmarks in view (vision_heading_valid);
//  - the twin: the camera-fed flight stays within 0.1 deg of the truth-fed one
//    (measured 0.025 / 0.012 / 0.023 deg max over 30 s): the estimates' error (about
//    0.05 deg RMS per frame, README) low-passed by the blend, far below the
//    targets;
//  - the held, delayed estimate (between_frames: hold): the same loop diverges
//    (README "Vision in the loop": 39 deg of phase at the fast roll loop's
//    10 rad/s against its ~23 deg margin), which the rate aiding removes.
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>

#include "aero/rotation.h"
#include "tests/test_constants.h"
#include "aero/scenario_loader.h"
#include "control/localization/localization_flight_controller.h"
#include "plugin/scenario_runner.h"

namespace {


struct VisionFlight {
  control::FlightLog log;
  Eigen::Vector3d trim_angles;  // [phi, theta, psi]
  const control::localization::LocalizationFlightController* controller = nullptr;
  plugin::PreparedRun prepared;
};

aero::Scenario load(const std::string& world) { return aero::load_scenario(AEROBULLET_SOURCE_DIR "/worlds/" + world); }

void fly_vision(const aero::Scenario& s, VisionFlight& r, double duration_s = 0.0) {
  plugin::RunOverrides o;
  if (duration_s > 0.0) o.duration_s = duration_s;
  r.prepared = plugin::prepare_run(s, o);
  ASSERT_EQ(r.prepared.settings.engine, aero::EngineKind::Bullet);
  const aero::EulerAngles e = aero::euler_from_quaternion(r.prepared.bodies.at(0).trim.state.q_NB);
  r.trim_angles = {e.phi_rad, e.theta_rad, e.psi_rad};
  r.controller = dynamic_cast<const control::localization::LocalizationFlightController*>(
      &r.prepared.bodies.at(0).controllers.back()->controller());
  r.log = plugin::run_prepared(r.prepared).front();
}

int vision_column(const control::FlightLog& log, const std::string& name) {
  for (std::size_t i = 0; i < log.extra_columns.size(); ++i) {
    if (log.extra_columns[i] == name) return static_cast<int>(i);
  }
  ADD_FAILURE() << "no column " << name;
  return 0;
}

Eigen::Vector3d vision_angles(const control::FlightSample& s) {
  const aero::EulerAngles e = aero::euler_from_quaternion(s.state.q_NB);
  return {e.phi_rad, e.theta_rad, e.psi_rad};
}

TEST(VisionLocalization, CameraFedHoldMeetsTheTargetsAndStaysWithTheTruthFedTwin) {
  // The first 12 s of the 30-s files (the test's time budget; the README's figures are for 30 s).
  VisionFlight v, t;
  fly_vision(load("f4c_vision_localization_hold.yaml"), v, 12.0);
  fly_vision(load("f4c_vision_localization_hold_truth.yaml"), t, 12.0);
  ASSERT_TRUE(v.log.status.ok) << v.log.status.reason;
  ASSERT_TRUE(t.log.status.ok) << t.log.status.reason;
  ASSERT_NE(v.controller, nullptr);
  ASSERT_EQ(v.log.samples.size(), t.log.samples.size());
  const int hv = vision_column(v.log, "vision_heading_valid");

  Eigen::Vector3d sum2 = Eigen::Vector3d::Zero(), worst_twin = Eigen::Vector3d::Zero();
  long n = 0, n_heading = 0;
  for (std::size_t k = 0; k < v.log.samples.size(); ++k) {
    const control::FlightSample& s = v.log.samples[k];
    const Eigen::Vector3d sp_tpp = v.controller->setpoints_at(s.t_s);  // [theta, phi, psi]
    const Eigen::Vector3d sp(sp_tpp(1), sp_tpp(0), sp_tpp(2));
    if (k == 0) {  // a hold: the setpoints are the trim
      EXPECT_NEAR(sp.x(), v.trim_angles.x(), 1e-12);
      EXPECT_NEAR(sp.y(), v.trim_angles.y(), 1e-12);
      EXPECT_NEAR(std::remainder(sp.z() - v.trim_angles.z(), 2 * M_PI), 0.0, 1e-12);
    }
    const Eigen::Vector3d x = vision_angles(s);
    sum2.x() += std::pow(std::remainder(x.x() - sp.x(), 2 * M_PI), 2);
    sum2.y() += std::pow(x.y() - sp.y(), 2);
    ++n;
    if (s.extra.at(static_cast<std::size_t>(hv)) == 1.0) {
      sum2.z() += std::pow(std::remainder(x.z() - sp.z(), 2 * M_PI), 2);
      ++n_heading;
    }
    const Eigen::Vector3d xt = vision_angles(t.log.samples[k]);
    worst_twin = worst_twin.cwiseMax(Eigen::Vector3d(std::abs(std::remainder(x.x() - xt.x(), 2 * M_PI)),
                                                     std::abs(x.y() - xt.y()),
                                                     std::abs(std::remainder(x.z() - xt.z(), 2 * M_PI))));
  }
  const Eigen::Vector3d rms(std::sqrt(sum2.x() / n), std::sqrt(sum2.y() / n),
                            std::sqrt(sum2.z() / std::max(n_heading, 1L)));
  std::cout << "localization fed by the camera: RMS vs setpoint roll / pitch / heading " << rms.x() / kDeg << " / "
            << rms.y() / kDeg << " / " << rms.z() / kDeg << " deg (heading over " << n_heading << " of " << n
            << " samples with landmarks in view); largest difference to the truth-fed twin " << worst_twin.x() / kDeg
            << " / " << worst_twin.y() / kDeg << " / " << worst_twin.z() / kDeg << " deg\n";
  EXPECT_GT(n_heading, n / 2);  // landmarks are in view most of the run
  EXPECT_LE(rms.x(), 0.5 * kDeg);
  EXPECT_LE(rms.y(), 0.5 * kDeg);
  EXPECT_LE(rms.z(), 1.0 * kDeg);
  EXPECT_LT(worst_twin.maxCoeff(), 0.1 * kDeg);
}

TEST(VisionLocalization, TheHeldDelayedEstimateDrivesTheSameLoopUnstable) {
  // The same scenario with between_frames: hold (the LQR scenarios' default), 10 s.
  aero::Scenario s = load("f4c_vision_localization_hold.yaml");
  s.aircraft.at(0).vision.between_frames = aero::VisionBetweenFrames::Hold;
  VisionFlight h;
  fly_vision(s, h, 10.0);
  double worst_phi = 0.0;
  for (const auto& x : h.log.samples) worst_phi = std::max(worst_phi, std::abs(vision_angles(x).x()));
  std::cout << "held estimate: " << (h.log.status.ok ? "ran to the end" : h.log.status.reason) << "; largest |phi| "
            << worst_phi / kDeg << " deg\n";
  // Diverged: the truth-fed and the rate-aided flights stay within 0.1 deg of wings level.
  EXPECT_TRUE(!h.log.status.ok || worst_phi > 10.0 * kDeg);
}

}  // namespace
