#pragma once
// Controllers in the per-step chain (design.md, "One step": state -> sensors ->
// controller -> actuators). A controller is sampled at t0 + k * period (by
// time, so the samples fall at the same instants on every engine, however
// often the engine calls the chain: Bullet calls it every substep) and holds
// its action in between (zero-order hold);
// it sees the measured signals (signals.h) and the command coming into it, and
// returns the command going out, before the actuators (whose position and rate
// limits and lag then apply, identically on every engine).
//
// Composition: the pilot's command xi (trim controls + the scenario's inputs)
// passes through the aircraft's controllers in the order given, each taking
// the previous one's output as its xi; e.g. a pitch-attitude loop then a yaw
// damper give delta_e = xi_e - K_theta theta, delta_r = xi_r - K_r r_washed.
// The same object runs on the Bullet, native and linear engines through
// AircraftChain's CommandSource (aircraft_chain.h), so a closed loop differs
// between engines only by integration.
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "aero/controls.h"
#include "control/aircraft_chain.h"
#include "control/signals.h"

namespace control {

class Controller {
 public:
  virtual ~Controller() = default;
  /// One sample at time t: the signals z and the incoming command xi; returns
  /// the outgoing command. Called exactly once per sample period (period_s()).
  virtual aero::Controls update(double t_s, const SignalFrame& z, const aero::Controls& xi) = 0;
  /// The sample period the controller was designed for (its filters and
  /// discrete gains assume it), s.
  virtual double period_s() const = 0;
  /// One line: type, gains, period (for logs and the CLI).
  virtual std::string describe() const = 0;
};

/// Runs a controller at t0 + k * period_s() (t0: the first call; a call within
/// 1e-6 period of a sample instant counts as on it) and holds its action
/// (out - xi at the sample) between samples: u(t) = xi(t) + (out_k - xi_k).
class SampledController {
 public:
  /// Throws std::invalid_argument for a null controller or a period that is not > 0 and finite.
  explicit SampledController(std::unique_ptr<Controller> controller);
  aero::Controls step(double t_s, const SignalFrame& z, const aero::Controls& xi);
  const Controller& controller() const { return *controller_; }

 private:
  std::unique_ptr<Controller> controller_;
  double period_s_;
  bool started_ = false;
  double t0_s_ = 0.0;
  long samples_ = 0;
  Eigen::Vector4d held_action_ = Eigen::Vector4d::Zero();
};

/// What the controllers see, from the true signals: e.g. a camera's attitude
/// estimate in place of the true Euler angles (control/vision/attitude_sensor.h,
/// VisionAttitudeSensor::measure). Called once per command evaluation (every
/// engine step, also between controller samples), with non-decreasing t.
using SignalSource =
    std::function<SignalFrame(double t_s, const aero::RigidBodyState& s, const SignalFrame& truth)>;

/// The command of one aircraft: xi = pilot(t) (trim + inputs), then each
/// controller in order. Signals are read once per step from the state with the
/// steady wind wind_N_m_s, then passed through `signals` when it is set (empty:
/// the controllers see the truth). With no controllers `signals` is not called.
using PilotCommand = std::function<aero::Controls(double t_s)>;
CommandSource make_command_source(PilotCommand pilot, std::vector<std::shared_ptr<SampledController>> controllers,
                                  const Eigen::Vector3d& wind_N_m_s, SignalSource signals = {});

}  // namespace control
