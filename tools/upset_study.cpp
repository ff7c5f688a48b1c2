#include "tools/text_split.h"
#include "tools/upset_study.h"

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <mutex>
#include <stdexcept>
#include <thread>

#include "aero/rotation.h"
#include "tools/interrupt.h"

namespace tools {
namespace {

constexpr double kStudyDeg = M_PI / 180.0;
constexpr std::size_t kMaxCases = 10000;
const char* const kFields[] = {"phi_deg", "theta_deg", "psi_deg", "p_deg_s", "q_deg_s", "r_deg_s"};


double number(const std::string& text, const std::string& field, const char* part) {
  const char* begin = text.c_str();
  char* end = nullptr;
  errno = 0;
  const double x = std::strtod(begin, &end);
  if (text.empty() || end == begin || *end != '\0') {
    throw std::invalid_argument("--grid: " + field + " " + part + " '" + text + "' is not a number");
  }
  if (!std::isfinite(x) || errno == ERANGE) {
    throw std::invalid_argument("--grid: " + field + " " + part + " must be finite (got '" + text + "')");
  }
  return x;
}

std::vector<double> range(const std::string& field, const std::string& text) {
  const std::vector<std::string> p = split(text, ':');
  if (p.size() != 3) {
    throw std::invalid_argument("--grid: " + field + " expects START:STOP:STEP (e.g. " + field +
                                "=0:90:15), got '" + text + "'");
  }
  const double start = number(p[0], field, "START"), stop = number(p[1], field, "STOP"),
               step = number(p[2], field, "STEP");
  if (!(step > 0.0)) throw std::invalid_argument("--grid: " + field + " STEP must be > 0 (got " + p[2] + ")");
  if (stop < start) {
    throw std::invalid_argument("--grid: " + field + " STOP (" + p[1] + ") must be >= START (" + p[0] + ")");
  }
  const double intervals = (stop - start) / step;
  if (!(intervals < static_cast<double>(kMaxCases))) {
    throw std::invalid_argument("--grid: " + field + "=" + text + " gives more than 10000 values");
  }
  const auto n = static_cast<std::size_t>(std::floor(intervals + 1e-9)) + 1;
  std::vector<double> v(n);
  for (std::size_t i = 0; i < n; ++i) v[i] = start + static_cast<double>(i) * step;
  if (std::abs(v.back() - stop) <= 1e-9 * step) v.back() = stop;
  // The scenario loader's bounds on a perturbation (aero/scenario_perturbation_loader.cpp).
  const bool angle = field.size() > 4 && field.compare(field.size() - 4, 4, "_deg") == 0;
  const double limit_deg = field == "theta_deg" ? 90.0 - 1e-3 / kStudyDeg : angle ? 180.0 : 10.0 / kStudyDeg;
  for (double x : v) {
    if (!(std::abs(x) < limit_deg)) {
      throw std::invalid_argument("--grid: " + field + " value " + std::to_string(x) + " is outside |" + field +
                                  "| < " + std::to_string(limit_deg));
    }
  }
  return v;
}

double wrap_pi(double a) {
  a = std::remainder(a, 2.0 * M_PI);  // in [-pi, pi]
  return a;
}

double nan() { return std::numeric_limits<double>::quiet_NaN(); }

}  // namespace

std::vector<GridAxis> parse_upset_grid(const std::string& text) {
  std::vector<std::vector<double>> values = {range("phi_deg", "0:90:15"), range("theta_deg", "-30:30:15"),
                                             {0.0}, {0.0}, {0.0}, {0.0}};
  std::vector<bool> given(6, false);
  if (!text.empty()) {
    for (const std::string& item : split(text, ',')) {
      const std::size_t eq = item.find('=');
      if (eq == std::string::npos) {
        throw std::invalid_argument("--grid: expected FIELD=START:STOP:STEP, got '" + item + "'");
      }
      const std::string field = item.substr(0, eq);
      const auto* it = std::find(std::begin(kFields), std::end(kFields), field);
      if (it == std::end(kFields)) {
        throw std::invalid_argument("--grid: unknown field '" + field +
                                    "' (fields: phi_deg, theta_deg, psi_deg, p_deg_s, q_deg_s, r_deg_s)");
      }
      const auto i = static_cast<std::size_t>(it - std::begin(kFields));
      if (given[i]) throw std::invalid_argument("--grid: field '" + field + "' given twice");
      given[i] = true;
      values[i] = range(field, item.substr(eq + 1));
    }
  }
  std::size_t n = 1;
  std::vector<GridAxis> axes;
  for (std::size_t i = 0; i < 6; ++i) {
    n *= values[i].size();
    if (n > kMaxCases) throw std::invalid_argument("--grid: more than 10000 cases; use larger steps");
    axes.push_back({kFields[i], values[i]});
  }
  return axes;
}

std::vector<aero::AircraftInitial::Perturbation> grid_cases(const std::vector<GridAxis>& axes) {
  std::vector<aero::AircraftInitial::Perturbation> cases(1);
  for (const GridAxis& a : axes) {
    std::vector<aero::AircraftInitial::Perturbation> next;
    for (const auto& c : cases) {
      for (double x : a.values) {
        aero::AircraftInitial::Perturbation p = c;
        const double si = x * kStudyDeg;
        if (a.field == "phi_deg") p.phi_rad = si;
        else if (a.field == "theta_deg") p.theta_rad = si;
        else if (a.field == "psi_deg") p.psi_rad = si;
        else if (a.field == "p_deg_s") p.w_B_rad_s.x() = si;
        else if (a.field == "q_deg_s") p.w_B_rad_s.y() = si;
        else if (a.field == "r_deg_s") p.w_B_rad_s.z() = si;
        else throw std::invalid_argument("grid_cases: unknown field '" + a.field + "'");
        next.push_back(p);
      }
    }
    cases = std::move(next);
  }
  return cases;
}

CaseResult judge_recovery(const control::FlightLog& log, const aero::RigidBodyState& trim, double g_m_s2,
                          const RecoveryCriteria& c) {
  CaseResult r;
  r.status = log.status.ok ? "ok" : log.status.reason;
  const auto& s = log.samples;
  if (s.empty()) {
    r.t_settle_s = r.max_alpha_rad = r.max_abs_n_z = nan();
    return r;
  }
  const aero::EulerAngles e0 = aero::euler_from_quaternion(trim.q_NB);
  const Eigen::Vector3d w0 = trim.w_B_rad_s;
  // Settling: scan backwards for the last sample outside the tolerances.
  std::size_t first_inside = s.size();
  for (std::size_t k = s.size(); k-- > 0;) {
    const aero::EulerAngles e = aero::euler_from_quaternion(s[k].state.q_NB);
    const Eigen::Vector3d dw = s[k].state.w_B_rad_s - w0;
    const bool inside = std::abs(wrap_pi(e.phi_rad - e0.phi_rad)) <= c.angle_tol_rad &&
                        std::abs(e.theta_rad - e0.theta_rad) <= c.angle_tol_rad &&
                        dw.cwiseAbs().maxCoeff() <= c.rate_tol_rad_s;  // false for NaN
    if (!inside) break;
    first_inside = k;
  }
  r.settled = first_inside < s.size();
  r.t_settle_s = r.settled ? s[first_inside].t_s : nan();
  r.max_alpha_rad = -std::numeric_limits<double>::infinity();
  r.max_abs_n_z = 0.0;
  for (std::size_t k = 0; k < s.size(); ++k) {
    r.max_alpha_rad = std::max(r.max_alpha_rad, s[k].air.alpha_rad);
    if (s.size() < 2) break;
    const std::size_t a = k == 0 ? 0 : k - 1, b = k + 1 == s.size() ? k : k + 1;
    const double dt = s[b].t_s - s[a].t_s;
    const aero::RigidBodyState& x = s[k].state;
    const Eigen::Vector3d dv = (s[b].state.v_B_m_s - s[a].state.v_B_m_s) / dt;
    const Eigen::Vector3d g_B = x.q_NB.conjugate() * Eigen::Vector3d(0.0, 0.0, g_m_s2);
    const Eigen::Vector3d f_B = dv + x.w_B_rad_s.cross(x.v_B_m_s) - g_B;
    const double n_z = -f_B.z() / g_m_s2;
    r.max_abs_n_z = std::max(r.max_abs_n_z, std::isfinite(n_z) ? std::abs(n_z) : std::numeric_limits<double>::infinity());
  }
  if (!std::isfinite(r.max_alpha_rad)) r.max_alpha_rad = std::numeric_limits<double>::infinity();
  r.recovered = log.status.ok && r.settled && r.t_settle_s <= c.t_settle_max_s &&
                r.max_alpha_rad <= c.alpha_max_rad && r.max_abs_n_z <= c.n_max;
  return r;
}

aero::Scenario upset_scenario(const aero::Scenario& base, const aero::AircraftInitial::Perturbation& p,
                              const std::vector<aero::ControllerSpec>& controllers) {
  if (base.aircraft.size() != 1 || !base.rigid_bodies.empty()) {
    throw std::invalid_argument("upset-study: the scenario '" + base.source_file +
                                "' must hold exactly one aircraft and no rigid bodies");
  }
  if (base.aircraft[0].initial.kind != aero::InitialKind::Trim) {
    throw std::invalid_argument("upset-study: the aircraft of '" + base.source_file +
                                "' must start from a trim (initial.trim), not an explicit state");
  }
  aero::Scenario s = base;
  s.aircraft[0].initial.perturbation = p;
  s.aircraft[0].controllers = controllers;
  return s;
}

CaseResult run_upset_case(const aero::Scenario& base, const aero::AircraftInitial::Perturbation& p,
                          const Candidate& candidate, const plugin::RunOverrides& overrides,
                          const RecoveryCriteria& c) {
  try {
    const aero::Scenario s = upset_scenario(base, p, candidate.controllers);
    plugin::PreparedRun run = plugin::prepare_run(s, overrides);
    run.stop_requested = [] { return interrupt_requested(); };  // Ctrl-C: the study is thrown away
    const aero::RigidBodyState trim = run.bodies.at(0).trim.state;
    const double g = run.settings.gravity_m_s2;
    const std::vector<control::FlightLog> logs = plugin::run_prepared(run);
    return judge_recovery(logs.at(0), trim, g, c);
  } catch (const std::exception& e) {
    CaseResult r;
    r.t_settle_s = r.max_alpha_rad = r.max_abs_n_z = nan();
    r.status = std::string("error: ") + e.what();
    return r;
  }
}

std::vector<std::vector<CaseResult>> run_upset_study(
    const aero::Scenario& base, const std::vector<aero::AircraftInitial::Perturbation>& cases,
    const std::vector<Candidate>& candidates, const plugin::RunOverrides& overrides, const RecoveryCriteria& c,
    unsigned jobs, const std::function<void(std::size_t, std::size_t)>& progress) {
  if (jobs < 1) throw std::invalid_argument("run_upset_study: jobs must be >= 1");
  std::vector<std::vector<CaseResult>> results(cases.size(), std::vector<CaseResult>(candidates.size()));
  const std::size_t total = cases.size() * candidates.size();
  std::atomic<std::size_t> next{0};
  std::size_t done = 0;
  std::mutex m;
  const auto work = [&] {
    for (std::size_t k = next++; k < total && !interrupt_requested(); k = next++) {
      const std::size_t i = k / candidates.size(), j = k % candidates.size();
      results[i][j] = run_upset_case(base, cases[i], candidates[j], overrides, c);
      std::lock_guard<std::mutex> lock(m);
      ++done;
      if (progress) progress(done, total);
    }
  };
  const unsigned n = static_cast<unsigned>(std::min<std::size_t>(jobs, std::max<std::size_t>(total, 1)));
  std::vector<std::thread> pool;
  for (unsigned t = 1; t < n; ++t) pool.emplace_back(work);
  work();
  for (auto& t : pool) t.join();
  return results;
}

}  // namespace tools
