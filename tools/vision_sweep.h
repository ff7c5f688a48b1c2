#pragma once
// Camera degradation sweep (`aerobullet vision-sweep`, issue 6: "report how
// performance degrades as rate falls and latency grows"): a scenario with a
// vision-fed aircraft flown once per (camera rate, latency) pair, each run
// judged against the same scenario flown with the controllers fed by the
// truth (its twin: `vision:` removed, everything else, gusts included, the
// same; the _truth twins in worlds/ are this scenario written out).
//
// Per case (angles phi, theta, psi; psi differences wrapped to (-pi, pi]):
//   est   RMS of (estimate - true angle at the estimate's capture time), the
//         true angle linearly interpolated between logged samples, over the
//         samples whose estimate is valid (psi: heading-valid) — the camera
//         and estimator alone;
//   seen  RMS of (what the controllers were given at t - true angle at t) over
//         the logged samples from the first valid estimate on — what the loop
//         feels: the estimate's error plus hold and latency (plus blending);
//   twin  RMS and max over all logged samples of (angle - twin's angle at the
//         same t) — what it does to the flight;
//   late_rate  max over the last quarter of the run of |w_B - w_B,twin|
//         (largest component, rad/s); stable = the run ended ok and
//         late_rate <= stable_rate_rad_s (a limit cycle or divergence shows as
//         rates the truth-fed twin does not have).
// The first aircraft with `vision:` is judged; every aircraft with a camera
// gets the case's rate and latency.
#include <functional>
#include <string>
#include <vector>

#include "aero/scenario.h"
#include "control/flight_log.h"
#include "plugin/camera_vision.h"
#include "plugin/scenario_runner.h"

namespace tools {

struct SweepCase {
  double rate_hz = 30.0;
  double latency_s = 0.05;
};

struct SweepRow {
  SweepCase camera;
  std::string status;  ///< "ok" or the run's stop reason / "error: <what it threw>"
  bool stable = false;
  long frames = 0;
  double valid_fraction = 0.0, heading_fraction = 0.0;  ///< of the logged samples after the first estimate
  Eigen::Vector3d est_rms_rad = Eigen::Vector3d::Zero();   ///< [phi, theta, psi]
  Eigen::Vector3d seen_rms_rad = Eigen::Vector3d::Zero();
  Eigen::Vector3d twin_rms_rad = Eigen::Vector3d::Zero();
  Eigen::Vector3d twin_max_rad = Eigen::Vector3d::Zero();
  double late_rate_rad_s = 0.0;
};

/// `sc` with `vision:` removed from every aircraft (the truth-fed twin).
aero::Scenario truth_twin(const aero::Scenario& sc);
/// `sc` with every camera's rate_hz and latency_s replaced. Throws
/// std::invalid_argument for rate <= 0 or latency < 0 (either not finite).
aero::Scenario with_camera_timing(const aero::Scenario& sc, const SweepCase& c);
/// The index of the first aircraft with `vision:`; std::invalid_argument naming
/// the file and the fix when none has one.
std::size_t vision_aircraft_index(const aero::Scenario& sc);

/// Judges one vision-fed run (its log and the sensor's records) against the
/// twin's log (same steps and log_every). stable_rate_rad_s > 0.
SweepRow judge_sweep_case(const SweepCase& c, const control::FlightLog& run,
                          const std::vector<plugin::VisionRecord>& records, long frames,
                          const control::FlightLog& twin, double stable_rate_rad_s);

/// Parses "30,15,10" (rates: each > 0) or "0,0.05" (latencies: each >= 0):
/// finite numbers, no empty items, no repeats; throws std::invalid_argument
/// starting with `option` ("--rates: ...").
std::vector<double> parse_sweep_list(const std::string& text, const std::string& option, bool allow_zero);

/// Runs the twin and every case (rates slowest, then latencies), `jobs` flights
/// at a time; `progress(done, total)` after each flight (optional);
/// `stop_requested` (optional) stops the remaining flights (the rows then
/// returned are incomplete: the caller checks). Throws what loading a case
/// throws, and std::runtime_error when the twin does not end ok.
std::vector<SweepRow> run_vision_sweep(const aero::Scenario& sc, const std::vector<SweepCase>& cases,
                                       const plugin::RunOverrides& overrides, double stable_rate_rad_s, unsigned jobs,
                                       const std::function<void(std::size_t, std::size_t)>& progress = {},
                                       const std::function<bool()>& stop_requested = {});

/// CSV: header rate_hz,latency_s,status,stable,frames,valid_fraction,heading_fraction,
/// est_{phi,theta,psi}_rms_deg, seen_{...}_rms_deg, twin_{...}_rms_deg, twin_{...}_max_deg,
/// late_rate_deg_s; one row per case. Degrees here (a file boundary).
std::string sweep_csv(const std::vector<SweepRow>& rows);
/// The same as a Markdown table (the README's).
std::string sweep_markdown(const std::vector<SweepRow>& rows);

}  // namespace tools
