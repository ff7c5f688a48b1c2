#pragma once
// The `localization` controller of a scenario file as plain data (format:
// worlds/README.md, "Controllers"; read by aero/scenario_localization_loader.cpp,
// built by control/controller_factory.cpp into
// control/localization/localization_flight_controller.h). SI units, radians,
// angle-space vectors in the paper's order [theta, phi, psi] (seed 001, section 3).
#include <Eigen/Core>
#include <cstdint>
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

/// What the controller BELIEVES of the aircraft, as factors on the true
/// values (the aircraft flown stays the true one): the robustness cases of
/// issue 5. mass and inertia scale the mass properties of the controller's
/// model (J of K0 (16); with derivatives: exact also f and B of (11)),
/// control_derivatives scales its S L B1 (12), (16) (and B of (11)). Applied
/// after the gain design: requirements are designed on the true model, so a
/// case differs from the nominal one only through the law's run-time model.
/// Each factor > 0; 1 = no error.
struct LocalizationModelError {
  double mass = 1.0;
  double inertia = 1.0;              ///< all of Ixx, Iyy, Izz, Ixz
  double control_derivatives = 1.0;  ///< all of M_delta (rows L M N, cols de da dr)
  bool any() const { return mass != 1.0 || inertia != 1.0 || control_derivatives != 1.0; }
};

/// White Gaussian noise on the angles [theta, phi, psi] as the controller
/// sees them: x_meas,k = x_k + sigma n_k, n_k ~ N(0, 1) independent per angle
/// and sample, from aero::PortableNormal(seed) (aero/turbulence.h: the same
/// sequence for a seed on every platform). sigma_i >= 0; all 0: no noise.
struct LocalizationMeasurementNoise {
  Eigen::Vector3d sigma_rad = Eigen::Vector3d::Zero();
  std::uint64_t seed = 0;
  bool any() const { return (sigma_rad.array() > 0.0).any(); }
};

/// The heading setpoint (control/localization/setpoint_schedule.h).
enum class LocalizationHeadingSetpoint {
  Hold,             ///< psi0 = trim heading + the schedule's offset (the paper's constant setpoints)
  CoordinatedTurn,  ///< plus the integral of g tan(phi_ref) / V of a coordinated level turn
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
  LocalizationHeadingSetpoint heading_setpoint = LocalizationHeadingSetpoint::Hold;
  LocalizationModelError model_error;
  LocalizationMeasurementNoise measurement_noise;
};

}  // namespace aero
