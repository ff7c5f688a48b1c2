#pragma once
// The WrenchProvider that runs an AircraftChain inside Bullet's substep: the
// same commands, actuators, gusts and aero model as the native and linear
// engines (control/aircraft_chain.h).
//
// Per substep: chain.begin_step(t, dt, state) (a closed-loop command source
// sees the state with its quaternion, as on the other engines; an open-loop
// chain starts the step from Bullet's R_NB without forming the quaternion),
// then the wrench of chain.evaluate() at Bullet's attitude matrix, without the
// state derivative Bullet does not use (chain.wrench: equal to
// chain.evaluate(state).F_B_N / M_B_N_m to rounding).
//
// Batched: when the chain's model is an aero::CoefficientModel and the CPU
// runs the lane-parallel kernel (aero::wrench_batch_vectorized()), the
// provider's batch key is the model, so AeroWorld evaluates the wrenches of
// all aircraft sharing that model up to eight at a time
// (aero/six_dof_wrench_batch.h: AVX-512 or AVX2 lanes, the same equations,
// libmvec's atan, asin and exp/log; equal to chain.wrench to ~1e-15 relative). A lane the kernel leaves
// (no airspeed, flying backwards, above the troposphere, a non-finite state)
// is evaluated by chain.wrench, which gives the value or its exact error.
//
// The scenario engines check the chain's runtime guards (control/run_guards.h)
// once per logged step; inside the substep they are not checked. Embedding,
// call provider.chain().check_guards(aero_world.time_s(), aero_world.state(id))
// after stepSimulation to have them.
#include <memory>
#include <stdexcept>
#include <utility>

#include "aero/coefficient_model.h"
#include "control/aircraft_chain.h"
#include "plugin/wrench_provider.h"

namespace plugin {

class ChainProvider final : public WrenchProvider {
 public:
  /// Shares the ownership of `chain`, so it lives as long as the provider
  /// (AeroWorld keeps its providers until the aircraft is removed). Throws
  /// std::invalid_argument for nullptr. For a chain owned elsewhere that
  /// outlives the aircraft, pass unowned(chain).
  explicit ChainProvider(std::shared_ptr<control::AircraftChain> chain)
      : owner_(chain ? std::move(chain) : throw std::invalid_argument("ChainProvider: null chain")),
        chain_(*owner_),
        batch_model_(aero::wrench_batch_vectorized() ? dynamic_cast<const aero::CoefficientModel*>(&chain_.model())
                                                     : nullptr) {}
  /// Takes the chain over.
  explicit ChainProvider(control::AircraftChain&& chain)
      : ChainProvider(std::make_shared<control::AircraftChain>(std::move(chain))) {}
  /// A reference alone gave a provider that outlived a local chain (a
  /// use-after-free): pass std::move(chain), a shared_ptr, or unowned(chain).
  explicit ChainProvider(control::AircraftChain&) = delete;

  /// A shared_ptr that does not own `chain` (the aliasing constructor with no
  /// owner): for a chain whose owner keeps it alive longer than the aircraft.
  static std::shared_ptr<control::AircraftChain> unowned(control::AircraftChain& chain) {
    return {std::shared_ptr<void>(), &chain};
  }

  /// The chain the provider steps (e.g. for check_guards after stepSimulation:
  /// the runtime guards are not checked inside the substep).
  control::AircraftChain& chain() const { return chain_; }

  Wrench wrench_B(double t_s, double dt_s, const BodyState& state) override {
    begin(t_s, dt_s, state);
    return scalar_wrench(state);
  }

  void prefetch() const noexcept override { chain_.prefetch(); }

  const void* batch_key() const override { return batch_model_; }
  void begin_batched(double t_s, double dt_s, const BodyState& state, aero::WrenchBatch& batch, int lane) override {
    begin(t_s, dt_s, state);
    aero::set_lane(batch, lane, state.v_B_m_s, state.w_B_rad_s, state.altitude_m(), state.R_NB, chain_.deflections(),
                   chain_.constants());
  }
  void evaluate_batch(aero::WrenchBatch& batch) const override { aero::coefficient_wrench_batch(*batch_model_, batch); }
  Wrench finish_batched(const aero::WrenchBatch&, int, const BodyState& state) override {
    return scalar_wrench(state);
  }

 private:
  void begin(double t_s, double dt_s, const BodyState& state) {
    if (chain_.command_reads_state()) {
      chain_.begin_step(t_s, dt_s, state.rigid_body_state());
    } else {
      chain_.begin_step(t_s, dt_s, state.R_NB, state.v_B_m_s, state.altitude_m());
    }
  }
  Wrench scalar_wrench(const BodyState& state) const {
    const aero::SixDofWrench w = chain_.wrench(state.v_B_m_s, state.w_B_rad_s, state.altitude_m(), state.R_NB);
    return {w.F_B_N, w.M_B_N_m};
  }

  std::shared_ptr<control::AircraftChain> owner_;  // empty for unowned(chain)
  control::AircraftChain& chain_;
  const aero::CoefficientModel* batch_model_;  // the batch key; nullptr: not batched
};

}  // namespace plugin
