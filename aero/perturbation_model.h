#pragma once
// The thesis's perturbation aerodynamic model (sections 3.1 and 3.5): forces
// and moments linear in the deviations from the reference (trimmed) condition,
//
//   [X Y Z L M N]^T = W_s + D_x [u-U_s, v-V_s, w-W_s, p, q, r]^T + D_wdot w_dot
//                     + D_u [de, da, dr, T - T_ref]^T,
//
// in body axes, with u, v, w the air-relative velocity. The reference is a
// trimmed straight flight at (V0, alpha_s, gamma_s, phi = 0, beta = 0), so the
// steady wrench follows from equilibrium there (thesis 3.2.1, (3.3)):
//   W_s = (m g sin theta_s, 0, -m g cos theta_s, 0, 0, 0),  theta_s = alpha_s + gamma_s,
// and the reference controls are zero deflection and the reference thrust.
// The rate variable is s = w_dot (ds/dv_rel = e_z), or w_dot + lambda u_dot when the
// derivatives carry u_dot terms parallel to the w_dot ones (coefficient-derived, alpha_ref != 0). Valid near the reference
// only: it has no density, speed or altitude dependence beyond the linear terms.
#include "aero/aero_model.h"
#include "aero/aircraft.h"

namespace aero {

class PerturbationModel final : public AeroModel {
 public:
  /// g_m_s2 must be the gravity of the equations of motion the model runs in.
  PerturbationModel(const Aircraft& aircraft, double g_m_s2);
  AeroWrench evaluate(const AeroInputs& in) const override;
  double alpha_min_rad() const override { return alpha_min_; }
  double alpha_max_rad() const override { return alpha_max_; }
  /// The reference altitude only (no density in the model: elsewhere it would
  /// fly the reference's air), and the gravity the model was built with (its
  /// steady wrench W_s balances the reference weight m g: another g would
  /// scale the aerodynamic forces with it).
  std::string condition_outside(double altitude_m, double g_m_s2) const override;

  const Eigen::Matrix<double, 6, 1>& steady_wrench() const { return W_s_; }
  const Eigen::Vector3d& reference_velocity_B() const { return v_ref_B_; }

 private:
  DimensionalDerivatives d_;
  Eigen::Matrix<double, 6, 1> W_s_;
  Eigen::Vector3d v_ref_B_;
  Eigen::Vector3d ds_dvrel_;
  double thrust_ref_N_;
  double alpha_min_, alpha_max_;
  double altitude_ref_m_, g_m_s2_;
};

}  // namespace aero
