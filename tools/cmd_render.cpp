// `aerobullet render SCENARIO.yaml --time T --out FRAME.png [--aircraft NAME]`:
// flies the scenario on the bullet engine to T and writes that aircraft's
// camera image (plugin/camera_recorder.h) as a PNG, written whole or not at all.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <memory>
#include <optional>

#include "aero/scenario_loader.h"
#include "plugin/camera_io.h"
#include "plugin/camera_recorder.h"
#include "plugin/camera_setup.h"
#include "plugin/scenario_runner.h"
#include "tools/cli_validators.h"
#include "tools/atomic_file.h"
#include "tools/commands.h"
#include "tools/interrupt.h"

namespace tools {

Command add_render_command(CLI::App& app) {
  auto* sub = app.add_subcommand("render", "fly a scenario on the bullet engine to T and write an aircraft's camera view");
  struct Options {
    std::string scenario, out, aircraft;
    double time_s = 0.0;
  };
  auto o = std::make_shared<Options>();
  sub->add_option("scenario", o->scenario, "scenario file (worlds/*.yaml) with a camera: on an aircraft")->required();
  sub->add_option("--time", o->time_s, "simulated time of the frame [s] (0: the initial state)")
      ->required()
      ->check(kNonNegativeNumber);
  sub->add_option("--out", o->out, "PNG of the camera's image (written whole or not at all)")->required();
  sub->add_option("--aircraft", o->aircraft, "the aircraft whose camera renders (default: the first with a camera)");
  return [o](std::ostream& out) {
    const aero::Scenario sc = aero::load_scenario(o->scenario);
    std::vector<std::string> inputs = {o->scenario};
    for (const auto& a : sc.aircraft) inputs.push_back(a.resolved_file);
    for (const std::string& input : inputs) {
      std::error_code ec;
      if (std::filesystem::equivalent(input, o->out, ec)) {
        throw std::runtime_error("refusing to overwrite the input '" + input + "' with an output");
      }
    }
    const std::size_t idx = plugin::camera_aircraft_index(sc, o->aircraft);
    const plugin::CameraRecorder camera(sc, idx);
    plugin::RunOverrides ov;
    ov.engine = aero::EngineKind::Bullet;
    // The flight ends at the first step >= T: at least one step of the file's dt.
    if (o->time_s > 0.0) ov.duration_s = std::max(o->time_s, sc.simulation.dt_s);
    plugin::PreparedRun run = plugin::prepare_run(sc, ov);
    std::vector<aero::RigidBodyState> states;
    for (const auto& b : run.bodies) states.push_back(b.initial);
    double t_frame = 0.0;
    if (o->time_s > 0.0) {
      run.on_step = [&](double t, const std::vector<aero::RigidBodyState>& s) {
        states = s;
        t_frame = t;
      };
      run.stop_requested = [] { return interrupt_requested(); };  // Ctrl-C / SIGTERM end the flight
      const std::vector<control::FlightLog> logs = plugin::run_prepared(run);
      throw_if_interrupted("the flight to the frame was stopped at t = " + std::to_string(t_frame) +
                           " s; nothing was written");
      for (const auto& log : logs) {
        if (!log.status.ok) {
          throw std::runtime_error("run stopped at t = " + std::to_string(log.status.t_s) + " s before the frame at " +
                                   std::to_string(o->time_s) + " s: " + log.status.reason);
        }
      }
    }
    const auto frame_index = static_cast<std::uint64_t>(std::llround(t_frame * camera.rate_hz()));
    const cv::Mat image = camera.render(states, frame_index);
    write_file_atomically(o->out, plugin::encode_png(image));
    out << sc.aircraft[idx].name << " camera at t = " << t_frame << " s (" << image.cols << " x " << image.rows
        << ") -> " << o->out << "\n";
  };
}

}  // namespace tools
