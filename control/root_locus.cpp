#include "control/root_locus.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <numbers>
#include <sstream>
#include <stdexcept>
#include <utility>

#include "control/feedback.h"
#include "control/root_locus_detail.h"

namespace control {

using detail::match;
using detail::state_space_locus;
using detail::uniform;

namespace {

using PoleFn = std::function<Eigen::VectorXcd(double)>;

}  // namespace

namespace detail {

// Reorders `next` so that next(b) continues branch b of `prev`: greedy over all
// pairs, closest first.
Eigen::VectorXcd match(const Eigen::VectorXcd& prev, const Eigen::VectorXcd& next) {
  const Eigen::Index n = prev.size();
  std::vector<std::pair<double, std::pair<Eigen::Index, Eigen::Index>>> d;
  d.reserve(static_cast<std::size_t>(n * n));
  for (Eigen::Index i = 0; i < n; ++i)
    for (Eigen::Index j = 0; j < n; ++j) d.push_back({std::abs(prev(i) - next(j)), {i, j}});
  std::sort(d.begin(), d.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  std::vector<bool> used_i(static_cast<std::size_t>(n), false), used_j(static_cast<std::size_t>(n), false);
  Eigen::VectorXcd out(n);
  Eigen::Index assigned = 0;
  for (const auto& [dist, ij] : d) {
    const auto [i, j] = ij;
    if (used_i[static_cast<std::size_t>(i)] || used_j[static_cast<std::size_t>(j)]) continue;
    used_i[static_cast<std::size_t>(i)] = used_j[static_cast<std::size_t>(j)] = true;
    out(i) = next(j);
    if (++assigned == n) break;
  }
  return out;
}

}  // namespace detail

namespace {

struct Refiner {
  const PoleFn& poles_at;
  const RootLocusOptions& opt;
  double floor;
  double min_step;
  RootLocus& out;

