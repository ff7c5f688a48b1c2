#include <filesystem>
#include <iomanip>
#include <iostream>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "aero/scenario_loader.h"
#include "plugin/scenario_runner.h"
#include "tools/atomic_file.h"
#include "tools/commands.h"
#include "tools/crosscheck.h"
#include "tools/crosscheck_report.h"
#include "tools/flight_csv.h"
#include "tools/interruptible_run.h"
#include "tools/plot.h"

#ifndef AEROBULLET_SOURCE_DIR
#define AEROBULLET_SOURCE_DIR "."
#endif

namespace tools {
namespace {
// The flights and the cross-check all run before the first file is written.
constexpr const char* kStopped = "demo stopped; nothing written";
}  // namespace

Command add_demo_command(CLI::App& app) {
  auto* sub = app.add_subcommand("demo", "the main demo: an F-4C elevator pulse and recovery on Bullet and the "
                                         "native engine, plots, and the cross-check");
  struct Options {
    std::string scenario = AEROBULLET_SOURCE_DIR "/worlds/f4c_step_and_recovery.yaml";
    std::string out_dir = "demo-output";
    std::string dt_list = "1/60,1/120,1/240,1/1000";
    std::string sas_scenario = AEROBULLET_SOURCE_DIR "/worlds/f4c_pitch_sas.yaml";
  };
  auto o = std::make_shared<Options>();
  sub->add_option("--scenario", o->scenario, "scenario file");
  sub->add_option("--out", o->out_dir, "output folder (created)");
  sub->add_option("--dt-list", o->dt_list, "cross-check step sizes");
  sub->add_option("--sas-scenario", o->sas_scenario, "closed-loop scenario flown with and without its controllers");
  return [o](std::ostream& out) {
    // Everything that can be refused is refused, and everything is computed,
    // before the first file is written: a bad option or an infeasible SAS
    // trim used to leave the first CSVs and plots behind.
    const aero::Scenario sc = aero::load_scenario(o->scenario);
    const aero::Scenario closed = aero::load_scenario(o->sas_scenario);
    const std::vector<double> dts = parse_dt_list(o->dt_list);
    bool any_controller = false;
    for (const auto& a : closed.aircraft) any_controller = any_controller || !a.controllers.empty();
    if (!any_controller) {
      throw std::runtime_error("--sas-scenario '" + o->sas_scenario +
                               "' has no controllers: its open- and closed-loop flights would be the same");
    }
    if (const size_t n = sc.aircraft.size() + sc.rigid_bodies.size(); n > 1) {
      std::cerr << "note: the cross-check flies the scenario's first body only (of " << n << ")\n";
    }
    const std::filesystem::path dir(o->out_dir);
    std::error_code ec;
    if (o->out_dir.empty()) throw std::runtime_error("--out is empty: give an output folder");
    if (std::filesystem::exists(dir, ec) && !std::filesystem::is_directory(dir, ec)) {
      throw std::runtime_error("--out '" + o->out_dir + "' is a file, not a folder");
    }
    std::filesystem::create_directories(dir);
    {  // the outputs have fixed names in the folder: none may be an input
      std::vector<std::string> inputs = {o->scenario, o->sas_scenario};
      for (const auto* s : {&sc, &closed}) {
        for (const auto& a : s->aircraft) inputs.push_back(a.resolved_file);
      }
      std::vector<std::string> outputs;
      std::vector<std::string> bodies;
      for (const auto& a : sc.aircraft) bodies.push_back(a.name);
      for (const auto& r : sc.rigid_bodies) bodies.push_back(r.name);
      for (const std::string& b : bodies) {
        for (const char* e : {"_bullet.csv", "_native.csv"}) outputs.push_back((dir / (b + e)).string());
      }
      for (const char* f : {"responses.png", "crosscheck.json", "crosscheck.png", "sas.png"}) {
        outputs.push_back((dir / f).string());
      }
      for (const char* e : {"_open_loop.csv", "_closed_loop.csv"}) {
        outputs.push_back((dir / (closed.name + e)).string());
      }
      check_outputs_spare_inputs(outputs, inputs);
    }
    // Both engines with the chain stepped at Bullet's substep, so they see the same inputs.
    plugin::RunOverrides common;
    common.dt_s = sc.simulation.dt_s / sc.simulation.substeps;
    common.substeps = 1;
    aero::Scenario one = sc;
    one.output.log_every = sc.output.log_every * sc.simulation.substeps;
    std::vector<control::FlightLog> logs;
    for (const auto engine : {aero::EngineKind::Bullet, aero::EngineKind::Native}) {
      plugin::RunOverrides ov = common;
      ov.engine = engine;
      ov.integrator = aero::IntegratorKind::Rk4;
      logs.push_back(run_scenario_interruptible(one, ov, kStopped).front());
    }
    const CrosscheckResult r = crosscheck(sc, dts, true);
    // The thesis's figure 18: the same pulse with and without the pitch-attitude SAS, in Bullet.
    aero::Scenario open = closed;
    for (auto& a : open.aircraft) a.controllers.clear();
    std::vector<control::FlightLog> sas_logs;
    for (const aero::Scenario* s : {static_cast<const aero::Scenario*>(&open), &closed}) {
      sas_logs.push_back(run_scenario_interruptible(*s, {}, kStopped).front());
    }

    for (const control::FlightLog& log : logs) {
      const std::string csv = (dir / (log.name + "_" + log.engine + ".csv")).string();
      write_file_atomically(csv, flight_csv(log));
      out << log.engine << ": " << log.samples.size() << " samples"
          << (log.status.ok ? "" : " (stopped: " + log.status.reason + ")") << " -> " << csv << "\n";
    }
    const std::string png = (dir / "responses.png").string();
    plot_flight({{"bullet (dt " + std::to_string(*common.dt_s) + " s)", &logs[0]}, {"native RK4", &logs[1]}},
                sc.name + ": Bullet and the native engine", png);
    out << "plot -> " << png << "\n\n";
    print_crosscheck(out, r);
    const std::string json = (dir / "crosscheck.json").string();
    write_file_atomically(json, crosscheck_json(r).dump(2) + "\n");
    plot_crosscheck(r, sc.name, (dir / "crosscheck.png").string());
    out << "\ncross-check -> " << json << ", " << (dir / "crosscheck.png").string() << "\n";
    for (size_t k = 0; k < sas_logs.size(); ++k) {
      const std::string csv = (dir / (closed.name + (k == 0 ? "_open_loop" : "_closed_loop") + ".csv")).string();
      write_file_atomically(csv, flight_csv(sas_logs[k]));
    }
    const std::string sas_png = (dir / "sas.png").string();
    plot_flight({{"open loop", &sas_logs[0]}, {"pitch-attitude SAS", &sas_logs[1]}},
                closed.name + ": with and without the SAS (thesis fig. 18)", sas_png);
    out << "\nSAS (" << closed.name << "): open and closed loop in Bullet -> " << sas_png << "\n";
  };
}

}  // namespace tools
