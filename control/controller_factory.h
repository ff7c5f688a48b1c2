#pragma once
// Builds a scenario aircraft's controllers (aero/controller_spec.h) at its
// trim: SAS loops get their references from the trimmed signals, an LQR is
// designed on the linearization there (state_feedback.h). Each is wrapped in a
// SampledController at its sample period.
#include <memory>
#include <vector>

#include "aero/aero_model.h"
#include "aero/controller_spec.h"
#include "aero/linearize.h"
#include "control/controller.h"

namespace control {

struct ControllerContext {
  const aero::AeroModel* model = nullptr;  ///< the aircraft's aero model (for linearization)
  aero::SixDofParams params;               ///< mass, gravity, steady wind (no gust)
  aero::OperatingPoint trim;               ///< the operating point the controllers hold
  bool trimmed = true;                     ///< false: `trim` is an explicit initial state, not an equilibrium
  double engine_dt_s = 0.0;                ///< the engine's step (sample periods are whole multiples of it)
  aero::ControlLimits limits;              ///< the aircraft's surface limits (the localization law saturates at them)
};

/// Sample period of a spec: 1 / sample_rate_hz, or the engine step when no
/// rate is given. Throws std::invalid_argument (prefixed by spec.where) when
/// the period is not a whole multiple of the engine step.
double sample_period_s(const aero::ControllerSpec& spec, double engine_dt_s);

/// Throws std::invalid_argument / std::runtime_error prefixed by spec.where:
/// unknown signal names, an LQR on an untrimmed start, a failed LQR design.
std::shared_ptr<SampledController> make_controller(const aero::ControllerSpec& spec, const ControllerContext& ctx);

std::vector<std::shared_ptr<SampledController>> make_controllers(const std::vector<aero::ControllerSpec>& specs,
                                                                 const ControllerContext& ctx);

}  // namespace control
