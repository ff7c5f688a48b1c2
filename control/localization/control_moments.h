#pragma once
// The aircraft side of the localization law (seed 001, section 3.2): the
// control-moment matrix S L B1 of (12), (16), the moment-axes rotation D_SP of
// the paper's (5), and the affine form (11)
//
//   [theta'' phi'' psi'']^T = f(.) + B(.) [delta_e delta_a delta_r]^T      (11)
//   B(.) = 1/2 rho v_a^2 T_omega(theta, phi) J^-1 D_SP(alpha, beta) S L B1   (12)
//
// of OUR aero models (aero/aero_model.h). Orders: angles [theta, phi, psi]
// (paper), deflections [delta_e, delta_a, delta_r] (aero::Controls; the paper
// writes delta_h, delta_v, delta_l = elevator, rudder, ailerons), moments
// [L, M, N] about B (roll, pitch, yaw; the paper's m_x, m_y, m_z).
//
// B1 is taken from the model, not from the paper's coefficients: M_delta_B =
// d M_B / d delta (3x3, N m per rad) at the current condition, and
//   S L B1 = M_delta_B / qbar,   qbar = 1/2 rho V^2 of that condition,
// in m^3 per rad. Both our models give the moment in body axes, so for them
// D_SP = I exactly (MomentAxes::Body); Stability and Wind are offered for a B1
// whose moments are stated in those axes (as the paper's m coefficients are).
// Three sources of M_delta_B, tested against each other:
//   - the dimensional derivatives (rows L M N, columns DELTA_E DELTA_A DELTA_R),
//     exact for the perturbation model at every condition;
//   - the coefficients: qbar S [b Clde=0 b Clda b Cldr; cbar Cmde 0 0; 0 b Cnda b Cndr]
//     (aero/coefficient_model.h), exact for the coefficient model at any qbar;
//   - central differences of model.evaluate(in).M_B_N_m (any model; exact to
//     rounding for both of ours, whose moments are affine in the deflections).
// These ignore the implicit w_dot / alpha_dot coupling (a deflection changes
// the normal force, hence w_dot, hence M through M_wdot / Cmadot). That term is
// in euler_affine_form()'s B, which differentiates the full 6-DOF right-hand
// side; for the F-4C it is 0.1 % of M_de (M_wdot Z_de / m vs M_de).
#include <Eigen/Core>

#include "aero/aero_model.h"
#include "aero/aircraft.h"
#include "aero/six_dof.h"

namespace control::localization {

enum class MomentAxes {
  Body,       ///< moments already in B: D_SP = I
  Stability,  ///< D_SP = R_BS(alpha) = rotation_body_from_wind(alpha, 0)
  Wind,       ///< D_SP = R_BW(alpha, beta) (aero/rotation.h, thesis (2.16)); the paper's (5)
};

/// D_SP(alpha, beta) of (12): takes moment components in `axes` to B. 3x3 rotation.
Eigen::Matrix3d moment_rotation_to_body(MomentAxes axes, double alpha_rad, double beta_rad);

/// M_delta_B from dimensional derivatives (rows L M N, cols de da dr), N m / rad.
Eigen::Matrix3d control_moment_derivatives(const aero::DimensionalDerivatives& d);

/// M_delta_B of the coefficient model at dynamic pressure qbar_Pa (> 0, else std::invalid_argument).
Eigen::Matrix3d control_moment_derivatives(const aero::AeroCoefficients& c, const aero::ReferenceGeometry& g,
                                           double qbar_Pa);

/// Central differences of model.evaluate(in).M_B_N_m (the s = 0 moment) in each
/// deflection, step h_rad (> 0) about in.controls. Throws std::invalid_argument
/// for h_rad <= 0, and what the model throws.
Eigen::Matrix3d control_moment_derivatives_fd(const aero::AeroModel& model, const aero::AeroInputs& in,
                                              double h_rad = 1e-3);

/// S L B1 = M_delta_B / (1/2 rho V^2). Throws std::invalid_argument unless rho > 0, V > 0.
Eigen::Matrix3d control_moment_per_dynamic_pressure(const Eigen::Matrix3d& M_delta_B, double rho_kg_m3,
                                                    double V_m_s);

/// The affine form (11) of the full 6-DOF model at a state.
struct EulerAffineForm {
  Eigen::Vector3d angles_rad = Eigen::Vector3d::Zero();  ///< [theta, phi, psi]
  Eigen::Vector3d rates_rad_s = Eigen::Vector3d::Zero(); ///< [theta', phi', psi'] = T_omega w_B
  Eigen::Vector3d f = Eigen::Vector3d::Zero();           ///< [theta'' phi'' psi''] at delta = 0 (absolute), rad/s^2
  Eigen::Matrix3d B = Eigen::Matrix3d::Zero();           ///< d[theta'' phi'' psi''] / d[de da dr], rad/s^2 per rad
  double qbar_Pa = 0.0;                                  ///< 1/2 rho V_a^2 at the state
  double u_m_s = 0.0;                                    ///< body x speed of the air-relative velocity
};

/// angle'' = T_omega' w_B + T_omega w_B' (euler_kinematics.h) from evaluate_six_dof
/// (implicit rate term included); f at zero deflections with thrust_N, B by
/// central differences of step h_rad about zero (the models are affine in the
/// deflections, so the difference is exact to rounding). Throws what
/// evaluate_six_dof throws, and std::domain_error at cos theta = 0.
EulerAffineForm euler_affine_form(const aero::AeroModel& model, const aero::RigidBodyConstants& k,
                                  const aero::RigidBodyState& x, double thrust_N, double h_rad = 1e-2);

}  // namespace control::localization
