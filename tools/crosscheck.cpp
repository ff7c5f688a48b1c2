#include "tools/crosscheck.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "aero/rotation.h"
#include "plugin/scenario_runner.h"
#include "tools/interruptible_run.h"

namespace tools {
namespace {

std::vector<double> quantities_of(const control::FlightSample& s) {
  const aero::EulerAngles e = aero::euler_from_quaternion(s.state.q_NB);
  return {s.state.v_B_m_s.x(), s.state.v_B_m_s.y(), s.state.v_B_m_s.z(), s.state.w_B_rad_s.x(),
          s.state.w_B_rad_s.y(), s.state.w_B_rad_s.z(), e.phi_rad, e.theta_rad, e.psi_rad,
          s.state.p_N_m.x(), s.state.p_N_m.y(), s.state.p_N_m.z(), s.air.V_m_s, s.air.alpha_rad,
          s.air.beta_rad};
}

bool is_angle(const std::string& q) { return q == "phi_rad" || q == "psi_rad"; }

}  // namespace

const std::vector<std::string>& crosscheck_quantities() {
  static const std::vector<std::string> q = {"u_m_s", "v_m_s", "w_m_s", "p_rad_s", "q_rad_s",
                                             "r_rad_s", "phi_rad", "theta_rad", "psi_rad", "north_m",
                                             "east_m", "down_m", "V_m_s", "alpha_rad", "beta_rad"};
  return q;
}

std::map<std::string, double> max_abs_error(const control::FlightLog& a, const control::FlightLog& ref) {
  const auto& names = crosscheck_quantities();
  std::vector<double> worst(names.size(), 0.0);
  const size_t n = std::min(a.samples.size(), ref.samples.size());
  for (size_t i = 0; i < n; ++i) {
    if (std::abs(a.samples[i].t_s - ref.samples[i].t_s) > 1e-9) {
      throw std::runtime_error("cross-check: sample times differ");
    }
    const std::vector<double> x = quantities_of(a.samples[i]), y = quantities_of(ref.samples[i]);
    for (size_t j = 0; j < names.size(); ++j) {
      double d = x[j] - y[j];
      if (is_angle(names[j])) d = std::remainder(d, 2 * M_PI);
      worst[j] = std::max(worst[j], std::abs(d));
    }
  }
  std::map<std::string, double> out;
  for (size_t j = 0; j < names.size(); ++j) out[names[j]] = worst[j];
  return out;
}

CrosscheckResult crosscheck(const aero::Scenario& scenario, const std::vector<double>& dts_in, bool include_linear) {
  if (scenario.aircraft.empty() && scenario.rigid_bodies.empty()) throw std::runtime_error("scenario has no body");
  std::vector<double> dts = dts_in;
  std::sort(dts.rbegin(), dts.rend());
  CrosscheckResult r;
  const bool aircraft = !scenario.aircraft.empty();
  r.body = aircraft ? scenario.aircraft.front().name : scenario.rigid_bodies.front().name;
  aero::Scenario one = scenario;  // the first body only
  if (aircraft) {
    one.aircraft.resize(1);
    one.rigid_bodies.clear();
  } else {
    one.rigid_bodies.resize(1);
  }
  one.output.log_every = 1;

  std::vector<std::string> engines = {"bullet"};
  if (include_linear && aircraft) engines.emplace_back("linear");
  for (double dt : dts) {
    plugin::RunOverrides ref_o;
    ref_o.engine = aero::EngineKind::Native;
    ref_o.integrator = aero::IntegratorKind::DormandPrince;
    ref_o.dt_s = dt;
    ref_o.substeps = 1;
    control::FlightLog ref = run_scenario_interruptible(one, ref_o, "cross-check stopped; nothing written").front();
    if (!ref.status.ok) throw std::runtime_error("reference run (native, dt " + std::to_string(dt) + " s) failed at t = " +
                                                 std::to_string(ref.status.t_s) + " s: " + ref.status.reason);
    for (const std::string& e : engines) {
      plugin::RunOverrides o;
      o.engine = e == "bullet" ? aero::EngineKind::Bullet : aero::EngineKind::Linear;
      o.dt_s = dt;
      o.substeps = 1;
      CrosscheckRun run{e, dt, {}, run_scenario_interruptible(one, o, "cross-check stopped; nothing written").front()};
      run.max_abs_error = max_abs_error(run.log, ref);
      r.runs.push_back(std::move(run));
    }
    r.references.push_back(std::move(ref));
  }
  for (const std::string& e : engines) {
    std::vector<const CrosscheckRun*> runs;
    for (const auto& run : r.runs) {
      if (run.engine == e) runs.push_back(&run);
    }
    for (size_t i = 0; i + 1 < runs.size(); ++i) {
      for (const auto& q : crosscheck_quantities()) {
        const double e1 = runs[i]->max_abs_error.at(q), e2 = runs[i + 1]->max_abs_error.at(q);
        const double order = (e1 > 0 && e2 > 0) ? std::log(e1 / e2) / std::log(runs[i]->dt_s / runs[i + 1]->dt_s)
                                                : std::nan("");
        r.observed_order[e][q].push_back(order);
      }
    }
  }
  return r;
}

nlohmann::json crosscheck_json(const CrosscheckResult& r) {
  nlohmann::json runs = nlohmann::json::array();
  for (const auto& run : r.runs) {
    runs.push_back({{"engine", run.engine},
                    {"dt_s", run.dt_s},
                    {"status", run.log.status.ok ? std::string("ok") : run.log.status.reason},
                    {"max_abs_error", run.max_abs_error}});
  }
  nlohmann::json order = nlohmann::json::object();
  for (const auto& [engine, per_q] : r.observed_order) {
    for (const auto& [q, values] : per_q) {
      nlohmann::json arr = nlohmann::json::array();
      for (double v : values) arr.push_back(std::isfinite(v) ? nlohmann::json(v) : nlohmann::json());
      order[engine][q] = arr;
    }
  }
  return {{"body", r.body},
          {"reference", {{"engine", "native"}, {"integrator", "dormand_prince"}, {"rtol", 1e-10}, {"atol", 1e-10},
                         {"note", "same dt and held inputs as each compared run"}}},
          {"runs", runs},
          {"observed_order", order}};
}

std::vector<double> parse_dt_list(const std::string& text) {
  std::vector<double> out;
  std::istringstream in(text);
  for (std::string item; std::getline(in, item, ',');) {
    double v = 0;
    try {
      const auto slash = item.find('/');
      size_t used = 0;
      if (slash == std::string::npos) {
        v = std::stod(item, &used);
        if (used != item.size()) throw std::invalid_argument("");
      } else {
        const double num = std::stod(item.substr(0, slash)), den = std::stod(item.substr(slash + 1), &used);
        if (used != item.size() - slash - 1) throw std::invalid_argument("");
        v = num / den;
      }
    } catch (const std::exception&) {
      throw std::invalid_argument("--dt-list: '" + item + "' is not a step size (use e.g. 1/60,1/120,0.005)");
    }
    if (!(v > 0) || !std::isfinite(v)) throw std::invalid_argument("--dt-list: step '" + item + "' must be > 0");
    for (const double earlier : out) {  // an order between equal steps is 0 / 0
      if (earlier == v) throw std::invalid_argument("--dt-list: step '" + item + "' is listed twice");
    }
    out.push_back(v);
  }
  if (out.empty()) throw std::invalid_argument("--dt-list is empty");
  return out;
}

}  // namespace tools
