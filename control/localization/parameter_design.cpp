#include "control/localization/parameter_design.h"

#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "aero/rotation.h"
#include "control/localization/control_moments.h"
#include "control/localization/desired_dynamics.h"
#include "control/localization/euler_kinematics.h"

namespace control::localization {

namespace {

const char* angle_name(int i) { return i == 0 ? "theta" : (i == 1 ? "phi" : "psi"); }

void require_positive(double v, const char* name) {
  if (!std::isfinite(v) || v <= 0.0) {
    throw std::invalid_argument(std::string("design_parameters: ") + name + " must be finite and > 0");
  }
}

aero::RigidBodyState with_angles(const aero::RigidBodyState& base, const Eigen::Vector3d& angles,
                                 const Eigen::Vector3d& rates) {
  aero::RigidBodyState s = base;
  aero::EulerAngles e;
  e.theta_rad = angles(0);
  e.phi_rad = angles(1);
  e.psi_rad = angles(2);
  s.q_NB = aero::quaternion_from_euler(e);
  s.w_B_rad_s = euler_rate_matrix_inverse(angles(0), angles(1)) * rates;
  return s;
}

}  // namespace

ParameterDesign design_parameters(const DesignRequirements& req, const aero::AeroModel& model,
                                  const aero::RigidBodyConstants& k,
                                  const std::vector<aero::OperatingPoint>& conditions,
                                  const aero::ControlLimits& limits) {
  if (conditions.empty()) throw std::invalid_argument("design_parameters: conditions is empty");
  for (int i = 0; i < 3; ++i) {
    require_positive(req.tau_s(i), "tau_s");
    require_positive(req.a(i), "a");
    require_positive(req.delta_s_max_rad(i), "delta_s_max_rad");
    require_positive(req.step_rad(i), "step_rad");
  }
  require_positive(req.d0, "d0");
  require_positive(req.transient_fraction, "transient_fraction");
  require_positive(req.mu_fraction, "mu_fraction");
  if (req.grid_points < 2) throw std::invalid_argument("design_parameters: grid_points must be >= 2");
  if (req.k < 0.0 || !std::isfinite(req.k)) throw std::invalid_argument("design_parameters: k must be >= 0");

  ParameterDesign r;
  std::ostringstream os;

  // Model data at the design condition: S L B1, and K~ = u^-2 B K0.
  const aero::OperatingPoint& c0 = conditions.front();
  const aero::AeroInputs in0 = aero::make_aero_inputs(c0.state, c0.controls, k.params);
  r.SLB1 = control_moment_per_dynamic_pressure(control_moment_derivatives_fd(model, in0), in0.rho_kg_m3,
                                               in0.air.V_m_s);
  {
    const EulerAffineForm af = euler_affine_form(model, k, c0.state, c0.controls.thrust_N);
    const Eigen::Matrix3d K0 =
        r.SLB1.inverse() * k.I_B * euler_rate_matrix_inverse(af.angles_rad(0), af.angles_rad(1));
    r.k_tilde_model = (af.B * K0 / (af.u_m_s * af.u_m_s)).diagonal();
  }

  // Densities, steady f (36) and the transient maxima (35).
  bool have_report = false;
  r.rho_min_kg_m3 = 1e300;
  r.rho_max_kg_m3 = 0.0;
  for (const aero::OperatingPoint& c : conditions) {
    const aero::AeroInputs in = aero::make_aero_inputs(c.state, c.controls, k.params);
    r.rho_min_kg_m3 = std::min(r.rho_min_kg_m3, in.rho_kg_m3);
    r.rho_max_kg_m3 = std::max(r.rho_max_kg_m3, in.rho_kg_m3);
    const EulerAffineForm af = euler_affine_form(model, k, c.state, c.controls.thrust_N);
    const Eigen::Vector3d fs = af.f + af.B * req.feedforward_rad;
    r.f_steady = r.f_steady.cwiseMax(fs.cwiseAbs());
    for (int i = 0; i < 3; ++i) {
      DesiredDynamics dd{req.tau_s(i), req.a(i)};
      for (int n = 0; n < req.grid_points; ++n) {
        const double t = 5.0 * req.tau_s(i) * n / (req.grid_points - 1);
        const Eigen::Vector3d x = desired_step_response(dd, req.step_rad(i), t);
        Eigen::Vector3d angles = af.angles_rad, rates = af.rates_rad_s;
        angles(i) += x(0);
        rates(i) += x(1);
        const EulerAffineForm at = euler_affine_form(model, k, with_angles(c.state, angles, rates), c.controls.thrust_N);
        const double f_i = (at.f + at.B * req.feedforward_rad)(i);
        // (20): the other channels are at rest on their setpoints, F_j = 0
        Eigen::Vector3d F = Eigen::Vector3d::Zero();
        F(i) = x(2);
        const RealizabilityReport rep = check_realizability(F, at.f + at.B * req.feedforward_rad, at.B, limits);
        if (!have_report || rep.margin_rad.minCoeff() < r.realizability.margin_rad.minCoeff()) {
          r.realizability = rep;
          r.realizability.text = std::string("worst point: ") + angle_name(i) + " step, t = " + std::to_string(t) +
                                 " s:\n" + rep.text;
          have_report = true;
        }
        r.F_max(i) = std::max(r.F_max(i), std::abs(x(2)));
        r.F_minus_f_max(i) = std::max(r.F_minus_f_max(i), std::abs(x(2) - f_i));
      }
    }
  }
  const double rho = r.rho_min_kg_m3;
  os << "Design condition: V = " << in0.air.V_m_s << " m/s, alpha = " << in0.air.alpha_rad
     << " rad, rho = " << in0.rho_kg_m3 << " kg/m^3; " << conditions.size()
     << " condition(s), rho in [" << r.rho_min_kg_m3 << ", " << r.rho_max_kg_m3 << "].\n";
  os << "K~ = u^-2 B K0 of the model: diag = (" << r.k_tilde_model.transpose()
     << "); the paper's approximation 0.5 rho = " << 0.5 * in0.rho_kg_m3 << ".\n";

  // (35), (36).
  for (int i = 0; i < 3; ++i) {
    r.k_transient(i) = 2.0 / rho * r.F_minus_f_max(i) / (req.transient_fraction * r.F_max(i));
    r.k_steady(i) = 2.0 / rho * req.tau_s(i) * req.tau_s(i) * r.f_steady(i) / req.delta_s_max_rad(i);
    r.k_i(i) = std::max(r.k_transient(i), r.k_steady(i));
    os << angle_name(i) << ": (35) |F|max = " << r.F_max(i) << " rad/s^2 (step " << req.step_rad(i)
       << " rad), |F - f|max = " << r.F_minus_f_max(i) << " -> k >= 2/rho * " << r.F_minus_f_max(i) / r.F_max(i)
       << " / " << req.transient_fraction << " = " << r.k_transient(i) << "; (36) |f|_s = " << r.f_steady(i)
       << " rad/s^2 -> k >= 2/rho tau^2 |f|_s / |Delta|max = " << r.k_steady(i) << "; k_" << angle_name(i) << " = "
       << r.k_i(i) << ".\n";
  }
  if (req.k > 0.0) {
    r.k = req.k;
    os << "k = " << r.k << " (given).\n";
  } else {
    const double gm = std::cbrt(r.k_i(0) * r.k_i(1) * r.k_i(2));
    r.k = std::pow(10.0, std::round(std::log10(std::max(gm, 1e-300))));
    os << "k = 10^round(log10(geometric mean " << gm << ")) = " << r.k << "; only k kbar_i matter.\n";
  }
  r.kbar = r.k_i / r.k;
  os << "kbar = k_i / k = (" << r.kbar.transpose() << ").\n";

  // (41), (42).
  r.mu_s = req.mu_fraction * req.tau_s.minCoeff();
  os << "(41) mu = " << req.mu_fraction << " min tau = " << r.mu_s << " s (all three filters).\n";
  for (int i = 0; i < 3; ++i) r.d(i) = req.d0 * std::sqrt(1.0 + 0.5 * r.rho_max_kg_m3 * r.k_i(i));
  os << "(42) d_i = d0 (1 + 0.5 rho_max k_i)^1/2 = (" << r.d.transpose() << "), rho_max = " << r.rho_max_kg_m3
     << "; with the model's k~: (" << (req.d0 * (Eigen::Vector3d::Ones() + r.k_tilde_model.cwiseProduct(r.k_i)).cwiseSqrt()).transpose()
     << ").\n";
  os << "(21)-(22) realizability of the asymptotic control delta^a = B^-1 (F - f) (20) along the steps: "
     << (r.realizability.realizable ? "inside the limits" : "NOT inside the limits") << "; "
     << r.realizability.text;
  r.explanation = os.str();
  return r;
}

}  // namespace control::localization
