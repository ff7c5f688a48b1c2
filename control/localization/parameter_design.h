#pragma once
// Parameters of the localization controller from requirements, by the rules
// of seed 001, sections 3.6, 3.9 and 3.11, for a given aircraft model and
// flight condition(s):
//
//   (35) transient:   k_i = k kbar_i >= 2 rho^-1 |F_i - f_i|max / (eps |F_i|max),  eps = 0.05
//   (36) steady:      k_i = k kbar_i >= 2 rho^-1 tau_i^2 |f_i|_s / |Delta^s_i|max
//   (41) filters:     mu_theta = mu_phi = mu_psi = mu0 ~ 0.1 min tau_i
//   (42) filter damping: d_i ~ d0 (1 + 0.5 rho k_i)^{1/2}_max
//
// 2 rho^-1 and 0.5 rho are the paper's approximations of 1/k~_ii and k~_ii,
// K~ = u^-2 B K0 ((39), (17), with the exact model B K0 = 1/2 rho v_a^2 I);
// the report also gives k~_ii of the model (B from euler_affine_form, K0 from
// the model's S L B1), which differs by (v_a/u)^2 = 1/cos^2 alpha and the
// implicit w_dot term.
//
// What the paper leaves open, and what is chosen here (all in the text):
//  - |F_i|max and |F_i - f_i|max: over the desired response (15) to a setpoint
//    step of step_rad[i] in angle i alone, from each design condition, on a
//    time grid [0, 5 tau_i]. Along it, angle i and its rate follow (15)
//    exactly (the ideal closed loop (19)); the body rates follow from
//    T_omega^-1; the air-relative velocity is frozen at the condition's (an
//    approximation: alpha and beta do move in the real transient).
//  - f of (11) is at zero deflections plus feedforward_rad, i.e. the f the
//    absolute law of localization_law.h sees: f + B delta_ff.
//  - |f_i|_s: at each design condition (a steady state: rates 0).
//  - k: k_i = max((35), (36)); k = 10^round(log10(geometric mean of k_i)) unless
//    requirements.k > 0; kbar_i = k_i / k (only the products k kbar_i matter).
//  - rho: the condition's density (max over the conditions for (42), min for (35)-(36)).
//  - realizability (21)-(22): the asymptotic control delta^a = B^-1 (F - f) of (20)
//    along the same transients, against the aircraft's limits; the point of
//    smallest margin is reported (absolute deflections, delta_ff included in f).
#include <Eigen/Core>
#include <string>
#include <vector>

#include "aero/aero_model.h"
#include "aero/linearize.h"
#include "aero/six_dof.h"
#include "control/localization/localization_law.h"

namespace control::localization {

struct DesignRequirements {
  Eigen::Vector3d tau_s{5.0, 5.0, 5.0};                  ///< (15), [theta, phi, psi]
  Eigen::Vector3d a{0.7, 0.7, 0.7};                      ///< (15)
  double d0 = 0.2;                                       ///< fast-subsystem damping (section 3.9)
  Eigen::Vector3d delta_s_max_rad{0.0174, 0.0174, 0.0174}; ///< |Delta^s|max of (36)
  double transient_fraction = 0.05;                      ///< eps of the bound |Delta^F| <= eps |F|max (section 3.6)
  Eigen::Vector3d step_rad{0.1745, 0.1745, 0.1745};      ///< setpoint steps for |F|max, |F - f|max (assumption: 10 deg)
  double mu_fraction = 0.1;                              ///< (41)
  double k = 0.0;                                        ///< > 0 fixes k; 0 = chosen as above
  Eigen::Vector3d feedforward_rad = Eigen::Vector3d::Zero(); ///< delta_ff of the law, [de da dr]
  int grid_points = 201;                                 ///< time grid of the transient
};

struct ParameterDesign {
  double mu_s = 0.0;                                     ///< (41)
  Eigen::Vector3d d = Eigen::Vector3d::Zero();           ///< (42)
  double k = 0.0;
  Eigen::Vector3d kbar = Eigen::Vector3d::Zero();
  Eigen::Vector3d k_i = Eigen::Vector3d::Zero();         ///< k kbar_i
  Eigen::Vector3d k_transient = Eigen::Vector3d::Zero(); ///< lower bound (35)
  Eigen::Vector3d k_steady = Eigen::Vector3d::Zero();    ///< lower bound (36)
  Eigen::Vector3d F_max = Eigen::Vector3d::Zero();       ///< |F_i|max, rad/s^2
  Eigen::Vector3d F_minus_f_max = Eigen::Vector3d::Zero(); ///< |F_i - f_i|max
  Eigen::Vector3d f_steady = Eigen::Vector3d::Zero();    ///< max over conditions of |f_i|_s
  Eigen::Vector3d k_tilde_model = Eigen::Vector3d::Zero(); ///< diag(u^-2 B K0) of the model at the first condition
  double rho_min_kg_m3 = 0.0, rho_max_kg_m3 = 0.0;
  Eigen::Matrix3d SLB1 = Eigen::Matrix3d::Zero();        ///< S L B1 of the model at the first condition (body axes)
  RealizabilityReport realizability;                     ///< (21)-(22) at the transient point of smallest margin
  std::string explanation;                               ///< one paragraph per choice
};

/// Runs the rules above. conditions: at least one steady operating point
/// (aero::trim's TrimResult::point); the first is the design condition.
/// Throws std::invalid_argument for no conditions, non-positive tau, a, d0,
/// Delta, fraction, step or grid < 2; std::domain_error from check_realizability
/// when B is singular at a transient point; and what the model evaluation throws.
/// limits: the aircraft's (for the realizability report).
ParameterDesign design_parameters(const DesignRequirements& req, const aero::AeroModel& model,
                                  const aero::RigidBodyConstants& k,
                                  const std::vector<aero::OperatingPoint>& conditions,
                                  const aero::ControlLimits& limits);

}  // namespace control::localization
