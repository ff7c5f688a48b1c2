#include "control/controller.h"

#include <cmath>
#include <stdexcept>
#include <utility>

namespace control {

SampledController::SampledController(std::unique_ptr<Controller> controller)
    : controller_(std::move(controller)), period_s_(controller_ ? controller_->period_s() : 0.0) {
  if (!controller_) throw std::invalid_argument("SampledController: controller is null");
  if (!(period_s_ > 0.0) || !std::isfinite(period_s_)) {
    throw std::invalid_argument("SampledController: the controller's sample period must be > 0 s and finite");
  }
}

aero::Controls SampledController::step(double t_s, const SignalFrame& z, const aero::Controls& xi) {
  if (!started_) {
    started_ = true;
    t0_s_ = t_s;
  }
  const double next_s = t0_s_ + static_cast<double>(samples_) * period_s_;
  if (t_s >= next_s - 1e-6 * period_s_) {
    held_action_ = controller_->update(t_s, z, xi).as_vector() - xi.as_vector();
    ++samples_;
  }
  return aero::Controls::from_vector(xi.as_vector() + held_action_);
}

CommandSource make_command_source(PilotCommand pilot, std::vector<std::shared_ptr<SampledController>> controllers,
                                  const Eigen::Vector3d& wind_N_m_s, SignalSource signals) {
  if (controllers.empty()) {
    return [pilot = std::move(pilot)](double t, const aero::RigidBodyState&) { return pilot(t); };
  }
  return [pilot = std::move(pilot), controllers = std::move(controllers), wind_N_m_s, signals = std::move(signals)](
             double t, const aero::RigidBodyState& s) {
    const SignalFrame truth = read_signals(s, wind_N_m_s);
    const SignalFrame z = signals ? signals(t, s, truth) : truth;
    aero::Controls u = pilot(t);
    for (const auto& c : controllers) u = c->step(t, z, u);
    return u;
  };
}

}  // namespace control
