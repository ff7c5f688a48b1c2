#pragma once
// AeroWorld's internals shared by its setup (aero_world.cpp) and its substep
// (aero_world_step.cpp): reading an aircraft's state from its Bullet body,
// and the finiteness tests and vector text of its error messages.
#include <btBulletDynamicsCommon.h>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <sstream>
#include <string>

#include "aero/six_dof.h"
#include "plugin/world_frame.h"
#include "plugin/wrench_provider.h"

namespace plugin::detail {

// x * 0 is 0 for a finite x and NaN for an infinite or NaN x, so a sum of
// such products is NaN exactly when a term is not finite (no branch per term).
inline bool finite(const aero::RigidBodyState& x) {
  const double z = (x.p_N_m * 0.0).sum() + (x.q_NB.coeffs() * 0.0).sum() + (x.v_B_m_s * 0.0).sum() +
                   (x.w_B_rad_s * 0.0).sum();
  return z == z;
}

inline std::string vec(const Eigen::Vector3d& v) {
  std::ostringstream os;
  os.precision(6);
  os << "(" << v.x() << ", " << v.y() << ", " << v.z() << ")";
  return os.str();
}

/// The state of a body from its Bullet transform (p_U, R_UP) and velocities
/// (in U): R_UB = R_UP R_BP^T (R_BP nullptr: identity, Ixz = 0), returned for
/// the forces; R_NB = R_NU R_UB, column by column with the exact WorldFrame::
/// to_ned; v_B = R_UB^T v_U, w_B = R_UB^T w_U. No quaternion is formed.
/// Returns whether p_N, v_B and w_B are all finite, tested on the values read
/// rather than by reloading x (that would stall store forwarding too). R_NB
/// is not tested itself: column i of R_UB (R_NB is a signed permutation of
/// its rows) enters v_B(i) = sum_j R_UB(j, i) v_U(j), and a non-finite entry
/// makes that sum non-finite whatever v_U is (inf * 0 = NaN, inf * v = +-inf,
/// NaN * v = NaN). So finite p, v_B, w_B imply a finite R_NB.
inline bool read_state(const WorldFrame& f, const btRigidBody& b, const Eigen::Matrix3d* R_BP, BodyState& x,
                       Eigen::Matrix3d& R_UB) {
  // Written in scalars, held in locals: Eigen's small products here went
  // through stack temporaries whose narrow stores and wide reloads stalled
  // store forwarding (perf annotate; R_UP R_BP^T from R_UB's own scalar
  // stores so stalled three times per aircraft). Sums in Eigen's order
  // (k = 0, 1, 2), so the values are those of R_UP R_BP^T and R_UB^T v_U.
  const btTransform& T = b.getWorldTransform();
  x.p_N_m = f.position_to_ned(T.getOrigin());
  const btMatrix3x3& m = T.getBasis();  // R_UP, rows
  double r[3][3];                       // R_UB(i, j) = r[i][j]
  if (R_BP) {
    const Eigen::Matrix3d& B = *R_BP;  // R_UB(i, j) = sum_k R_UP(i, k) R_BP(j, k)
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) r[i][j] = (m[i][0] * B(j, 0) + m[i][1] * B(j, 1)) + m[i][2] * B(j, 2);
  } else {
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) r[i][j] = m[i][j];
  }
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) R_UB(i, j) = r[i][j];
  for (int i = 0; i < 3; ++i) f.to_ned(r[0][i], r[1][i], r[2][i], x.R_NB.col(i).data());
  const btVector3& v = b.getLinearVelocity();
  const btVector3& w = b.getAngularVelocity();
  const double vx = v.x(), vy = v.y(), vz = v.z(), wx = w.x(), wy = w.y(), wz = w.z();
  const btVector3& p_U = T.getOrigin();
  double z = (p_U.x() * 0.0 + p_U.y() * 0.0) + p_U.z() * 0.0;
  for (int i = 0; i < 3; ++i) {
    const double c0 = r[0][i], c1 = r[1][i], c2 = r[2][i];
    const double v_i = c0 * vx + c1 * vy + c2 * vz, w_i = c0 * wx + c1 * wy + c2 * wz;
    x.v_B_m_s(i) = v_i;
    x.w_B_rad_s(i) = w_i;
    z += v_i * 0.0 + w_i * 0.0;
  }
  return z == z;
}

inline BodyState read_state(const WorldFrame& f, const btRigidBody& b, const Eigen::Quaterniond& q_BP) {
  const bool identity = q_BP.coeffs() == Eigen::Quaterniond::Identity().coeffs();
  const Eigen::Matrix3d R_BP = q_BP.normalized().toRotationMatrix();
  BodyState x;
  Eigen::Matrix3d R_UB;
  read_state(f, b, identity ? nullptr : &R_BP, x, R_UB);
  return x;
}

}  // namespace plugin::detail
