#include <cmath>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <sstream>

#include "aero/scenario_loader.h"
#include "plugin/camera_io.h"
#include "plugin/camera_recorder.h"
#include "plugin/camera_setup.h"
#include "plugin/scenario_runner.h"
#include "tools/cli_validators.h"
#include "tools/atomic_file.h"
#include "tools/commands.h"
#include "tools/flight_csv.h"
#include "tools/interrupt.h"
#include "tools/plot.h"
#include "tools/staged_file.h"

namespace tools {
namespace {

// RUN.csv for one body; RUN.<name>.csv for each of several.
std::string path_for(const std::string& out, const std::string& name, size_t n_bodies, const char* option) {
  if (n_bodies == 1) return out;
  const std::filesystem::path p(out);
  std::error_code ec;
  const auto st = std::filesystem::status(p, ec);
  if (std::filesystem::exists(st) && !std::filesystem::is_regular_file(st)) {  // --out /dev/null: no /dev/null.<body>
    throw std::runtime_error(std::string(option) + " '" + out + "' is not a regular file, and " +
                             std::to_string(n_bodies) + " bodies are written to NAME.<body>.EXT beside it: give a file path");
  }
  return (p.parent_path() / (p.stem().string() + "." + name + p.extension().string())).string();
}

}  // namespace

Command add_simulate_command(CLI::App& app) {
  auto* sub = app.add_subcommand("simulate", "run a scenario on the bullet, native or linear engine");
  struct Options {
    std::string scenario, engine, out, plot, integrator, video, video_aircraft;
    std::optional<double> dt, duration;
    std::optional<int> substeps;
  };
  auto o = std::make_shared<Options>();
  sub->add_option("scenario", o->scenario, "scenario file (worlds/*.yaml)")->required();
  sub->add_option("--engine", o->engine, "bullet | native | linear (default: the scenario's)")
      ->check(CLI::IsMember({"bullet", "native", "linear"}));
  sub->add_option("--integrator", o->integrator, "native engine: rk4 | dormand_prince | abm")
      ->check(CLI::IsMember({"rk4", "dormand_prince", "abm"}));
  sub->add_option("--dt", o->dt, "step [s] (logging and control; Bullet steps dt / substeps)")
      ->check(kPositiveNumber);
  sub->add_option("--substeps", o->substeps, "Bullet substeps per step (1 .. 10^6, as the file's)")
      ->check(kPositiveNumber & CLI::Range(1, 1000000));
  sub->add_option("--duration", o->duration, "simulated time [s]")->check(kPositiveNumber);
  sub->add_option("--out", o->out, "CSV of the run (written whole or not at all)")->required();
  sub->add_option("--plot", o->plot, "PNG of the main responses");
  sub->add_option("--video", o->video, "AVI (MJPG) of every camera frame, at the camera's rate (engine bullet)");
  sub->add_option("--video-aircraft", o->video_aircraft, "the aircraft whose camera --video records (default: the "
                                                         "first with a camera)");
  return [o](std::ostream& out) {
    const aero::Scenario sc = aero::load_scenario(o->scenario);
    // Outputs never replace an input, nor each other.
    std::vector<std::string> outputs = {o->out};
    if (!o->plot.empty()) outputs.push_back(o->plot);
    if (!o->video.empty()) outputs.push_back(o->video);
    std::vector<std::string> inputs = {o->scenario};
    for (const auto& a : sc.aircraft) inputs.push_back(a.resolved_file);
    check_outputs_spare_inputs(outputs, inputs);  // also: every output's folder exists
    const size_t n_bodies = sc.aircraft.size() + sc.rigid_bodies.size();
    path_for(o->out, "", n_bodies, "--out");  // several bodies need file paths: checked before the run
    if (!o->plot.empty()) path_for(o->plot, "", n_bodies, "--plot");
    if (o->video.empty() && !o->video_aircraft.empty()) throw std::runtime_error("--video-aircraft needs --video");
    plugin::RunOverrides ov;
    if (!o->engine.empty()) ov.engine = aero::engine_kind_from(o->engine);
    if (o->integrator == "rk4") ov.integrator = aero::IntegratorKind::Rk4;
    if (o->integrator == "dormand_prince") ov.integrator = aero::IntegratorKind::DormandPrince;
    if (o->integrator == "abm") ov.integrator = aero::IntegratorKind::AdamsBashforthMoulton;
    ov.dt_s = o->dt;
    ov.duration_s = o->duration;
    ov.substeps = o->substeps;
    // An option of another engine would be ignored without a word: refused.
    const aero::EngineKind engine = ov.engine.value_or(sc.simulation.engine);
    if (!o->integrator.empty() && engine != aero::EngineKind::Native) {
      throw std::runtime_error("--integrator chooses the native engine's integrator; the " +
                               std::string(aero::to_string(engine)) +
                               " engine has its own (give --engine native, or drop --integrator)");
    }
    if (o->substeps && engine != aero::EngineKind::Bullet) {
      throw std::runtime_error("--substeps sets Bullet's substeps; the " + std::string(aero::to_string(engine)) +
                               " engine steps at dt (give --engine bullet, or a smaller --dt)");
    }
    plugin::PreparedRun run = plugin::prepare_run(sc, ov);
    throw_if_interrupted("before the run started; nothing was written");
    run.stop_requested = [] { return interrupt_requested(); };
    const double T = run.settings.duration_s;
    if (run.settings.steps >= 100000) {
      run.progress = [T](double t) { std::cerr << "\r  simulated " << t << " of " << T << " s" << std::flush; };
    }
    std::unique_ptr<StagedFile> staged_video;  // declared first: removed after the writer closed it
    std::unique_ptr<plugin::VideoFile> video;
    std::unique_ptr<plugin::CameraRecorder> camera;
    if (!o->video.empty()) {
      if (run.settings.engine != aero::EngineKind::Bullet) {
        throw std::runtime_error("--video renders the Bullet world: run on the bullet engine");
      }
      const std::size_t idx = plugin::camera_aircraft_index(sc, o->video_aircraft);
      const aero::CameraSpec& cam = sc.aircraft[idx].camera;
      staged_video = std::make_unique<StagedFile>(o->video, ".avi");
      video = std::make_unique<plugin::VideoFile>(staged_video->staging_path(), cam.rate_hz,
                                                  cv::Size(cam.width_px, cam.height_px));
      camera = std::make_unique<plugin::CameraRecorder>(
          sc, idx, [v = video.get()](std::uint64_t, double, const cv::Mat& frame) { v->write(frame); });
      run.on_step = [c = camera.get()](double t, const std::vector<aero::RigidBodyState>& s) { c->observe(t, s); };
    }
    const std::vector<control::FlightLog> logs = plugin::run_prepared(run);
    if (run.progress) std::cerr << "\n";
    if (video) {
      video->finish();
      staged_video->commit();
      out << sc.aircraft[plugin::camera_aircraft_index(sc, o->video_aircraft)].name << " camera: " << video->frames()
          << " frames at " << camera->rate_hz() << " Hz -> " << o->video << "\n";
    }
    // An interrupted run writes its log up to the stop, whole (as a run stopped
    // by a guard does), but no plot: the previous PNG, if any, stays.
    const bool interrupted = interrupt_requested();
    std::string written;
    for (const auto& log : logs) {
      const std::string path = path_for(o->out, log.name, logs.size(), "--out");
      check_outputs_spare_inputs({path}, inputs);  // RUN.<body>.csv of several bodies, too
      write_flight_csv_file(log, path);
      written += (written.empty() ? "" : ", ") + path;
      out << log.name << ": " << log.samples.size() << " samples on the " << log.engine << " engine -> " << path
          << "\n";
      for (const std::string& w : log.warnings) out << "warning: " << log.name << ": " << w << "\n";
      if (!o->plot.empty() && !interrupted) {
        plot_flight({{log.name + " (" + log.engine + ")", &log}}, sc.name + ": " + log.name,
                    path_for(o->plot, log.name, logs.size(), "--plot"));
      }
    }
    if (interrupted) {
      const double t_stop = logs.empty() ? 0.0 : logs.front().status.t_s;
      std::ostringstream why;
      why << "run stopped at t = " << t_stop << " s of " << T << " s; the log up to that moment was written to "
          << written << (o->plot.empty() ? "" : " (no plot)");
      throw Interrupted(interrupt_signal(), why.str());
    }
    for (const auto& log : logs) {
      if (!log.status.ok) {
        throw std::runtime_error("run stopped at t = " + std::to_string(log.status.t_s) + " s: " + log.status.reason +
                                 " (the log up to that moment was written)");
      }
    }
  };
}

}  // namespace tools
