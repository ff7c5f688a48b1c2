// Dryden turbulence, MIL-F-8785C; equations and sources in turbulence.h.
#include "aero/turbulence.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>

namespace aero {
namespace {

constexpr double kFt_m = 0.3048;
constexpr double kKnot_m_s = 1852.0 / 3600.0;
constexpr double kSqrt3 = 1.7320508075688772935;

std::string dryden_number(double v) {
  std::ostringstream s;
  s.precision(10);
  s << v;
  return s.str();
}

[[noreturn]] void fail(const std::string& what) { throw std::invalid_argument("Dryden turbulence: " + what); }

// MIL-F-8785C figure 7 as digitized in JSBSim's FGWinds.cpp: sigma in ft/s at
// altitudes kFig7Alt_ft for the curves P = 2e-1, 1e-1, 1e-2, 1e-3, 1e-4, 1e-5, 1e-6.
constexpr std::array<double, 12> kFig7Alt_ft = {500.0,   1750.0,  3750.0,  7500.0,  15000.0, 25000.0,
                                                35000.0, 45000.0, 55000.0, 65000.0, 75000.0, 80000.0};
constexpr std::array<std::array<double, 12>, 7> kFig7Sigma_ft_s = {{
    {3.2, 2.2, 1.5, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0},
    {4.2, 3.6, 3.3, 1.6, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0},
    {6.6, 6.9, 7.4, 6.7, 4.6, 2.7, 0.4, 0.0, 0.0, 0.0, 0.0, 0.0},
    {8.6, 9.6, 10.6, 10.1, 8.0, 6.6, 5.0, 4.2, 2.7, 0.0, 0.0, 0.0},
    {11.8, 13.0, 16.0, 15.1, 11.6, 9.7, 8.1, 8.2, 7.9, 4.9, 3.2, 2.1},
    {15.6, 17.6, 23.0, 23.6, 22.1, 20.0, 16.0, 15.1, 12.1, 7.9, 6.2, 5.1},
    {18.7, 21.5, 28.4, 30.2, 30.7, 31.0, 25.2, 23.1, 17.5, 10.7, 8.4, 7.2},
}};

double fig7_sigma_ft_s(double h_ft, Exceedance e) {
  const auto& row = kFig7Sigma_ft_s.at(static_cast<std::size_t>(e));
  if (h_ft <= kFig7Alt_ft.front()) return row.front();
  if (h_ft >= kFig7Alt_ft.back()) return row.back();
  std::size_t i = 1;
  while (kFig7Alt_ft[i] < h_ft) ++i;
  const double f = (h_ft - kFig7Alt_ft[i - 1]) / (kFig7Alt_ft[i] - kFig7Alt_ft[i - 1]);
  return row[i - 1] + f * (row[i] - row[i - 1]);
}

/// g_n(z) = 1 - e^{-z} sum_{k=0..n} z^k / k!  (regularized lower incomplete gamma P(n+1, z)), z >= 0.
double incomplete_gamma_tail(int n, double z) {
  if (z <= 0.0) return 0.0;
  if (z < 1.0) {  // e^{-z} sum_{k>n} z^k/k!: positive terms, no cancellation
    double term = 1.0;
    for (int k = 1; k <= n + 1; ++k) term *= z / k;
    double sum = 0.0;
    for (int k = n + 2; k < n + 60 && term > 1e-18 * sum; ++k) {
      sum += term;
      term *= z / k;
    }
    return std::exp(-z) * sum;
  }
  double partial = 1.0, term = 1.0;
  for (int k = 1; k <= n; ++k) {
    term *= z / k;
    partial += term;
  }
  return 1.0 - std::exp(-z) * partial;  // >= 1 - 2.5/e = 0.08 for n <= 2: no cancellation
}

void check_a_h(double a_h) {
  if (!(a_h >= 0.0) || !std::isfinite(a_h)) fail("a h = V dt / L = " + dryden_number(a_h) + " must be finite and >= 0");
}

DrydenScales low_altitude(double h_ft, double W20_m_s) {
  const double d = 0.177 + 0.000823 * h_ft;
  DrydenScales s;
  s.L_w_m = h_ft * kFt_m;
  s.L_u_m = s.L_v_m = h_ft / std::pow(d, 1.2) * kFt_m;
  s.sigma_w_m_s = 0.1 * W20_m_s;
  s.sigma_u_m_s = s.sigma_v_m_s = s.sigma_w_m_s / std::pow(d, 0.4);
  return s;
}

DrydenScales high_altitude(double h_ft, Exceedance e) {
  DrydenScales s;
  s.L_u_m = s.L_v_m = s.L_w_m = 1750.0 * kFt_m;
  s.sigma_u_m_s = s.sigma_v_m_s = s.sigma_w_m_s = fig7_sigma_ft_s(h_ft, e) * kFt_m;
  return s;
}

void check_exceedance(Exceedance e) {
  if (static_cast<int>(e) < 0 || static_cast<int>(e) > 6) fail("unknown exceedance curve");
}

}  // namespace

// ---------------------------------------------------------------- random numbers

double PortableNormal::next() {
  if (has_spare_) {
    has_spare_ = false;
    return spare_;
  }
  // Top 53 bits v in [0, 2^53) -> (2v + 1 - 2^53) / 2^53: an odd multiple of 2^-53 in (-1, 1).
  // The numerator is formed in 64-bit integers (2v + 1 needs 54 bits), then converted exactly.
  constexpr std::int64_t kTwoPow53 = std::int64_t{1} << 53;
  auto uniform = [this] {
    const auto v = static_cast<std::int64_t>(engine_() >> 11);
    return static_cast<double>(2 * v + 1 - kTwoPow53) / static_cast<double>(kTwoPow53);
  };
  for (;;) {
    const double u1 = uniform();
    const double u2 = uniform();
    const double s = u1 * u1 + u2 * u2;  // > 0: neither u is zero
    if (s >= 1.0) continue;
    const double f = std::sqrt(-2.0 * std::log(s) / s);
    spare_ = u2 * f;
    has_spare_ = true;
    return u1 * f;
  }
}

// ---------------------------------------------------------------- exact steps

DrydenLongitudinalStep dryden_longitudinal_step(double a_h) {
  check_a_h(a_h);
  DrydenLongitudinalStep s;
  s.phi = std::exp(-a_h);
  s.noise_gain = std::sqrt(-std::expm1(-2.0 * a_h));
  return s;
}

DrydenTransverseStep dryden_transverse_step(double a_h) {
  check_a_h(a_h);
  DrydenTransverseStep s;
  const double e = std::exp(-a_h), z = 2.0 * a_h;
  s.Phi << e, 0.0, a_h * e, e;
  const double q11 = -std::expm1(-z) / 2.0, q12 = incomplete_gamma_tail(1, z) / 4.0,
               q22 = incomplete_gamma_tail(2, z) / 4.0;
  s.Q << q11, q12, q12, q22;
  if (q11 > 0.0) {
    const double l11 = std::sqrt(q11), l21 = q12 / l11;
    s.L << l11, 0.0, l21, std::sqrt(std::max(0.0, q22 - l21 * l21));
  }
  return s;
}

Eigen::Matrix2d dryden_transverse_stationary_covariance() { return (Eigen::Matrix2d() << 0.5, 0.25, 0.25, 0.25).finished(); }

Eigen::RowVector2d dryden_transverse_output() { return {kSqrt3, 1.0 - kSqrt3}; }

// ---------------------------------------------------------------- scales

double severity_W20_m_s(TurbulenceSeverity s) {
  switch (s) {
    case TurbulenceSeverity::Light: return 15.0 * kKnot_m_s;
    case TurbulenceSeverity::Moderate: return 30.0 * kKnot_m_s;
    case TurbulenceSeverity::Severe: return 45.0 * kKnot_m_s;
  }
  fail("unknown severity");
}

Exceedance severity_exceedance(TurbulenceSeverity s) {
  switch (s) {
    case TurbulenceSeverity::Light: return Exceedance::P1e_2;
    case TurbulenceSeverity::Moderate: return Exceedance::P1e_3;
    case TurbulenceSeverity::Severe: return Exceedance::P1e_5;
  }
  fail("unknown severity");
}

double mil_f_8785c_high_altitude_sigma_m_s(double altitude_m, Exceedance e) {
  if (std::isnan(altitude_m)) fail("altitude_m is NaN");
  check_exceedance(e);
  return fig7_sigma_ft_s(altitude_m / kFt_m, e) * kFt_m;
}

DrydenScales mil_f_8785c_scales(double altitude_m, double W20_m_s, Exceedance e) {
  if (std::isnan(altitude_m)) fail("altitude_m is NaN");
  if (!(W20_m_s >= 0.0) || !std::isfinite(W20_m_s)) fail("W20_m_s = " + dryden_number(W20_m_s) + " must be finite and >= 0");
  check_exceedance(e);
  const double h_ft = std::max(altitude_m / kFt_m, 10.0);
  if (h_ft <= 1000.0) return low_altitude(h_ft, W20_m_s);
  if (h_ft >= 2000.0) return high_altitude(h_ft, e);
  const DrydenScales lo = low_altitude(1000.0, W20_m_s), hi = high_altitude(2000.0, e);
  const double f = (h_ft - 1000.0) / 1000.0;
  auto lerp = [f](double a, double b) { return a + f * (b - a); };
  DrydenScales s;
  s.sigma_u_m_s = lerp(lo.sigma_u_m_s, hi.sigma_u_m_s);
  s.sigma_v_m_s = lerp(lo.sigma_v_m_s, hi.sigma_v_m_s);
  s.sigma_w_m_s = lerp(lo.sigma_w_m_s, hi.sigma_w_m_s);
  s.L_u_m = lerp(lo.L_u_m, hi.L_u_m);
  s.L_v_m = lerp(lo.L_v_m, hi.L_v_m);
  s.L_w_m = lerp(lo.L_w_m, hi.L_w_m);
  return s;
}

DrydenParams DrydenParams::fixed_scales(const DrydenScales& s) {
  DrydenParams p;
  p.source = DrydenScaleSource::Fixed;
  p.fixed = s;
  return p;
}

DrydenParams DrydenParams::mil_f_8785c(double W20_m_s, Exceedance e) {
  DrydenParams p;
  p.source = DrydenScaleSource::MilF8785c;
  p.W20_m_s = W20_m_s;
  p.exceedance = e;
  return p;
}

DrydenParams DrydenParams::mil_f_8785c(TurbulenceSeverity s) {
  return mil_f_8785c(severity_W20_m_s(s), severity_exceedance(s));
}

void validate_dryden_params(const DrydenParams& p) {
  if (p.source == DrydenScaleSource::Fixed) {
    const DrydenScales& s = p.fixed;
    auto sigma = [](double v, const char* name) {
      if (!(v >= 0.0) || !std::isfinite(v)) fail(std::string(name) + " = " + dryden_number(v) + " must be finite and >= 0");
    };
    auto length = [](double v, const char* name) {
      if (!(v > 0.0) || !std::isfinite(v)) fail(std::string(name) + " = " + dryden_number(v) + " must be finite and > 0");
    };
    sigma(s.sigma_u_m_s, "sigma_u_m_s");
    sigma(s.sigma_v_m_s, "sigma_v_m_s");
    sigma(s.sigma_w_m_s, "sigma_w_m_s");
    length(s.L_u_m, "L_u_m");
    length(s.L_v_m, "L_v_m");
    length(s.L_w_m, "L_w_m");
  } else if (p.source == DrydenScaleSource::MilF8785c) {
    if (!(p.W20_m_s >= 0.0) || !std::isfinite(p.W20_m_s))
      fail("W20_m_s = " + dryden_number(p.W20_m_s) + " must be finite and >= 0");
    check_exceedance(p.exceedance);
  } else {
    fail("unknown scale source");
  }
}

// ---------------------------------------------------------------- the filters

DrydenTurbulence::DrydenTurbulence(const DrydenParams& params, std::uint64_t seed) : params_(params), noise_(seed) {
  validate_dryden_params(params_);
  reset(seed);
}

void DrydenTurbulence::reset(std::uint64_t seed) {
  noise_.reset(seed);
  cache_ = Coefficients{};
  // Stationary start: x_u ~ N(0, 1); x_v, x_w ~ N(0, P), chol(P) = [1/sqrt2 0; sqrt2/4 1/(2 sqrt2)].
  const double r2 = std::sqrt(2.0);
  x_u_ = noise_.next();
  for (Eigen::Vector2d* x : {&x_v_, &x_w_}) {
    const double n1 = noise_.next(), n2 = noise_.next();
    *x = Eigen::Vector2d(n1 / r2, r2 / 4.0 * n1 + n2 / (2.0 * r2));
  }
}

DrydenScales DrydenTurbulence::scales_at(double altitude_m) const {
  if (params_.source == DrydenScaleSource::Fixed) return params_.fixed;
  return mil_f_8785c_scales(altitude_m, params_.W20_m_s, params_.exceedance);
}

Eigen::Vector3d DrydenTurbulence::gust_B_m_s(double altitude_m) const {
  if (!std::isfinite(altitude_m)) fail("altitude_m = " + dryden_number(altitude_m) + " is not finite");
  const DrydenScales s = scales_at(altitude_m);
  const Eigen::RowVector2d C = dryden_transverse_output();
  return {s.sigma_u_m_s * x_u_, s.sigma_v_m_s * C.dot(x_v_), s.sigma_w_m_s * C.dot(x_w_)};
}

Eigen::Vector3d DrydenTurbulence::step(double dt_s, double V_m_s, double altitude_m) {
  if (!(dt_s >= 0.0) || !std::isfinite(dt_s)) fail("dt_s = " + dryden_number(dt_s) + " must be finite and >= 0");
  if (!(V_m_s >= 0.0) || !std::isfinite(V_m_s)) fail("V_m_s = " + dryden_number(V_m_s) + " must be finite and >= 0");
  if (!std::isfinite(altitude_m)) fail("altitude_m = " + dryden_number(altitude_m) + " is not finite");
  if (dt_s == 0.0) return gust_B_m_s(altitude_m);
  const DrydenScales s = scales_at(altitude_m);
  const double a_u = V_m_s / s.L_u_m, a_v = V_m_s / s.L_v_m, a_w = V_m_s / s.L_w_m;
  if (dt_s != cache_.dt_s || a_u != cache_.a_u || a_v != cache_.a_v || a_w != cache_.a_w) {
    cache_.dt_s = dt_s;
    cache_.a_u = a_u;
    cache_.a_v = a_v;
    cache_.a_w = a_w;
    cache_.u = dryden_longitudinal_step(a_u * dt_s);
    cache_.v = dryden_transverse_step(a_v * dt_s);
    cache_.w = a_w == a_v ? cache_.v : dryden_transverse_step(a_w * dt_s);
  }
  // Noise drawn in a fixed order: u, v1, v2, w1, w2.
  // (Separate statements: the evaluation order of constructor arguments is unspecified.)
  Eigen::Vector2d n_v, n_w;
  const double n_u = noise_.next();
  n_v(0) = noise_.next();
  n_v(1) = noise_.next();
  n_w(0) = noise_.next();
  n_w(1) = noise_.next();
  x_u_ = cache_.u.phi * x_u_ + cache_.u.noise_gain * n_u;
  x_v_ = cache_.v.Phi * x_v_ + cache_.v.L * n_v;
  x_w_ = cache_.w.Phi * x_w_ + cache_.w.L * n_w;
  const Eigen::RowVector2d C = dryden_transverse_output();
  return {s.sigma_u_m_s * x_u_, s.sigma_v_m_s * C.dot(x_v_), s.sigma_w_m_s * C.dot(x_w_)};
}

}  // namespace aero
