#pragma once
// The localization controller (seed 001, section 3; localization_law.h) in the
// per-step chain (control/controller.h): the scenario type `localization`
// (aero/localization_spec.h, worlds/README.md "Controllers").
//
// At each sample t (period T):
//   x  = [theta, phi, psi] = SignalFrame x(6), x(7), x(8)   (measured)
//   x0 = trim angles + offset(t),  offset(t) = the last schedule entry with t_s <= t (0 before the first);
//        heading_setpoint coordinated_turn adds int g tan(phi_ref)/V dt to psi0 (setpoint_schedule.h)
//   measurement noise (optional): x += sigma n, n ~ N(0, 1) per angle and sample, aero::PortableNormal(seed)
//        (aero/localization_spec.h); the law, the filters and the exact model all see the noisy angles
//   model error (optional): J, S L B1 (and for exact: the mass properties of f, B and B's scale) are
//        what the controller believes (make_localization_controller applies the factors)
//   air data: u = V cos alpha cos beta (the body x air-relative speed of (17), = x(0) in still air),
//             V = airspeed, alpha, beta; rho = ISA 1976 at the altitude (aero/atmosphere.h), the density
//             aero::make_aero_inputs gives the model (the perturbation model itself ignores rho;
//             rho only enters the law through scheduling: dynamic_pressure)
//   derivatives: filters -> LocalizationController::step (the filters (37), law (44));
//                exact   -> LocalizationLaw::evaluate_ideal with f, B of euler_affine_form (control_moments.h)
//                           of the aircraft's model at the state rebuilt from the frame (aero::state_from_euler,
//                           lossless) and xi's thrust: the ideal case (40)
//   output: delta_e, delta_a, delta_r ABSOLUTE from the law (the pilot's surface commands are replaced;
//           feedforward = the trim deflections unless the spec says `feedforward: none`);
//           thrust = xi's thrust (the paper leaves the throttle outside the law: add a speed_hold loop).
// The law's std::domain_error (u <= 0, a singular I + K0 K1 B, cos theta = 0, ...) is rethrown as a
// std::runtime_error naming the sample time; the engines turn it into the run's status (native:
// native_engine.cpp; Bullet: AeroWorld records "wrench provider threw: ..."), never a crash.
#include <Eigen/Core>
#include <array>
#include <memory>
#include <string>
#include <vector>

#include "aero/aero_model.h"
#include "aero/controller_spec.h"
#include "aero/six_dof.h"
#include "control/controller.h"
#include "control/controller_factory.h"
#include "aero/turbulence.h"
#include "control/localization/localization_law.h"
#include "control/localization/setpoint_schedule.h"

namespace control::localization {

struct FlightControllerConfig {
  LocalizationLawConfig law;                       ///< desired dynamics, S L B1, J, k, kbar, limits, feedforward
  Eigen::Vector3d mu_s = Eigen::Vector3d::Constant(0.5);  ///< filters (37), [theta, phi, psi]
  Eigen::Vector3d d = Eigen::Vector3d(1.4, 3.3, 3.0);
  FilteredSignals signals = FilteredSignals::Paper;
  bool exact = false;                              ///< derivatives: exact (needs model)
  const aero::AeroModel* model = nullptr;          ///< exact only; must outlive the controller
  aero::SixDofParams params;                       ///< exact only: mass, gravity, steady wind
  Eigen::Vector3d trim_angles_rad = Eigen::Vector3d::Zero();  ///< setpoint base [theta, phi, psi]
  std::vector<aero::LocalizationSetpoint> setpoints;          ///< offsets; times strictly increasing
  aero::LocalizationHeadingSetpoint heading = aero::LocalizationHeadingSetpoint::Hold;
  double turn_V_ref_m_s = 0.0;                     ///< CoordinatedTurn: V of g tan(phi_ref) / V (the trim airspeed)
  aero::LocalizationMeasurementNoise noise;        ///< on the angles the controller sees
  double control_derivative_factor = 1.0;          ///< exact only: believed B of (11) = factor * the model's B
  aero::LocalizationModelError model_error;        ///< as applied (for describe() and the logs)
  std::string design_text;                         ///< parameter_design.h explanation ("" for explicit parameters)
};

/// One controller sample, for logs and tests.
struct LocalizationTraceSample {
  double t_s = 0.0;
  Eigen::Vector3d angles_rad, setpoints_rad, F, rates_rad_s, accelerations_rad_s2, delta_rad;  ///< angles: as seen (noisy)
  std::array<bool, 3> saturated{};
};

class LocalizationFlightController final : public Controller {
 public:
  /// Throws std::invalid_argument: what the law, the filters and SetpointSchedule throw, period_s not
  /// > 0, exact without a model, a negative or non-finite noise sigma or control_derivative_factor <= 0.
  LocalizationFlightController(FlightControllerConfig config, double period_s);
  aero::Controls update(double t_s, const SignalFrame& z, const aero::Controls& xi) override;
  double period_s() const override { return period_s_; }
  std::string describe() const override;

  /// The stepped setpoints at time t: trim angles + the schedule's offset (without the turn's heading).
  Eigen::Vector3d setpoints_at(double t_s) const { return schedule_.stepped_at(t_s); }
  /// The setpoint schedule (its turn integral is advanced by update()).
  const SetpointSchedule& schedule() const { return schedule_; }
  const FlightControllerConfig& config() const { return c_; }
  /// Every sample so far (the first 10^6).
  const std::vector<LocalizationTraceSample>& trace() const { return trace_; }

 private:
  FlightControllerConfig c_;
  LocalizationController ctl_;
  double period_s_;
  aero::RigidBodyConstants k_;
  SetpointSchedule schedule_;
  aero::PortableNormal noise_;
  std::vector<LocalizationTraceSample> trace_;
};

/// The scenario's `localization` spec at the context's trim: requirements -> design_parameters (the
/// design condition = ctx.trim; needs a trimmed start) or the explicit parameters; S L B1 of the model
/// at ctx.trim (control_moment_derivatives_fd / qbar), re-expressed in spec.moment_axes at the trim's
/// alpha, beta (so K0 is the same at the trim whichever axes are chosen). The spec's model_error then
/// scales what the law believes: J_B by inertia, S L B1 and the exact B by control_derivatives, the exact
/// model's mass properties by mass and inertia (after the design, which uses the true model). The
/// coordinated-turn heading uses V = the trim airspeed and g of ctx.params. Throws std::invalid_argument
/// prefixed by spec.where (no model, an untrimmed start with requirements, invalid parameters) and what
/// design_parameters throws, prefixed likewise.
std::unique_ptr<LocalizationFlightController> make_localization_controller(const aero::ControllerSpec& spec,
                                                                           const ControllerContext& ctx,
                                                                           double period_s);

}  // namespace control::localization
