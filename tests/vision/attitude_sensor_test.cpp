// The camera attitude sensor (control/vision/attitude_sensor.h) and its hook in
// the controllers (control/controller.h SignalSource): timing (a frame captured at
// t_k is seen from t_k + latency on, exactly), the three OnLoss policies, the
// combined estimator, and a controller that sees the estimate and not the truth.
// Truth: the states the test builds (a roll ramp with a constant roll rate), the
// frame instants k / rate, and the horizon estimator's quantization bound
// (horizon_estimator_test.cpp: 0.1 deg for the forward camera).
#include "control/vision/attitude_sensor.h"
#include "tests/test_constants.h"

#include <gtest/gtest.h>

#include <cmath>

#include "aero/rotation.h"
#include "control/controller.h"
#include "synthetic_view.h"

namespace {

const vision::Intrinsics kCam = vision::Intrinsics::from_horizontal_fov(640, 480, 60.0 * kDeg);
constexpr double kBound = 0.15 * kDeg;  // horizon estimate error bound (0.1 deg, with margin)
constexpr double kRollRate = 0.3;       // rad/s

// Roll ramp phi = p t at theta = 0.05, psi = 0.4, constant body rate p (so phi_dot = p exactly:
// thesis (2.22) with q = r = 0 gives phi_dot = p, theta_dot = 0, psi_dot = 0).
aero::RigidBodyState ramp_state(double t) {
  aero::RigidBodyState s;
  s.p_N_m = {0.0, 0.0, -300.0};
  s.q_NB = aero::quaternion_from_euler({kRollRate * t, 0.05, 0.4});
  s.w_B_rad_s = {kRollRate, 0.0, 0.0};
  s.v_B_m_s = {200.0, 0.0, 0.0};
  return s;
}

vision::FrameSource horizon_frames(double lose_from_s = 1e9) {
  return [lose_from_s](double t, const aero::RigidBodyState& s) {
    const vision::test::SyntheticScene scene;
    if (t >= lose_from_s)
      return cv::Mat(kCam.height_px, kCam.width_px, CV_8UC3, cv::Scalar(scene.sky));  // all sky: no horizon
    return vision::test::render_view(kCam, vision::camera_pose(s, {}), scene);
  };
}

vision::VisionSensorSettings settings(vision::EstimatorKind kind, vision::OnLoss policy) {
  vision::VisionSensorSettings st;
  st.rate_hz = 30.0;
  st.latency_s = 0.05;
  st.estimator = kind;
  st.on_loss = policy;
  st.max_hold_s = 0.3;
  return st;
}

constexpr int kPhi = static_cast<int>(control::Signal::Phi);
constexpr int kTheta = static_cast<int>(control::Signal::Theta);
constexpr int kPsi = static_cast<int>(control::Signal::Psi);

TEST(VisionAttitudeSensor, FrameCapturedAtTkIsSeenAtTkPlusLatency) {
  // Steps of 1/240 s land on every frame instant (8 steps per frame) and on t_k + 0.05 s
  // (12 steps). Expected at t: the newest k with k/30 + 0.05 <= t; before any, the truth
  // at the first call (phi = 0). The ramp moves 0.3/30 rad = 0.57 deg per frame, so an
  // error under 0.15 deg identifies the frame.
  std::vector<double> captured_at;
  const auto base = horizon_frames();
  vision::VisionAttitudeSensor sensor(kCam, {}, {}, 0.0, settings(vision::EstimatorKind::Horizon, vision::OnLoss::Hold),
                                      [&](double t, const aero::RigidBodyState& s) {
                                        captured_at.push_back(t);
                                        return base(t, s);
                                      });
  for (int i = 0; i <= 240; ++i) {
    const double t = i / 240.0;
    const auto s = ramp_state(t);
    const auto truth = control::read_signals(s, Eigen::Vector3d::Zero());
    const auto z = sensor.measure(t, s, truth);
    int k_seen = -1;
    for (int k = 0; k <= 30; ++k)
      if (k / 30.0 + 0.05 <= t + 1e-12) k_seen = k;
    const double expected = k_seen < 0 ? 0.0 : kRollRate * k_seen / 30.0;
    EXPECT_NEAR(z.x(kPhi), expected, kBound) << "t " << t << " expected frame " << k_seen;
    EXPECT_NEAR(z.x(kTheta), 0.05, kBound) << "t " << t;
    EXPECT_EQ(z.x(kPsi), truth.x(kPsi)) << "the horizon gives no heading: psi is the truth";
    EXPECT_EQ(z.x(0), truth.x(0)) << "other signals pass through";
    if (k_seen >= 0) {
      EXPECT_NEAR(sensor.latest().t_capture_s, k_seen / 30.0, 1e-12);
    }
    EXPECT_FALSE(sensor.attitude_lost());
  }
  ASSERT_EQ(captured_at.size(), 31u);  // t = 0, 1/30, ..., 1
  for (int k = 0; k <= 30; ++k) EXPECT_NEAR(captured_at[k], k / 30.0, 1e-12);
  EXPECT_EQ(sensor.frames_captured(), 31);
}

// Frames lost from t = 0.5 s: the last valid frame is k = 14 (t = 0.4667 s, seen from
// 0.5167 s); frame 15 (no horizon) is seen from 0.55 s.
struct LossRun {
  std::vector<double> t, seen_phi, truth_phi;
  std::vector<bool> lost;
};

LossRun run_loss(vision::OnLoss policy) {
  vision::VisionAttitudeSensor sensor(kCam, {}, {}, 0.0, settings(vision::EstimatorKind::Horizon, policy),
                                      horizon_frames(0.5));
  LossRun r;
  for (int i = 0; i <= 288; ++i) {  // to 1.2 s
    const double t = i / 240.0;
    const auto s = ramp_state(t);
    const auto truth = control::read_signals(s, Eigen::Vector3d::Zero());
    const auto z = sensor.measure(t, s, truth);
    r.t.push_back(t);
    r.seen_phi.push_back(z.x(kPhi));
    r.truth_phi.push_back(truth.x(kPhi));
    r.lost.push_back(sensor.attitude_lost());
  }
  return r;
}

TEST(VisionAttitudeSensor, OnLossHoldKeepsTheLastValidEstimate) {
  const LossRun r = run_loss(vision::OnLoss::Hold);
  for (size_t i = 0; i < r.t.size(); ++i) {
    if (r.t[i] < 0.55 - 1e-9) continue;
    EXPECT_NEAR(r.seen_phi[i], kRollRate * 14.0 / 30.0, kBound) << "t " << r.t[i];
    // lost once max_hold_s = 0.3 s has passed since the last valid estimate became available (0.5167 s)
    EXPECT_EQ(r.lost[i], r.t[i] > 14.0 / 30.0 + 0.05 + 0.3 + 1e-9) << "t " << r.t[i];
  }
}

TEST(VisionAttitudeSensor, OnLossIntegrateRatesTracksTheRamp) {
  // Dead reckoning from the last valid estimate (captured at 14/30 s) with phi_dot = p:
  // seen = est_14 + p (t - 14/30) = p t + (est_14 - p 14/30), so it stays within the
  // estimate's bound of the truth (forward Euler is exact for a constant rate).
  const LossRun r = run_loss(vision::OnLoss::IntegrateRates);
  for (size_t i = 0; i < r.t.size(); ++i) {
    if (r.t[i] < 0.55 - 1e-9) continue;
    EXPECT_NEAR(r.seen_phi[i], r.truth_phi[i], kBound) << "t " << r.t[i];
  }
  EXPECT_TRUE(r.lost.back());  // still reported lost: the estimate is dead reckoning
  // and it is not Hold: at 1.2 s the ramp is 0.22 rad past the held value
  EXPECT_GT(std::abs(r.seen_phi.back() - kRollRate * 14.0 / 30.0), 0.2);
}

TEST(VisionAttitudeSensor, OnLossTruthFallsBackToTheTruth) {
  const LossRun r = run_loss(vision::OnLoss::Truth);
  for (size_t i = 0; i < r.t.size(); ++i) {
    if (r.t[i] < 0.55 - 1e-9) continue;
    EXPECT_EQ(r.seen_phi[i], r.truth_phi[i]) << "t " << r.t[i];
  }
}

TEST(VisionAttitudeSensor, CombinedUsesLandmarksForHeadingAndTheHorizonWithout) {
  // A depressed camera sees markers and the horizon. Frames before 0.3 s show markers
  // (heading valid from landmarks); later frames only the horizon (markers not drawn):
  // attitude stays valid (horizon), heading is held (Hold) at the landmark value.
  // Bounds: roll/pitch 0.2 deg (the horizon's 0.1 deg bound, with markers as clutter),
  // heading 0.3 deg (two markers ~80 px wide: 0.3 px corners over 80 px = 0.2 deg).
  vision::CameraMount mount;
  mount.R_BC = vision::CameraMount::forward_looking_depressed(20.0 * kDeg);
  const double psi = 0.4;
  const Eigen::Vector3d p0(0.0, 0.0, -100.0);
  std::vector<vision::GroundMarker> markers;
  for (int i = 0; i < 3; ++i) {
    vision::GroundMarker m;
    m.id = 5 + i;
    m.size_m = 30.0;
    m.yaw_rad = psi;
    const double ahead = 130.0 + 40.0 * i, side = (i - 1) * 40.0;  // staggered in depth: pitch well conditioned
    m.center_N_m = {ahead * std::cos(psi) - side * std::sin(psi), ahead * std::sin(psi) + side * std::cos(psi), 0.0};
    markers.push_back(m);
  }
  auto state = [&](double) {
    aero::RigidBodyState s;
    s.p_N_m = p0;
    s.q_NB = aero::quaternion_from_euler({0.1, 0.02, psi});
    return s;
  };
  vision::VisionAttitudeSensor sensor(
      kCam, mount, markers, 0.0, settings(vision::EstimatorKind::Combined, vision::OnLoss::Hold),
      [&](double t, const aero::RigidBodyState& s) {
        vision::test::SyntheticScene scene;
        if (t < 0.3) scene.markers = markers;
        cv::Mat img = vision::test::render_view(kCam, vision::camera_pose(s, mount), scene);
        return img;
      });
  for (int i = 0; i <= 120; ++i) {
    const double t = i / 240.0;
    const auto s = state(t);
    auto truth = control::read_signals(s, Eigen::Vector3d::Zero());
    truth.x(kPsi) += 0.5;  // a wrong "truth" heading: what the sensor outputs must not be it
    const auto z = sensor.measure(t, s, truth);
    if (t < 0.05 - 1e-9) continue;
    EXPECT_NEAR(z.x(kPhi), 0.1, 0.2 * kDeg) << "t " << t << " " << sensor.latest().status;
    EXPECT_NEAR(z.x(kTheta), 0.02, 0.2 * kDeg) << "t " << t << " " << sensor.latest().status;
    EXPECT_NEAR(z.x(kPsi), psi, 0.3 * kDeg) << "t " << t << " " << sensor.latest().status;
    EXPECT_FALSE(sensor.attitude_lost());
    const bool landmark_frame = sensor.latest().t_capture_s < 0.3;
    EXPECT_EQ(sensor.latest().heading_valid, landmark_frame) << "t " << t << " " << sensor.latest().status;
    if (landmark_frame) {  // both estimators valid: roll/pitch from the horizon, position re-solved with it
      EXPECT_NE(sensor.latest().status.find("roll and pitch from the horizon"), std::string::npos);
      EXPECT_LT((sensor.latest().p_N_m - p0).norm(), 1.0) << sensor.latest().p_N_m.transpose();
    }
    EXPECT_TRUE(sensor.latest().attitude_valid) << "t " << t << " " << sensor.latest().status;
  }
}

TEST(VisionAttitudeSensor, RejectsBadSettings) {
  auto st = settings(vision::EstimatorKind::Horizon, vision::OnLoss::Hold);
  st.rate_hz = 0.0;
  EXPECT_THROW(vision::VisionAttitudeSensor(kCam, {}, {}, 0.0, st, horizon_frames()), std::invalid_argument);
  st = settings(vision::EstimatorKind::Horizon, vision::OnLoss::Hold);
  st.latency_s = -0.01;
  EXPECT_THROW(vision::VisionAttitudeSensor(kCam, {}, {}, 0.0, st, horizon_frames()), std::invalid_argument);
  st = settings(vision::EstimatorKind::Landmarks, vision::OnLoss::Hold);
  EXPECT_THROW(vision::VisionAttitudeSensor(kCam, {}, {}, 0.0, st, horizon_frames()), std::invalid_argument);
  st = settings(vision::EstimatorKind::Horizon, vision::OnLoss::Hold);
  EXPECT_THROW(vision::VisionAttitudeSensor(kCam, {}, {}, 0.0, st, {}), std::invalid_argument);
  EXPECT_THROW(vision::parse_on_loss("freeze"), std::invalid_argument);
  EXPECT_EQ(vision::parse_on_loss("integrate_rates"), vision::OnLoss::IntegrateRates);
  EXPECT_EQ(vision::parse_estimator_kind("combined"), vision::EstimatorKind::Combined);
  // time must not go back
  vision::VisionAttitudeSensor sensor(kCam, {}, {}, 0.0, settings(vision::EstimatorKind::Horizon, vision::OnLoss::Hold),
                                      horizon_frames());
  const auto s = ramp_state(0.0);
  const auto truth = control::read_signals(s, Eigen::Vector3d::Zero());
  sensor.measure(0.1, s, truth);
  EXPECT_THROW(sensor.measure(0.05, s, truth), std::invalid_argument);
}

// A controller that records the roll angle it sees and commands nothing.
class RecordingController final : public control::Controller {
 public:
  explicit RecordingController(std::vector<double>* seen) : seen_(seen) {}
  aero::Controls update(double, const control::SignalFrame& z, const aero::Controls& xi) override {
    seen_->push_back(z.value(control::Signal::Phi));
    return xi;
  }
  double period_s() const override { return 1.0 / 60.0; }
  std::string describe() const override { return "recording"; }

