#pragma once
// The second-order differentiating filter of the localization paper (seed 001,
// section 3.7, the filter equations above (37); the same filter in (38), (39)):
//
//   mu^2 x^'' + 2 d mu x^' + x^ = x_measured                          (37)
//
// gives the estimates x^ (smoothed signal), x^' (first derivative) and
//   x^'' = (x_measured - x^ - 2 d mu x^') / mu^2                      (the equation itself)
// Frequency response, continuous: x^/x = H(jw) = 1 / (1 - mu^2 w^2 + 2 j d mu w),
// x^'/x = jw H, x^''/x = (jw)^2 H.
//
// Discretization for a fixed sample time h, exact for the stated hold of the
// samples x_k = x_measured(t_k). State z = [x^, x^']:
//   z' = A z + b x,   A = [0 1; -1/mu^2 -2d/mu],   b = [0; 1/mu^2].
//   Phi = exp(A h) in closed form: with s = -d/mu, q^2 = (d^2 - 1)/mu^2 (A = s I + N, N^2 = q^2 I),
//     Phi = e^{s h} [ c I + S (A - s I) ],  c = cosh(q h), S = sinh(q h)/q
//     (cos / sin for d < 1, the series for |q h| small, S = h at d = 1).
//   Hold::Zero  (ZOH, x held at x_k over [t_k, t_k+1)):
//     z_{k+1} = Phi z_k + G0 x_k,                 G0 = A^-1 (Phi - I) b = (I - Phi) e1
//   Hold::Linear (first-order hold, x linear from x_k to x_k+1; causal because the
//     state at t_k+1 is formed when x_k+1 arrives):
//     z_{k+1} = Phi z_k + G0 x_k + G1 (x_k+1 - x_k),  G1 = e1 - (1/h) A^-1 (Phi - I) e1,
//     A^-1 = [-2 d mu  -mu^2; 1 0]  (the integrals of e^{A s} and s e^{A s}, e1 = [1 0]^T).
// ZOH lags the continuous filter by about h/2 (the staircase is the signal
// delayed h/2); the linear hold is exact for ramps and has O(h^2) error on smooth
// signals, so it is the default. x^'' at t_k always uses the newest sample x_k
// (it is the right-hand limit of the continuous filter's x^'' at t_k).
//
// Step convention: step(x_k) first advances the state from t_k-1 to t_k with
// the hold (skipped on the first call after construction or reset(): the reset
// state is the state AT the next sample), then returns the estimates at t_k.
#include <Eigen/Core>

namespace control::localization {

enum class FilterHold { Zero, Linear };

struct FilterEstimate {
  double x = 0.0;      ///< x^ (units of the input)
  double x_dot = 0.0;  ///< x^' (input units per second)
  double x_ddot = 0.0; ///< x^'' (input units per second^2)
};

/// Exact discrete matrices of (37) for one sample time (see the header comment).
struct FilterDiscretization {
  Eigen::Matrix2d Phi;
  Eigen::Vector2d G0, G1;  ///< G1 = 0 for Hold::Zero
};

/// Throws std::invalid_argument unless mu > 0, d > 0, h > 0, all finite.
FilterDiscretization discretize_filter(double mu_s, double d, double h_s, FilterHold hold);

class DifferentiatingFilter {
 public:
  /// Throws as discretize_filter().
  DifferentiatingFilter(double mu_s, double d, double h_s, FilterHold hold = FilterHold::Linear);

  /// Estimates at the new sample (see the step convention). Throws
  /// std::invalid_argument for a non-finite sample.
  FilterEstimate step(double x_measured);

  /// The state at the next sample becomes x^ = x, x^' = x_dot, and the
  /// measurement is taken to have been x (so a constant input x starting at the
  /// next sample gives x^' = 0, x^'' = 0 from the start when x_dot = 0).
  void reset(double x, double x_dot = 0.0);

  /// Re-discretizes for a new sample time (keeps the state). Throws as the constructor.
  void set_sample_time(double h_s);

  double mu_s() const { return mu_; }
  double d() const { return d_; }
  double sample_time_s() const { return h_; }
  FilterHold hold() const { return hold_; }
  const FilterDiscretization& discretization() const { return D_; }
  /// Current state [x^, x^'] (at the last sample returned by step()).
  Eigen::Vector2d state() const { return z_; }

 private:
  double mu_, d_, h_;
  FilterHold hold_;
  FilterDiscretization D_;
  Eigen::Vector2d z_ = Eigen::Vector2d::Zero();
  double x_prev_ = 0.0;
  bool first_ = true;
};

}  // namespace control::localization
