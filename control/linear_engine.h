#pragma once
// The linear engine: the Jacobian model of aero/linearize.h at a straight-flight
// trim, discretized exactly (zero-order hold, Van Loan) at the step, driven by
// the same AircraftChain (actuators, commands, gusts) as the nonlinear engines:
//
//   dx_{k+1} = Ad dx_k + Bd (u_k - u*) + Gd g_k,     x_k = x*(t_k) + dx_k
//
// with x = [u v w p q r theta phi psi north east down], u* the trim controls,
// g_k the gust held over the step (Gd from the Jacobian G = df/d(gust_B),
// central differences), and x*(t) = x* + f(x*, u*) t the trim trajectory
// (only the positions move in straight flight). The logged state is x_k
// mapped back to a quaternion attitude, so the CSV has the same columns.
#include <optional>

#include "aero/linearize.h"
#include "control/aircraft_chain.h"
#include "control/flight_log.h"
#include "control/native_engine.h"

namespace control {

/// Starts at the trim (dx_0 = 0), or at `initial` when given: dx_0 =
/// euler_state_of(initial) - x* (angle differences wrapped to (-pi, pi]).
/// Throws std::invalid_argument for a turning trim (psi_dot != 0: the trim
/// trajectory is not a fixed point of the Euler-state model).
FlightLog run_linear(const std::string& name, AircraftChain& chain, const aero::OperatingPoint& trim,
                     const RunOptions& options, const std::optional<aero::RigidBodyState>& initial = std::nullopt);

}  // namespace control
