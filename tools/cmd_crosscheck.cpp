#include <iomanip>
#include <iostream>
#include <memory>
#include <sstream>

#include "aero/scenario_loader.h"
#include "tools/atomic_file.h"
#include "tools/commands.h"
#include "tools/crosscheck.h"
#include "tools/crosscheck_report.h"

namespace tools {

Command add_crosscheck_command(CLI::App& app) {
  auto* sub = app.add_subcommand("crosscheck", "Bullet (and the linear model) against the native reference");
  struct Options {
    std::string scenario, dt_list = "1/60,1/120,1/240,1/1000", plot, out;
    bool json = false, linear = true;
  };
  auto o = std::make_shared<Options>();
  sub->add_option("scenario", o->scenario, "scenario file")->required();
  sub->add_option("--dt-list", o->dt_list, "step sizes, e.g. 1/60,1/120,1/240,1/1000");
  sub->add_flag("--json", o->json, "print JSON");
  sub->add_flag("!--no-linear", o->linear, "skip the linear engine");
  sub->add_option("--plot", o->plot, "PNG of the largest error against the step (log-log)");
  sub->add_option("--out", o->out, "write the report (the JSON with --json) to this file, whole, not to stdout");
  return [o](std::ostream& out) {
    const aero::Scenario sc = aero::load_scenario(o->scenario);
    std::vector<std::string> outputs;
    for (const std::string* f : {&o->out, &o->plot})
      if (!f->empty()) outputs.push_back(*f);
    if (!outputs.empty()) {
      std::vector<std::string> inputs = {o->scenario};
      for (const auto& a : sc.aircraft) inputs.push_back(a.resolved_file);
      check_outputs_spare_inputs(outputs, inputs);
    }
    const CrosscheckResult r = crosscheck(sc, parse_dt_list(o->dt_list), o->linear);
    if (const size_t n = sc.aircraft.size() + sc.rigid_bodies.size(); n > 1) {
      std::cerr << "note: the cross-check flies the scenario's first body only, '" << r.body << "' (of " << n
                << ")\n";
    }
    std::ostringstream report;
    if (o->json) {
      report << crosscheck_json(r).dump(2) << "\n";
    } else {
      print_crosscheck(report, r);
    }
    if (o->out.empty()) {
      out << report.str();
    } else {
      write_file_atomically(o->out, report.str());
    }
    if (!o->plot.empty()) plot_crosscheck(r, sc.name, o->plot);
  };
}

}  // namespace tools
