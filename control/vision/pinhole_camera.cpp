#include "control/vision/pinhole_camera.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace vision {

Intrinsics Intrinsics::from_horizontal_fov(int width_px, int height_px, double hfov_rad) {
  if (width_px <= 0 || height_px <= 0)
    throw std::invalid_argument("camera resolution: width and height must be > 0 pixels, got " +
                                std::to_string(width_px) + " x " + std::to_string(height_px));
  if (!(hfov_rad > 0.0 && hfov_rad < M_PI))
    throw std::invalid_argument("camera hfov: the horizontal field of view must be in (0, 180) deg, got " +
                                std::to_string(hfov_rad * 180.0 / M_PI) + " deg");
  Intrinsics k;
  k.width_px = width_px;
  k.height_px = height_px;
  k.fx_px = k.fy_px = 0.5 * width_px / std::tan(0.5 * hfov_rad);
  k.cx_px = 0.5 * (width_px - 1);
  k.cy_px = 0.5 * (height_px - 1);
  return k;
}

void Intrinsics::validate() const {
  auto positive = [](double x, const char* name) {
    if (!(std::isfinite(x) && x > 0.0))
      throw std::invalid_argument(std::string("camera ") + name + ": must be finite and > 0, got " + std::to_string(x));
  };
  positive(fx_px, "fx_px");
  positive(fy_px, "fy_px");
  positive(width_px, "width_px");
  positive(height_px, "height_px");
  if (!std::isfinite(cx_px)) throw std::invalid_argument("camera cx_px: must be finite");
  if (!std::isfinite(cy_px)) throw std::invalid_argument("camera cy_px: must be finite");
}

Eigen::Matrix3d Intrinsics::K() const {
  Eigen::Matrix3d k;
  k << fx_px, 0.0, cx_px, 0.0, fy_px, cy_px, 0.0, 0.0, 1.0;
  return k;
}

bool Intrinsics::contains(const Eigen::Vector2d& uv_px) const {
  return uv_px.x() >= -0.5 && uv_px.x() < width_px - 0.5 && uv_px.y() >= -0.5 && uv_px.y() < height_px - 0.5;
}

Eigen::Matrix3d CameraMount::forward_looking() {
  Eigen::Matrix3d R_BC;
  // columns: x_C, y_C, z_C in body axes
  R_BC.col(0) = Eigen::Vector3d::UnitY();
  R_BC.col(1) = Eigen::Vector3d::UnitZ();
  R_BC.col(2) = Eigen::Vector3d::UnitX();
  return R_BC;
}

Eigen::Matrix3d CameraMount::forward_looking_depressed(double depression_rad) {
  // Rotation about y_B by -depression (a positive pitch about y_B raises the nose).
  return Eigen::AngleAxisd(-depression_rad, Eigen::Vector3d::UnitY()).toRotationMatrix() * forward_looking();
}

CameraPose camera_pose(const aero::RigidBodyState& s, const CameraMount& mount) {
  const Eigen::Matrix3d R_NB = s.q_NB.normalized().toRotationMatrix();
  return {R_NB * mount.R_BC, s.p_N_m + R_NB * mount.r_B_m};
}

std::optional<Eigen::Vector2d> project(const Intrinsics& k, const CameraPose& pose, const Eigen::Vector3d& p_N_m) {
  const Eigen::Vector3d x_C = pose.R_NC.transpose() * (p_N_m - pose.c_N_m);
  if (!(x_C.z() > 1e-9)) return std::nullopt;
  return Eigen::Vector2d(k.fx_px * x_C.x() / x_C.z() + k.cx_px, k.fy_px * x_C.y() / x_C.z() + k.cy_px);
}

Eigen::Vector3d pixel_ray_N(const Intrinsics& k, const CameraPose& pose, const Eigen::Vector2d& uv_px) {
  const Eigen::Vector3d m_C((uv_px.x() - k.cx_px) / k.fx_px, (uv_px.y() - k.cy_px) / k.fy_px, 1.0);
  return (pose.R_NC * m_C).normalized();
}

Eigen::Vector3d horizon_line(const Intrinsics& k, const CameraPose& pose) {
  const Eigen::Vector3d n_C = pose.R_NC.transpose() * Eigen::Vector3d::UnitZ();
  const Eigen::Vector3d l = k.K().transpose().inverse() * n_C;
  const double norm = l.head<2>().norm();
  if (norm < 1e-12 * std::abs(l.z())) return {0.0, 0.0, l.z() > 0.0 ? 1.0 : -1.0};
  return l / norm;
}

Eigen::Matrix3d ground_homography(const Intrinsics& k, const CameraPose& pose, double ground_down_m) {
  Eigen::Matrix3d M;
  M.col(0) = Eigen::Vector3d::UnitX();
  M.col(1) = Eigen::Vector3d::UnitY();
  M.col(2) = Eigen::Vector3d(0.0, 0.0, ground_down_m) - pose.c_N_m;
  return k.K() * pose.R_NC.transpose() * M;
}

}  // namespace vision
