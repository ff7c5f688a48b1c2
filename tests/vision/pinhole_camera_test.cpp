// The camera model against closed-form geometry (control/vision/pinhole_camera.h).
#include "control/vision/pinhole_camera.h"

#include <gtest/gtest.h>

#include <cmath>

#include "aero/rotation.h"

namespace {

aero::RigidBodyState level_at(double altitude_m, double theta_rad = 0.0, double phi_rad = 0.0, double psi_rad = 0.0) {
  aero::RigidBodyState s;
  s.p_N_m = {0.0, 0.0, -altitude_m};
  s.q_NB = aero::quaternion_from_euler({phi_rad, theta_rad, psi_rad});
  return s;
}

const vision::Intrinsics kPinholeCam = vision::Intrinsics::from_horizontal_fov(640, 480, 60.0 * M_PI / 180.0);

TEST(PinholeCamera, FocalLengthFromFieldOfView) {
  // fx = (w/2) / tan(hfov/2) = 320 / tan(30 deg) = 554.256...
  EXPECT_NEAR(kPinholeCam.fx_px, 320.0 / std::tan(M_PI / 6.0), 1e-9);
  EXPECT_DOUBLE_EQ(kPinholeCam.cx_px, 319.5);
  EXPECT_DOUBLE_EQ(kPinholeCam.cy_px, 239.5);
  EXPECT_THROW(vision::Intrinsics::from_horizontal_fov(640, 480, M_PI), std::invalid_argument);
  EXPECT_THROW(vision::Intrinsics::from_horizontal_fov(0, 480, 1.0), std::invalid_argument);
}

TEST(PinholeCamera, GroundPointProjectsWhereTheAngleSays) {
  // Level at 100 m, looking north: the ground point 100 m ahead is 45 deg below
  // the optical axis, so v = cy + fy tan(45 deg), u = cx.
  const auto pose = vision::camera_pose(level_at(100.0), {});
  const auto uv = vision::project(kPinholeCam, pose, {100.0, 0.0, 0.0});
  ASSERT_TRUE(uv);
  EXPECT_NEAR(uv->x(), kPinholeCam.cx_px, 1e-9);
  EXPECT_NEAR(uv->y(), kPinholeCam.cy_px + kPinholeCam.fy_px, 1e-9);
  // A point 100 m ahead and 50 m to the right (east): u = cx + fx * 50/100.
  const auto uv_r = vision::project(kPinholeCam, pose, {100.0, 50.0, 0.0});
  ASSERT_TRUE(uv_r);
  EXPECT_NEAR(uv_r->x(), kPinholeCam.cx_px + 0.5 * kPinholeCam.fx_px, 1e-9);
  // Behind the camera: not seen.
  EXPECT_FALSE(vision::project(kPinholeCam, pose, {-100.0, 0.0, 0.0}));
}

TEST(PinholeCamera, MountOffsetAndDepression) {
  // A camera 2 m ahead of the centre of gravity, depressed 45 deg: the point
  // straight below-ahead at 45 deg from the lens is on the optical axis.
  vision::CameraMount mount;
  mount.r_B_m = {2.0, 0.0, 0.0};
  mount.R_BC = vision::CameraMount::forward_looking_depressed(M_PI / 4.0);
  const auto pose = vision::camera_pose(level_at(100.0), mount);
  EXPECT_NEAR((pose.c_N_m - Eigen::Vector3d(2.0, 0.0, -100.0)).norm(), 0.0, 1e-12);
  const auto uv = vision::project(kPinholeCam, pose, {102.0, 0.0, 0.0});
  ASSERT_TRUE(uv);
  EXPECT_NEAR(uv->x(), kPinholeCam.cx_px, 1e-9);
  EXPECT_NEAR(uv->y(), kPinholeCam.cy_px, 1e-9);
}

TEST(PinholeCamera, PixelRayInvertsProjection) {
  const auto pose = vision::camera_pose(level_at(300.0, 0.1, -0.4, 1.2), {});
  const Eigen::Vector3d p_N(250.0, 140.0, -20.0);
  const auto uv = vision::project(kPinholeCam, pose, p_N);
  ASSERT_TRUE(uv);
  const Eigen::Vector3d ray = vision::pixel_ray_N(kPinholeCam, pose, *uv);
  EXPECT_NEAR((ray - (p_N - pose.c_N_m).normalized()).norm(), 0.0, 1e-12);
}

TEST(PinholeCamera, HorizonLineMatchesTheClosedForm) {
  // Forward camera, 3-2-1 angles: the horizon is
  //   sin(phi) (u - cx) + cos(phi) (v - cy) = f tan(theta)
  // (body components of the down axis: (-sin th, sin ph cos th, cos ph cos th)).
  for (double theta : {-0.3, 0.0, 0.2}) {
    for (double phi : {-1.0, 0.0, 0.5}) {
      for (double psi : {0.0, 2.0}) {
        const auto pose = vision::camera_pose(level_at(500.0, theta, phi, psi), {});
        const Eigen::Vector3d l = vision::horizon_line(kPinholeCam, pose);
        for (double du : {-200.0, 0.0, 150.0}) {
          // the point of the closed-form line at u = cx + du
          const double v = kPinholeCam.cy_px + (kPinholeCam.fx_px * std::tan(theta) - std::sin(phi) * du) / std::cos(phi);
          EXPECT_NEAR(l.dot(Eigen::Vector3d(kPinholeCam.cx_px + du, v, 1.0)), 0.0, 1e-9)
              << "theta " << theta << " phi " << phi << " psi " << psi;
        }
        // Sign: a pixel 10 px on the ground side is at signed distance +10, and
        // its ray points down (positive z_N).
        const Eigen::Vector2d on_line(kPinholeCam.cx_px, kPinholeCam.cy_px + kPinholeCam.fx_px * std::tan(theta) / std::cos(phi));
        const Eigen::Vector2d below = on_line + 10.0 * l.head<2>();
        EXPECT_NEAR(l.dot(Eigen::Vector3d(below.x(), below.y(), 1.0)), 10.0, 1e-9);
        EXPECT_GT(vision::pixel_ray_N(kPinholeCam, pose, below).z(), 0.0);
      }
    }
  }
}

TEST(PinholeCamera, GroundHomographyAgreesWithProjection) {
  // Second method: H (n, e, 1) against project() of the ground point.
  const double ground_down_m = 12.0;
  const auto pose = vision::camera_pose(level_at(400.0, -0.15, 0.3, -0.7), {});
  const Eigen::Matrix3d H = vision::ground_homography(kPinholeCam, pose, ground_down_m);
  for (double n : {300.0, 800.0, 2000.0}) {
    for (double e : {-400.0, 0.0, 250.0}) {
      const Eigen::Vector3d p_N(n, e, ground_down_m);
      const auto uv = vision::project(kPinholeCam, pose, p_N);
      const Eigen::Vector3d h = H * Eigen::Vector3d(n, e, 1.0);
      ASSERT_EQ(uv.has_value(), h.z() > 0.0);
      if (!uv) continue;
      EXPECT_NEAR(h.x() / h.z(), uv->x(), 1e-7);
      EXPECT_NEAR(h.y() / h.z(), uv->y(), 1e-7);
    }
  }
}

}  // namespace
