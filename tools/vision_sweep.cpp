#include "tools/vision_sweep.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <iomanip>
#include <limits>
#include <mutex>
#include <set>
#include <sstream>
#include <stdexcept>
#include <thread>

#include "aero/rotation.h"
#include "tools/text_split.h"

namespace tools {
namespace {

constexpr double kSweepDeg = M_PI / 180.0;

Eigen::Vector3d angles(const aero::RigidBodyState& s) {
  const aero::EulerAngles e = aero::euler_from_quaternion(s.q_NB);
  return {e.phi_rad, e.theta_rad, e.psi_rad};
}

Eigen::Vector3d angle_diff(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  return {std::remainder(a.x() - b.x(), 2 * M_PI), a.y() - b.y(), std::remainder(a.z() - b.z(), 2 * M_PI)};
}

/// True [phi, theta, psi] at t, linear between logged samples (clamped at the ends).
Eigen::Vector3d truth_at(const control::FlightLog& log, double t) {
  const auto& s = log.samples;
  auto it = std::upper_bound(s.begin(), s.end(), t, [](double x, const control::FlightSample& f) { return x < f.t_s; });
  if (it == s.begin()) return angles(s.front().state);
  if (it == s.end()) return angles(s.back().state);
  const control::FlightSample& b = *it;
  const control::FlightSample& a = *(it - 1);
  const double w = (t - a.t_s) / (b.t_s - a.t_s);
  const Eigen::Vector3d xa = angles(a.state);
  return xa + w * angle_diff(angles(b.state), xa);
}

std::string sweep_fixed(double x, int digits) {
  std::ostringstream s;
  s << std::fixed << std::setprecision(digits) << x;
  return s.str();
}

}  // namespace

aero::Scenario truth_twin(const aero::Scenario& sc) {
  aero::Scenario t = sc;
  for (auto& a : t.aircraft) a.vision = aero::VisionSpec{};
  return t;
}

aero::Scenario with_camera_timing(const aero::Scenario& sc, const SweepCase& c) {
  if (!(c.rate_hz > 0.0 && std::isfinite(c.rate_hz)))
    throw std::invalid_argument("camera rate must be > 0 Hz and finite, got " + std::to_string(c.rate_hz));
  if (!(c.latency_s >= 0.0 && std::isfinite(c.latency_s)))
    throw std::invalid_argument("camera latency must be >= 0 s and finite, got " + std::to_string(c.latency_s));
  aero::Scenario out = sc;
  for (auto& a : out.aircraft) {
    if (!a.camera.present) continue;
    a.camera.rate_hz = c.rate_hz;
    a.camera.latency_s = c.latency_s;
  }
  return out;
}

std::size_t vision_aircraft_index(const aero::Scenario& sc) {
  for (std::size_t i = 0; i < sc.aircraft.size(); ++i) {
    if (sc.aircraft[i].vision.present) return i;
  }
  throw std::invalid_argument(sc.source_file + ": no aircraft has 'vision:' (controllers fed by the camera); fix: "
                              "add 'vision: {estimator: combined}' beside an aircraft's 'camera:', e.g. "
                              "worlds/f4c_vision_attitude_hold.yaml");
}

SweepRow judge_sweep_case(const SweepCase& c, const control::FlightLog& run,
                          const std::vector<plugin::VisionRecord>& records, long frames,
                          const control::FlightLog& twin, double stable_rate_rad_s) {
  if (!(stable_rate_rad_s > 0.0)) throw std::invalid_argument("judge_sweep_case: stable_rate_rad_s must be > 0");
  SweepRow row;
  row.camera = c;
  row.frames = frames;
  row.status = run.status.ok ? "ok" : run.status.reason;
  Eigen::Vector3d est2 = Eigen::Vector3d::Zero(), seen2 = Eigen::Vector3d::Zero();
  long n_seen = 0, n_att = 0, n_head = 0;
  std::size_t j = 0;
  bool started = false;
  for (const control::FlightSample& s : run.samples) {
    while (j < records.size() && records[j].t_s <= s.t_s + 1e-9) ++j;
    if (j == 0) continue;
    const plugin::VisionRecord& r = records[j - 1];
    started = started || r.attitude_valid || r.heading_valid;
    if (!started) continue;
    ++n_seen;
    const Eigen::Vector3d now = angles(s.state);
    seen2 += angle_diff({r.phi_seen_rad, r.theta_seen_rad, r.psi_seen_rad}, now).cwiseAbs2();
    const Eigen::Vector3d at_capture = truth_at(run, r.t_capture_s);
    const Eigen::Vector3d d = angle_diff({r.phi_rad, r.theta_rad, r.psi_rad}, at_capture);
    if (r.attitude_valid) {
      est2.head<2>() += d.head<2>().cwiseAbs2();
      ++n_att;
    }
    if (r.heading_valid) {
      est2.z() += d.z() * d.z();
      ++n_head;
    }
  }
  // No frame measured: no error either (NaN: "nan" in the CSV, "-" in the table), not 0.
  const auto root = [](double sum, long n) {
    return n > 0 ? std::sqrt(sum / static_cast<double>(n)) : std::numeric_limits<double>::quiet_NaN();
  };
  row.seen_rms_rad = {root(seen2.x(), n_seen), root(seen2.y(), n_seen), root(seen2.z(), n_seen)};
  row.est_rms_rad = {root(est2.x(), n_att), root(est2.y(), n_att), root(est2.z(), n_head)};
  row.valid_fraction = n_seen > 0 ? static_cast<double>(n_att) / static_cast<double>(n_seen) : 0.0;
  row.heading_fraction = n_seen > 0 ? static_cast<double>(n_head) / static_cast<double>(n_seen) : 0.0;

  const std::size_t n = std::min(run.samples.size(), twin.samples.size());
  Eigen::Vector3d tw2 = Eigen::Vector3d::Zero();
  const double t_late = 0.75 * (twin.samples.empty() ? 0.0 : twin.samples.back().t_s);
  for (std::size_t k = 0; k < n; ++k) {
    const Eigen::Vector3d d = angle_diff(angles(run.samples[k].state), angles(twin.samples[k].state)).cwiseAbs();
    tw2 += d.cwiseAbs2();
    row.twin_max_rad = row.twin_max_rad.cwiseMax(d);
    if (run.samples[k].t_s >= t_late) {
      row.late_rate_rad_s = std::max(
          row.late_rate_rad_s, (run.samples[k].state.w_B_rad_s - twin.samples[k].state.w_B_rad_s).cwiseAbs().maxCoeff());
    }
  }
  if (n > 0) row.twin_rms_rad = (tw2 / static_cast<double>(n)).cwiseSqrt();
  const bool complete = run.samples.size() == twin.samples.size();
  row.stable = run.status.ok && complete && row.late_rate_rad_s <= stable_rate_rad_s;
  return row;
}

std::vector<double> parse_sweep_list(const std::string& text, const std::string& option, bool allow_zero) {
  std::vector<double> out;
  std::set<double> seen;
  const std::string need = allow_zero ? ">= 0" : "> 0";
  for (const std::string& item : split(text, ',')) {
    std::size_t used = 0;
    double x = 0.0;
    try {
      x = std::stod(item, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (item.empty() || used != item.size() || !std::isfinite(x)) {
      throw std::invalid_argument(option + ": expected comma-separated numbers " + need + ", got '" + item + "' in '" +
                                  text + "'");
    }
    if (allow_zero ? x < 0.0 : x <= 0.0) {
      throw std::invalid_argument(option + ": each value must be " + need + ", got " + item);
    }
    if (!seen.insert(x).second) throw std::invalid_argument(option + ": " + item + " is given twice");
    out.push_back(x);
  }
  return out;
}

std::vector<SweepRow> run_vision_sweep(const aero::Scenario& sc, const std::vector<SweepCase>& cases,
                                       const plugin::RunOverrides& overrides, double stable_rate_rad_s, unsigned jobs,
                                       const std::function<void(std::size_t, std::size_t)>& progress,
                                       const std::function<bool()>& stop_requested) {
  const std::size_t judged = vision_aircraft_index(sc);
  std::vector<aero::Scenario> scenarios;  // built first: bad timing throws before any flight
  scenarios.reserve(cases.size());
  for (const SweepCase& c : cases) scenarios.push_back(with_camera_timing(sc, c));
  const std::size_t total = cases.size() + 1;
  std::size_t done = 0;
  std::mutex m;
  const auto tick = [&] {
    std::lock_guard<std::mutex> lock(m);
    ++done;
    if (progress) progress(done, total);
  };

  plugin::PreparedRun twin_run = plugin::prepare_run(truth_twin(sc), overrides);
  twin_run.stop_requested = stop_requested;
  const control::FlightLog twin = plugin::run_prepared(twin_run).at(judged);
  if (!twin.status.ok && !(stop_requested && stop_requested())) {
    throw std::runtime_error("the truth-fed twin of " + sc.source_file + " did not end ok: " + twin.status.reason +
                             " (t = " + std::to_string(twin.status.t_s) + " s); the sweep needs a twin that flies");
  }
  tick();

  std::vector<SweepRow> rows(cases.size());
  std::atomic<std::size_t> next{0};
  const auto worker = [&] {
    for (std::size_t i = next++; i < cases.size(); i = next++) {
      if (stop_requested && stop_requested()) return;
      SweepRow row;
      try {
        plugin::PreparedRun run = plugin::prepare_run(scenarios[i], overrides);
        run.stop_requested = stop_requested;
        const control::FlightLog log = plugin::run_prepared(run).at(judged);
        const plugin::PreparedBody& b = run.bodies.at(judged);
        row = judge_sweep_case(cases[i], log, *b.vision_records, b.vision_sensor->frames_captured(), twin,
                               stable_rate_rad_s);
      } catch (const std::exception& e) {
        row.camera = cases[i];
        row.status = std::string("error: ") + e.what();
      }
      rows[i] = row;
      tick();
    }
  };
  const unsigned n_threads = std::max(1u, std::min<unsigned>(jobs, static_cast<unsigned>(cases.size())));
  if (n_threads == 1) {
    worker();
  } else {
    std::vector<std::thread> pool;
    for (unsigned k = 0; k < n_threads; ++k) pool.emplace_back(worker);
    for (auto& t : pool) t.join();
  }
  return rows;
}

std::string sweep_csv(const std::vector<SweepRow>& rows) {
  std::ostringstream o;
  o << "rate_hz,latency_s,status,stable,frames,valid_fraction,heading_fraction,"
       "est_phi_rms_deg,est_theta_rms_deg,est_psi_rms_deg,seen_phi_rms_deg,seen_theta_rms_deg,seen_psi_rms_deg,"
       "twin_phi_rms_deg,twin_theta_rms_deg,twin_psi_rms_deg,twin_phi_max_deg,twin_theta_max_deg,twin_psi_max_deg,"
       "late_rate_deg_s\n";
  o << std::setprecision(10);
  for (const SweepRow& r : rows) {
    std::string status = r.status;
    std::replace(status.begin(), status.end(), '"', '\'');
    o << r.camera.rate_hz << ',' << r.camera.latency_s << ",\"" << status << "\"," << (r.stable ? 1 : 0) << ','
      << r.frames << ',' << r.valid_fraction << ',' << r.heading_fraction;
    for (const Eigen::Vector3d* v : {&r.est_rms_rad, &r.seen_rms_rad, &r.twin_rms_rad, &r.twin_max_rad}) {
      for (int i = 0; i < 3; ++i) o << ',' << (*v)(i) / kSweepDeg;
    }
    o << ',' << r.late_rate_rad_s / kSweepDeg << '\n';
  }
  return o.str();
}

std::string sweep_markdown(const std::vector<SweepRow>& rows) {
  std::ostringstream o;
  o << "| camera | seen roll / pitch / heading error, RMS | roll / pitch vs truth-fed twin, RMS | max pitch "
       "difference to the twin | closed loop |\n|---|---|---|---|---|\n";
  const auto deg = [](double rad) {  // "-" when nothing was measured (NaN)
    return std::isnan(rad) ? std::string("-") : sweep_fixed(rad / kSweepDeg, 3) + "°";
  };
  for (const SweepRow& r : rows) {
    o << "| " << sweep_fixed(r.camera.rate_hz, 0) << " Hz, " << sweep_fixed(r.camera.latency_s * 1000.0, 0) << " ms | "
      << deg(r.seen_rms_rad.x()) << " / " << deg(r.seen_rms_rad.y()) << " / " << deg(r.seen_rms_rad.z()) << " | "
      << deg(r.twin_rms_rad.x()) << " / " << deg(r.twin_rms_rad.y()) << " | " << deg(r.twin_max_rad.y()) << " | "
      << (r.stable ? "stable" : (r.status == "ok" ? "not stable" : "stopped")) << " |\n";
  }
  return o.str();
}

}  // namespace tools
