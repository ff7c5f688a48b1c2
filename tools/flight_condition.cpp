#include "tools/flight_condition.h"

#include <cmath>
#include <stdexcept>

#include "aero/aircraft_loader.h"
#include "tools/cli_validators.h"

namespace tools {

void FlightConditionOptions::add_to(CLI::App& app) {
  app.add_option("aircraft", aircraft_path, "aircraft file (worlds/aircraft/*.yaml)")->required();
  app.add_option("--model", model, "aerodynamic model: auto | perturbation | coefficient")
      ->check(CLI::IsMember({"auto", "perturbation", "coefficient"}));
  app.add_option("--mode", mode, "trim: level | climb | turn (default: the file's reference condition)")
      ->check(CLI::IsMember({"level", "climb", "turn"}));
  app.add_option("--speed", speed_m_s, "true airspeed [m/s] (default: reference)")->check(kPositiveNumber);
  app.add_option("--altitude", altitude_m, "geometric altitude [m] (default: reference)")->check(kFiniteNumber);
  app.add_option("--gamma-deg", gamma_deg, "flight-path angle [deg] (climb, turn)")->check(kFiniteNumber);
  auto* rate = app.add_option("--turn-rate-deg-s", turn_rate_deg_s, "turn rate [deg/s], + = right (turn)")->check(kFiniteNumber);
  auto* bank = app.add_option("--bank-deg", bank_deg, "bank angle [deg] (turn)")->check(kFiniteNumber);
  rate->excludes(bank);
  app.add_option("--gravity", g_m_s2, "gravity [m/s^2]")->check(kPositiveNumber);
  app.add_flag("--json", json, "print JSON (SI units, radians) instead of a table");
}

TrimmedAircraft trim_from_options(const FlightConditionOptions& o, bool require_converged) {
  TrimmedAircraft t;
  t.aircraft = aero::load_aircraft(o.aircraft_path);
  t.model = aero::make_aero_model(t.aircraft, aero::parse_aero_model_kind(o.model), o.g_m_s2);
  t.params.mass = t.aircraft.mass;
  t.params.g_m_s2 = o.g_m_s2;

  constexpr double deg = M_PI / 180.0;
  t.request = aero::reference_trim_request(t.aircraft);
  if (!o.mode.empty()) t.request.mode = aero::parse_trim_mode(o.mode);
  if (o.speed_m_s) t.request.V_m_s = *o.speed_m_s;
  if (o.altitude_m) t.request.altitude_m = *o.altitude_m;
  if (o.gamma_deg) t.request.gamma_rad = *o.gamma_deg * deg;
  if (o.turn_rate_deg_s || o.bank_deg) {
    if (t.request.mode != aero::TrimMode::Turn) {
      throw std::runtime_error("--turn-rate-deg-s and --bank-deg need --mode turn");
    }
  }
  if (t.request.mode == aero::TrimMode::Turn) {
    if (!o.turn_rate_deg_s && !o.bank_deg) {
      throw std::runtime_error("--mode turn needs --turn-rate-deg-s or --bank-deg");
    }
    t.request.turn_by_bank = o.bank_deg.has_value();
    if (o.bank_deg) t.request.bank_rad = *o.bank_deg * deg;
    if (o.turn_rate_deg_s) t.request.turn_rate_rad_s = *o.turn_rate_deg_s * deg;
  }
  if (t.request.mode == aero::TrimMode::Level && o.gamma_deg && *o.gamma_deg != 0.0) {
    throw std::runtime_error("--gamma-deg needs --mode climb (level flight has gamma = 0)");
  }
  t.trim = aero::trim(t.aircraft, *t.model, t.params, t.request);
  if (require_converged && !t.trim.converged) throw std::runtime_error(trim_failure(o, t));
  return t;
}

std::string trim_failure(const FlightConditionOptions& o, const TrimmedAircraft& t) {
  const bool from_file = !o.speed_m_s && !o.altitude_m && !o.gamma_deg && !o.turn_rate_deg_s && !o.bank_deg;
  return o.aircraft_path + ": " +
         (from_file ? "field 'reference': at the file's reference condition, "
                    : "at the condition of the options (--mode, --speed, --altitude, ...), ") +
         t.trim.message + "; fix: choose a speed, altitude or manoeuvre the aircraft can hold" +
         (from_file ? " (check the reference speed against the thrust range and the alpha validity)" : "");
}

}  // namespace tools
