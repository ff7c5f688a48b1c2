#include "control/localization/localization_law.h"

#include <Eigen/Cholesky>
#include <Eigen/LU>
#include <Eigen/SVD>
#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>

#include "control/localization/euler_kinematics.h"

namespace control::localization {

namespace {

const aero::SurfaceLimits& limit_of(const aero::ControlLimits& l, int j) {
  return j == 0 ? l.elevator : (j == 1 ? l.aileron : l.rudder);
}
const char* surface_name(int j) { return j == 0 ? "delta_e" : (j == 1 ? "delta_a" : "delta_r"); }

void require_finite(double v, const char* name) {
  if (!std::isfinite(v)) throw std::domain_error(std::string("localization law: ") + name + " is not finite");
}

/// sigma_min / sigma_max (0 for a zero or non-finite matrix).
double reciprocal_condition(const Eigen::Matrix3d& M) {
  if (!M.allFinite()) return 0.0;
  const Eigen::Vector3d s = Eigen::JacobiSVD<Eigen::Matrix3d>(M).singularValues();
  return s(0) > 0.0 ? s(2) / s(0) : 0.0;
}

}  // namespace

LocalizationLaw::LocalizationLaw(const LocalizationLawConfig& config) : c_(config) {
  c_.desired.validate();
  if (!c_.SLB1.allFinite()) throw std::invalid_argument("localization law: SLB1 has non-finite entries");
  const double rc = reciprocal_condition(c_.SLB1);
  if (rc < 1e-12) {
    throw std::invalid_argument("localization law: SLB1 is singular (sigma_min/sigma_max = " + std::to_string(rc) +
                                "): K0 of (16) does not exist");
  }
  SLB1_inv_ = c_.SLB1.inverse();
  if (!c_.J_B.allFinite() || (c_.J_B - c_.J_B.transpose()).norm() > 1e-12 * c_.J_B.norm() ||
      Eigen::LLT<Eigen::Matrix3d>(c_.J_B).info() != Eigen::Success) {
    throw std::invalid_argument("localization law: J_B must be symmetric positive definite");
  }
  if (!std::isfinite(c_.k) || c_.k <= 0.0) throw std::invalid_argument("localization law: k must be finite and > 0");
  for (int i = 0; i < 3; ++i) {
    if (!std::isfinite(c_.kbar(i)) || c_.kbar(i) <= 0.0) {
      throw std::invalid_argument("localization law: kbar(" + std::to_string(i) + ") must be finite and > 0");
    }
    const aero::SurfaceLimits& l = limit_of(c_.limits, i);
    if (!(l.min_rad <= l.max_rad)) {
      throw std::invalid_argument(std::string("localization law: limits of ") + surface_name(i) + " have min > max");
    }
  }
  if (c_.scheduling == GainScheduling::DynamicPressure &&
      (!std::isfinite(c_.rho_design_kg_m3) || c_.rho_design_kg_m3 <= 0.0)) {
    throw std::invalid_argument("localization law: DynamicPressure scheduling needs rho_design_kg_m3 > 0");
  }
}

Eigen::Matrix3d LocalizationLaw::K0(double theta_rad, double phi_rad, double alpha_rad, double beta_rad) const {
  const Eigen::Matrix3d Ti = euler_rate_matrix_inverse(theta_rad, phi_rad);
  if (c_.moment_axes == MomentAxes::Body) return SLB1_inv_ * (c_.J_B * Ti);
  const Eigen::Matrix3d D = moment_rotation_to_body(c_.moment_axes, alpha_rad, beta_rad);
  return SLB1_inv_ * (D.transpose() * (c_.J_B * Ti));
}

LawOutput LocalizationLaw::prepare(const LawInputs& in) const {
  if (!in.angles_rad.allFinite() || !in.rates_rad_s.allFinite() || !in.setpoints_rad.allFinite()) {
    throw std::domain_error("localization law: angles, rates or setpoints are not finite");
  }
  require_finite(in.u_m_s, "u_m_s");
  if (in.u_m_s <= 0.0) throw std::domain_error("localization law: u_m_s must be > 0 (K1 = k u^-2 kbar, (17))");
  LawOutput out;
  for (int i = 0; i < 3; ++i) {
    const double e = in.setpoints_rad(i) - in.angles_rad(i);
    out.error_rad(i) = c_.wrap_error[static_cast<size_t>(i)] ? wrap_pi(e) : e;
  }
  out.F = c_.desired.F_of_error(in.rates_rad_s, out.error_rad);
  out.K0 = K0(in.angles_rad(0), in.angles_rad(1), in.alpha_rad, in.beta_rad);
  double s;
  if (c_.scheduling == GainScheduling::PaperSpeedSquared) {
    s = c_.k / (in.u_m_s * in.u_m_s);
  } else {
    require_finite(in.V_m_s, "V_m_s");
    require_finite(in.rho_kg_m3, "rho_kg_m3");
    if (in.V_m_s <= 0.0 || in.rho_kg_m3 <= 0.0) {
      throw std::domain_error("localization law: DynamicPressure scheduling needs V_m_s > 0 and rho_kg_m3 > 0");
    }
    s = c_.k * c_.rho_design_kg_m3 / (in.rho_kg_m3 * in.V_m_s * in.V_m_s);
  }
  out.K1_diag = s * c_.kbar;
  return out;
}

void LocalizationLaw::finish(LawOutput& out) const {
  for (int j = 0; j < 3; ++j) {
    const aero::SurfaceLimits& l = limit_of(c_.limits, j);
    const double v = out.delta_unsaturated_rad(j);
    out.delta_rad(j) = std::clamp(v, l.min_rad, l.max_rad);
    out.saturated[static_cast<size_t>(j)] = v < l.min_rad || v > l.max_rad;
  }
  out.controls.delta_e_rad = out.delta_rad(0);
  out.controls.delta_a_rad = out.delta_rad(1);
  out.controls.delta_r_rad = out.delta_rad(2);
  out.controls.thrust_N = c_.thrust_N;
}

LawOutput LocalizationLaw::evaluate(const LawInputs& in) const {
  LawOutput out = prepare(in);
  if (!in.accelerations_rad_s2.allFinite()) throw std::domain_error("localization law: accelerations are not finite");
  out.delta_unsaturated_rad =
      c_.feedforward_rad + out.K0 * (out.K1_diag.asDiagonal() * (out.F - in.accelerations_rad_s2));
  finish(out);
  return out;
}

LawOutput LocalizationLaw::evaluate_ideal(const LawInputs& in, const Eigen::Vector3d& f,
                                          const Eigen::Matrix3d& B) const {
  LawOutput out = prepare(in);
  const Eigen::Matrix3d G = out.K0 * out.K1_diag.asDiagonal();
  const Eigen::Matrix3d M = Eigen::Matrix3d::Identity() + G * B;
  if (reciprocal_condition(M) < 1e-14) throw std::domain_error("localization law (ideal): I + K0 K1 B is singular");
  out.delta_unsaturated_rad = M.fullPivLu().solve(c_.feedforward_rad + G * (out.F - f));
  finish(out);
  return out;
}

RealizabilityReport check_realizability(const Eigen::Vector3d& F, const Eigen::Vector3d& f, const Eigen::Matrix3d& B,
                                        const aero::ControlLimits& limits) {
  if (reciprocal_condition(B) < 1e-14) throw std::domain_error("check_realizability: B is singular, (20) has no solution");
  RealizabilityReport r;
  r.delta_a_rad = B.fullPivLu().solve(F - f);
  r.realizable = true;
  std::ostringstream os;
  for (int j = 0; j < 3; ++j) {
    const aero::SurfaceLimits& l = limit_of(limits, j);
    const double v = r.delta_a_rad(j);
    r.margin_rad(j) = std::min(v - l.min_rad, l.max_rad - v);
    const bool ok = r.margin_rad(j) > 0.0;
    r.realizable = r.realizable && ok;
    os << surface_name(j) << "^a = " << v << " rad in [" << l.min_rad << ", " << l.max_rad << "]: margin "
       << r.margin_rad(j) << " rad" << (ok ? "" : "  NOT REALIZABLE (22)") << "\n";
  }
  r.text = os.str();
  return r;
}

LocalizationController::LocalizationController(const LocalizationLawConfig& config, const Eigen::Vector3d& mu_s,
                                               const Eigen::Vector3d& d, double dt_s, FilterHold hold,
                                               FilteredSignals signals)
    : law_(config),
      signals_(signals),
      filters_{DifferentiatingFilter(mu_s(0), d(0), dt_s, hold), DifferentiatingFilter(mu_s(1), d(1), dt_s, hold),
               DifferentiatingFilter(mu_s(2), d(2), dt_s, hold)},
      setpoint_filters_(filters_) {}

void LocalizationController::reset(const Eigen::Vector3d& angles_rad, const Eigen::Vector3d& rates_rad_s) {
  if (!angles_rad.allFinite() || !rates_rad_s.allFinite()) {
    throw std::invalid_argument("localization controller: reset angles or rates are not finite");
  }
  unwrapped_ = angles_rad;
  setpoint_unwrapped_ = angles_rad;
  for (int i = 0; i < 3; ++i) {
    filters_[static_cast<size_t>(i)].reset(angles_rad(i), rates_rad_s(i));
    setpoint_filters_[static_cast<size_t>(i)].reset(angles_rad(i), 0.0);
  }
  started_ = true;
}

LawOutput LocalizationController::step(double dt_s, const StepInputs& in) {
  if (!std::isfinite(dt_s) || dt_s <= 0.0) {
    throw std::invalid_argument("localization controller: dt_s must be finite and > 0");
  }
  if (!in.angles_rad.allFinite() || !in.setpoints_rad.allFinite()) {
    throw std::invalid_argument("localization controller: angles or setpoints are not finite");
  }
  if (!started_) reset(in.angles_rad);
  LawInputs li;
  for (int i = 0; i < 3; ++i) {
    DifferentiatingFilter& fl = filters_[static_cast<size_t>(i)];
    if (std::abs(dt_s - fl.sample_time_s()) > 1e-12 * fl.sample_time_s()) fl.set_sample_time(dt_s);
    const bool wrap = law_.config().wrap_error[static_cast<size_t>(i)];
    unwrapped_(i) = wrap ? unwrapped_(i) + wrap_pi(in.angles_rad(i) - unwrapped_(i)) : in.angles_rad(i);
    est_[static_cast<size_t>(i)] = fl.step(unwrapped_(i));
    li.rates_rad_s(i) = est_[static_cast<size_t>(i)].x_dot;
    li.accelerations_rad_s2(i) = est_[static_cast<size_t>(i)].x_ddot;
    if (signals_ == FilteredSignals::Consistent) {
      DifferentiatingFilter& sf = setpoint_filters_[static_cast<size_t>(i)];
      if (std::abs(dt_s - sf.sample_time_s()) > 1e-12 * sf.sample_time_s()) sf.set_sample_time(dt_s);
      setpoint_unwrapped_(i) =
          wrap ? setpoint_unwrapped_(i) + wrap_pi(in.setpoints_rad(i) - setpoint_unwrapped_(i)) : in.setpoints_rad(i);
      li.setpoints_rad(i) = sf.step(setpoint_unwrapped_(i)).x;
      li.angles_rad(i) = est_[static_cast<size_t>(i)].x;
    } else {
      li.setpoints_rad(i) = in.setpoints_rad(i);
      li.angles_rad(i) = unwrapped_(i);  // measured angle (unwrapped), as in (44)
    }
  }
  li.u_m_s = in.u_m_s;
  li.alpha_rad = in.alpha_rad;
  li.beta_rad = in.beta_rad;
  li.V_m_s = in.V_m_s;
  li.rho_kg_m3 = in.rho_kg_m3;
  return law_.evaluate(li);
}

}  // namespace control::localization
