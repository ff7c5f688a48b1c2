// `aerobullet vision-sweep SCENARIO.yaml --rates 30,15,10,5 --latencies 0,0.05,0.1,0.2,0.3 --out sweep.csv`:
// the scenario's vision-fed aircraft flown once per camera rate and latency and
// judged against its truth-fed twin (tools/vision_sweep.h). The CSV is written
// whole or not at all; the Markdown table goes to stdout.
#include <algorithm>
#include <iostream>
#include <memory>
#include <optional>
#include <thread>

#include "aero/scenario_loader.h"
#include "tools/cli_validators.h"
#include "tools/atomic_file.h"
#include "tools/commands.h"
#include "tools/interrupt.h"
#include "tools/vision_sweep.h"

namespace tools {

Command add_vision_sweep_command(CLI::App& app) {
  auto* sub = app.add_subcommand(
      "vision-sweep", "camera degradation sweep: a vision-fed scenario flown at each camera rate x latency, each run "
                      "against its truth-fed twin");
  sub->footer(
      "SCENARIO needs an aircraft with 'vision:' (e.g. worlds/f4c_vision_attitude_hold.yaml). Every camera gets each "
      "case's rate_hz and latency_s; the twin is SCENARIO with 'vision:' removed (same gusts, truth-fed). Columns "
      "(degrees): est = estimate vs truth at capture, seen = what the controllers got vs truth now, twin = flown "
      "angle vs the twin's; stable = ended ok and the late body rates (last quarter) within --stable-rate-deg-s of "
      "the twin's. Example:\n"
      "  aerobullet vision-sweep worlds/f4c_vision_attitude_hold.yaml --rates 30,15,10,5 \\\n"
      "    --latencies 0,0.05,0.1,0.2,0.3 --out sweep.csv");
  struct Options {
    std::string scenario, rates = "30,15,10,5", latencies = "0,0.05,0.1,0.2,0.3", out;
    std::optional<double> duration;
    double stable_rate_deg_s = 3.0;
    unsigned jobs = 1;
  };
  auto o = std::make_shared<Options>();
  sub->add_option("scenario", o->scenario, "scenario with a vision-fed aircraft")->required();
  sub->add_option("--rates", o->rates, "camera rates [Hz], comma-separated, each > 0 (default 30,15,10,5)");
  sub->add_option("--latencies", o->latencies,
                  "camera latencies [s], comma-separated, each >= 0 (default 0,0.05,0.1,0.2,0.3)");
  sub->add_option("--out", o->out, "CSV, one row per case (written whole or not at all)")->required();
  sub->add_option("--duration", o->duration, "simulated time per run [s] (default: the scenario's)")
      ->check(kPositiveNumber);
  sub->add_option("--stable-rate-deg-s", o->stable_rate_deg_s,
                  "largest late |w_B - w_B,twin| still called stable [deg/s] (default 3)")
      ->check(kPositiveNumber);
  sub->add_option("--jobs", o->jobs, "parallel flights (default 1: rendering is the cost)")->check(kPositiveNumber);
  return [o](std::ostream& out) {
    const std::vector<double> rates = parse_sweep_list(o->rates, "--rates", false);
    const std::vector<double> latencies = parse_sweep_list(o->latencies, "--latencies", true);
    const aero::Scenario sc = aero::load_scenario(o->scenario);
    vision_aircraft_index(sc);  // throws when no aircraft is vision-fed
    std::vector<std::string> inputs = {o->scenario};
    for (const auto& a : sc.aircraft) inputs.push_back(a.resolved_file);
    check_outputs_spare_inputs({o->out}, inputs);
    std::vector<SweepCase> cases;
    for (double r : rates) {
      for (double l : latencies) cases.push_back({r, l});
    }
    plugin::RunOverrides ov;
    ov.duration_s = o->duration;
    const auto progress = [](std::size_t done, std::size_t total) {
      std::cerr << "\r  vision-sweep: " << done << " / " << total << " flights" << (done == total ? "\n" : "")
                << std::flush;
    };
    const std::vector<SweepRow> rows = run_vision_sweep(sc, cases, ov, o->stable_rate_deg_s * M_PI / 180.0, o->jobs,
                                                        progress, [] { return interrupt_requested(); });
    if (interrupt_requested()) {
      std::cerr << "\n";
      throw_if_interrupted("vision sweep stopped; no CSV written");
    }
    write_file_atomically(o->out, sweep_csv(rows));
    out << "vision sweep of " << sc.name << ": " << rates.size() << " rates x " << latencies.size()
        << " latencies -> " << o->out << "\n\n"
        << sweep_markdown(rows);
    for (const SweepRow& r : rows) {
      if (r.status != "ok") out << "  " << r.camera.rate_hz << " Hz, " << r.camera.latency_s << " s: " << r.status << "\n";
    }
  };
}

}  // namespace tools
