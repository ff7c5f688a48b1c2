// The landmark estimator (control/vision/landmark_estimator.h): the pose algebra
// on exact corners (projected by pinhole_camera.h, independent of OpenCV), and
// the full chain on synthetic views (synthetic_view.h: markers warped by their
// plane's homography), against the true state.
#include "control/vision/landmark_estimator.h"
#include "tests/test_constants.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "aero/rotation.h"
#include "synthetic_view.h"

namespace {

const vision::Intrinsics kLandmarkCam = vision::Intrinsics::from_horizontal_fov(640, 480, 60.0 * kDeg);
constexpr double kGround = 5.0;  // ground plane at down = 5 m (not 0: catches a dropped offset)

vision::CameraMount depressed_mount() {
  vision::CameraMount m;
  m.R_BC = vision::CameraMount::forward_looking_depressed(35.0 * kDeg);
  m.r_B_m = {4.0, 0.3, 0.5};
  return m;
}

aero::RigidBodyState state_at(double phi, double theta, double psi, const Eigen::Vector3d& p_N) {
  aero::RigidBodyState s;
  s.p_N_m = p_N;
  s.q_NB = aero::quaternion_from_euler({phi, theta, psi});
  return s;
}

// Four markers about 110..190 m ahead of an aircraft at p0 heading psi.
std::vector<vision::GroundMarker> markers_ahead(const Eigen::Vector3d& p0, double psi) {
  const Eigen::Vector2d fwd(std::cos(psi), std::sin(psi)), right(-std::sin(psi), std::cos(psi));
  const std::array<std::array<double, 3>, 4> layout{{{140, -40, 0.3}, {140, 40, -0.5}, {190, 0, 1.4}, {110, 0, 2.9}}};
  const std::array<int, 4> ids{3, 7, 12, 21};
  std::vector<vision::GroundMarker> out;
  for (int i = 0; i < 4; ++i) {
    vision::GroundMarker m;
    m.id = ids[i];
    const Eigen::Vector2d c = p0.head<2>() + layout[i][0] * fwd + layout[i][1] * right;
    m.center_N_m = {c.x(), c.y(), kGround};
    m.size_m = 25.0;
    m.yaw_rad = psi + layout[i][2];
    out.push_back(m);
  }
  return out;
}

double angle_error(double a, double b) { return std::abs(std::remainder(a - b, 2.0 * M_PI)); }

std::vector<vision::MarkerDetection> exact_detections(const std::vector<vision::GroundMarker>& markers,
                                                      const vision::CameraPose& pose) {
  std::vector<vision::MarkerDetection> det;
  for (const auto& m : markers) {
    vision::MarkerDetection d;
    d.id = m.id;
    const auto c = m.corners_N_m();
    for (int i = 0; i < 4; ++i) d.corners_px[i] = *vision::project(kLandmarkCam, pose, c[i]);
    det.push_back(d);
  }
  return det;
}

TEST(LandmarkEstimator, ExactCornersGiveTheTruePose) {
  // Corners projected with pinhole_camera.h's project() (an independent model): the
  // PnP + frame algebra (R_NB = R_NC R_BC^T, p = c - R_NB r_B) returns the state to
  // rounding (1e-7 rad, 1e-5 m: the PnP solver's convergence).
  const auto mount = depressed_mount();
  for (double phi : {-0.3, 0.0, 0.25})
    for (double theta : {-0.15, 0.1})
      for (double psi : {0.0, 1.7, -2.8}) {
        const Eigen::Vector3d p0(1200.0, -300.0, kGround - 100.0);
        const auto markers = markers_ahead(p0, psi);
        const vision::LandmarkEstimator est(kLandmarkCam, mount, markers, kGround);
        const auto s = state_at(phi, theta, psi, p0);
        const auto e = est.estimate_from_detections(exact_detections(markers, vision::camera_pose(s, mount)));
        ASSERT_TRUE(e.attitude_valid && e.heading_valid && e.position_valid) << e.status;
        EXPECT_NEAR(e.phi_rad, phi, 1e-7);
        EXPECT_NEAR(e.theta_rad, theta, 1e-7);
        EXPECT_LT(angle_error(e.psi_rad, psi), 1e-7);
        EXPECT_LT((e.p_N_m - p0).norm(), 1e-5);
        EXPECT_GT(e.quality, 0.99);
      }
}

// A false detection among good ones: ArUco reads the id of a marker far away
// (here: the fifth known marker, 2 km off) on another marker's square. The
// joint fit was pulled off the genuine markers and the frame rejected (or,
// dropping the worst-fitting marker in turn, the genuine ones went first:
// an external review saw a 3900-px misread do both). The markers' consensus
// keeps the four true ones and gives their exact pose (truth: the state).
TEST(LandmarkEstimator, AFalseDetectionIsOutvotedByTheMarkersThatAgree) {
  const auto mount = depressed_mount();
  const Eigen::Vector3d p0(1200.0, -300.0, kGround - 100.0);
  auto markers = markers_ahead(p0, 0.4);
  vision::GroundMarker far = markers[0];
  far.id = 33;
  far.center_N_m += Eigen::Vector3d(2000.0, 0.0, 0.0);
  markers.push_back(far);
  const vision::LandmarkEstimator est(kLandmarkCam, mount, markers, kGround);
  const auto s = state_at(0.1, 0.05, 0.4, p0);
  std::vector<vision::MarkerDetection> det =
      exact_detections({markers.begin(), markers.begin() + 4}, vision::camera_pose(s, mount));
  vision::MarkerDetection wrong = det[2];  // marker 12's square read as id 33
  wrong.id = 33;
  det.erase(det.begin() + 2);
  det.push_back(wrong);
  const auto e = est.estimate_from_detections(det);
  ASSERT_TRUE(e.attitude_valid) << e.status;
  EXPECT_NE(e.status.find("1 dropped as outliers"), std::string::npos) << e.status;
  EXPECT_NEAR(e.phi_rad, 0.1, 1e-7);
  EXPECT_NEAR(e.theta_rad, 0.05, 1e-7);
  EXPECT_LT(angle_error(e.psi_rad, 0.4), 1e-7);
  EXPECT_LT((e.p_N_m - p0).norm(), 1e-5);
  // four seen, three left: not enough for an estimator that needs four
  vision::LandmarkSettings four;
  four.min_markers = 4;
  const vision::LandmarkEstimator est4(kLandmarkCam, mount, markers, kGround, four);
  EXPECT_EQ(est4.estimate_from_detections(det).status, "3 markers < 4 needed (1 dropped as outliers)");
}

// The planar ambiguity: one small marker seen nearly face-on from far away has
// two poses that reproject its corners alike (Collins & Bartoli 2014); a
// single marker's estimate is valid only when the other pose does not fit
// within max_reprojection_px. A review saw roll -170 deg accepted at 0.46 px.
TEST(LandmarkEstimator, OneMarkerWhoseTwoPlanarPosesBothFitIsAmbiguous) {
  vision::CameraMount down;  // looking straight down at the marker: the ambiguous view
  down.R_BC = vision::CameraMount::forward_looking_depressed(90.0 * kDeg);
  const Eigen::Vector3d p0(0.0, 0.0, kGround - 400.0);
  vision::GroundMarker m;
  m.id = 5;
  m.center_N_m = {3.0, 2.0, kGround};
  m.size_m = 4.0;  // ~5.5 px at 400 m
  const vision::LandmarkEstimator est(kLandmarkCam, down, {m}, kGround);
  const auto e = est.estimate_from_detections(exact_detections({m}, vision::camera_pose(state_at(0.02, 0.01, 0.3, p0), down)));
  EXPECT_FALSE(e.attitude_valid) << e.status;
  EXPECT_NE(e.status.find("ambiguous pose"), std::string::npos) << e.status;
  // the same marker large and near is not ambiguous
  m.size_m = 60.0;
  const vision::LandmarkEstimator near(kLandmarkCam, down, {m}, kGround);
  const auto s_near = state_at(0.02, 0.01, 0.3, Eigen::Vector3d(0, 0, kGround - 80.0));
  const auto e2 = near.estimate_from_detections(exact_detections({m}, vision::camera_pose(s_near, down)));
  EXPECT_TRUE(e2.attitude_valid) << e2.status;
}

TEST(LandmarkEstimator, RenderedMarkersGrid) {
  // Full chain: detection + sub-pixel corners on rendered images. The expected
  // precision: ArUco sub-pixel corners on a clean synthetic image are good to
  // ~0.1-0.3 px; with 16 corners spread over ~200 px, attitude is then good to
  // about atan(0.3 px / 200 px) ~ 0.1 deg and the range (~170 m) to 0.3 px / 80 px
  // (the marker width) ~ 0.4 %. Bounds (checked): 0.2 deg in angle, 1 m in position.
  const auto mount = depressed_mount();
  vision::test::SyntheticScene scene;
  scene.ground_down_m = kGround;
  double max_att = 0.0, max_psi = 0.0, max_pos = 0.0, ss_att = 0.0, ss_psi = 0.0, ss_pos = 0.0;
  int n = 0;
  for (double phi_deg : {-20.0, 0.0, 20.0})
    for (double theta_deg : {-10.0, 0.0, 10.0})
      for (double psi_deg : {0.0, 100.0, -150.0}) {
        const double phi = phi_deg * kDeg, theta = theta_deg * kDeg, psi = psi_deg * kDeg;
        const Eigen::Vector3d p0(-500.0, 800.0, kGround - 100.0);
        scene.markers = markers_ahead(p0, psi);
        const vision::LandmarkEstimator est(kLandmarkCam, mount, scene.markers, kGround);
        const auto s = state_at(phi, theta, psi, p0);
        const cv::Mat img = vision::test::render_view(kLandmarkCam, vision::camera_pose(s, mount), scene);
        const auto det = est.detect(img);
        // detected: exactly the markers whose four corners project into the image
        size_t in_view = 0;
        for (const auto& m : scene.markers) {
          bool all = true;
          for (const auto& c : m.corners_N_m()) {
            const auto uv = vision::project(kLandmarkCam, vision::camera_pose(s, mount), c);
            all = all && uv && kLandmarkCam.contains(*uv);
          }
          in_view += all;
        }
        EXPECT_GE(in_view, 3u);
        EXPECT_EQ(det.size(), in_view) << "phi " << phi_deg << " theta " << theta_deg << " psi " << psi_deg;
        const auto e = est.estimate(img);
        ASSERT_TRUE(e.attitude_valid) << e.status;
        const double da = std::max(std::abs(e.phi_rad - phi), std::abs(e.theta_rad - theta));
        const double dp = angle_error(e.psi_rad, psi), dx = (e.p_N_m - p0).norm();
        EXPECT_LT(da, 0.2 * kDeg) << "phi " << phi_deg << " theta " << theta_deg << " psi " << psi_deg;
        EXPECT_LT(dp, 0.2 * kDeg) << "phi " << phi_deg << " theta " << theta_deg << " psi " << psi_deg;
        EXPECT_LT(dx, 1.0) << "phi " << phi_deg << " theta " << theta_deg << " psi " << psi_deg;
        max_att = std::max(max_att, da);
        max_psi = std::max(max_psi, dp);
        max_pos = std::max(max_pos, dx);
        ss_att += da * da;
        ss_psi += dp * dp;
        ss_pos += dx * dx;
        ++n;
      }
  std::printf("[ landmarks ] %d frames: roll/pitch max %.4f deg rms %.4f deg; heading max %.4f deg rms %.4f deg; "
              "position max %.3f m rms %.3f m\n",
              n, max_att / kDeg, std::sqrt(ss_att / n) / kDeg, max_psi / kDeg, std::sqrt(ss_psi / n) / kDeg,
              max_pos, std::sqrt(ss_pos / n));
}

TEST(LandmarkEstimator, GaussianNoise) {
  // sigma = 8 grey levels per channel: the corner sub-pixel fit averages the noise
  // over its 7 x 7 window (~8 / 7 levels against a ~200-level edge: < 0.05 px more),
  // so the clean grid's bounds (0.2 deg, 1 m) hold.
  const auto mount = depressed_mount();
  vision::test::SyntheticScene scene;
  scene.ground_down_m = kGround;
  unsigned seed = 11;
  for (double phi_deg : {-15.0, 10.0})
    for (double psi_deg : {30.0, -120.0}) {
      const double phi = phi_deg * kDeg, theta = 0.05, psi = psi_deg * kDeg;
      const Eigen::Vector3d p0(200.0, 100.0, kGround - 100.0);
      scene.markers = markers_ahead(p0, psi);
      const vision::LandmarkEstimator est(kLandmarkCam, mount, scene.markers, kGround);
      const auto s = state_at(phi, theta, psi, p0);
      cv::Mat img = vision::test::render_view(kLandmarkCam, vision::camera_pose(s, mount), scene);
      vision::test::add_gaussian_noise(img, 8.0, seed++);
      const auto e = est.estimate(img);
      ASSERT_TRUE(e.attitude_valid) << e.status;
      EXPECT_LT(std::max(std::abs(e.phi_rad - phi), std::abs(e.theta_rad - theta)), 0.2 * kDeg) << e.status;
      EXPECT_LT(angle_error(e.psi_rad, psi), 0.2 * kDeg);
      EXPECT_LT((e.p_N_m - p0).norm(), 1.0);
    }
}

TEST(LandmarkEstimator, TooFewMarkersIsFlagged) {
  const auto mount = depressed_mount();
  const Eigen::Vector3d p0(0.0, 0.0, kGround - 100.0);
  vision::test::SyntheticScene scene;
  scene.ground_down_m = kGround;
  const auto markers = markers_ahead(p0, 0.0);
  // markers known to the estimator but not drawn: nothing to see
  const vision::LandmarkEstimator est(kLandmarkCam, mount, markers, kGround);
  const cv::Mat img = vision::test::render_view(kLandmarkCam, vision::camera_pose(state_at(0, 0, 0, p0), mount), scene);
  const auto e = est.estimate(img);
  EXPECT_FALSE(e.attitude_valid || e.heading_valid || e.position_valid);
  EXPECT_EQ(e.status, "0 markers < 1 needed");
  EXPECT_EQ(e.quality, 0.0);
  // one marker drawn but two needed
  vision::LandmarkSettings two;
  two.min_markers = 2;
  scene.markers = {markers[0]};
  const vision::LandmarkEstimator est2(kLandmarkCam, mount, markers, kGround, two);
  const cv::Mat img1 = vision::test::render_view(kLandmarkCam, vision::camera_pose(state_at(0, 0, 0, p0), mount), scene);
  EXPECT_EQ(est2.estimate(img1).status, "1 markers < 2 needed");
  // a drawn marker the estimator does not know is ignored
  const vision::LandmarkEstimator est3(kLandmarkCam, mount, {markers[1]}, kGround);
  EXPECT_FALSE(est3.estimate(img1).attitude_valid);
}

TEST(LandmarkEstimator, RejectsBadMarkers) {
  vision::GroundMarker m;
  m.center_N_m = {0, 0, kGround};
  m.id = 50;
  EXPECT_THROW(vision::LandmarkEstimator(kLandmarkCam, {}, {m}, kGround), std::invalid_argument);
  m.id = 4;
  EXPECT_THROW(vision::LandmarkEstimator(kLandmarkCam, {}, {m, m}, kGround), std::invalid_argument);
  EXPECT_THROW(vision::LandmarkEstimator(kLandmarkCam, {}, {m}, kGround + 1.0), std::invalid_argument);
  m.size_m = 0.0;
  EXPECT_THROW(vision::LandmarkEstimator(kLandmarkCam, {}, {m}, kGround), std::invalid_argument);
}

}  // namespace
