#pragma once
// The aerodynamic + thrust wrench of the 6-DOF equations (aero/six_dof.h)
// alone, for engines that integrate the motion themselves and need only the
// force and moment each step (the Bullet plugin: plugin/chain_provider.h).
//
//   F_B = F0_B + dF_B_ds s,   M_B = M0_B + dM_B_ds s,
//   s (1 - c . dF_ds / m) = c . (a0 + w_B x w_wind_B),
//   a0 = F0_B / m + R_NB^T (0, 0, g) - w_B x v_B            (thesis (2.20) at s = 0)
// with the model's wrench (F0, M0, dF_ds, dM_ds, c = ds_dvrel) at the air data
// of v_rel_B = v_B - R_NB^T wind_N - gust_B (six_dof.h, "implicit" term).
// The attitude is a rotation matrix R_NB instead of the quaternion, and
// nothing of the state derivative beyond a0 is formed (no p_N', q_NB', w_B').
#include <Eigen/Core>

#include "aero/aero_model.h"
#include "aero/controls.h"
#include "aero/six_dof.h"

namespace aero {

/// Total aero + thrust wrench including the implicit rate term (as
/// SixDofEvaluation::F_B_N, M_B_N_m).
struct SixDofWrench {
  Eigen::Vector3d F_B_N = Eigen::Vector3d::Zero();    ///< force, N, body axes B
  Eigen::Vector3d M_B_N_m = Eigen::Vector3d::Zero();  ///< moment about the CG, N m, body axes B
};

/// The wrench of evaluate_six_dof at the state (v_B_m_s, w_B_rad_s, altitude_m,
/// attitude R_NB: 3x3, v_N = R_NB v_B), the controls u and the constants k
/// (mass, gravity, steady wind, gust). Bit for bit evaluate_six_dof(x, u, model,
/// k).F_B_N / .M_B_N_m when R_NB is Eigen's toRotationMatrix of x.q_NB times
/// 1 / sqrt(|x.q_NB|^2) (the same operations in the same order); for
/// another orthonormal R_NB of the same attitude it differs at rounding level.
/// Preconditions: R_NB orthonormal (not checked; only its last row and, with a
/// non-zero wind, R_NB^T wind_N are used). Throws as evaluate_six_dof:
/// std::out_of_range outside the atmosphere, std::domain_error for an airspeed
/// below 1e-6 m/s or a non-physical implicit term (1 - c . dF/ds / m <= 0).
SixDofWrench six_dof_wrench(const Eigen::Vector3d& v_B_m_s, const Eigen::Vector3d& w_B_rad_s, double altitude_m,
                            const Eigen::Matrix3d& R_NB, const Controls& u, const AeroModel& model,
                            const RigidBodyConstants& k);

}  // namespace aero
