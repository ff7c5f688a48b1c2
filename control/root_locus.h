#pragma once
// Root locus of a single loop (gain design on it: control/gain_design.h) (thesis 5.2.3, rules 1-5;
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
// rule 5 reads "an even number". The rules are stated for monic N and Delta:
// with leading coefficients of opposite sign (the thesis's theta/delta_e, whose
// N leads with M_de < 0), K > 0 follows the K < 0 forms and K < 0 the K > 0 ones.
// Also computed: breakaway / break-in points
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

}  // namespace control
