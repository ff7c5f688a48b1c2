#pragma once
// The WrenchProvider that runs an AircraftChain inside Bullet's substep: the
// same commands, actuators, gusts and aero model as the native and linear
// engines (control/aircraft_chain.h).
//
// Per substep: chain.begin_step(t, dt, state.rigid_body_state()) (commands and
// controllers see the state with its quaternion, as on the other engines), then
// chain.wrench(v_B, w_B, altitude, R_NB): the wrench of chain.evaluate() with
// Bullet's own attitude matrix, without the state derivative Bullet does not use
// (equal to chain.evaluate(state).F_B_N / M_B_N_m to rounding).
#include "control/aircraft_chain.h"
#include "plugin/wrench_provider.h"

namespace plugin {

class ChainProvider final : public WrenchProvider {
 public:
  explicit ChainProvider(control::AircraftChain& chain) : chain_(chain) {}
  Wrench wrench_B(double t_s, double dt_s, const BodyState& state) override {
    chain_.begin_step(t_s, dt_s, state.rigid_body_state());
    const aero::SixDofWrench w = chain_.wrench(state.v_B_m_s, state.w_B_rad_s, state.altitude_m(), state.R_NB);
    return {w.F_B_N, w.M_B_N_m};
  }

 private:
  control::AircraftChain& chain_;
};

}  // namespace plugin
