#pragma once
// Options shared by `trim`, `linearize` and `modes`: the aircraft file, the
// aerodynamic model and the trim request, and the trimmed aircraft they give.
#include <CLI/CLI.hpp>
#include <memory>
#include <optional>
#include <string>

#include "aero/aero_model.h"
#include "aero/aero_model_factory.h"
#include "aero/aircraft.h"
#include "aero/six_dof.h"
#include "aero/trim.h"

namespace tools {

struct FlightConditionOptions {
  std::string aircraft_path;
  std::string model = "auto";
  std::string mode;  ///< empty: the file's reference condition
  std::optional<double> speed_m_s, altitude_m, gamma_deg, turn_rate_deg_s, bank_deg;
  double g_m_s2 = 9.80665;
  bool json = false;

  /// Adds AIRCRAFT.yaml and the trim options to a subcommand.
  void add_to(CLI::App& app);
};

struct TrimmedAircraft {
  aero::Aircraft aircraft;
  std::unique_ptr<aero::AeroModel> model;
  aero::SixDofParams params;
  aero::TrimRequest request;
  aero::TrimResult trim;
};

/// Loads, builds the model and trims. Throws std::runtime_error with a one-line
/// reason (bad file, bad option, or an infeasible trim when require_converged).
TrimmedAircraft trim_from_options(const FlightConditionOptions& o, bool require_converged);

/// The one-line message of a trim that did not converge: the aircraft file, the
/// field 'reference' when the condition is the file's own (else the options),
/// the trim's reason (aero::TrimResult::message) and a fix.
std::string trim_failure(const FlightConditionOptions& o, const TrimmedAircraft& t);

}  // namespace tools
