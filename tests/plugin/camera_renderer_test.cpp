// Tests of the synthetic camera (plugin/camera_renderer.h). Every expected
// number comes from outside the renderer: marker corners found by OpenCV's own
// ArUco detector against the pinhole projection; the horizon against the
// closed form of the gravity direction in body axes; the noise's sample
// statistics against its sigma; disc area against pi r^2.
#include <gtest/gtest.h>

#include <opencv2/aruco.hpp>
#include <opencv2/imgproc.hpp>

#include <cmath>

#include "aero/rotation.h"
#include "tests/test_constants.h"
#include "plugin/camera_renderer.h"
#include "plugin/camera_setup.h"

namespace {


aero::RigidBodyState level_at(double north, double east, double alt, double phi = 0, double theta = 0, double psi = 0) {
  aero::RigidBodyState s;
  s.p_N_m = Eigen::Vector3d(north, east, -alt);
  s.q_NB = aero::quaternion_from_euler({phi, theta, psi});
  return s;
}

plugin::CameraScene flat_scene() {
  plugin::CameraScene sc;
  sc.texture_contrast = 0.0;  // flat ground: the edges are geometry only
  return sc;
}

// GIVEN an 80 m marker 300 m ahead of a camera 150 m up looking 30 deg down,
// WHEN it is rendered, THEN OpenCV's ArUco detector (an independent image
// measurement, with sub-pixel corner refinement) finds id 7 with its four corners
// within 0.4 px of project() of GroundMarker::corners_N_m() (H&Z eq. 6.8)
// (measured: <= 0.25 px; a 40 m marker, 5 px per module, is too small for the
// refinement's window and gives 3 px).
TEST(CameraRenderer, MarkerCornersRenderWhereTheProjectionPredicts) {
  const vision::Intrinsics k = vision::Intrinsics::from_horizontal_fov(640, 480, 60 * kDeg);
  plugin::CameraScene sc;  // textured ground (contrast 0.35): the detector must cope with it
  vision::GroundMarker m;
  m.id = 7;
  m.center_N_m = Eigen::Vector3d(300.0, 20.0, 0.0);
  m.size_m = 80.0;
  m.yaw_rad = 25 * kDeg;
  sc.markers.push_back(m);
  const plugin::CameraRenderer r(k, sc);
  vision::CameraMount mount;
  mount.R_BC = vision::CameraMount::forward_looking_depressed(30 * kDeg);
  const vision::CameraPose pose = vision::camera_pose(level_at(0, 0, 150, 0, 0, 5 * kDeg), mount);
  const cv::Mat img = r.render(pose);

  std::vector<int> ids;
  std::vector<std::vector<cv::Point2f>> corners;
  auto params = cv::aruco::DetectorParameters::create();
  params->cornerRefinementMethod = cv::aruco::CORNER_REFINE_SUBPIX;
  cv::Mat grey;
  cv::cvtColor(img, grey, cv::COLOR_BGR2GRAY);
  cv::aruco::detectMarkers(grey, cv::aruco::getPredefinedDictionary(cv::aruco::DICT_4X4_50), corners, ids, params);
  ASSERT_EQ(ids.size(), 1u);
  EXPECT_EQ(ids[0], 7);
  const auto truth = m.corners_N_m();
  for (int c = 0; c < 4; ++c) {
    const auto uv = vision::project(k, pose, truth[static_cast<std::size_t>(c)]);
    ASSERT_TRUE(uv.has_value());
    EXPECT_NEAR(corners[0][static_cast<std::size_t>(c)].x, uv->x(), 0.4) << "corner " << c;
    EXPECT_NEAR(corners[0][static_cast<std::size_t>(c)].y, uv->y(), 0.4) << "corner " << c;
  }
}

// A ground point: the centre of a runway (asphalt, 62 grey) renders at the
// pixel project() predicts, and the texture never paints the sky.
TEST(CameraRenderer, RunwayCentreIsAsphaltAtItsProjectedPixel) {
  const vision::Intrinsics k = vision::Intrinsics::from_horizontal_fov(640, 480, 60 * kDeg);
  plugin::CameraScene sc = flat_scene();
  plugin::RunwayPaint rw;
  rw.center_NE_m = Eigen::Vector2d(1500.0, -30.0);
  rw.heading_rad = 10 * kDeg;
  rw.markings = false;
  sc.runways.push_back(rw);
  const plugin::CameraRenderer r(k, sc);
  vision::CameraMount mount;
  mount.R_BC = vision::CameraMount::forward_looking_depressed(12 * kDeg);
  const vision::CameraPose pose = vision::camera_pose(level_at(0, 0, 300), mount);
  const cv::Mat img = r.render(pose);
  const auto uv = vision::project(k, pose, Eigen::Vector3d(1500.0, -30.0, 0.0));
  ASSERT_TRUE(uv && k.contains(*uv));
  const cv::Vec3b px = img.at<cv::Vec3b>(static_cast<int>(std::lround(uv->y())), static_cast<int>(std::lround(uv->x())));
  for (int c = 0; c < 3; ++c) EXPECT_EQ(px[c], 62) << "channel " << c;
  // Far off the runway (the ground at the image's bottom-left corner) is the ground colour.
  const cv::Vec3b g = img.at<cv::Vec3b>(479, 0);
  for (int c = 0; c < 3; ++c) EXPECT_EQ(g[c], sc.ground_bgr[c]);
}

// GIVEN attitudes phi, theta (forward-looking camera, heading 20 deg), WHEN
// rendered, THEN in every 16th column the sky/ground edge (the row where the
// anti-aliased green channel crosses halfway between sky and ground) lies
// within 0.25 px of the closed form: the gravity direction in body axes
// g_B ~ (-sin theta, sin phi cos theta, cos phi cos theta) (Stevens & Lewis,
// "Aircraft Control and Simulation", eq. 1.3-x: the third row of R_BN) in
// the camera (x_C = y_B, y_C = z_B, z_C = x_B) gives the horizon
// y = tan(theta) / cos(phi) - tan(phi) x in normalized image coordinates.
TEST(CameraRenderer, HorizonLiesWhereTheAttitudeSays) {
  const vision::Intrinsics k = vision::Intrinsics::from_horizontal_fov(640, 480, 70 * kDeg);
  plugin::CameraScene sc = flat_scene();
  sc.sky_horizon_bgr = sc.sky_top_bgr = cv::Vec3b(230, 200, 160);  // flat sky too
  sc.ground_bgr = cv::Vec3b(40, 60, 50);
  const plugin::CameraRenderer r(k, sc);
  for (const auto& [phi, theta] : {std::pair{0.0, 0.0}, std::pair{20 * kDeg, 5 * kDeg}, std::pair{-35 * kDeg, -8 * kDeg},
                                   std::pair{10 * kDeg, 12 * kDeg}}) {
    SCOPED_TRACE("phi " + std::to_string(phi / kDeg) + " theta " + std::to_string(theta / kDeg));
    const vision::CameraPose pose = vision::camera_pose(level_at(0, 0, 2000, phi, theta, 20 * kDeg), {});
    const cv::Mat img = r.render(pose);
    const double sky = 200, gnd = 60;  // green channel
    int checked = 0;
    for (int u = 0; u < k.width_px; u += 16) {
      const double x = (u - k.cx_px) / k.fx_px;
      const double v_expected = k.cy_px + k.fy_px * (std::tan(theta) / std::cos(phi) - std::tan(phi) * x);
      if (v_expected < 1 || v_expected > k.height_px - 2) continue;
      double v_found = -1;
      for (int v = 0; v + 1 < k.height_px; ++v) {
        const double a = img.at<cv::Vec3b>(v, u)[1], b = img.at<cv::Vec3b>(v + 1, u)[1];
        const double half = 0.5 * (sky + gnd);
        if (a >= half && b < half) {
          v_found = v + (a - half) / (a - b);
          break;
        }
      }
      // A pixel's value is its ground coverage; the half crossing between
      // pixel centres v and v + 1 lies at the edge v + 0.5 * ... : the 50 % pixel is on the line.
      EXPECT_NEAR(v_found, v_expected, 0.25) << "column " << u;
      ++checked;
    }
    EXPECT_GT(checked, 10);
  }
}

// Straight down: no horizon in view, all ground. Below the ground plane: all sky.
TEST(CameraRenderer, NoHorizonInViewGivesAllGroundOrAllSky) {
  const vision::Intrinsics k = vision::Intrinsics::from_horizontal_fov(160, 120, 60 * kDeg);
  plugin::CameraScene sc = flat_scene();
  const plugin::CameraRenderer r(k, sc);
  vision::CameraMount down;
  down.R_BC = vision::CameraMount::forward_looking_depressed(90 * kDeg);
  cv::Mat img = r.render(vision::camera_pose(level_at(0, 0, 500), down));
  cv::Mat diff;
  cv::absdiff(img, cv::Scalar(sc.ground_bgr[0], sc.ground_bgr[1], sc.ground_bgr[2]), diff);
  EXPECT_EQ(cv::countNonZero(diff.reshape(1)), 0);
  img = r.render(vision::camera_pose(level_at(0, 0, -10), {}));  // 10 m below the ground
  cv::Mat g;
  cv::inRange(img, cv::Scalar(sc.ground_bgr[0], sc.ground_bgr[1], sc.ground_bgr[2]),
              cv::Scalar(sc.ground_bgr[0], sc.ground_bgr[1], sc.ground_bgr[2]), g);
  EXPECT_EQ(cv::countNonZero(g), 0);
}

// A marker under and behind a low camera (most of it behind the lens) must not
// appear in the sky: every pixel above the horizon keeps the sky colours.
TEST(CameraRenderer, PatchBehindTheCameraIsClippedNotMirrored) {
  const vision::Intrinsics k = vision::Intrinsics::from_horizontal_fov(320, 240, 90 * kDeg);
  plugin::CameraScene sc = flat_scene();
  sc.sky_horizon_bgr = sc.sky_top_bgr = cv::Vec3b(230, 200, 160);
  vision::GroundMarker m;
  m.id = 3;
  m.center_N_m = Eigen::Vector3d(-40.0, 0.0, 0.0);  // mostly behind
  m.size_m = 120.0;
  sc.markers.push_back(m);
  const plugin::CameraRenderer r(k, sc);
  const vision::CameraPose pose = vision::camera_pose(level_at(0, 0, 5), {});
  const cv::Mat img = r.render(pose);
  // horizon at v = cy (level); rows above it by more than a pixel are sky.
  const cv::Mat sky = img.rowRange(0, static_cast<int>(k.cy_px) - 1);
  cv::Mat not_sky;
  cv::inRange(sky, cv::Scalar(230, 200, 160), cv::Scalar(230, 200, 160), not_sky);
  EXPECT_EQ(cv::countNonZero(not_sky), sky.rows * sky.cols);
  // ... and the visible front part of the marker is drawn (white quiet zone or black bits below the horizon).
  cv::Mat white;
  cv::inRange(img, cv::Scalar(250, 250, 250), cv::Scalar(255, 255, 255), white);
  EXPECT_GT(cv::countNonZero(white), 100);
}

// Same seed: identical images; another seed: different noise; the noise's
// sample mean and standard deviation match sigma (N = 921600 samples: the
// sample sigma's relative standard error is 1 / sqrt(2 N) = 0.07 %).
TEST(CameraRenderer, NoiseIsDeterministicPerSeedWithTheGivenSigma) {
  const vision::Intrinsics k = vision::Intrinsics::from_horizontal_fov(640, 480, 60 * kDeg);
  plugin::CameraScene sc = flat_scene();
  sc.sky_horizon_bgr = sc.sky_top_bgr = sc.ground_bgr = cv::Vec3b(128, 120, 110);  // far from 0 and 255
  plugin::ImageEffects fx;
  fx.noise_sigma = 6.0;
  fx.seed = 42;
  const vision::CameraPose pose = vision::camera_pose(level_at(0, 0, 1000), {});
  const cv::Mat a = plugin::CameraRenderer(k, sc, fx).render(pose, {}, 3);
  const cv::Mat b = plugin::CameraRenderer(k, sc, fx).render(pose, {}, 3);
  EXPECT_EQ(cv::norm(a, b, cv::NORM_INF), 0.0);
  EXPECT_GT(cv::norm(a, plugin::CameraRenderer(k, sc, fx).render(pose, {}, 4), cv::NORM_L1), 0.0);  // next frame
  fx.seed = 43;
  const cv::Mat c = plugin::CameraRenderer(k, sc, fx).render(pose, {}, 3);
  EXPECT_GT(cv::norm(a, c, cv::NORM_L1), 0.0);
  const cv::Mat clean = plugin::CameraRenderer(k, sc).render(pose);
  cv::Mat d;
  cv::subtract(a, clean, d, cv::noArray(), CV_32F);
  cv::Scalar mean, sd;
  cv::meanStdDev(d.reshape(1), mean, sd);
  EXPECT_NEAR(mean[0], 0.0, 0.05);
  // Rounding to whole levels adds 1/12 level^2 of variance: sqrt(36 + 1/12).
  EXPECT_NEAR(sd[0], std::sqrt(36.0 + 1.0 / 12.0), 0.03);
}

// Exposure multiplies every channel (saturated); blur keeps a flat image flat.
TEST(CameraRenderer, ExposureScalesAndBlurKeepsFlatAreas) {
  const vision::Intrinsics k = vision::Intrinsics::from_horizontal_fov(160, 120, 60 * kDeg);
  plugin::CameraScene sc = flat_scene();
  sc.ground_bgr = cv::Vec3b(40, 100, 200);
  plugin::ImageEffects fx;
  fx.exposure = 1.5;
  fx.blur_sigma_px = 1.5;
  vision::CameraMount down;
  down.R_BC = vision::CameraMount::forward_looking_depressed(90 * kDeg);
  const cv::Mat img = plugin::CameraRenderer(k, sc, fx).render(vision::camera_pose(level_at(0, 0, 500), down));
  const cv::Vec3b px = img.at<cv::Vec3b>(60, 80);
  EXPECT_EQ(px[0], 60);   // 1.5 * 40
  EXPECT_EQ(px[1], 150);  // 1.5 * 100
  EXPECT_EQ(px[2], 255);  // 1.5 * 200 = 300, saturated
}

// Other bodies: a sphere of radius R at distance z covers a disc of radius
// f R / sqrt(z^2 - R^2) (its silhouette cone), area pi r^2; a box's nearest
// face is centred on project() of its centre.
TEST(CameraRenderer, BodiesDrawAsSpheresAndBoxes) {
  const vision::Intrinsics k = vision::Intrinsics::from_horizontal_fov(640, 480, 60 * kDeg);
  plugin::CameraScene sc = flat_scene();
  sc.sky_horizon_bgr = sc.sky_top_bgr = cv::Vec3b(230, 200, 160);
  const plugin::CameraRenderer r(k, sc);
  const vision::CameraPose pose = vision::camera_pose(level_at(0, 0, 1000, 0, 20 * kDeg), {});  // looking up at the sky
  plugin::RenderBody ball;
  ball.sphere = true;
  ball.radius_m = 10.0;
  ball.colour_bgr = cv::Vec3b(0, 0, 255);
  const Eigen::Vector3d ahead = pose.c_N_m + 400.0 * pose.R_NC.col(2);
  ball.p_N_m = ahead;
  cv::Mat img = r.render(pose, {ball});
  cv::Mat red;
  cv::inRange(img, cv::Scalar(0, 0, 128), cv::Scalar(120, 120, 255), red);
  const double r_px = k.fx_px * 10.0 / std::sqrt(400.0 * 400.0 - 100.0);
  EXPECT_NEAR(cv::countNonZero(red), M_PI * r_px * r_px, 0.03 * M_PI * r_px * r_px);

  plugin::RenderBody box;
  box.half_extents_B_m = Eigen::Vector3d(8.0, 5.0, 2.0);
  box.p_N_m = ahead + 30.0 * pose.R_NC.col(0);  // right of the centre
  box.colour_bgr = cv::Vec3b(0, 200, 0);
  img = r.render(pose, {box});
  const auto uv = vision::project(k, pose, box.p_N_m);
  ASSERT_TRUE(uv.has_value());
  const cv::Vec3b px = img.at<cv::Vec3b>(static_cast<int>(std::lround(uv->y())), static_cast<int>(std::lround(uv->x())));
  EXPECT_EQ(px[0], 0);
  EXPECT_GT(px[1], 100);  // shaded green: 0.55 .. 1 of 200
  EXPECT_EQ(px[2], 0);
}

// The mount from the file's angles: pitch = -depression reproduces
// CameraMount::forward_looking_depressed (a second construction).
TEST(CameraSetup, DepressionIsNegativePitchOfTheForwardMount) {
  aero::CameraSpec c;
  c.pitch_rad = -15 * kDeg;
  const vision::CameraMount m = plugin::camera_mount(c);
  EXPECT_LT((m.R_BC - vision::CameraMount::forward_looking_depressed(15 * kDeg)).norm(), 1e-15);
  // yaw 90 deg: looking along the right wing (z_C = y_B).
  c.pitch_rad = 0;
  c.yaw_rad = 90 * kDeg;
  EXPECT_LT((plugin::camera_mount(c).R_BC.col(2) - Eigen::Vector3d::UnitY()).norm(), 1e-15);
  // The equivalent box of a solid cuboid 2a x 2b x 2c of mass m (I_x = m (b^2 + c^2) / 3, cyclic).
  aero::MassProperties mp;
  mp.mass_kg = 12.0;
  const double a = 3, b = 2, cc = 0.5;
  mp.Ixx_kg_m2 = 12.0 * (b * b + cc * cc) / 3;
  mp.Iyy_kg_m2 = 12.0 * (a * a + cc * cc) / 3;
  mp.Izz_kg_m2 = 12.0 * (a * a + b * b) / 3;
  EXPECT_LT((plugin::body_half_extents_m(mp) - Eigen::Vector3d(a, b, cc)).norm(), 1e-12);
}

}  // namespace
