#pragma once
// Stability augmentation: single loops u_i = xi_i - K (z_f - 0), with z the
// measured signal's deviation from its reference, z = z_meas - z_ref
// (signals.h, angles wrapped), and z_f = z or, with a washout time constant
// tau > 0, z through the high-pass  tau s / (tau s + 1)  (Cook, Flight Dynamics
// Principles, 11.4: a yaw damper must wash out the steady yaw rate of a turn).
// Thesis 5.2.2, (5.3): the pitch-attitude loop delta_e = xi - K_theta theta.
//
// The washout is discretized exactly for a signal held over the sample period T
// (zero-order hold):  z_lp[k+1] = a z_lp[k] + (1 - a) z[k],  a = exp(-T / tau),
// z_f[k] = z[k] - z_lp[k], starting from z_lp = 0 (the trim equilibrium, as the
// linear closed loop assumes).
//
// Sign: K > 0 is negative feedback of the signal as written. With the Cook
// sign convention of our aircraft files (M_delta_e < 0: trailing edge down
// pitches the nose down) the stabilizing pitch-attitude and pitch-damper gains
// are negative (tests/control/sas_test.cpp shows which sign each F-4C loop needs).
#include <string>
#include <vector>

#include "aero/controller_spec.h"
#include "control/controller.h"

namespace control {

struct SasLoop {
  Signal measured = Signal::Theta;
  aero::InputChannel input = aero::InputChannel::DeltaE;
  double gain = 0.0;       ///< K in u = xi - K z_f
  double washout_s = 0.0;  ///< tau (0: no washout)
  double reference = 0.0;  ///< z_ref, the signal's absolute reference [SI]
};

// Presets (the scenario file's types of the same names).
SasLoop pitch_attitude_loop(double gain, double reference_rad);   ///< theta -> delta_e (thesis 5.3)
SasLoop pitch_damper_loop(double gain);                           ///< q -> delta_e
SasLoop roll_damper_loop(double gain);                            ///< p -> delta_a
SasLoop yaw_damper_loop(double gain, double washout_s);           ///< r -> delta_r, washed out
SasLoop heading_hold_loop(double gain, double reference_rad);     ///< psi -> delta_a (thesis K_psi loop)
SasLoop speed_hold_loop(double gain, double reference_m_s);       ///< airspeed -> thrust (K > 0: N per m/s)

class SasController final : public Controller {
 public:
  /// Throws std::invalid_argument for no loops, a non-finite gain or
  /// reference, a negative washout, or period_s not > 0.
  SasController(std::vector<SasLoop> loops, double period_s);
  aero::Controls update(double t_s, const SignalFrame& z, const aero::Controls& xi) override;
  double period_s() const override { return period_s_; }
  std::string describe() const override;
  const std::vector<SasLoop>& loops() const { return loops_; }

 private:
  std::vector<SasLoop> loops_;
  std::vector<double> lowpass_;  ///< washout states z_lp
  std::vector<double> decay_;    ///< a = exp(-T / tau) per loop
  double period_s_;
};

}  // namespace control
