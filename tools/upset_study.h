#pragma once
// Upset-recovery study (`aerobullet upset-study`): a scenario with one trimmed
// aircraft is released from a grid of upsets (initial.perturbation: Euler-angle
// offsets and body rates added to the trim, aero/scenario.h) and flown once per
// candidate controller set; each flight is judged recovered or not.
//
// Recovered (all of):
//  - the run ended with status ok (not stopped: non-finite state, ground, ...)
//    and did not throw;
//  - the settling time t_settle <= t_settle_max, where t_settle is the time of
//    the first logged sample from which every later sample has
//    |phi - phi_trim| (wrapped to (-pi, pi]), |theta - theta_trim| <= angle_tol
//    and |p - p_trim|, |q - q_trim|, |r - r_trim| <= rate_tol (psi is free: a
//    recovered aircraft may fly a new heading);
//  - max alpha over the run <= alpha_max;
//  - max |n_z| over the run <= n_max, with the load factor along -z_B
//    n_z = -f_z / g, f_B = (dv_B/dt + w_B x v_B) - R_NB^T [0 0 g]^T the specific
//    force (Newton's second law in the rotating body frame: the inertial
//    acceleration in B is dv_B/dt + w_B x v_B), dv_B/dt by central differences
//    of the log (one-sided at the ends). n_z = 1 in level flight.
#include <cstddef>
#include <functional>
#include <string>
#include <vector>

#include "aero/scenario.h"
#include "control/flight_log.h"
#include "plugin/scenario_runner.h"

namespace tools {

/// One perturbation field swept over START, START + STEP, ..., <= STOP.
struct GridAxis {
  std::string field;            ///< phi_deg, theta_deg, psi_deg, p_deg_s, q_deg_s or r_deg_s
  std::vector<double> values;   ///< in the field's unit (deg, deg/s), ascending
};

/// Parses "FIELD=START:STOP:STEP,..." (e.g. "phi_deg=0:90:15,theta_deg=-30:30:15").
/// Fields not named keep the defaults phi_deg=0:90:15, theta_deg=-30:30:15,
/// p_deg_s 0 (the others 0 too). An empty text gives the defaults. Returns all
/// six axes in the fixed order phi, theta, psi, p, q, r. Throws
/// std::invalid_argument ("--grid: ...", one line) for an unknown or repeated
/// field, a malformed range, STEP <= 0, STOP < START, more than 10000 cases,
/// or a value outside the loader's bounds (|phi|, |psi| < 180 deg,
/// |theta| < 90 deg, |rate| < 10 rad/s).
std::vector<GridAxis> parse_upset_grid(const std::string& text);

/// The cases of a grid in row-major order (the first axis slowest).
std::vector<aero::AircraftInitial::Perturbation> grid_cases(const std::vector<GridAxis>& axes);

struct RecoveryCriteria {
  double t_settle_max_s = 20.0;
  double angle_tol_rad = 2.0 * M_PI / 180.0;
  double rate_tol_rad_s = 0.5 * M_PI / 180.0;
  double alpha_max_rad = 0.35;
  double n_max = 7.0;
};

struct CaseResult {
  bool recovered = false;
  bool settled = false;         ///< the tolerances hold from t_settle to the end
  double t_settle_s = 0.0;      ///< NaN when never settled
  double max_alpha_rad = 0.0;   ///< NaN when the run threw before logging
  double max_abs_n_z = 0.0;     ///< NaN likewise
  std::string status;           ///< "ok", the run's stop reason, or "error: <what it threw>"
};

/// Judges one flight against its trim (operating point the controllers hold).
/// `g_m_s2` is the scenario's gravity. An empty log gives settled = false.
CaseResult judge_recovery(const control::FlightLog& log, const aero::RigidBodyState& trim, double g_m_s2,
                          const RecoveryCriteria& c);

/// A candidate: a name and the controller specs it flies with.
struct Candidate {
  std::string name;
  std::vector<aero::ControllerSpec> controllers;
};

/// `base` with its single aircraft's perturbation and controllers replaced.
/// Throws std::invalid_argument unless base has exactly one aircraft, starting
/// from a trim, and no rigid bodies.
aero::Scenario upset_scenario(const aero::Scenario& base, const aero::AircraftInitial::Perturbation& p,
                              const std::vector<aero::ControllerSpec>& controllers);

/// Runs one case (prepare_run + run_prepared) and judges it; never throws for
/// a failing run (its what() goes into status).
CaseResult run_upset_case(const aero::Scenario& base, const aero::AircraftInitial::Perturbation& p,
                          const Candidate& candidate, const plugin::RunOverrides& overrides,
                          const RecoveryCriteria& c);

/// results[case][candidate], every case on a pool of `jobs` std::threads
/// (jobs >= 1); the results do not depend on jobs. progress(done, total) is
/// called under a lock after each flight.
std::vector<std::vector<CaseResult>> run_upset_study(
    const aero::Scenario& base, const std::vector<aero::AircraftInitial::Perturbation>& cases,
    const std::vector<Candidate>& candidates, const plugin::RunOverrides& overrides, const RecoveryCriteria& c,
    unsigned jobs, const std::function<void(std::size_t done, std::size_t total)>& progress = {});

}  // namespace tools