 private:
  std::vector<double>* seen_;
};

TEST(VisionAttitudeSensor, ControllerSeesTheEstimateNotTheTruth) {
  // The camera's images show the aircraft banked 0.3 rad more than the true state (as a
  // camera mounted with a roll error would): through the SignalSource hook the controller
  // sees ~true + 0.3 rad; without the hook it sees the truth.
  const double offset = 0.3;
  auto sensor = std::make_shared<vision::VisionAttitudeSensor>(
      kCam, vision::CameraMount{}, std::vector<vision::GroundMarker>{}, 0.0,
      settings(vision::EstimatorKind::Horizon, vision::OnLoss::Hold), [&](double, const aero::RigidBodyState& s) {
        aero::RigidBodyState shown = s;
        auto e = aero::euler_from_quaternion(s.q_NB);
        e.phi_rad += offset;
        shown.q_NB = aero::quaternion_from_euler(e);
        return vision::test::render_view(kCam, vision::camera_pose(shown, {}), vision::test::SyntheticScene{});
      });
  std::vector<double> with_hook, without_hook;
  const aero::Controls u0{};
  auto ctrl = std::make_shared<control::SampledController>(std::make_unique<RecordingController>(&with_hook));
  auto ctrl_truth = std::make_shared<control::SampledController>(std::make_unique<RecordingController>(&without_hook));
  const auto cmd = control::make_command_source([u0](double) { return u0; }, {ctrl}, Eigen::Vector3d::Zero(),
                                                [sensor](double t, const aero::RigidBodyState& s,
                                                         const control::SignalFrame& truth) {
                                                  return sensor->measure(t, s, truth);
                                                });
  const auto cmd_truth = control::make_command_source([u0](double) { return u0; }, {ctrl_truth},
                                                      Eigen::Vector3d::Zero());
  aero::RigidBodyState s;
  s.q_NB = aero::quaternion_from_euler({0.1, 0.0, 0.0});
  s.p_N_m = {0, 0, -300};
  for (int i = 0; i <= 60; ++i) {
    cmd(i / 120.0, s);
    cmd_truth(i / 120.0, s);
  }
  ASSERT_EQ(with_hook.size(), 31u);  // 60 Hz controller over 0.5 s
  ASSERT_EQ(without_hook.size(), 31u);
  EXPECT_NEAR(with_hook.front(), 0.1, 1e-12);  // before the first frame is available: the truth (alignment)
  for (size_t i = 4; i < with_hook.size(); ++i) {  // from 0.0667 s > latency 0.05 s on
    EXPECT_NEAR(with_hook[i], 0.1 + offset, kBound) << i;
    EXPECT_NEAR(without_hook[i], 0.1, 1e-12) << i;
  }
}

}  // namespace
