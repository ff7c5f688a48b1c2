#pragma once
// The localization control law of seed 001, section 3 (Polish paper, "metoda
// lokalizacji"): stabilization of the three Euler angles [theta, phi, psi]
// with the elevator, ailerons and rudder, without linearizing the model.
//
//   delta~ = delta_ff + K0 K1 { F(x', x, x0) - x'' }                   (13), (37), (44)
//   delta  = sat(delta~) into [min, max] of aero::ControlLimits        (43)-(44)
//   F      = componentwise (15), desired_dynamics.h
//   K0     = { T_omega(theta, phi) J^-1 D_SP(alpha, beta) S L B1 }^-1  (16)
//          = (S L B1)^-1 D_SP^T J T_omega^-1   (no inverse at run time; finite at every attitude)
//   K1     = k u^-2 diag(kbar)                                         (17), GainScheduling::PaperSpeedSquared
//   K1     = k (rho_d / (rho V_a^2)) diag(kbar)                         GainScheduling::DynamicPressure
//
// Orders: angle-space vectors [theta, phi, psi] (the paper's), deflection
// vectors [delta_e, delta_a, delta_r] (aero::Controls; the paper's delta_h,
// delta_l, delta_v). K0 maps angle space to deflections, so the pairing of the
// paper's order does not matter: K0 inverts the whole matrix.
//
// Dynamic pressure. With the paper's (17) the loop gain is
//   u^-2 B K0 = K~ = 1/2 rho (v_a / u)^2 I   (exact model, (39): k~_ii ~ 0.5 rho),
// i.e. density stays in the loop gain and k absorbs rho/2 at the design
// condition; the design rules (35), (36), (42) carry the matching 2/rho and
// 0.5 rho. That is the default (the paper's form). GainScheduling::DynamicPressure
// divides by the measured 1/2 rho V_a^2 instead and multiplies by 1/2 rho_d, so
// that K~ = 1/2 rho_d I at EVERY condition and equals the paper's at the design
// condition (rho = rho_d, V_a = u): the same k, kbar, d hold across altitude
// and speed (with (17) a climb from sea level to 11 km divides the loop gain
// by 3.3, which loosens (35)-(36) and over-damps the fast loop of (42)).
//
// Output: ABSOLUTE deflections. delta_ff = 0 is the paper's law: the steady
// state then needs a steady error Delta^s = -k^-1 [B K0 Kbar T]^-1 f (the
// paper's (36)); delta_ff = the trim deflections removes most of it.
// Thrust is not controlled: Controls::thrust_N = config.thrust_N.
#include <Eigen/Core>
#include <array>
#include <string>

#include "aero/aircraft.h"
#include "aero/controls.h"
#include "control/localization/control_moments.h"
#include "control/localization/desired_dynamics.h"
#include "control/localization/differentiating_filter.h"

