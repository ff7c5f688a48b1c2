#pragma once
// Root locus of a single loop and gain design on it (thesis 5.2.3, rules 1-5;
// Ogata, Modern Control Engineering, ch. 6; Cook, Flight Dynamics Principles,
// ch. 11).
//
// Loop u = xi - K z on a plant with open-loop path G(s) = N(s)/Delta(s)
// (feedback.h).  The closed-loop poles are the roots of
//
//   Delta(s) + K N(s) = 0          (thesis 5.2.2: Delta_co = Delta + K_theta N)
//
// as K runs over a gain range.  Rules (thesis 5.2.3, for K > 0):
//   1. symmetric about the real axis (real coefficients);
//   2. number of branches = order of the characteristic equation = deg Delta;
//   3. branches start at the poles (K = 0) and end at the zeros (K -> inf);
//   4. the other q = #poles - #zeros branches go to infinity along asymptotes
//      through sigma = (sum p_i - sum z_i)/q at angles (2r+1) 180 deg / q;
//   5. the real axis belongs to the locus left of an odd number of real poles
//      plus zeros.
// For K < 0 (the complementary locus) rule 4's angles are 2r 180 deg / q and
// rule 5 reads "an even number".  Also computed: breakaway / break-in points
// (real roots of dK/ds = 0 with K(s) = -Delta(s)/N(s), i.e. of
// Delta' N - Delta N' = 0) and imaginary-axis crossings (s = j w with
// Delta(jw) + K N(jw) = 0 for real K, the Routh-Hurwitz marginal gains).
#include <Eigen/Core>
#include <complex>
#include <string>
#include <vector>

#include "aero/modes.h"
#include "aero/polynomial.h"
#include "control/state_space.h"

namespace control {

struct RootLocusOptions {
  /// Refinement: between neighbouring gains every branch moves by at most
  /// max_pole_step_rel * (|p| + floor), floor = scale_floor_rel * (largest
  /// |open-loop pole or zero|, or 1 if all are 0); otherwise the midpoint gain
  /// is inserted (recursively).  This keeps branches smooth through breakaway
  /// points (where poles move like sqrt(K)) and on their way to infinity.
  double max_pole_step_rel = 0.02;
  double scale_floor_rel = 1e-2;
  int initial_samples = 51;         ///< uniform gains for the range overloads, >= 2
  int max_points = 20000;           ///< refinement stops at this many gains
  double min_gain_step_rel = 1e-9;  ///< no interval shorter than this * |k_max - k_min|
};

/// poles[i](b) is branch b at gains[i]; branches are tracked by nearest
/// matching (greedy over all pole pairs, closest first) between neighbours.
struct RootLocus {
  std::vector<double> gains;             ///< ascending
  std::vector<Eigen::VectorXcd> poles;   ///< one vector of n closed-loop poles per gain
  aero::Polynomial numerator;            ///< N(s)
  aero::Polynomial denominator;          ///< Delta(s)
  Eigen::VectorXcd open_loop_poles;      ///< roots of Delta
  Eigen::VectorXcd open_loop_zeros;      ///< roots of N
  int branches() const { return poles.empty() ? 0 : static_cast<int>(poles.front().size()); }
};

/// Locus of Delta + K N over the given gains (>= 2, strictly ascending,
/// finite), refined as in the options.  deg N <= deg Delta = n >= 1.
/// Throws std::invalid_argument on bad polynomials or gains, std::domain_error
/// when at some gain the degree of Delta + K N drops (deg N = n and
/// K = -Delta_0/N_0: a pole passes through infinity).
RootLocus root_locus(const aero::Polynomial& numerator, const aero::Polynomial& denominator,
                     std::vector<double> gains, const RootLocusOptions& options = {});
/// Over [k_min, k_max] (k_min < k_max) starting from initial_samples uniform gains.
RootLocus root_locus(const aero::Polynomial& numerator, const aero::Polynomial& denominator, double k_min,
                     double k_max, const RootLocusOptions& options = {});

/// Locus of the loop input <- measured of a state-space model: the closed-loop
/// poles are the eigenvalues of close_loop(sys, {measured, input, K}).A
/// (feedback.h; eigenvalues rather than polynomial roots for accuracy);
/// numerator / denominator / open-loop poles and zeros are those of
/// loop_transfer_function.  Throws as close_loop and the overloads above.
RootLocus root_locus(const StateSpace& sys, const std::string& measured, const std::string& input,
                     std::vector<double> gains, const RootLocusOptions& options = {});
RootLocus root_locus(const StateSpace& sys, const std::string& measured, const std::string& input,
                     double k_min, double k_max, const RootLocusOptions& options = {});

struct RealInterval {
  double left;   ///< may be -infinity
  double right;
};
struct ImaginaryAxisCrossing {
  double gain;
  double omega_rad_s;  ///< >= 0; the crossing pair is +- j omega
};

/// The rules' predictions (see the header comment), for K > 0
/// (positive_gain) or K < 0.
struct RootLocusRules {
  int branches = 0;                    ///< rule 2: deg Delta
  Eigen::VectorXcd poles;              ///< rule 3: starts (K = 0)
  Eigen::VectorXcd zeros;              ///< rule 3: finite ends
  int q = 0;                           ///< rule 4: deg Delta - deg N
  double centroid = 0.0;               ///< rule 4: (sum p - sum z)/q (0 when q = 0)
  std::vector<double> asymptote_angles_rad;     ///< rule 4: q angles in (-pi, pi], ascending
  std::vector<RealInterval> real_axis_segments; ///< rule 5, ascending, disjoint
  std::vector<double> breakaway_points;         ///< real s with dK/ds = 0 and K of the right sign
  std::vector<ImaginaryAxisCrossing> imaginary_axis_crossings;  ///< with K of the right sign (K = 0 included)
};
/// Throws std::invalid_argument when N is zero, Delta is constant, or deg N > deg Delta.
RootLocusRules root_locus_rules(const aero::Polynomial& numerator, const aero::Polynomial& denominator,
                                bool positive_gain = true);

// ---------------------------------------------------------------- gain design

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
