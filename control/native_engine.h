#pragma once
// The native engine: the aircraft's 6-DOF equations integrated by aero's own
// integrators, one AircraftChain step at a time (controls and gusts held over
// each step, exactly as on the Bullet engine). Never throws for a diverging
// or failing run: the log's status says what, when and where, and the log
// keeps every sample up to that moment.
#include <functional>
#include <string>

#include "control/aircraft_chain.h"
#include "control/flight_log.h"

namespace control {

enum class NativeIntegrator { Rk4, DormandPrince, AdamsBashforthMoulton };
/// "rk4" | "dormand_prince" | "abm"; throws std::invalid_argument otherwise.
NativeIntegrator parse_native_integrator(const std::string& name);

struct RunOptions {
  double dt_s = 0.01;
  long steps = 0;
  int log_every = 1;
  double ground_altitude_m = -1e300;  ///< altitude below which the run stops ("ground contact")
  /// Called every progress_every steps with the simulated time (for progress on stderr).
  std::function<void(double t_s)> progress;
  long progress_every = 10000;
  /// Polled at the start of every step; returning true stops the run there with
  /// status "interrupted" and the log up to that moment (a Ctrl-C in the CLI).
  std::function<bool()> stop_requested;
};

/// The status reason of a run stopped by RunOptions::stop_requested.
inline constexpr const char* kInterruptedReason = "interrupted (stop requested)";

struct NativeOptions : RunOptions {
  NativeIntegrator integrator = NativeIntegrator::Rk4;
  double rtol = 1e-10, atol = 1e-10;  ///< Dormand-Prince tolerances inside each step
};

FlightLog run_native(const std::string& name, AircraftChain& chain, const aero::RigidBodyState& initial,
                     const NativeOptions& options);

/// Shared run guards: a non-finite state, or altitude below the ground.
/// Returns an empty string when the state is fine.
std::string check_state(const aero::RigidBodyState& s, double ground_altitude_m);

/// The start of step k of an engine's loop, shared by the engines: progress,
/// stop request, guards (check_state, then chain.check_guards; log.warnings
/// follows the chain's), chain.begin_step and the log sample. Returns false when the run must
/// stop (status set, or k is the last sample). May throw what begin_step throws.
bool begin_engine_step(FlightLog& log, AircraftChain& chain, const RunOptions& o, long k,
                       const aero::RigidBodyState& s);

}  // namespace control
