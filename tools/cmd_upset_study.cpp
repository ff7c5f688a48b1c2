// `aerobullet upset-study SCENARIO.yaml --controllers NAME=FILE.yaml,...`: the
// scenario's single trimmed aircraft released from a grid of upsets and flown
// by each candidate controller set; which cases recover (tools/upset_study.h).
#include <cmath>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <memory>
#include <optional>
#include <set>
#include <sstream>
#include <stdexcept>
#include <thread>

#include <nlohmann/json.hpp>

#include "aero/scenario_loader.h"
#include "tools/cli_validators.h"
#include "tools/atomic_file.h"
#include "tools/interrupt.h"
#include "tools/text_split.h"
#include "tools/commands.h"
#include "tools/plot.h"
#include "tools/upset_study.h"

namespace tools {
namespace {

constexpr double kDeg = M_PI / 180.0;


bool valid_name(const std::string& n) {
  if (n.empty()) return false;
  for (char c : n) {
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-' || c == '.')) return false;
  }
  return true;
}

/// NAME=FILE (the controllers of FILE's single aircraft) or NAME (the scenario's own).
std::vector<Candidate> parse_candidates(const std::string& text, const aero::Scenario& base,
                                        std::vector<std::string>& inputs) {
  if (text.empty()) return {{"scenario", base.aircraft.at(0).controllers}};
  std::vector<Candidate> out;
  std::set<std::string> names;
  for (const std::string& item : split(text, ',')) {
    const std::size_t eq = item.find('=');
    const std::string name = item.substr(0, eq);
    if (!valid_name(name)) {
      throw std::invalid_argument("--controllers: expected NAME=FILE.yaml or NAME ([A-Za-z0-9_.-]+), got '" + item +
                                  "'");
    }
    if (!names.insert(name).second) throw std::invalid_argument("--controllers: name '" + name + "' given twice");
    if (eq == std::string::npos) {
      out.push_back({name, base.aircraft.at(0).controllers});
      continue;
    }
    const std::string file = item.substr(eq + 1);
    if (file.empty()) throw std::invalid_argument("--controllers: no file after '" + name + "='");
    const aero::Scenario s = aero::load_scenario(file);
    if (s.aircraft.size() != 1) {
      throw std::invalid_argument("--controllers: '" + file + "' must hold exactly one aircraft (it has " +
                                  std::to_string(s.aircraft.size()) + ")");
    }
    inputs.push_back(file);
    out.push_back({name, s.aircraft[0].controllers});
  }
  return out;
}

nlohmann::json number_or_null(double x) { return std::isfinite(x) ? nlohmann::json(x) : nlohmann::json(nullptr); }

std::string fixed(double x, int digits) {
  if (!std::isfinite(x)) return "-";
  std::ostringstream s;
  s << std::fixed << std::setprecision(digits) << x;
  return s.str();
}

}  // namespace

Command add_upset_study_command(CLI::App& app) {
  auto* sub = app.add_subcommand(
      "upset-study",
      "upset-recovery map: the scenario's one trimmed aircraft released from a grid of upsets "
      "(initial.perturbation) and flown by each candidate controller set");
  sub->footer(
      "SCENARIO gives the aircraft, its trim, actuators and the simulation (engine, duration, dt); its "
      "perturbation is replaced per case. Each --controllers entry NAME=FILE.yaml flies with the controllers of "
      "FILE's single aircraft (only its controllers are taken); a bare NAME flies with SCENARIO's own. Example:\n"
      "  aerobullet upset-study worlds/f4c_upset_study.yaml \\\n"
      "    --controllers lqr=worlds/f4c_lqr_upset.yaml,localization=worlds/f4c_localization_upset.yaml\n"
      "A case is recovered when the run ends ok, |phi - phi_trim|, |theta - theta_trim| <= --angle-tol-deg and "
      "|p|, |q|, |r| (minus the trim's) <= --rate-tol-deg-s from some t_settle <= --t-settle-max to the end, "
      "max alpha <= --alpha-max-deg and max |n_z| <= --n-max (n_z from the logged motion).");
  struct Options {
    std::string scenario, controllers, grid, plot, engine;
    bool json = false;
    double t_settle_max_s = 20.0, angle_tol_deg = 2.0, rate_tol_deg_s = 0.5, n_max = 7.0;
    std::optional<double> alpha_max_deg, duration, dt;
    unsigned jobs = std::max(1u, std::thread::hardware_concurrency());
  };
  auto o = std::make_shared<Options>();
  sub->add_option("scenario", o->scenario, "scenario with one aircraft starting from a trim")->required();
  sub->add_option("--controllers", o->controllers,
                  "NAME=FILE.yaml,... candidates (FILE's aircraft's controllers) or NAME (SCENARIO's own); "
                  "default: one candidate 'scenario' with SCENARIO's own");
  sub->add_option("--grid", o->grid,
                  "FIELD=START:STOP:STEP,... over phi_deg, theta_deg, psi_deg, p_deg_s, q_deg_s, r_deg_s; "
                  "default phi_deg=0:90:15,theta_deg=-30:30:15 (others 0)");
  sub->add_option("--t-settle-max", o->t_settle_max_s, "latest settling time counted as recovered [s]")
      ->check(kPositiveNumber);
  sub->add_option("--angle-tol-deg", o->angle_tol_deg, "phi, theta tolerance around the trim [deg]")
      ->check(kPositiveNumber);
  sub->add_option("--rate-tol-deg-s", o->rate_tol_deg_s, "p, q, r tolerance around the trim [deg/s]")
      ->check(kPositiveNumber);
  sub->add_option("--alpha-max-deg", o->alpha_max_deg,
                  "alpha limit [deg]; default: the aircraft's coefficient-model alpha_max, else 20.05 deg (0.35 rad)");
  sub->add_option("--n-max", o->n_max, "load-factor limit |n_z| [g]")->check(kPositiveNumber);
  sub->add_option("--engine", o->engine, "bullet | native | linear (default: the scenario's)")
      ->check(CLI::IsMember({"bullet", "native", "linear"}));
  sub->add_option("--duration", o->duration, "simulated time per case [s] (default: the scenario's)")
      ->check(kPositiveNumber);
  sub->add_option("--dt", o->dt, "step [s] (default: the scenario's)")->check(kPositiveNumber);
  sub->add_option("--jobs", o->jobs, "parallel flights (default: the number of cores)")->check(kPositiveNumber);
  sub->add_flag("--json", o->json, "JSON instead of the table");
  sub->add_option("--plot", o->plot, "PNG map phi0 vs theta0, one panel per candidate (gnuplot)");
  return [o](std::ostream& out) {
    const std::vector<GridAxis> axes = parse_upset_grid(o->grid);
    if (o->alpha_max_deg && !std::isfinite(*o->alpha_max_deg)) {
      throw std::invalid_argument("--alpha-max-deg must be finite");
    }
    const aero::Scenario base = aero::load_scenario(o->scenario);
    upset_scenario(base, {}, {});  // checks: one aircraft from a trim
    std::vector<std::string> inputs = {o->scenario, base.aircraft[0].resolved_file};
    const std::vector<Candidate> candidates = parse_candidates(o->controllers, base, inputs);
    if (!o->plot.empty()) check_outputs_spare_inputs({o->plot}, inputs);
    RecoveryCriteria c;
    c.t_settle_max_s = o->t_settle_max_s;
    c.angle_tol_rad = o->angle_tol_deg * kDeg;
    c.rate_tol_rad_s = o->rate_tol_deg_s * kDeg;
    c.n_max = o->n_max;
    const auto& coeff = base.aircraft[0].aircraft.coefficients;
    c.alpha_max_rad = o->alpha_max_deg ? *o->alpha_max_deg * kDeg : coeff ? coeff->alpha_max_rad : 0.35;
    plugin::RunOverrides ov;
    if (!o->engine.empty()) ov.engine = aero::engine_kind_from(o->engine);
    ov.duration_s = o->duration;
    ov.dt_s = o->dt;

    const std::vector<aero::AircraftInitial::Perturbation> cases = grid_cases(axes);
    const auto progress = [](std::size_t done, std::size_t total) {
      std::cerr << "\r  upset-study: " << done << " / " << total << " flights" << (done == total ? "\n" : "")
                << std::flush;
    };
    const auto results = run_upset_study(base, cases, candidates, ov, c, o->jobs, progress);
    if (interrupt_requested()) {
      std::cerr << "\n";  // end the progress line
      throw_if_interrupted("upset study stopped; no table, JSON or plot written");
    }

    // A configuration error (e.g. a controller's sample period that is no
    // whole multiple of --dt) fails every flight alike: that is no study.
    for (std::size_t j = 0; j < candidates.size() && !results.empty(); ++j) {
      const std::string& first = results.front()[j].status;
      bool all_same_error = first.rfind("error: ", 0) == 0;
      for (const auto& row : results) all_same_error = all_same_error && row[j].status == first;
      if (all_same_error) {
        throw std::runtime_error("upset study: every flight of candidate '" + candidates[j].name +
                                 "' failed the same way (" + first + "); no table, JSON or plot written");
      }
    }
    std::vector<std::size_t> recovered(candidates.size(), 0);
    for (const auto& row : results) {
      for (std::size_t j = 0; j < row.size(); ++j) recovered[j] += row[j].recovered ? 1 : 0;
    }
    const auto fraction = [&](std::size_t j) {
      return cases.empty() ? 0.0 : static_cast<double>(recovered[j]) / static_cast<double>(cases.size());
    };

    if (!o->plot.empty()) {
      std::vector<RecoveryMapPanel> panels;
      for (std::size_t j = 0; j < candidates.size(); ++j) {
        RecoveryMapPanel p;
        p.title = candidates[j].name + ": " + fixed(100.0 * fraction(j), 0) + " % recovered";
        for (std::size_t i = 0; i < cases.size(); ++i) {
          p.phi0_deg.push_back(cases[i].phi_rad / kDeg);
          p.theta0_deg.push_back(cases[i].theta_rad / kDeg);
          p.recovered.push_back(results[i][j].recovered);
        }
        panels.push_back(std::move(p));
      }
      plot_recovery_map(panels, base.name + ": upset recovery (t_settle <= " + fixed(c.t_settle_max_s, 1) + " s)",
                        o->plot);
    }

    if (o->json) {
      nlohmann::json jc = nlohmann::json::array();
      for (std::size_t i = 0; i < cases.size(); ++i) {
        const auto& p = cases[i];
        nlohmann::json r = nlohmann::json::object();
        for (std::size_t j = 0; j < candidates.size(); ++j) {
          const CaseResult& x = results[i][j];
          r[candidates[j].name] = {{"recovered", x.recovered},
                                   {"t_settle_s", number_or_null(x.t_settle_s)},
                                   {"max_alpha_rad", number_or_null(x.max_alpha_rad)},
                                   {"max_abs_n_z", number_or_null(x.max_abs_n_z)},
                                   {"status", x.status}};
        }
        jc.push_back({{"phi0_rad", p.phi_rad},
                      {"theta0_rad", p.theta_rad},
                      {"psi0_rad", p.psi_rad},
                      {"p0_rad_s", p.w_B_rad_s.x()},
                      {"q0_rad_s", p.w_B_rad_s.y()},
                      {"r0_rad_s", p.w_B_rad_s.z()},
                      {"results", r}});
      }
      nlohmann::json summary = nlohmann::json::object();
      for (std::size_t j = 0; j < candidates.size(); ++j) {
        summary[candidates[j].name] = {{"recovered_fraction", fraction(j)},
                                       {"recovered", recovered[j]},
                                       {"cases", cases.size()}};
      }
      const nlohmann::json criteria = {{"t_settle_max_s", c.t_settle_max_s},
                                       {"angle_tol_rad", c.angle_tol_rad},
                                       {"rate_tol_rad_s", c.rate_tol_rad_s},
                                       {"alpha_max_rad", c.alpha_max_rad},
                                       {"n_max", c.n_max}};
      out << nlohmann::json{{"cases", jc}, {"summary", summary}, {"criteria", criteria}}.dump(2) << "\n";
      return;
    }

    out << "upset study of " << base.name << ": " << cases.size() << " cases x " << candidates.size()
        << " controller sets; recovered = settled within " << o->angle_tol_deg << " deg, " << o->rate_tol_deg_s
        << " deg/s by t = " << c.t_settle_max_s << " s, alpha <= " << fixed(c.alpha_max_rad / kDeg, 2)
        << " deg, |n_z| <= " << c.n_max << "\n\n";
    std::vector<const GridAxis*> shown;
    for (const GridAxis& a : axes) {
      if (a.values.size() > 1 || a.field == "phi_deg" || a.field == "theta_deg") shown.push_back(&a);
    }
    for (const GridAxis* a : shown) out << std::setw(10) << a->field;
    for (const Candidate& k : candidates) {
      out << "  | " << std::left << std::setw(38) << k.name.substr(0, 38) << std::right;
    }
    out << "\n" << std::string(10 * shown.size(), ' ');
    for (std::size_t j = 0; j < candidates.size(); ++j) out << "  | rec  t_settle_s  alpha_deg  max|n_z|  ";
    out << "\n";
    std::vector<std::string> notes;
    for (std::size_t i = 0; i < cases.size(); ++i) {
      const auto& p = cases[i];
      for (const GridAxis* a : shown) {
        const double v = a->field == "phi_deg"     ? p.phi_rad
                         : a->field == "theta_deg" ? p.theta_rad
                         : a->field == "psi_deg"   ? p.psi_rad
                         : a->field == "p_deg_s"   ? p.w_B_rad_s.x()
                         : a->field == "q_deg_s"   ? p.w_B_rad_s.y()
                                                   : p.w_B_rad_s.z();
        out << std::setw(10) << fixed(v / kDeg, 1);
      }
      for (std::size_t j = 0; j < candidates.size(); ++j) {
        const CaseResult& x = results[i][j];
        out << "  | " << (x.recovered ? "yes" : " no") << std::setw(12) << fixed(x.t_settle_s, 2) << std::setw(11)
            << fixed(x.max_alpha_rad / kDeg, 2) << std::setw(10) << fixed(x.max_abs_n_z, 2) << "  ";
        if (x.status != "ok") notes.push_back("case " + std::to_string(i + 1) + " " + candidates[j].name + ": " + x.status);
      }
      out << "\n";
    }
    for (const std::string& n : notes) out << "  " << n << "\n";
    out << "\nrecovered:\n";
    for (std::size_t j = 0; j < candidates.size(); ++j) {
      out << "  " << std::left << std::setw(16) << candidates[j].name << std::right << recovered[j] << " / "
          << cases.size() << " (" << fixed(100.0 * fraction(j), 1) << " %)\n";
    }
  };
}

}  // namespace tools
