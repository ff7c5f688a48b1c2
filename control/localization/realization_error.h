#pragma once
// Measurements of a recorded angle response against the desired dynamics of
// the localization paper (seed 001): the realization error of section 3.6 and
// the decoupling of the other angles during a single-angle step.
//
// Realization error of one angle x with setpoint x0 and desired dynamics (15):
//   Delta^F(t_k) = x''(t_k) - F(x'(t_k), x(t_k), x0(t_k)),   F = tau^-2 (-2 a tau x' - x + x0)
// with x', x'' by central differences of the record (uniform step h):
//   x'_k = (x_k+1 - x_k-1) / (2h),   x''_k = (x_k+1 - 2 x_k + x_k-1) / h^2
// (truncation h^2/6 x''' and h^2/12 x''''; on x = sin(w t) exactly
//  w cos(w t) sin(w h)/(w h) and -w^2 sin(w t) (sin(w h/2)/(w h/2))^2).
// The paper's bound (section 3.6) is |Delta^F| <= eps |F|max, eps = 0.05, with
// |F|max of a step of size A from rest = |A| / tau^2 (F(0+) of (15),
// desired_dynamics.h). The window [t0, t1) takes the samples k with
// t_k-1 >= t0 and t_k+1 < t1, so no stencil straddles a setpoint jump at t0 or t1.
// F jumps by A / tau^2 at a step while x'' follows only through the fast loop
// (filters, sampling, surface rate limits), so the first samples after a step
// carry Delta^F of order |F|max; max_rel_after reports the max after a settling
// time, the slow time scale the paper's singular-perturbation argument is about.
#include <Eigen/Core>
#include <vector>

#include "control/localization/desired_dynamics.h"

namespace control::localization {

struct RealizationError {
  double F_max_rad_s2 = 0.0;     ///< |A| / tau^2
  double max_abs_rad_s2 = 0.0;   ///< max |Delta^F| over the window
  double max_rel = 0.0;          ///< max |Delta^F| / |F|max over the window
  double max_rel_after = 0.0;    ///< the same over the samples with t_k >= t0 + settle_s
  double rms_rel = 0.0;          ///< rms of |Delta^F| / |F|max over the window
  int samples = 0;               ///< samples in the window
};

/// t_s: sample times, strictly increasing and uniform (|h_k - h_0| <= 1e-6 h_0); x_rad, x0_rad: the angle and
/// its setpoint at each sample (same sizes); step_rad != 0 the step size A for |F|max; t0 < t1; settle_s >= 0.
/// Throws std::invalid_argument: sizes differ or < 3, times not strictly increasing or not uniform, non-finite
/// values, step_rad = 0, t1 <= t0, settle_s < 0, invalid dynamics, or no sample in the window.
RealizationError realization_error(const std::vector<double>& t_s, const std::vector<double>& x_rad,
                                   const std::vector<double>& x0_rad, const DesiredDynamics& dd, double t0_s,
                                   double t1_s, double step_rad, double settle_s = 0.0);

/// Decoupling: max |x_k - x_ref| over the samples with t0 <= t_k < t1, x_ref = the last sample before t0
/// (the first sample when none precedes t0). Throws std::invalid_argument for different sizes, an empty
/// record, t1 <= t0 or no sample in the window.
double max_excursion(const std::vector<double>& t_s, const std::vector<double>& x_rad, double t0_s, double t1_s);

}  // namespace control::localization