  bool too_far(const Eigen::VectorXcd& p0, const Eigen::VectorXcd& p1) const {
    for (Eigen::Index b = 0; b < p0.size(); ++b)
      if (std::abs(p1(b) - p0(b)) > opt.max_pole_step_rel * (std::abs(p0(b)) + floor)) return true;
    return false;
  }
  // out ends with (k0, p0); appends the refined interior and (k1, p1 matched).
  void segment(double k0, const Eigen::VectorXcd& p0, double k1, const Eigen::VectorXcd& p1_raw) {
    Eigen::VectorXcd p1 = match(p0, p1_raw);
    if (k1 - k0 > min_step && static_cast<int>(out.gains.size()) < opt.max_points && too_far(p0, p1)) {
      const double km = 0.5 * (k0 + k1);
      const Eigen::VectorXcd pm = match(p0, poles_at(km));
      segment(k0, p0, km, pm);
      segment(km, out.poles.back(), k1, p1);
      return;
    }
    out.gains.push_back(k1);
    out.poles.push_back(std::move(p1));
  }
};

void check_gains(const std::vector<double>& gains) {
  if (gains.size() < 2) throw std::invalid_argument("root_locus: need at least 2 gains");
  for (std::size_t i = 0; i < gains.size(); ++i) {
    if (!std::isfinite(gains[i])) throw std::invalid_argument("root_locus: gain " + std::to_string(i) + " is not finite");
    if (i > 0 && !(gains[i] > gains[i - 1]))
      throw std::invalid_argument("root_locus: gains must be strictly ascending (gain " + std::to_string(i) + ")");
  }
}

}  // namespace

namespace detail {

std::vector<double> uniform(double k_min, double k_max, int samples, const char* who) {
  if (!std::isfinite(k_min) || !std::isfinite(k_max) || !(k_min < k_max))
    throw std::invalid_argument(std::string(who) + ": need finite k_min < k_max");
  if (samples < 2) throw std::invalid_argument(std::string(who) + ": need at least 2 samples");
  std::vector<double> g(static_cast<std::size_t>(samples));
  for (int i = 0; i < samples; ++i) g[static_cast<std::size_t>(i)] = k_min + (k_max - k_min) * i / (samples - 1);
  g.back() = k_max;
  return g;
}

}  // namespace detail

namespace {

void check_loop_polynomials(const aero::Polynomial& num, const aero::Polynomial& den, const char* who) {
  if (!num.coefficients.allFinite() || !den.coefficients.allFinite())
    throw std::invalid_argument(std::string(who) + ": non-finite coefficients");
  if (num.degree() < 0) throw std::invalid_argument(std::string(who) + ": N(s) is the zero polynomial (no loop)");
  if (den.degree() < 1) throw std::invalid_argument(std::string(who) + ": Delta(s) must have degree >= 1");
  if (num.degree() > den.degree())
    throw std::invalid_argument(std::string(who) + ": deg N > deg Delta (improper loop)");
}

Eigen::VectorXcd roots_or_empty(const aero::Polynomial& p) {
  return p.degree() <= 0 ? Eigen::VectorXcd(0) : aero::roots(p);
}

RootLocus run(const PoleFn& poles_at, std::vector<double> gains, const RootLocusOptions& opt, RootLocus base) {
  check_gains(gains);
  if (!(opt.max_pole_step_rel > 0.0) || !(opt.scale_floor_rel > 0.0))
    throw std::invalid_argument("root_locus: max_pole_step_rel and scale_floor_rel must be positive");
  double scale = 0.0;
  for (Eigen::Index i = 0; i < base.open_loop_poles.size(); ++i) scale = std::max(scale, std::abs(base.open_loop_poles(i)));
  for (Eigen::Index i = 0; i < base.open_loop_zeros.size(); ++i) scale = std::max(scale, std::abs(base.open_loop_zeros(i)));
  if (scale == 0.0) scale = 1.0;
  Refiner r{poles_at, opt, opt.scale_floor_rel * scale, opt.min_gain_step_rel * (gains.back() - gains.front()), base};
  base.gains.push_back(gains.front());
  base.poles.push_back(poles_at(gains.front()));
  for (std::size_t i = 1; i < gains.size(); ++i) {
    const Eigen::VectorXcd p0 = base.poles.back();
    r.segment(gains[i - 1], p0, gains[i], poles_at(gains[i]));
  }
  return base;
}

// p(j w) = re(w) + j im(w) as real polynomials in w.
std::pair<aero::Polynomial, aero::Polynomial> on_imaginary_axis(const aero::Polynomial& p) {
  const int d = std::max(p.degree(), 0);
  Eigen::VectorXd re = Eigen::VectorXd::Zero(d + 1), im = Eigen::VectorXd::Zero(d + 1);
  for (int k = 0; k <= d; ++k) {
    const double c = p.coefficient_of_power(k);
    const int idx = d - k;  // highest power first
    switch (k % 4) {
      case 0: re(idx) = c; break;
      case 1: im(idx) = c; break;
      case 2: re(idx) = -c; break;
      default: im(idx) = -c; break;
    }
  }
  return {aero::Polynomial(re), aero::Polynomial(im)};
}

bool is_real(std::complex<double> z) { return std::abs(z.imag()) <= 1e-7 * std::max(1.0, std::abs(z)); }

}  // namespace

RootLocus root_locus(const aero::Polynomial& numerator, const aero::Polynomial& denominator, std::vector<double> gains,
                     const RootLocusOptions& options) {
  check_loop_polynomials(numerator, denominator, "root_locus");
  RootLocus base;
  base.numerator = aero::trim_leading_zeros(numerator);
  base.denominator = aero::trim_leading_zeros(denominator);
  base.open_loop_poles = aero::roots(base.denominator);
  base.open_loop_zeros = roots_or_empty(base.numerator);
  const int n = base.denominator.degree();
  const double lead = base.denominator.coefficients(0);
  const aero::Polynomial num = base.numerator, den = base.denominator;
  const PoleFn poles_at = [num, den, n, lead](double k) {
    const aero::Polynomial cl = den + k * num;
    const double c0 = cl.coefficient_of_power(n);
    if (std::abs(c0) <= 1e-12 * std::abs(lead)) {
      std::ostringstream s;
      s << "root_locus: at K = " << k << " the s^" << n
        << " coefficient of Delta + K N vanishes (a closed-loop pole at infinity); exclude this gain";
      throw std::domain_error(s.str());
    }
    return aero::roots(aero::Polynomial(cl.coefficients.tail(n + 1)));
  };
  return run(poles_at, std::move(gains), options, std::move(base));
}

RootLocus root_locus(const aero::Polynomial& numerator, const aero::Polynomial& denominator, double k_min,
                     double k_max, const RootLocusOptions& options) {
  return root_locus(numerator, denominator, uniform(k_min, k_max, options.initial_samples, "root_locus"), options);
}

namespace detail {

// The state-space locus; *evaluations (if given) counts the closed loops solved.
RootLocus state_space_locus(const StateSpace& sys, const std::string& measured, const std::string& input,
                            std::vector<double> gains, const RootLocusOptions& options, int* evaluations) {
  const aero::TransferFunction g = loop_transfer_function(sys, measured, input);
  RootLocus base;
  base.numerator = aero::trim_leading_zeros(g.numerator);
  base.denominator = g.denominator;
  base.open_loop_poles = poles(sys);
  base.open_loop_zeros = base.numerator.degree() < 0 ? Eigen::VectorXcd(0) : roots_or_empty(base.numerator);
  const PoleFn poles_at = [&sys, &measured, &input, evaluations](double k) {
    if (evaluations) ++*evaluations;
    return poles(close_loop(sys, SingleLoop{measured, input, k}));
  };
  return run(poles_at, std::move(gains), options, std::move(base));
}

}  // namespace detail

RootLocus root_locus(const StateSpace& sys, const std::string& measured, const std::string& input,
                     std::vector<double> gains, const RootLocusOptions& options) {
  return state_space_locus(sys, measured, input, std::move(gains), options, nullptr);
}

RootLocus root_locus(const StateSpace& sys, const std::string& measured, const std::string& input, double k_min,
                     double k_max, const RootLocusOptions& options) {
  return root_locus(sys, measured, input, uniform(k_min, k_max, options.initial_samples, "root_locus"), options);
}

RootLocusRules root_locus_rules(const aero::Polynomial& numerator, const aero::Polynomial& denominator,
                                bool positive_gain) {
  check_loop_polynomials(numerator, denominator, "root_locus_rules");
  const aero::Polynomial N = aero::trim_leading_zeros(numerator), D = aero::trim_leading_zeros(denominator);
  RootLocusRules r;
  r.branches = D.degree();
  r.poles = aero::roots(D);
  r.zeros = roots_or_empty(N);
  r.q = D.degree() - N.degree();
  const double pi = std::numbers::pi;
  // Rules 4 and 5 hold for K N/Delta with monic N and Delta: the sign that
  // decides between their K > 0 and K < 0 forms is that of K lead(N)/lead(Delta)
  // (the thesis's theta/delta_e has lead(N) < 0: its K < 0 branch follows the
  // K > 0 rules, asymptotes vertical through the centroid).
  const bool rules_positive = positive_gain == (N.coefficients(0) / D.coefficients(0) > 0.0);
  if (r.q > 0) {
    r.centroid = (r.poles.sum().real() - (r.zeros.size() ? r.zeros.sum().real() : 0.0)) / r.q;
    for (int k = 0; k < r.q; ++k) {
      double a = (rules_positive ? (2 * k + 1) : (2 * k)) * pi / r.q;
      while (a > pi) a -= 2 * pi;
      r.asymptote_angles_rad.push_back(a);
    }
    std::sort(r.asymptote_angles_rad.begin(), r.asymptote_angles_rad.end());
  }

  // Rule 5: real poles and zeros, descending; interval below the k-th has k of them to its right.
  std::vector<double> crit;
  for (Eigen::Index i = 0; i < r.poles.size(); ++i)
    if (is_real(r.poles(i))) crit.push_back(r.poles(i).real());
  for (Eigen::Index i = 0; i < r.zeros.size(); ++i)
    if (is_real(r.zeros(i))) crit.push_back(r.zeros(i).real());
  std::sort(crit.begin(), crit.end(), std::greater<>());
  const int want = rules_positive ? 1 : 0;
  std::vector<RealInterval> segs;
  if (!rules_positive && !crit.empty()) segs.push_back({crit.front(), std::numeric_limits<double>::infinity()});
  if (!rules_positive && crit.empty())
    segs.push_back({-std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity()});
  for (std::size_t k = 0; k < crit.size(); ++k) {
    const int right = static_cast<int>(k + 1);
    if (right % 2 != want) continue;
    const double lo = k + 1 < crit.size() ? crit[k + 1] : -std::numeric_limits<double>::infinity();
    if (lo < crit[k]) segs.push_back({lo, crit[k]});
  }
  std::sort(segs.begin(), segs.end(), [](const auto& a, const auto& b) { return a.left < b.left; });
  for (const auto& s : segs) {
    if (!r.real_axis_segments.empty() && r.real_axis_segments.back().right >= s.left)
      r.real_axis_segments.back().right = std::max(r.real_axis_segments.back().right, s.right);
    else
      r.real_axis_segments.push_back(s);
  }

  const auto gain_ok = [positive_gain](double k) { return positive_gain ? k >= 0.0 : k <= 0.0; };
  // Breakaway / break-in: Delta' N - Delta N' = 0, K = -Delta/N.
  const aero::Polynomial dk = aero::derivative(D) * N - D * aero::derivative(N);
  if (aero::trim_leading_zeros(dk).degree() > 0) {
    const Eigen::VectorXcd s = aero::roots(aero::trim_leading_zeros(dk));
    for (Eigen::Index i = 0; i < s.size(); ++i) {
      if (!is_real(s(i))) continue;
      const double x = s(i).real(), nx = N(x);
      if (nx == 0.0) continue;
      const double k = -D(x) / nx;
      if (gain_ok(k) && std::isfinite(k)) r.breakaway_points.push_back(x);
    }
    std::sort(r.breakaway_points.begin(), r.breakaway_points.end());
  }
  // Imaginary-axis crossings: Im(Delta(jw) conj N(jw)) = Di Nr - Dr Ni = 0.
  const auto [Dr, Di] = on_imaginary_axis(D);
  const auto [Nr, Ni] = on_imaginary_axis(N);
  const aero::Polynomial cross = aero::trim_leading_zeros(Di * Nr - Dr * Ni);
  std::vector<double> omegas;
  if (cross.degree() > 0) {
    const Eigen::VectorXcd w = aero::roots(cross);
    for (Eigen::Index i = 0; i < w.size(); ++i)
      if (is_real(w(i)) && w(i).real() >= -1e-9) omegas.push_back(std::max(0.0, w(i).real()));
  } else if (cross.degree() < 0) {
    omegas.push_back(0.0);  // Delta/N real on the whole axis: only s = 0 is tested
  }
  std::sort(omegas.begin(), omegas.end());
  for (double w : omegas) {
    if (!r.imaginary_axis_crossings.empty() &&
        std::abs(r.imaginary_axis_crossings.back().omega_rad_s - w) <= 1e-9 * std::max(1.0, w))
      continue;
    const std::complex<double> jw(0.0, w);
    const std::complex<double> nv = N(jw);
    if (std::abs(nv) == 0.0) continue;
    const std::complex<double> k = -D(jw) / nv;
    if (std::abs(k.imag()) > 1e-7 * std::max(1.0, std::abs(k))) continue;
    if (gain_ok(k.real())) r.imaginary_axis_crossings.push_back({k.real(), w});
  }
  return r;
}

}  // namespace control
