#include "control/sas.h"

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace control {

SasLoop pitch_attitude_loop(double gain, double reference_rad) {
  return {Signal::Theta, aero::InputChannel::DeltaE, gain, 0.0, reference_rad};
}
SasLoop pitch_damper_loop(double gain) { return {Signal::Q, aero::InputChannel::DeltaE, gain, 0.0, 0.0}; }
SasLoop roll_damper_loop(double gain) { return {Signal::P, aero::InputChannel::DeltaA, gain, 0.0, 0.0}; }
SasLoop yaw_damper_loop(double gain, double washout_s) {
  return {Signal::R, aero::InputChannel::DeltaR, gain, washout_s, 0.0};
}
SasLoop heading_hold_loop(double gain, double reference_rad) {
  return {Signal::Psi, aero::InputChannel::DeltaA, gain, 0.0, reference_rad};
}
SasLoop speed_hold_loop(double gain, double reference_m_s) {
  return {Signal::Airspeed, aero::InputChannel::Thrust, gain, 0.0, reference_m_s};
}

SasController::SasController(std::vector<SasLoop> loops, double period_s)
    : loops_(std::move(loops)), lowpass_(loops_.size(), 0.0), decay_(loops_.size(), 0.0), period_s_(period_s) {
  if (loops_.empty()) throw std::invalid_argument("SasController: no loops");
  if (!(period_s_ > 0.0) || !std::isfinite(period_s_)) {
    throw std::invalid_argument("SasController: sample period must be > 0 s and finite");
  }
  for (std::size_t i = 0; i < loops_.size(); ++i) {
    const SasLoop& l = loops_[i];
    if (!std::isfinite(l.gain) || !std::isfinite(l.reference)) {
      throw std::invalid_argument(std::string("SasController: loop ") + to_string(l.measured) +
                                  ": gain and reference must be finite");
    }
    if (!(l.washout_s >= 0.0) || !std::isfinite(l.washout_s)) {
      throw std::invalid_argument(std::string("SasController: loop ") + to_string(l.measured) +
                                  ": washout time constant must be >= 0 s");
    }
    decay_[i] = l.washout_s > 0.0 ? std::exp(-period_s_ / l.washout_s) : 0.0;
  }
}

aero::Controls SasController::update(double, const SignalFrame& z, const aero::Controls& xi) {
  Eigen::Vector4d u = xi.as_vector();
  for (std::size_t i = 0; i < loops_.size(); ++i) {
    const SasLoop& l = loops_[i];
    const double e = signal_difference(l.measured, z.value(l.measured), l.reference);
    double e_f = e;
    if (l.washout_s > 0.0) {
      e_f = e - lowpass_[i];
      lowpass_[i] = decay_[i] * lowpass_[i] + (1.0 - decay_[i]) * e;
    }
    u(static_cast<int>(l.input)) -= l.gain * e_f;
  }
  return aero::Controls::from_vector(u);
}

std::string SasController::describe() const {
  std::ostringstream o;
  o << "sas, period " << period_s_ << " s:";
  for (const SasLoop& l : loops_) {
    o << " " << aero::to_string(l.input) << " = xi - " << l.gain << " * " << to_string(l.measured);
    if (l.washout_s > 0) o << " (washout " << l.washout_s << " s)";
    o << ";";
  }
  return o.str();
}

}  // namespace control
