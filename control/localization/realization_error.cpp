#include "control/localization/realization_error.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace control::localization {

RealizationError realization_error(const std::vector<double>& t, const std::vector<double>& x,
                                   const std::vector<double>& x0, const DesiredDynamics& dd, double t0_s,
                                   double t1_s, double step_rad, double settle_s) {
  dd.validate("realization_error: dynamics");
  if (t.size() != x.size() || t.size() != x0.size()) {
    throw std::invalid_argument("realization_error: t_s, x_rad and x0_rad must have the same size");
  }
  if (t.size() < 3) throw std::invalid_argument("realization_error: need at least 3 samples");
  if (!std::isfinite(step_rad) || step_rad == 0.0) throw std::invalid_argument("realization_error: step_rad must be finite and != 0");
  if (!std::isfinite(t0_s) || !std::isfinite(t1_s) || !(t1_s > t0_s)) {
    throw std::invalid_argument("realization_error: the window needs finite t0 < t1");
  }
  if (!std::isfinite(settle_s) || settle_s < 0.0) throw std::invalid_argument("realization_error: settle_s must be >= 0");
  const double h = t[1] - t[0];
  for (std::size_t k = 0; k < t.size(); ++k) {
    if (!std::isfinite(t[k]) || !std::isfinite(x[k]) || !std::isfinite(x0[k])) {
      throw std::invalid_argument("realization_error: non-finite value at sample " + std::to_string(k));
    }
    if (k > 0 && (!(t[k] > t[k - 1]) || std::abs((t[k] - t[k - 1]) - h) > 1e-6 * h)) {
      throw std::invalid_argument("realization_error: sample times must be strictly increasing and uniform (sample " +
                                  std::to_string(k) + ")");
    }
  }
  RealizationError r;
  r.F_max_rad_s2 = std::abs(step_rad) / (dd.tau_s * dd.tau_s);
  double sum2 = 0.0;
  for (std::size_t k = 1; k + 1 < t.size(); ++k) {
    if (t[k - 1] < t0_s - 1e-9 * h || t[k + 1] >= t1_s - 1e-9 * h) continue;
    const double xd = (x[k + 1] - x[k - 1]) / (2.0 * h);
    const double xdd = (x[k + 1] - 2.0 * x[k] + x[k - 1]) / (h * h);
    const double e = std::abs(xdd - dd.F(xd, x[k], x0[k]));
    r.max_abs_rad_s2 = std::max(r.max_abs_rad_s2, e);
    if (t[k] >= t0_s + settle_s - 1e-9 * h) r.max_rel_after = std::max(r.max_rel_after, e / r.F_max_rad_s2);
    sum2 += e * e;
    ++r.samples;
  }
  if (r.samples == 0) throw std::invalid_argument("realization_error: no sample in the window");
  r.max_rel = r.max_abs_rad_s2 / r.F_max_rad_s2;
  r.rms_rel = std::sqrt(sum2 / r.samples) / r.F_max_rad_s2;
  return r;
}

double max_excursion(const std::vector<double>& t, const std::vector<double>& x, double t0_s, double t1_s) {
  if (t.size() != x.size() || t.empty()) throw std::invalid_argument("max_excursion: t_s and x_rad must have the same, non-zero size");
  if (!(t1_s > t0_s)) throw std::invalid_argument("max_excursion: the window needs t0 < t1");
  double ref = x.front();
  for (std::size_t k = 0; k < t.size() && t[k] < t0_s; ++k) ref = x[k];
  double m = 0.0;
  int n = 0;
  for (std::size_t k = 0; k < t.size(); ++k) {
    if (t[k] < t0_s || t[k] >= t1_s) continue;
    m = std::max(m, std::abs(x[k] - ref));
    ++n;
  }
  if (n == 0) throw std::invalid_argument("max_excursion: no sample in the window");
  return m;
}

}  // namespace control::localization
