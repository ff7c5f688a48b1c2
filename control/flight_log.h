#pragma once
// What every engine records: one sample per logged step, and how the run ended.
#include <string>
#include <vector>

#include "aero/air_data.h"
#include "aero/controls.h"
#include "aero/six_dof.h"

namespace control {

struct FlightSample {
  double t_s = 0.0;
  aero::RigidBodyState state;
  aero::Controls deflections;  ///< held over the step that starts at t_s
  aero::AirData air;           ///< of the air-relative velocity (wind and gust included)
  Eigen::Vector3d gust_B_m_s = Eigen::Vector3d::Zero();
  /// Values of FlightLog::extra_columns, in that order (empty when there are none).
  std::vector<double> extra;
};

/// ok = false stops a run: what happened, when, and where. `reason` starts with
/// the body's name and states the value and the limit (control/run_guards.h).
struct RunStatus {
  bool ok = true;
  std::string reason;
  double t_s = 0.0;  ///< simulated time of the step (or Bullet substep) the failure was seen in
};

struct FlightLog {
  std::string name;    ///< aircraft or body name
  std::string engine;  ///< "bullet", "native", "linear"
  std::vector<FlightSample> samples;
  RunStatus status;
  /// Guard crossings that did not stop the run (on_validity: warn), in order
  /// (control/run_guards.h).
  std::vector<std::string> warnings;
  /// Columns beyond the standard ones (e.g. a camera's attitude estimate,
  /// plugin/camera_vision.h); every sample's `extra` holds one value each.
  std::vector<std::string> extra_columns;
};

/// Appends the derived quantities `names` (aero/derived_quantities.h, e.g.
/// "alpha_deg", "mach") to the log's extra columns, one value per sample.
/// Throws std::invalid_argument naming an unknown quantity (the scenario
/// loader rejects those first, at their line) or one already a column.
void append_derived_columns(FlightLog& log, const std::vector<std::string>& names);

/// Sample of a state under a chain's held values (air data from its wind and gust).
FlightSample make_sample(double t_s, const aero::RigidBodyState& s, const aero::Controls& deflections,
                         const aero::SixDofParams& air_mass);

}  // namespace control
