#pragma once
// The `localization` controller of a scenario file as plain data (format:
// worlds/README.md, "Controllers"; read by aero/scenario_localization_loader.cpp,
// built by control/controller_factory.cpp into
// control/localization/localization_flight_controller.h). SI units, radians,
// angle-space vectors in the paper's order [theta, phi, psi] (seed 001, section 3).
#include <Eigen/Core>
#include <vector>

namespace aero {

/// How the law gets theta'', phi'', psi'' (and the rates).
enum class LocalizationDerivatives {
  Filters,  ///< the differentiating filters (37) of the paper: the law (44)
  Exact,    ///< the ideal case (40): f and B of the aircraft's model at the measured state, rates from the state
};
/// K1 of (17): the paper's k u^-2 kbar, or k rho_d / (rho V^2) kbar (localization_law.h).
enum class LocalizationScheduling { Paper, DynamicPressure };
/// The signals F sees (localization_law.h FilteredSignals).
enum class LocalizationSignals { Paper, Consistent };
/// Axes of the control moments' S L B1 (control_moments.h MomentAxes).
enum class LocalizationMomentAxes { Body, Stability, Wind };

/// One entry of the setpoint schedule: from t_s on (until the next entry) the
/// setpoints are the trim angles plus these offsets (all three: an angle the
/// entry does not name has offset 0).
struct LocalizationSetpoint {
  double t_s = 0.0;
  Eigen::Vector3d offset_rad = Eigen::Vector3d::Zero();  ///< [theta, phi, psi]
};

struct LocalizationSpec {
  /// true: `requirements:` -> design_parameters (parameter_design.h) at the trim;
  /// false: explicit `parameters:`.
  bool from_requirements = true;

  // requirements (parameter_design.h DesignRequirements; defaults: the paper's section 3.11)
  Eigen::Vector3d tau_s{5.0, 5.0, 5.0};
  Eigen::Vector3d a{0.7, 0.7, 0.7};
  double d0 = 0.2;
  Eigen::Vector3d steady_error_max_rad{0.0174, 0.0174, 0.0174};
  double transient_fraction = 0.05;
  Eigen::Vector3d step_rad{0.1745, 0.1745, 0.1745};
  double mu_fraction = 0.1;
  double k_fixed = 0.0;  ///< requirements.k: > 0 fixes k, 0 lets the design choose

  // explicit parameters (tau_s and a above are shared)
  Eigen::Vector3d mu_s{0.5, 0.5, 0.5};
  Eigen::Vector3d d{1.4, 3.3, 3.0};
  Eigen::Vector3d kbar{0.8, 4.4, 3.6};
  double k = 100.0;

  LocalizationDerivatives derivatives = LocalizationDerivatives::Filters;
  LocalizationScheduling scheduling = LocalizationScheduling::Paper;
  LocalizationSignals filtered_signals = LocalizationSignals::Paper;
  LocalizationMomentAxes moment_axes = LocalizationMomentAxes::Body;
  bool trim_feedforward = true;  ///< delta_ff = the trim deflections (false: 0, the paper's bare law)
  std::vector<LocalizationSetpoint> setpoints;  ///< times strictly increasing, >= 0; empty: hold the trim
};

}  // namespace aero
