#include "plugin/world_frame.h"

#include <cmath>

namespace plugin {

const char* to_string(UpAxis up) { return up == UpAxis::Y ? "y" : "z"; }

std::optional<UpAxis> parse_up_axis(std::string_view text) {
  if (text == "y" || text == "Y") return UpAxis::Y;
  if (text == "z" || text == "Z") return UpAxis::Z;
  return std::nullopt;
}

btVector3 as_bt(const Eigen::Vector3d& v) { return btVector3(v.x(), v.y(), v.z()); }
Eigen::Vector3d as_eigen(const btVector3& v) { return Eigen::Vector3d(v.x(), v.y(), v.z()); }
btQuaternion as_bt(const Eigen::Quaterniond& q) { return btQuaternion(q.x(), q.y(), q.z(), q.w()); }
Eigen::Quaterniond as_eigen(const btQuaternion& q) { return Eigen::Quaterniond(q.w(), q.x(), q.y(), q.z()); }

WorldFrame::WorldFrame(UpAxis up) : up_(up) {
  // Rows: the U axes in N components (row i of R_UN is x_i,U expressed in N).
  if (up == UpAxis::Z) {
    // x_U = north, y_U = west, z_U = up: 180 deg about north.
    R_UN_ << 1, 0, 0,
             0, -1, 0,
             0, 0, -1;
    q_UN_ = Eigen::Quaterniond(0.0, 1.0, 0.0, 0.0);
  } else {
    // x_U = north, y_U = up, z_U = east: +90 deg about north,
    // R_UN = Rx(+90 deg) = [1 0 0; 0 cos -sin; 0 sin cos].
    R_UN_ << 1, 0, 0,
             0, 0, -1,
             0, 1, 0;
    const double h = std::sqrt(0.5);
    q_UN_ = Eigen::Quaterniond(h, h, 0.0, 0.0);
  }
}

btQuaternion WorldFrame::world_orientation(const Eigen::Quaterniond& q_NB, const Eigen::Quaterniond& q_BP) const {
  return as_bt((q_UN_ * q_NB.normalized() * q_BP.normalized()).normalized());
}

Eigen::Quaterniond WorldFrame::ned_orientation(const btQuaternion& q_UP, const Eigen::Quaterniond& q_BP) const {
  return (q_UN_.conjugate() * as_eigen(q_UP).normalized() * q_BP.normalized().conjugate()).normalized();
}

btTransform WorldFrame::world_transform(const Eigen::Vector3d& p_N, const Eigen::Quaterniond& q_NB,
                                        const Eigen::Quaterniond& q_BP) const {
  return btTransform(world_orientation(q_NB, q_BP), position_to_world(p_N));
}

btVector3 WorldFrame::body_to_world(const Eigen::Vector3d& v_B, const Eigen::Quaterniond& q_NB) const {
  return to_world(q_NB.normalized() * v_B);
}

Eigen::Vector3d WorldFrame::world_to_body(const btVector3& v_U, const Eigen::Quaterniond& q_NB) const {
  return q_NB.normalized().conjugate() * to_ned(v_U);
}

btVector3 WorldFrame::gravity_world(double g_m_s2) const { return to_world(Eigen::Vector3d(0.0, 0.0, g_m_s2)); }

}  // namespace plugin
