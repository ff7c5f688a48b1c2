#pragma once
// A known square marker lying flat on the ground (an ArUco marker of
// OpenCV's DICT_4X4_50, id 0..49): what the renderer paints and the landmark
// estimator looks for. Pure Eigen.
#include <Eigen/Core>
#include <array>
#include <cmath>

namespace vision {

struct GroundMarker {
  int id = 0;                                          ///< ArUco id in DICT_4X4_50 (0..49)
  Eigen::Vector3d center_N_m = Eigen::Vector3d::Zero();  ///< on the ground plane (down = ground's down)
  double size_m = 20.0;                                 ///< side of the black square, > 0
  double yaw_rad = 0.0;                                 ///< rotation of the marker's "up" edge from north, about down

  /// Corners in N, in ArUco's order (top-left, top-right, bottom-right,
  /// bottom-left of the marker image): the marker image's "up" points along
  /// the horizontal direction (cos yaw, sin yaw, 0) (north for yaw = 0) and
  /// its "right" along (-sin yaw, cos yaw, 0) (east for yaw = 0): seen from
  /// above with north up, a yaw-0 marker reads as its image.
  std::array<Eigen::Vector3d, 4> corners_N_m() const {
    const Eigen::Vector3d up(std::cos(yaw_rad), std::sin(yaw_rad), 0.0);
    const Eigen::Vector3d right(-std::sin(yaw_rad), std::cos(yaw_rad), 0.0);
    const double h = 0.5 * size_m;
    return {center_N_m + h * (up - right), center_N_m + h * (up + right), center_N_m + h * (-up + right),
            center_N_m + h * (-up - right)};
  }
};

}  // namespace vision
