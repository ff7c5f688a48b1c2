#pragma once
// Nonlinear 6-DOF rigid-body equations of motion of the aircraft, thesis
// (2.20)-(2.22), with the attitude as a unit quaternion and the position in N.
//
// State (13): p_N (3, m), q_NB (4, w x y z), v_B (3, m/s, CG velocity relative
// to N in body axes), w_B (3, rad/s, body rates p q r).
//
//   p_N'  = R_NB v_B
//   q_NB' = 1/2 q_NB (x) (0, w_B)
//   m (v_B' + w_B x v_B) = F_B + m g_B,        g_B = R_NB^T (0, 0, g)   (2.20)
//   I w_B' + w_B x I w_B = M_B                                          (2.21)
//
// The aerodynamic wrench may depend on a rate s = c . v_rel_B' (w_dot or
// alpha_dot, see aero_model.h), which makes the system implicit (thesis 3.5).
// With a steady wind w_N and a gust g_B held over the step,
// v_rel_B = v_B - R_NB^T w_N - g_B, so v_rel_B' = v_B' + w_B x w_wind_B. Writing v_B' = a0 + (dF_ds / m) s, with a0
// the acceleration at s = 0, gives one scalar linear equation for s:
//   s (1 - c . dF_ds / m) = c . (a0 + w_B x w_wind_B),
// solved exactly (Sherman-Morrison on the rank-one coupling). The solve
// throws std::domain_error when 1 - c . dF_ds / m <= 0 (an apparent-mass term
// as large as the aircraft's mass is not physical).
#include <Eigen/Core>
#include <Eigen/Geometry>

#include "aero/aero_model.h"
#include "aero/aircraft.h"
#include "aero/controls.h"

namespace aero {

using StateVector = Eigen::Matrix<double, 13, 1>;

struct RigidBodyState {
  Eigen::Vector3d p_N_m = Eigen::Vector3d::Zero();
  Eigen::Quaterniond q_NB = Eigen::Quaterniond::Identity();
  Eigen::Vector3d v_B_m_s = Eigen::Vector3d::Zero();
  Eigen::Vector3d w_B_rad_s = Eigen::Vector3d::Zero();

  StateVector pack() const;
  static RigidBodyState unpack(const StateVector& x);
  double altitude_m() const { return -p_N_m.z(); }
};

/// Everything the right-hand side needs besides state and controls.
struct SixDofParams {
  MassProperties mass;
  double g_m_s2 = 9.80665;
  Eigen::Vector3d wind_N_m_s = Eigen::Vector3d::Zero();  ///< steady wind (air velocity over ground), N axes
  /// Turbulent gust velocity of the air mass in B, held constant over a step by
  /// the engines (Dryden samples); v_rel_B = v_B - R_NB^T wind_N - gust_B.
  Eigen::Vector3d gust_B_m_s = Eigen::Vector3d::Zero();
};

/// Precomputed mass data (inverse mass and inertia) so the hot path does no
/// inversions or divisions by the mass. Made from params.mass at construction:
/// after changing params.mass, make a new RigidBodyConstants (the wind and the
/// gust in params may be changed in place).
struct RigidBodyConstants {
  explicit RigidBodyConstants(const SixDofParams& p);
  SixDofParams params;
  Eigen::Matrix3d I_B, I_B_inv;
  double inv_mass_kg = 0.0;  ///< 1 / params.mass.mass_kg
};

/// Result of one evaluation: the derivative and what produced it (for logs).
struct SixDofEvaluation {
  StateVector x_dot;
  AeroInputs aero_inputs;     ///< air data the model saw
  AeroWrench wrench;          ///< model output at s = 0
  double s = 0.0;             ///< solved rate variable (w_dot or alpha_dot)
  Eigen::Vector3d F_B_N;      ///< total aero + thrust force incl. the s term
  Eigen::Vector3d M_B_N_m;
};

/// Air-relative inputs for the aero model at a state (ISA density at the altitude).
/// Throws std::domain_error when the airspeed is below 1e-6 m/s (alpha undefined).
AeroInputs make_aero_inputs(const RigidBodyState& x, const Controls& u, const SixDofParams& p);

/// The full evaluation. Throws std::out_of_range outside the atmosphere,
/// std::domain_error for V ~ 0 or a non-physical implicit term.
SixDofEvaluation evaluate_six_dof(const RigidBodyState& x, const Controls& u, const AeroModel& model,
                                  const RigidBodyConstants& k);

/// evaluate_six_dof(RigidBodyState::unpack(x), u, model, k).x_dot, bit for bit,
/// without building the SixDofEvaluation (the integrators' hot path). Throws the same.
StateVector six_dof_derivative(const StateVector& x, const Controls& u, const AeroModel& model,
                               const RigidBodyConstants& k);

/// Renormalize the quaternion part of a packed state (after an integrator step).
inline void normalize_quaternion(StateVector& x) { x.segment<4>(3).normalize(); }

}  // namespace aero
