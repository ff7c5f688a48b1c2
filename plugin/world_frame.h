#pragma once
// The one place where aero/'s frames meet the Bullet world (design.md,
// "plugin/": "Bullet <-> aero frame conversion (one file)").
//
// Frames (design.md "Conventions"):
//   N  local NED: x north, y east, z down; flat, non-rotating Earth.
//   B  body FRD: x forward, y right wing, z down.
//   P  the inertia principal axes Bullet integrates in (plugin/principal_axes.h).
//   U  the Bullet world.
//
// ---- The Bullet world frame U (README "Bullet world axes"; this is the only
// ---- place the choice is made) ----------------------------------------------
// U shares N's origin and N's x axis (north). It is N turned about the north
// axis so that the chosen Bullet axis points up. Both choices are right-handed,
// so R_UN is a proper rotation (det +1): forces, positions, velocities, angular
// velocities and torques all convert with the same matrix.
//
//   UpAxis::Z (pybullet style): U = north-west-up.
//       x_U = north, y_U = west, z_U = up.
//       R_UN = diag(1, -1, -1) = Rx(180 deg)
//       gravity_world(g) = (0, 0, -g)
//   UpAxis::Y (Bullet's default, btDiscreteDynamicsWorld starts with (0,-10,0)):
//       x_U = north, y_U = up, z_U = east  (z = x cross y = north cross up = east).
//       R_UN = [1 0 0; 0 0 -1; 0 1 0] = Rx(+90 deg)  (the U axes are the N axes
//       turned -90 deg about north)
//       gravity_world(g) = (0, -g, 0)
//
// In both, an aircraft at heading 0 flies along +x_U, and altitude is
// h = -p_N.z = p_U.z (Z-up) or p_U.y (Y-up). A world modelled ENU (x east,
// y north, z up; ROS REP 103) is the Z-up U turned 90 deg about up:
// p_ENU = (-y_U, x_U, z_U).
//
// ---- What Bullet hands over, in which frame -----------------------------------
// btRigidBody's world transform is (p_U, q_UP): the orientation is that of the
// principal frame P, not of B. getLinearVelocity(), getAngularVelocity(),
// applyCentralForce() and applyTorque() are all in U (world) components, not
// in body components. Use body_to_world / world_to_body with q_NB for B.
//
// Precision: aerobullet links Bullet's double-precision build (*-float64
// libraries) and must be compiled with -DBT_USE_DOUBLE_PRECISION. A mismatch
// is caught twice: the static_assert below (wrong compile flag), and the linker
// (functions taking btScalar, e.g. btDiscreteDynamicsWorld::stepSimulation(double,
// int, double), are mangled with the scalar type, so the float library has no
// such symbol).
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <LinearMath/btQuaternion.h>
#include <LinearMath/btScalar.h>
#include <LinearMath/btTransform.h>
#include <LinearMath/btVector3.h>

#include <optional>
#include <string_view>

static_assert(sizeof(btScalar) == sizeof(double),
              "aerobullet needs Bullet's double-precision build: compile with "
              "-DBT_USE_DOUBLE_PRECISION and link BulletDynamics-float64, "
              "BulletCollision-float64, LinearMath-float64");

namespace plugin {

/// Which Bullet world axis points up. See the header comment for the axes.
enum class UpAxis { Y, Z };

/// "y" or "z".
const char* to_string(UpAxis up);
/// Parses "y"/"Y"/"z"/"Z"; std::nullopt for anything else (the caller names the
/// file and field in its message).
std::optional<UpAxis> parse_up_axis(std::string_view text);

// ---- Plain copies, no change of frame (both sides must already be in the same
// ---- frame; prefer the WorldFrame members below) -----------------------------
btVector3 as_bt(const Eigen::Vector3d& v);
Eigen::Vector3d as_eigen(const btVector3& v);
/// Same rotation: Eigen stores (w, x, y, z), Bullet takes (x, y, z, w).
btQuaternion as_bt(const Eigen::Quaterniond& q);
Eigen::Quaterniond as_eigen(const btQuaternion& q);

/// The fixed rotation between N and the Bullet world U for one up axis.
/// Cheap to copy; all members are const.
class WorldFrame {
 public:
  explicit WorldFrame(UpAxis up);

  UpAxis up_axis() const { return up_; }
  /// R_UN (3x3): v_U = R_UN v_N. Entries are exactly 0, +1 or -1.
  const Eigen::Matrix3d& R_UN() const { return R_UN_; }
  /// q_UN, the same rotation as R_UN.
  const Eigen::Quaterniond& q_UN() const { return q_UN_; }

