#pragma once
// Gain design on a single loop's root locus (thesis 5.2.3-5.3: the
// pitch-attitude SAS gain read off the locus; Cook, Flight Dynamics
// Principles, ch. 11): the gain that gives a mode a damping ratio, and the
// gain that maximizes the smallest damping ratio of the closed loop.
#include <string>

#include "aero/modes.h"
#include "control/root_locus.h"
#include "control/state_space.h"

namespace control {


struct GainDesignOptions {
  int scan_samples = 201;       ///< uniform scan of [k_min, k_max] that brackets the answer, >= 3
  double gain_tol_rel = 1e-10;  ///< final bracket width relative to k_max - k_min
  /// design_gain_for_damping accepts a bisected gain only if the tracked
  /// branch's damping there is within zeta_tol of the target (a sign change
  /// that is a jump, e.g. a real root through s = 0, is rejected), > 0.
  double zeta_tol = 1e-6;
  int max_iterations = 200;
  /// Branch tracking of design_gain_for_damping: the refined locus
  /// (initial_samples is ignored: the scan_samples gains are the start).
  RootLocusOptions tracking;
  aero::ModalOptions modal;     ///< for modal_analysis of the closed loop
};

struct GainDesign {
  bool found = false;           ///< false: nothing in the range meets the request (see report)
  double gain = 0.0;            ///< the chosen K (u = xi - K z)
  double zeta = 0.0;            ///< the tracked mode's damping (target design) or the minimum damping (max-min)
  std::string mode;             ///< the named mode, or the mode that limits the minimum damping
  /// Target design: the tracked pole at `gain` (Im >= 0), and the label
  /// modal_analysis gives it there (labels can move to another pair along the
  /// locus, so it need not be `mode`; "" if not found).
  std::complex<double> pole{0.0, 0.0};
  std::string label_at_gain;
  double bracket_low = 0.0, bracket_high = 0.0;  ///< final search bracket
  int evaluations = 0;          ///< closed-loop models analysed (eigenvalues or modal analysis)
  std::vector<aero::Mode> modes;  ///< closed-loop modes at `gain` (modes.h labels)
  std::string report;           ///< one paragraph: what was chosen and why
};

/// The gain in [k_min, k_max] at which the closed-loop mode `mode` (an
/// aero::modal_analysis label of close_loop(...).A with sys.state_names, e.g.
/// "phugoid", "short_period", "dutch_roll") has damping ratio zeta_target.
/// The mode is identified once, at the anchor: the scan gain of smallest |K|
/// (nearest the open loop; ties: the lower K) where modal_analysis finds the
/// label.  From there it is followed by continuity along its root-locus
/// branch (root_locus() with options.tracking, started from the scan_samples
/// uniform gains: nearest matching between neighbouring gains), not by its
/// label, which modal_analysis may move to another pair of roots as K changes
/// (e.g. "dutch_roll" = largest v + r participation).  Along the branch
/// zeta(K) = -Re p / |p| (0 when |p| <= modal.zero_eigenvalue_tol_rad_s, +-1
/// for a real root).
/// Method: brackets are sign changes of zeta(K) - zeta_target between
/// neighbouring locus gains; in order of smallest |K| (least control effort)
/// each is bisected to gain_tol_rel, every midpoint's poles matched to the
/// branch at the bracket's lower end; the result is verified by recomputing
/// the branch damping there and accepted only if within zeta_tol of the target
/// (otherwise the sign change was a jump and the next bracket is tried).
/// found = false when no bracket exists or none is verified; the report then
/// gives the range of zeta the tracked branch reached.
/// Throws std::invalid_argument (k_min >= k_max, bad target or options,
/// names), and whatever close_loop / modal_analysis / root_locus throw.
GainDesign design_gain_for_damping(const StateSpace& sys, const std::string& measured, const std::string& input,
                                   const std::string& mode, double zeta_target, double k_min, double k_max,
                                   double V_ref_m_s, const GainDesignOptions& options = {});

/// The gain in [k_min, k_max] maximizing the minimum damping ratio
/// -Re(lambda)/|lambda| over all non-zero closed-loop poles (zero roots,
/// |lambda| <= modal.zero_eigenvalue_tol_rad_s, are excluded: kinematic).
/// The objective uses no mode labels (only `mode`, the label of the limiting
/// pole at the chosen gain, does), so a label moving between pairs cannot
/// affect it.
/// Method: uniform scan, then golden-section search on the two scan intervals
/// around the best sample (exact for a unimodal function, which max-min damping
/// usually is near its optimum).  Always found = true.  Throws as above.
GainDesign design_gain_max_min_damping(const StateSpace& sys, const std::string& measured, const std::string& input,
                                       double k_min, double k_max, double V_ref_m_s,
                                       const GainDesignOptions& options = {});

}  // namespace control
