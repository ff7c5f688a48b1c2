#pragma once
// Runtime guards of a run (design.md "Errors in three tiers": inside a step,
// never throw through Bullet; record the failure and stop the run with a
// status). The limits are per aircraft and are checked by the AircraftChain
// (control/aircraft_chain.h), which every engine (bullet, native, linear)
// runs, so the three engines stop for the same reasons at the same step
// instants t_k = k dt:
//
//   non-finite state        control::check_state (native_engine.h), every engine, every step
//   ground contact          altitude < ground (check_state); Bullet also its contact manifolds
//   airspeed floor          V = |v_B - R_NB^T w_N - g_B| < min_airspeed_m_s        (stop)
//   model validity          alpha < alpha_min or alpha > alpha_max, |beta| > beta_max,
//                           alpha = atan2(w_rel, u_rel), beta = asin(v_rel / V)   (stop or warn)
//   controller output       a commanded channel not finite                          (stop)
//   saturation              a commanded channel outside its actuator's [min, max]
//                           without interruption for longer than max_saturation_s   (stop)
//
// Air-data guards are skipped for models that use no air data (a plain rigid
// body). Every reason names what, the aircraft (the engine prefixes its name),
// the value and the limit; the time is the status's t_s (and is in the text).
#include <limits>
#include <string>

namespace control {

enum class ValidityAction { Stop, Warn };

struct RunGuards {
  /// Stop when the airspeed falls below this (m/s; 0 = no floor). Default 1 m/s:
  /// below it alpha and beta lose their meaning (atan2 of near-zero components)
  /// and the rate terms p b / (2 V) of the aero models diverge.
  double min_airspeed_m_s = 1.0;
  /// The aero model's stated validity (AeroModel::alpha_min_rad/alpha_max_rad/
  /// beta_max_rad); +-inf: unchecked (the default of a bare chain).
  double alpha_min_rad = -std::numeric_limits<double>::infinity();
  double alpha_max_rad = std::numeric_limits<double>::infinity();
  double beta_max_rad = std::numeric_limits<double>::infinity();
  ValidityAction on_validity = ValidityAction::Stop;
  /// Stop when a command stays outside its actuator's position limits for longer
  /// than this (s); inf: never.
  double max_saturation_s = std::numeric_limits<double>::infinity();
};

const char* to_string(ValidityAction action);  ///< "stop", "warn"

}  // namespace control
