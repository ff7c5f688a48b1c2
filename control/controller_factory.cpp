#include "control/controller_factory.h"

#include <cmath>
#include <sstream>
#include <stdexcept>

#include "control/localization/localization_flight_controller.h"
#include "control/sas.h"
#include "control/state_feedback.h"
#include "control/tracking_controller.h"

namespace control {

double sample_period_s(const aero::ControllerSpec& spec, double engine_dt_s) {
  if (!(engine_dt_s > 0.0)) throw std::invalid_argument(spec.where + ": the engine step must be > 0 s");
  if (spec.sample_rate_hz <= 0.0) return engine_dt_s;
  const double T = 1.0 / spec.sample_rate_hz;
  const double n = T / engine_dt_s;
  if (n < 1.0 - 1e-9 || std::abs(n - std::round(n)) > 1e-9 * n) {
    std::ostringstream o;
    o << spec.where << ": sample_rate_hz " << spec.sample_rate_hz << ": the sample period " << T
      << " s must be a whole multiple of the simulation step dt_s " << engine_dt_s
      << " s (the controller runs on step instants); fix: choose a rate of 1 / (k dt_s)";
    throw std::invalid_argument(o.str());
  }
  return std::round(n) * engine_dt_s;
}

std::shared_ptr<SampledController> make_controller(const aero::ControllerSpec& spec, const ControllerContext& ctx) {
  const double T = sample_period_s(spec, ctx.engine_dt_s);
  const SignalFrame trim = read_signals(ctx.trim.state, ctx.params.wind_N_m_s);
  switch (spec.kind) {
    case aero::ControllerKind::Sas: {
      std::vector<SasLoop> loops;
      for (const aero::LoopSpec& l : spec.loops) {
        SasLoop s;
        try {
          s.measured = parse_signal(l.measured);
        } catch (const std::invalid_argument& e) {
          throw std::invalid_argument(spec.where + ": " + e.what());
        }
        s.input = l.input;
        s.gain = l.gain;
        s.washout_s = l.washout_s;
        s.reference = trim.value(s.measured) + l.offset;
        loops.push_back(s);
      }
      return std::make_shared<SampledController>(std::make_unique<SasController>(std::move(loops), T));
    }
    case aero::ControllerKind::Lqr:
    case aero::ControllerKind::LqTracker: {
      if (!ctx.trimmed) {
        throw std::invalid_argument(spec.where + ": an lqr is designed at a trim; the aircraft starts from an explicit "
                                                 "state (fix: start it with 'initial: {trim: ...}')");
      }
      if (ctx.model == nullptr) throw std::invalid_argument(spec.where + ": no aero model to linearize");
      const aero::LinearModel full = aero::linearize(*ctx.model, aero::RigidBodyConstants(ctx.params), ctx.trim);
      if (spec.kind == aero::ControllerKind::LqTracker) {
        return std::make_shared<SampledController>(std::make_unique<TrackingController>(spec, full, ctx.trim, T));
      }
      LqrDesign d = design_lqr(spec, full, ctx.trim, T);
      return std::make_shared<SampledController>(
          std::make_unique<StateFeedbackController>(std::move(d.law), T, d.discrete ? "lqr (discrete)" : "lqr"));
    }
    case aero::ControllerKind::Localization:
      return std::make_shared<SampledController>(localization::make_localization_controller(spec, ctx, T));
  }
  throw std::invalid_argument(spec.where + ": unknown controller kind");
}

std::vector<std::shared_ptr<SampledController>> make_controllers(const std::vector<aero::ControllerSpec>& specs,
                                                                 const ControllerContext& ctx) {
  std::vector<std::shared_ptr<SampledController>> out;
  out.reserve(specs.size());
  for (const auto& s : specs) out.push_back(make_controller(s, ctx));
  return out;
}

}  // namespace control
