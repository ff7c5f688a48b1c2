// The horizon estimator (control/vision/horizon_estimator.h) on synthetic views
// (synthetic_view.h: sky and ground split at the analytic horizon_line()), with
// the true attitude as the independent truth.
//
// Error bound from the pixel quantization: the test image classifies each pixel
// by its centre, so every boundary crossing (placed midway between two pixel
// centres) is within 0.5 px of the true line along the scan, and the fitted line
// is within 1 px of the truth anywhere on the visible chord. Its distance from the
// principal point (f tan theta for the forward camera: the closed form of
// pinhole_camera_test) is then off by <= 1 px: |d theta| <= atan(1 px / f) =
// 0.103 deg at f = 554 px; its direction (phi for the forward camera) by
// <= atan(1 px / (L / 2)) over a chord of L px.
#include "control/vision/horizon_estimator.h"
#include "tests/test_constants.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "aero/rotation.h"
#include "synthetic_view.h"

namespace {

const vision::Intrinsics kHorizonCam = vision::Intrinsics::from_horizontal_fov(640, 480, 60.0 * kDeg);

aero::RigidBodyState state_at(double phi, double theta, double psi, double altitude_m = 300.0) {
  aero::RigidBodyState s;
  s.p_N_m = {0.0, 0.0, -altitude_m};
  s.q_NB = aero::quaternion_from_euler({phi, theta, psi});
  return s;
}

// Length of the part of the line l . [u v 1] = 0 inside the image rectangle.
double chord_px(const Eigen::Vector3d& l, const vision::Intrinsics& k) {
  std::vector<Eigen::Vector2d> hits;
  const double u0 = -0.5, u1 = k.width_px - 0.5, v0 = -0.5, v1 = k.height_px - 0.5;
  for (double u : {u0, u1})
    if (std::abs(l.y()) > 1e-12) {
      const double v = -(l.x() * u + l.z()) / l.y();
      if (v >= v0 && v <= v1) hits.emplace_back(u, v);
    }
  for (double v : {v0, v1})
    if (std::abs(l.x()) > 1e-12) {
      const double u = -(l.y() * v + l.z()) / l.x();
      if (u >= u0 && u <= u1) hits.emplace_back(u, v);
    }
  double L = 0.0;
  for (const auto& a : hits)
    for (const auto& b : hits) L = std::max(L, (a - b).norm());
  return L;
}

struct GridStats {
  double max_phi = 0.0, max_theta = 0.0, ss_phi = 0.0, ss_theta = 0.0;
  int n = 0, out_of_view = 0;
};

GridStats run_grid(double noise_sigma, double bound_scale, const vision::CameraMount& mount = {},
                   const vision::HorizonSettings& hs = {}) {
  const vision::test::SyntheticScene scene;
  GridStats g;
  unsigned seed = 7;
  for (double phi_deg = -60.0; phi_deg <= 60.0; phi_deg += 15.0) {
    for (double theta_deg = -20.0; theta_deg <= 20.0; theta_deg += 5.0) {
      for (double psi_deg : {0.0, 70.0, -135.0}) {
        const double phi = phi_deg * kDeg, theta = theta_deg * kDeg, psi = psi_deg * kDeg;
        const auto pose = vision::camera_pose(state_at(phi, theta, psi), mount);
        cv::Mat img = vision::test::render_view(kHorizonCam, pose, scene);
        if (noise_sigma > 0.0) vision::test::add_gaussian_noise(img, noise_sigma, seed++);
        const auto e = vision::estimate_from_horizon(img, kHorizonCam, mount, hs);
        const double L = chord_px(vision::horizon_line(kHorizonCam, pose), kHorizonCam);
        if (L == 0.0) {  // the true horizon is out of view: must be flagged
          EXPECT_FALSE(e.attitude_valid) << e.status << " at phi " << phi_deg << " theta " << theta_deg;
          ++g.out_of_view;
          continue;
        }
        if (L < 100.0) continue;  // a corner of the view: no claim either way
        EXPECT_TRUE(e.attitude_valid) << e.status << " at phi " << phi_deg << " theta " << theta_deg;
        if (!e.attitude_valid) continue;
        EXPECT_FALSE(e.heading_valid);
        EXPECT_GT(e.quality, 0.5);
        const double dphi = std::abs(e.phi_rad - phi), dtheta = std::abs(e.theta_rad - theta);
        EXPECT_LE(dphi, bound_scale * std::atan(1.0 / (0.5 * L))) << "phi " << phi_deg << " theta " << theta_deg;
        EXPECT_LE(dtheta, bound_scale * std::atan(1.0 / kHorizonCam.fx_px)) << "phi " << phi_deg << " theta " << theta_deg;
        g.max_phi = std::max(g.max_phi, dphi);
        g.max_theta = std::max(g.max_theta, dtheta);
        g.ss_phi += dphi * dphi;
        g.ss_theta += dtheta * dtheta;
        ++g.n;
      }
    }
  }
  std::printf("[ grid noise %.0f blur %d ] %d frames out of view (flagged), %d estimated: phi max %.4f deg rms %.4f deg; theta max %.4f deg rms %.4f deg\n",
              noise_sigma, hs.blur_px, g.out_of_view, g.n, g.max_phi / kDeg, std::sqrt(g.ss_phi / g.n) / kDeg, g.max_theta / kDeg,
              std::sqrt(g.ss_theta / g.n) / kDeg);
  return g;
}

TEST(HorizonEstimator, InvertsHorizonLineExactly) {
  // roll_pitch_from_horizon() is the inverse of horizon_line() (no image): exact to rounding,
  // for the forward and a depressed, offset mount.
  vision::CameraMount depressed;
  depressed.R_BC = vision::CameraMount::forward_looking_depressed(25.0 * kDeg);
  depressed.r_B_m = {3.0, 0.5, -1.0};
  for (const auto& mount : {vision::CameraMount{}, depressed})
    for (double phi : {-1.2, -0.3, 0.0, 0.8})
      for (double theta : {-0.5, 0.0, 0.35})
        for (double psi : {0.0, 2.5}) {
          const auto pose = vision::camera_pose(state_at(phi, theta, psi), mount);
          const Eigen::Vector2d pt = vision::roll_pitch_from_horizon(vision::horizon_line(kHorizonCam, pose), kHorizonCam, mount);
          EXPECT_NEAR(pt.x(), phi, 1e-12);
          EXPECT_NEAR(pt.y(), theta, 1e-12);
        }
  EXPECT_THROW(vision::roll_pitch_from_horizon(Eigen::Vector3d::Zero(), kHorizonCam, {}), std::invalid_argument);
}

TEST(HorizonEstimator, GridOfAttitudesWithinTheQuantizationBound) {
  // roll -60..60 deg, pitch -20..20 deg, three headings; the bound of the header comment.
  const GridStats g = run_grid(0.0, 1.0);
  EXPECT_EQ(g.n, 9 * 9 * 3);  // the forward camera sees the horizon at every grid attitude
}

TEST(HorizonEstimator, GridWithGaussianNoise) {
  // sigma = 10 grey levels per channel (no blur, the default). Across the edge the blue
  // channel steps by 200 levels within one pixel, so a crossing moves by ~10/200 = 0.05 px
  // and noise alone (P(|n| > 100) ~ 1e-23) makes no crossings: the quantization bound
  // (with 50 % margin) still holds. With a 3x3 blur (noise 10/3, edge spread over 3 px) too.
  run_grid(10.0, 1.5);
  vision::HorizonSettings blurred;
  blurred.blur_px = 3;
  run_grid(10.0, 1.5, {}, blurred);
}

TEST(HorizonEstimator, DepressedCameraGrid) {
  // The mount enters through R_BC (step 5): a camera depressed 10 deg sees the horizon
  // 10 deg higher; the same bounds hold where it is in view, and the nose-down frames
  // that lose it (horizon over 23.4 deg above the optical axis) are flagged.
  vision::CameraMount m;
  m.R_BC = vision::CameraMount::forward_looking_depressed(10.0 * kDeg);
  const GridStats g = run_grid(0.0, 1.0, m);
  EXPECT_GT(g.out_of_view, 0);
  EXPECT_GT(g.n, 150);
}

void expect_no_horizon(const cv::Mat& img, const char* what) {
  const auto e = vision::estimate_from_horizon(img, kHorizonCam, {});
  EXPECT_FALSE(e.attitude_valid) << what << ": " << e.status;
  EXPECT_EQ(e.phi_rad, 0.0) << what;
  EXPECT_EQ(e.theta_rad, 0.0) << what;
  EXPECT_EQ(e.quality, 0.0) << what;
  EXPECT_FALSE(e.status.empty()) << what;
}

TEST(HorizonEstimator, NoHorizonInViewIsFlaggedNotGarbage) {
  const vision::test::SyntheticScene scene;
  // Pitch +-60 deg: the vertical half field of view is atan(240 / 554) = 23.4 deg,
  // so the horizon is 36.6 deg out of the view: all sky / all ground.
  const cv::Mat sky = vision::test::render_view(kHorizonCam, vision::camera_pose(state_at(0.2, 60 * kDeg, 0), {}), scene);
  const cv::Mat ground = vision::test::render_view(kHorizonCam, vision::camera_pose(state_at(0.2, -60 * kDeg, 0), {}), scene);
  expect_no_horizon(sky, "all sky");
  expect_no_horizon(ground, "all ground (checkerboard fields)");
  EXPECT_NE(vision::estimate_from_horizon(sky, kHorizonCam, {}).status.find("no horizon"), std::string::npos);
  cv::Mat noisy_sky = sky.clone(), noisy_ground = ground.clone();
  vision::test::add_gaussian_noise(noisy_sky, 10.0, 3);
  vision::test::add_gaussian_noise(noisy_ground, 10.0, 4);
  expect_no_horizon(noisy_sky, "all sky with noise");
  expect_no_horizon(noisy_ground, "all ground with noise");
  // A smooth sky gradient (a renderer's haze) has an Otsu split and a straight iso-line,
  // but no edge: rejected by the step test.
  cv::Mat gradient(kHorizonCam.height_px, kHorizonCam.width_px, CV_8UC3);
  for (int v = 0; v < gradient.rows; ++v)
    gradient.row(v).setTo(cv::Scalar(255 - 0.25 * v, 200, 120));
  expect_no_horizon(gradient, "sky gradient");
  // Random blobs (no straight boundary): the fit residual / inlier test.
  cv::Mat blobs(kHorizonCam.height_px, kHorizonCam.width_px, CV_8UC3, scene.field_a);
  cv::RNG rng(5);
  for (int i = 0; i < 25; ++i)
    cv::circle(blobs, cv::Point(rng.uniform(0, 640), rng.uniform(0, 480)), rng.uniform(10, 60),
               cv::Scalar(scene.sky), cv::FILLED);
  expect_no_horizon(blobs, "sky-coloured blobs on ground");
}

TEST(HorizonEstimator, RejectsBadInput) {
  cv::Mat gray(480, 640, CV_8UC1, cv::Scalar(0));
  EXPECT_THROW(vision::fit_horizon(gray, kHorizonCam), std::invalid_argument);
  cv::Mat small(240, 320, CV_8UC3);
  EXPECT_THROW(vision::fit_horizon(small, kHorizonCam), std::invalid_argument);
  vision::HorizonSettings bad;
  bad.blur_px = 4;
  cv::Mat ok(480, 640, CV_8UC3, cv::Scalar(0));
  EXPECT_THROW(vision::fit_horizon(ok, kHorizonCam, bad), std::invalid_argument);
}

}  // namespace
