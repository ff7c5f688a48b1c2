#pragma once
// The pinhole camera shared by the renderer (plugin/) and the estimators
// (control/vision/): intrinsics, the mount on the body, and the geometry of
// the flat ground seen from a pose. Pure Eigen (no OpenCV), so the geometry is
// testable in closed form.
//
// Frames (design.md): N local NED, B body FRD, C the camera's optical frame in
// OpenCV's convention: x_C right in the image, y_C down in the image, z_C along
// the optical axis (out of the lens). Pixels (u, v): u to the right, v down,
// OpenCV's convention: the centre of the pixel in column i, row j is (u, v) = (i, j).
//
// Projection (Hartley & Zisserman, "Multiple View Geometry", 2nd ed., eq. 6.8):
//   x_C = R_NC^T (p_N - c_N),   [u v 1]^T ~ K x_C,   K = [fx 0 cx; 0 fy cy; 0 0 1].
// Camera pose from the body state: R_NC = R_NB R_BC, c_N = p_N + R_NB r_B.
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <optional>

#include "aero/six_dof.h"

namespace vision {

struct Intrinsics {
  double fx_px = 0.0, fy_px = 0.0;  ///< focal lengths in pixels (> 0)
  double cx_px = 0.0, cy_px = 0.0;  ///< principal point
  int width_px = 0, height_px = 0;  ///< resolution (> 0)

  /// Square pixels, principal point at the image centre ((w - 1) / 2, (h - 1) / 2),
  /// fx = fy = (w / 2) / tan(hfov / 2). Throws std::invalid_argument for
  /// w, h <= 0 or hfov outside (0, pi).
  static Intrinsics from_horizontal_fov(int width_px, int height_px, double hfov_rad);
  /// Throws std::invalid_argument naming the bad field (non-finite or non-positive
  /// focal length or size, non-finite principal point).
  void validate() const;
  Eigen::Matrix3d K() const;
  /// True when (u, v) lies on the image: -0.5 <= u < w - 0.5, -0.5 <= v < h - 0.5.
  bool contains(const Eigen::Vector2d& uv_px) const;
};

/// Where the camera sits on the body. R_BC takes C components to B.
struct CameraMount {
  Eigen::Vector3d r_B_m = Eigen::Vector3d::Zero();        ///< lens centre in body axes
  Eigen::Matrix3d R_BC = forward_looking();               ///< default: looking along x_B, image up = -z_B

  /// z_C = x_B (forward), x_C = y_B (right wing), y_C = z_B (down): a camera
  /// looking straight ahead, level with the wings.
  static Eigen::Matrix3d forward_looking();
  /// The forward-looking mount pitched by depression_rad about y_B (positive:
  /// looking down), so the horizon and the ground both stay in view in a climb.
  static Eigen::Matrix3d forward_looking_depressed(double depression_rad);
};

/// Camera pose in N.
struct CameraPose {
  Eigen::Matrix3d R_NC = Eigen::Matrix3d::Identity();
  Eigen::Vector3d c_N_m = Eigen::Vector3d::Zero();  ///< lens centre
};

/// R_NC = R_NB R_BC, c_N = p_N + R_NB r_B.
CameraPose camera_pose(const aero::RigidBodyState& s, const CameraMount& mount);

/// Pixel of a point in N, or nullopt when it is not in front of the lens
/// (z_C <= 1e-9 m). The pixel may lie outside the image (see Intrinsics::contains).
std::optional<Eigen::Vector2d> project(const Intrinsics& k, const CameraPose& pose, const Eigen::Vector3d& p_N_m);

/// Unit direction in N of the ray through pixel (u, v): R_NC K^-1 [u v 1]^T, normalized.
Eigen::Vector3d pixel_ray_N(const Intrinsics& k, const CameraPose& pose, const Eigen::Vector2d& uv_px);

/// The horizon of the flat Earth: the vanishing line of horizontal planes,
/// l = K^-T R_NC^T e_z (H&Z eq. 8.17, l = K^-T n for a plane of normal n),
/// scaled so that (l0, l1) is a unit vector and l . [u v 1] > 0 on the ground
/// side (rays with a downward component). l . [u v 1] is then the signed pixel
/// distance to the horizon, positive below it. A camera looking straight up or
/// down has its horizon at infinity: l = (0, 0, +-1) (all ground or all sky).
Eigen::Vector3d horizon_line(const Intrinsics& k, const CameraPose& pose);

/// The homography that takes ground coordinates (north, east, 1) of the plane
/// down = ground_down_m to homogeneous pixels: H = K R_NC^T [e_n  e_e  (ground point at 0,0) - c_N]
/// (H&Z eq. 8.1, a plane's image is a homography of the camera pose). Only
/// points in front of the camera (third homogeneous component > 0) are seen.
Eigen::Matrix3d ground_homography(const Intrinsics& k, const CameraPose& pose, double ground_down_m);

}  // namespace vision
