#pragma once
// Controllers of a scenario's aircraft as plain data (the `controllers:` list
// of an aircraft entry in worlds/*.yaml; format in worlds/README.md). SI units
// and radians; the loader (scenario_loader.h) converts and checks the fields,
// control/controller_factory.h designs and builds the controllers at the trim.
#include <string>
#include <utility>
#include <vector>

#include "aero/input_signal.h"
#include "aero/localization_spec.h"

namespace aero {

enum class ControllerKind {
  Sas,  ///< single loops u = xi - K (z - z_ref), optional washout (control/sas.h)
  Lqr,  ///< state feedback u = xi - K (x - x_ref), K by LQR at the trim (control/state_feedback.h)
  LqTracker,  ///< the paper's LQ tracker toward a reference schedule (control/tracking_controller.h)
  Localization,  ///< attitude by the localization method (seed 001 section 3; aero/localization_spec.h)
};

/// From t_s on, the reference is the trim plus these offsets (by state name,
/// SI); entries apply in time order, later ones replacing earlier ones.
struct ReferenceStep {
  double t_s = 0.0;
  std::vector<std::pair<std::string, double>> offsets;
};

/// One SAS loop. The presets of the file format map onto it:
/// pitch_attitude (theta -> delta_e), pitch_damper (q -> delta_e),
/// roll_damper (p -> delta_a), yaw_damper (r -> delta_r, washout),
/// heading_hold (psi -> delta_a; the thesis's K_psi loop), speed_hold (airspeed -> thrust).
struct LoopSpec {
  std::string measured;                        ///< a signal name of control/signals.h
  InputChannel input = InputChannel::DeltaE;
  double gain = 0.0;                           ///< K in u = xi - K z [input unit / signal unit]
  double washout_s = 0.0;                      ///< > 0: z passes s tau / (tau s + 1) first
  double offset = 0.0;                         ///< z_ref = trim value + offset [signal unit]
};

/// The signals a controller can measure (control/signals.h computes them):
/// u v w p q r theta phi psi north east down (the 12 linearization states,
/// aero/linearize.h, in its order), then altitude airspeed alpha beta.
const std::vector<std::string>& measured_signal_names();

struct ControllerSpec {
  ControllerKind kind = ControllerKind::Sas;
  std::string type;             ///< as written: sas, pitch_attitude, ..., lqr
  std::string where;            ///< "FILE:LINE: field 'aircraft[0].controllers[1]'" for design errors
  double sample_rate_hz = 0.0;  ///< 0: every engine step
  std::vector<LoopSpec> loops;  ///< Sas

  // Lqr: design on the linearized aircraft at the trim (aero/linearize.h)
  std::vector<std::string> states;  ///< state names fed back (subset of the 12 linearization states)
  std::vector<std::string> inputs;  ///< inputs it drives (delta_e, delta_a, delta_r, thrust)
  std::vector<std::pair<std::string, double>> Q_diag;  ///< state weight per name (others 0)
  std::vector<std::pair<std::string, double>> R_diag;  ///< input weight per name (every input > 0)
  bool discrete = true;  ///< dlqr on the exact ZOH model at the sample period, else continuous lqr
  std::vector<std::pair<std::string, double>> setpoint;  ///< x_ref = trim + offset, per state name

  // LqTracker (with the Lqr fields above for the model and the weights)
  std::vector<ReferenceStep> reference;  ///< piecewise-constant reference offsets, by time
  double horizon_s = 0.0;                ///< > 0: finite-horizon tracker (4)-(8); 0: steady state (9)

  LocalizationSpec localization;  ///< Localization
};

}  // namespace aero