namespace control::localization {

enum class GainScheduling { PaperSpeedSquared, DynamicPressure };

struct LocalizationLawConfig {
  DesiredDynamics3 desired;                                  ///< (15) per angle
  Eigen::Matrix3d SLB1 = Eigen::Matrix3d::Identity();        ///< S L B1, m^3/rad: rows L M N, cols de da dr (control_moments.h)
  MomentAxes moment_axes = MomentAxes::Body;                 ///< axes of SLB1's moments; Body = the paper's simplified D_SP = I
  Eigen::Matrix3d J_B = Eigen::Matrix3d::Identity();         ///< inertia with Ixz, aero::MassProperties::inertia_B()
  double k = 100.0;                                          ///< k of (17)
  Eigen::Vector3d kbar = Eigen::Vector3d::Ones();            ///< kbar of (17), [theta, phi, psi]
  GainScheduling scheduling = GainScheduling::PaperSpeedSquared;
  double rho_design_kg_m3 = 0.0;                             ///< DynamicPressure only: rho_d
  Eigen::Vector3d feedforward_rad = Eigen::Vector3d::Zero(); ///< delta_ff [de da dr]
  aero::ControlLimits limits;                                ///< (43)
  double thrust_N = 0.0;                                     ///< passed through
  std::array<bool, 3> wrap_error = {false, true, true};      ///< wrap x0 - x into (-pi, pi] (phi, psi)
};

struct LawInputs {
  Eigen::Vector3d angles_rad = Eigen::Vector3d::Zero();        ///< x = [theta, phi, psi] (measured or estimated)
  Eigen::Vector3d rates_rad_s = Eigen::Vector3d::Zero();       ///< x' estimates
  Eigen::Vector3d accelerations_rad_s2 = Eigen::Vector3d::Zero(); ///< x'' estimates (unused by evaluate_ideal)
  Eigen::Vector3d setpoints_rad = Eigen::Vector3d::Zero();     ///< x0 = [theta0, phi0, psi0]
  double u_m_s = 0.0;      ///< body x speed (17), > 0
  double alpha_rad = 0.0;  ///< for D_SP (MomentAxes Stability / Wind)
  double beta_rad = 0.0;
  double V_m_s = 0.0;      ///< airspeed v_a, DynamicPressure only
  double rho_kg_m3 = 0.0;  ///< density, DynamicPressure only
};

struct LawOutput {
  Eigen::Vector3d F = Eigen::Vector3d::Zero();                  ///< desired x'' of (15)
  Eigen::Vector3d error_rad = Eigen::Vector3d::Zero();          ///< x0 - x (wrapped as configured)
  Eigen::Matrix3d K0 = Eigen::Matrix3d::Zero();                 ///< (16), 3x3 deflections per angle-space unit
  Eigen::Vector3d K1_diag = Eigen::Vector3d::Zero();            ///< (17)
  Eigen::Vector3d delta_unsaturated_rad = Eigen::Vector3d::Zero(); ///< delta~ of (44), [de da dr]
  Eigen::Vector3d delta_rad = Eigen::Vector3d::Zero();          ///< after (43)-(44)
  std::array<bool, 3> saturated = {false, false, false};
  aero::Controls controls;                                      ///< delta_rad + thrust_N
};

/// The memoryless law. Construction throws std::invalid_argument for a
/// singular or non-finite SLB1 (reciprocal condition < 1e-12), J not symmetric
/// positive definite, k <= 0, kbar_i <= 0, invalid desired dynamics, min > max in
/// a limit, or DynamicPressure with rho_design <= 0.
class LocalizationLaw {
 public:
  explicit LocalizationLaw(const LocalizationLawConfig& config);

  /// (13)/(44) with the given derivative estimates. Throws std::domain_error
  /// unless u > 0 (and, for DynamicPressure, V > 0 and rho > 0), all finite.
  LawOutput evaluate(const LawInputs& in) const;

  /// The ideal case of exact derivatives ((18), (20), (40)): x'' is the plant's
  /// f + B delta at the same instant, so (13) is the linear equation
  ///   (I + K0 K1 B) delta~ = delta_ff + K0 K1 (F - f)
  /// solved exactly (then saturated). in.accelerations is ignored. Throws as
  /// evaluate() and std::domain_error when I + K0 K1 B is singular.
  LawOutput evaluate_ideal(const LawInputs& in, const Eigen::Vector3d& f, const Eigen::Matrix3d& B) const;

  /// K0 of (16) at an attitude and air data.
  Eigen::Matrix3d K0(double theta_rad, double phi_rad, double alpha_rad, double beta_rad) const;
  const LocalizationLawConfig& config() const { return c_; }