  /// v_U = R_UN v_N for any free vector (force, velocity, angular velocity,
  /// torque: R_UN is proper, so pseudovectors need no sign change). Exact (no
  /// rounding): R_UN only permutes and negates components.
  /// (Inline: called per body and substep. Written component by component
  /// rather than as R_UN_ * v: a permutation with sign flips is exact, and an inf
  /// in one component stays there instead of becoming 0 * inf = NaN in the others.)
  btVector3 to_world(const Eigen::Vector3d& v_N) const {
    const double n = v_N.x(), e = v_N.y(), d = v_N.z();
    return up_ == UpAxis::Z ? btVector3(n, -e, -d) : btVector3(n, -d, e);
  }
  /// v_N = R_UN^T v_U. Exact.
  Eigen::Vector3d to_ned(const btVector3& v_U) const {
    Eigen::Vector3d v_N;
    to_ned(v_U.x(), v_U.y(), v_U.z(), v_N.data());
    return v_N;
  }
  /// to_ned of (x, y, z) in U, written as three doubles to v_N[0..2]: for the
  /// substep's hot loop, where a vector built on the stack and copied wide
  /// stalled store forwarding (perf annotate).
  void to_ned(double x, double y, double z, double* v_N) const {
    v_N[0] = x;
    v_N[1] = up_ == UpAxis::Z ? -y : z;
    v_N[2] = up_ == UpAxis::Z ? -z : -y;
  }

  /// p_U = R_UN p_N: N's origin is the Bullet world origin, so a position
  /// converts as a vector. Exact.
  btVector3 position_to_world(const Eigen::Vector3d& p_N) const { return to_world(p_N); }
  Eigen::Vector3d position_to_ned(const btVector3& p_U) const { return to_ned(p_U); }

  /// Orientation of the Bullet body (its P frame) in U:
  ///   q_UP = q_UN * q_NB * q_BP, normalized.
  /// q_NB: body attitude (aero/rotation.h); q_BP: principal axes in B
  /// (plugin/principal_axes.h; identity when Ixz = 0). Precondition: non-zero
  /// quaternions (they are normalized here).
  btQuaternion world_orientation(const Eigen::Quaterniond& q_NB,
                                 const Eigen::Quaterniond& q_BP = Eigen::Quaterniond::Identity()) const;
  /// Inverse of world_orientation: q_NB = q_UN^-1 * q_UP * q_BP^-1, normalized.
  /// The sign of the returned quaternion is not canonicalized.
  Eigen::Quaterniond ned_orientation(const btQuaternion& q_UP,
                                     const Eigen::Quaterniond& q_BP = Eigen::Quaterniond::Identity()) const;

  /// q_UN^-1 * q_U for any quaternion q_U given in U (not normalized: the
  /// caller normalizes once). Exact for UpAxis::Z, where it only permutes and
  /// negates components; Eigen's quaternion product for UpAxis::Y.
  Eigen::Quaterniond ned_from_world(const Eigen::Quaterniond& q_U) const {
    // Z-up: q_UN^-1 = (0, -1, 0, 0), and (0, -1, 0, 0) * (w, x, y, z) = (x, -w, z, -y).
    if (up_ == UpAxis::Z) return Eigen::Quaterniond(q_U.x(), -q_U.w(), q_U.z(), -q_U.y());
    return q_UN_.conjugate() * q_U;
  }

  /// The Bullet world transform (q_UP, p_U) of a body at p_N with attitude q_NB:
  /// pass to btRigidBody::setWorldTransform / btDefaultMotionState.
  btTransform world_transform(const Eigen::Vector3d& p_N, const Eigen::Quaterniond& q_NB,
                              const Eigen::Quaterniond& q_BP = Eigen::Quaterniond::Identity()) const;

  /// v_U = R_UN R_NB v_B: a body-axis vector (aero force, torque, w_B) to the
  /// world components Bullet's applyCentralForce / applyTorque /
  /// setAngularVelocity take.
  btVector3 body_to_world(const Eigen::Vector3d& v_B, const Eigen::Quaterniond& q_NB) const;
  /// v_B = R_NB^T R_UN^T v_U: Bullet's world-component getLinearVelocity /
  /// getAngularVelocity to body axes (v_B, w_B).
  Eigen::Vector3d world_to_body(const btVector3& v_U, const Eigen::Quaterniond& q_NB) const;

  /// The vector to pass to btDiscreteDynamicsWorld::setGravity so that gravity
  /// of magnitude g_m_s2 points down (+z_N): to_world((0, 0, g)).
  /// Z-up: (0, 0, -g); Y-up: (0, -g, 0).
  btVector3 gravity_world(double g_m_s2) const;

 private:
  UpAxis up_;
  Eigen::Matrix3d R_UN_;
  Eigen::Quaterniond q_UN_;
};

}  // namespace plugin
