// The two attitude estimators (control/vision/horizon_estimator.h,
// landmark_estimator.h) on every camera frame of a shipped vision scenario, as
// the camera renders it in flight (plugin/camera_recorder.h: noise, texture,
// 50 ArUco markers), against the true attitude of the frame: how often each
// gives an estimate, and how far it is from the truth. Expected values: the
// simulation's own state at the frame's capture instant.
//
// An external review found the horizon lost in 418 of the ~420 frames of
// f4c_vision_bank_and_return.yaml's 10-deg bank: the markers' edges
// outnumbered the horizon's points 8 to 1 and 64 RANSAC draws missed it; and
// the markers' pose rejected 20-30 frames of each flight for one false
// detection among good markers.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "aero/rotation.h"
#include "aero/scenario_loader.h"
#include "control/vision/horizon_estimator.h"
#include "control/vision/landmark_estimator.h"
#include "plugin/camera_recorder.h"
#include "plugin/camera_setup.h"
#include "plugin/scenario_runner.h"
#include "tests/test_constants.h"

// A named namespace around the anonymous one: in a unity build this file shares a
// translation unit with the other plugin tests, whose helpers have the same names.
namespace vision_estimators_in_flight_test {
namespace {

struct FrameStats {
  int frames = 0, horizon_valid = 0, landmarks_valid = 0;
  double horizon_max_err_rad = 0.0, landmarks_max_err_rad = 0.0;
};

FrameStats estimate_every_frame(const std::string& world) {
  const aero::Scenario sc = aero::load_scenario(AEROBULLET_SOURCE_DIR "/worlds/" + world);
  plugin::PreparedRun run = plugin::prepare_run(sc, {});
  const plugin::CameraRecorder camera(sc, 0);
  const aero::CameraSpec& spec = sc.aircraft[0].camera;
  const vision::Intrinsics k = plugin::camera_intrinsics(spec);
  const vision::CameraMount mount = plugin::camera_mount(spec);
  const vision::LandmarkEstimator landmarks(k, mount, plugin::scene_markers(sc.scene), -sc.scene.ground_altitude_m);
  struct Frame {
    std::uint64_t index;
    aero::RigidBodyState state;
  };
  std::vector<Frame> frames;
  std::uint64_t next = 0;
  const double rate_hz = camera.rate_hz();
  const auto user = run.on_step;
  run.on_step = [&](double t, const std::vector<aero::RigidBodyState>& s) {
    if (user) user(t, s);
    // frame k is captured at the first step at or after k / rate (the sensor's rule)
    while (static_cast<double>(next) / rate_hz <= t + 1e-9) frames.push_back({next++, s.front()});
  };
  const std::vector<control::FlightLog> logs = plugin::run_prepared(run);
  EXPECT_TRUE(logs.front().status.ok) << logs.front().status.reason;
  FrameStats st;
  for (const Frame& f : frames) {
    const cv::Mat image = camera.render({f.state}, f.index);
    const aero::EulerAngles truth = aero::euler_from_quaternion(f.state.q_NB);
    const auto err = [&truth](const vision::AttitudeEstimate& e) {
      return std::max(std::abs(std::remainder(e.phi_rad - truth.phi_rad, 2 * M_PI)),
                      std::abs(e.theta_rad - truth.theta_rad));
    };
    ++st.frames;
    const vision::AttitudeEstimate h = vision::estimate_from_horizon(image, k, mount);
    if (h.attitude_valid) {
      ++st.horizon_valid;
      st.horizon_max_err_rad = std::max(st.horizon_max_err_rad, err(h));
    }
    const vision::AttitudeEstimate l = landmarks.estimate(image);
    if (l.attitude_valid) {
      ++st.landmarks_valid;
      st.landmarks_max_err_rad = std::max(st.landmarks_max_err_rad, err(l));
    }
  }
  std::printf("  [%s] %d frames: horizon valid %d (max error %.4f deg), landmarks valid %d (max error %.4f deg)\n",
              world.c_str(), st.frames, st.horizon_valid, st.horizon_max_err_rad / kDeg, st.landmarks_valid,
              st.landmarks_max_err_rad / kDeg);
  return st;
}

TEST(VisionEstimatorsInFlight, TheHorizonIsFoundInNearlyEveryFrameOfTheBankAndReturn) {
  const FrameStats st = estimate_every_frame("f4c_vision_bank_and_return.yaml");
  ASSERT_GT(st.frames, 800);
  EXPECT_GE(st.horizon_valid, 0.98 * st.frames);  // measured 900 of 901 (482 before)
  EXPECT_LT(st.horizon_max_err_rad, 0.05 * kDeg);  // measured 0.0093 deg
  // the markers: every frame (881 before the consensus over markers, false detections rejecting frames)
  EXPECT_GE(st.landmarks_valid, 0.99 * st.frames);  // measured 901 of 901
}

TEST(VisionEstimatorsInFlight, TheHorizonIsFoundInEveryFrameOfTheAttitudeHold) {
  const FrameStats st = estimate_every_frame("f4c_vision_attitude_hold.yaml");
  ASSERT_GT(st.frames, 800);
  EXPECT_GE(st.horizon_valid, 0.99 * st.frames);  // measured 901 of 901 (820 before, none in the first 0.8 s)
  EXPECT_LT(st.horizon_max_err_rad, 0.05 * kDeg);  // measured 0.018 deg
  EXPECT_GE(st.landmarks_valid, 0.99 * st.frames);  // measured 901 of 901 (870 before)
  EXPECT_LT(st.landmarks_max_err_rad, 1.0 * kDeg);  // measured 0.38 deg
}

}  // namespace
}  // namespace vision_estimators_in_flight_test