 private:
  LawOutput prepare(const LawInputs& in) const;
  void finish(LawOutput& out) const;
  LocalizationLawConfig c_;
  Eigen::Matrix3d SLB1_inv_;
};

/// Realizability (21)-(22) at one instant: the asymptotic control (20)
///   delta^a = B^-1 (F - f)
/// must lie strictly inside the limits. margin_i = distance to the nearest
/// limit (negative outside). Throws std::domain_error for a singular B.
struct RealizabilityReport {
  Eigen::Vector3d delta_a_rad = Eigen::Vector3d::Zero();  ///< [de da dr]
  Eigen::Vector3d margin_rad = Eigen::Vector3d::Zero();
  bool realizable = false;
  std::string text;  ///< one line per surface
};
RealizabilityReport check_realizability(const Eigen::Vector3d& F, const Eigen::Vector3d& f, const Eigen::Matrix3d& B,
                                        const aero::ControlLimits& limits);

/// Which signals F of the filtered law sees.
///  Paper:      F(x^', x, x0), the paper's (37)/(44): measured angle, raw setpoint.
///  Consistent: F(x^', x^, x0^), angle AND setpoint through the same filter (37).
/// Why it matters (derived for one channel, f = 0, exact matching, loop gain
/// g = k~_ii k_i, filter P(s) = mu^2 s^2 + 2 d mu s + 1): with Paper the closed loop is
///   mu^2 s^4 + 2 d mu s^3 + [1 + g (1 + mu^2/tau^2)] s^2 + g (2a/tau + 2 d mu/tau^2) s + g/tau^2 = 0,
/// and its high-gain limit (g -> inf) is NOT (15) but
///   x / x0 = P(s) / ((tau^2 + mu^2) s^2 + (2 a tau + 2 d mu) s + 1):
/// the filter's d of (42) leaks into the slow dynamics (the paper's values d = 3.3,
/// mu = 0.5, tau = 5, a = 0.7 give a denominator damping 1.03 instead of 0.7) and P
/// adds a lead 2 d mu = 3.3 s on the setpoint. With Consistent, H = 1/P multiplies
/// every term and the high-gain limit is exactly (15) for any mu, d
/// (tests/control/localization_law_test.cpp measures both).
enum class FilteredSignals { Paper, Consistent };

/// The law with its three differentiating filters (37): the per-sample
/// controller. Bank and heading are unwrapped before filtering (a +-pi jump
/// of the measurement does not reach the filter).
class LocalizationController {
 public:
  struct StepInputs {
    Eigen::Vector3d angles_rad = Eigen::Vector3d::Zero();     ///< measured [theta, phi, psi]
    Eigen::Vector3d setpoints_rad = Eigen::Vector3d::Zero();  ///< [theta0, phi0, psi0]
    double u_m_s = 0.0, alpha_rad = 0.0, beta_rad = 0.0, V_m_s = 0.0, rho_kg_m3 = 0.0;  ///< as LawInputs
  };
  /// mu_s, d per angle [theta, phi, psi]; dt_s the sample time. Throws as the
  /// law and the filters.
  LocalizationController(const LocalizationLawConfig& config, const Eigen::Vector3d& mu_s, const Eigen::Vector3d& d,
                         double dt_s, FilterHold hold = FilterHold::Linear,
                         FilteredSignals signals = FilteredSignals::Paper);

  /// Filters start at these angles and rates; the setpoint filters (Consistent)
  /// at the angles (the first step() resets to its measurement if reset() was
  /// never called).
  void reset(const Eigen::Vector3d& angles_rad, const Eigen::Vector3d& rates_rad_s = Eigen::Vector3d::Zero());

  /// One sample: filters, then the law. A dt_s different from the current sample
  /// time re-discretizes the filters. Throws as LocalizationLaw::evaluate and
  /// std::invalid_argument for dt_s <= 0 or non-finite angles.
  LawOutput step(double dt_s, const StepInputs& in);

  const LocalizationLaw& law() const { return law_; }
  /// Estimates of the last step, [theta, phi, psi].
  const std::array<FilterEstimate, 3>& estimates() const { return est_; }

 private:
  LocalizationLaw law_;
  FilteredSignals signals_;
  std::array<DifferentiatingFilter, 3> filters_, setpoint_filters_;
  std::array<FilterEstimate, 3> est_{};
  Eigen::Vector3d unwrapped_ = Eigen::Vector3d::Zero(), setpoint_unwrapped_ = Eigen::Vector3d::Zero();
  bool started_ = false;
};

}  // namespace control::localization
