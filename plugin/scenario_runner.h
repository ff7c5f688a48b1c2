#pragma once
// Running a loaded scenario (aero/scenario.h) on one of the three engines:
// builds each aircraft's model, trim, actuators, command schedule and
// turbulence into an AircraftChain, then runs bullet, native or linear.
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "aero/scenario.h"
#include "control/aircraft_chain.h"
#include "control/controller.h"
#include "control/flight_log.h"
#include "plugin/camera_vision.h"

namespace plugin {

/// Command-line overrides of the scenario's simulation settings (unset: the file's).
struct RunOverrides {
  std::optional<aero::EngineKind> engine;
  std::optional<aero::IntegratorKind> integrator;
  std::optional<double> dt_s, duration_s;
  std::optional<int> substeps;
};

/// One body of a run, ready for an engine.
struct PreparedBody {
  std::string name;
  std::unique_ptr<control::AircraftChain> chain;
  aero::RigidBodyState initial;
  aero::OperatingPoint trim;  ///< the trim (aircraft) or the initial state (rigid bodies)
  bool is_aircraft = true;
  /// The aircraft's controllers, in the order applied (its chain's command runs them).
  std::vector<std::shared_ptr<control::SampledController>> controllers;
  /// With `vision:`: the camera's attitude sensor the controllers are fed by
  /// (plugin/camera_vision.h) and its estimates for the log columns.
  std::shared_ptr<vision::VisionAttitudeSensor> vision_sensor;
  std::shared_ptr<std::vector<VisionRecord>> vision_records;
};

struct PreparedRun {
  aero::SimulationSettings settings;  ///< with the overrides applied
  int log_every = 1;
  /// Derived log columns (output.columns; aero/derived_quantities.h), after any vision columns.
  std::vector<std::string> columns;
  std::function<void(double t_s)> progress;  ///< optional, called every 10000 steps
  /// Optional, polled every step: true stops the run (status "interrupted", the log kept).
  std::function<bool()> stop_requested;
  /// Optional, engine bullet only: BulletOptions::on_step (every body's state at
  /// the start of every step; the order of `bodies`). run_prepared throws
  /// std::invalid_argument when it is set for another engine.
  std::function<void(double t_s, const std::vector<aero::RigidBodyState>& states)> on_step;
  std::vector<PreparedBody> bodies;
  /// Set when an aircraft has `vision:`: the bodies' states the cameras draw
  /// (the Bullet engine updates it every step).
  std::shared_ptr<WorldSnapshot> world;
};

/// Trims and builds every body. Throws std::runtime_error naming the body for
/// an infeasible trim or invalid settings.
PreparedRun prepare_run(const aero::Scenario& scenario, const RunOverrides& overrides = {});

/// Runs the prepared bodies on the settings' engine; one log per body. Bodies
/// with a vision sensor get the log columns of plugin::vision_log_columns(),
/// every body then the derived columns `columns`.
/// Throws std::invalid_argument for a combination an engine cannot run
/// (e.g. rigid bodies on the linear engine).
std::vector<control::FlightLog> run_prepared(PreparedRun& run);

inline std::vector<control::FlightLog> run_scenario(const aero::Scenario& s, const RunOverrides& o = {}) {
  PreparedRun run = prepare_run(s, o);
  return run_prepared(run);
}

}  // namespace plugin
