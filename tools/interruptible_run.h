#pragma once
// plugin::run_scenario that a SIGINT / SIGTERM stops (tools/interrupt.h): the
// engines poll the flag every step; a stopped run throws Interrupted, so the
// command writes none of the outputs that depend on it.
#include <string>
#include <vector>

#include "plugin/scenario_runner.h"
#include "tools/interrupt.h"

namespace tools {

/// Throws Interrupted naming `what` if a signal stopped the run, else as plugin::run_scenario.
inline std::vector<control::FlightLog> run_scenario_interruptible(const aero::Scenario& s,
                                                                  const plugin::RunOverrides& o,
                                                                  const std::string& what) {
  plugin::PreparedRun run = plugin::prepare_run(s, o);
  run.stop_requested = [] { return interrupt_requested(); };
  std::vector<control::FlightLog> logs = plugin::run_prepared(run);
  throw_if_interrupted(what);
  return logs;
}

}  // namespace tools
