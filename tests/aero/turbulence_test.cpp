// Tests of aero/turbulence.h and aero/wind.h against independent truth:
//  * the exact one-step models against Van Loan's matrix-exponential formula for
//    int_0^h e^{As} B B^T e^{A^T s} ds (C. F. Van Loan, "Computing integrals
//    involving the matrix exponential", IEEE TAC 23(3), 1978), computed here with
//    Eigen's general matrix exponential, and against the Taylor series of the
//    integral for a h -> 0 (where a naive closed form cancels);
//  * the Dryden autocovariances, closed forms of the MIL-F-8785C spectra
//    (R_u = sigma^2 e^{-a tau}, R_v = R_w = sigma^2 (1 - a tau/2) e^{-a tau}, a = V/L):
//    exactly for the discrete model (C Phi^k P C^T), and statistically for the
//    generated sequences, with tolerances from Bartlett's formula for the
//    variance of a sample autocovariance of a Gaussian process,
//      var R^(k) ~= (sigma^4 / N) sum_m [rho(m)^2 + rho(m+k) rho(m-k)]
//    (M. S. Bartlett 1946; Box & Jenkins, Time Series Analysis, eq. 2.1.13):
//    every statistic must lie within 4 standard errors (two-sided p = 6e-5);
//  * the MIL-F-8785C scale lengths and intensities restated from the standard
//    (figures 10, 11 formulas; figure 7 values at its digitized breakpoints);
//  * the C++ standard's fixed value for std::mt19937_64 ([rand.predef]).
// The seeds are fixed, so each run is deterministic; the tolerances say that the
// seeds were not chosen to pass.
#include "aero/turbulence.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <limits>
#include <random>
#include <stdexcept>
#include <string>
#include <unsupported/Eigen/MatrixFunctions>
#include <vector>

#include "aero/wind.h"

namespace {

using aero::DrydenParams;
using aero::DrydenScales;
using aero::DrydenTurbulence;
using aero::Exceedance;

constexpr double kFt = 0.3048;
constexpr double kNaNValue = std::numeric_limits<double>::quiet_NaN();

double rho_u(double a_tau) { return std::exp(-std::fabs(a_tau)); }
double rho_vw(double a_tau) { return (1.0 - std::fabs(a_tau) / 2.0) * std::exp(-std::fabs(a_tau)); }

/// Bartlett's sum S_k = sum_m [rho(m)^2 + rho(m+k) rho(m-k)] for a sampled correlation rho(a m dt).
double bartlett_sum(const std::function<double(double)>& rho, double a_dt, int k) {
  double s = 0.0;
  const int M = static_cast<int>(60.0 / a_dt) + k + 1;
  for (int m = -M; m <= M; ++m) s += rho(a_dt * m) * rho(a_dt * m) + rho(a_dt * (m + k)) * rho(a_dt * (m - k));
  return s;
}

/// Fixed scales for the statistical tests: short scale lengths so that a few
/// thousand seconds hold tens of thousands of correlation times.
DrydenScales test_scales() {
  DrydenScales s;
  s.sigma_u_m_s = 1.5;
  s.sigma_v_m_s = 1.0;
  s.sigma_w_m_s = 0.8;
  s.L_u_m = 5.0;
  s.L_v_m = 4.0;
  s.L_w_m = 3.0;
  return s;
}
constexpr double kV = 50.0;  // a_u = 10, a_v = 12.5, a_w = 16.7 1/s

/// Running sums of x_i x_{i+k} for k = 0..K-1 of the three components, and of u_i w_i.
struct Moments {
  explicit Moments(int lags) : K(lags), ring(lags), lag(3, std::vector<double>(lags, 0.0)) {}
  void add(const Eigen::Vector3d& g) {
    ring[n % K] = g;
    for (int k = 0; k < K && k <= static_cast<int>(n); ++k) {
      const Eigen::Vector3d& past = ring[(n - k) % K];
      for (int c = 0; c < 3; ++c) lag[c][k] += g(c) * past(c);
    }
    cross_uw += g(0) * g(2);
    ++n;
  }
  double R(int c, int k) const { return lag[c][k] / static_cast<double>(n - k); }
  int K;
  std::vector<Eigen::Vector3d> ring;
  std::vector<std::vector<double>> lag;
  double cross_uw = 0.0;
  std::size_t n = 0;
};

Moments run(double dt, double duration_s, int K, std::uint64_t seed) {
  DrydenTurbulence t(DrydenParams::fixed_scales(test_scales()), seed);
  Moments m(K);
  const long steps = std::lround(duration_s / dt);
  for (long i = 0; i < steps; ++i) m.add(t.step(dt, kV, 100.0));
  return m;
}

// ---------------------------------------------------------------- exact step models

Eigen::Matrix2d transverse_A(double a) { return (Eigen::Matrix2d() << -a, 0.0, a, -a).finished(); }

TEST(DrydenStep, TransverseModelMatchesVanLoanAndTheTaylorSeries) {
  const double a = 1.0;
  Eigen::Matrix2d BBt = Eigen::Matrix2d::Zero();
  BBt(0, 0) = a;  // B = [sqrt(a); 0] (unit-intensity noise)
  const Eigen::Matrix2d P = aero::dryden_transverse_stationary_covariance();
  for (double h : {1e-3, 0.02, 0.3, 1.0, 4.0}) {
    Eigen::Matrix4d M = Eigen::Matrix4d::Zero();
    M.topLeftCorner<2, 2>() = -transverse_A(a);
    M.topRightCorner<2, 2>() = BBt;
    M.bottomRightCorner<2, 2>() = transverse_A(a).transpose();
    const Eigen::Matrix4d F = (M * h).exp();
    const Eigen::Matrix2d Phi_vl = F.bottomRightCorner<2, 2>().transpose();
    const Eigen::Matrix2d Q_vl = Phi_vl * F.topRightCorner<2, 2>();
    const aero::DrydenTransverseStep s = aero::dryden_transverse_step(a * h);
    EXPECT_LT((s.Phi - Phi_vl).cwiseAbs().maxCoeff(), 1e-14) << "h = " << h;
    EXPECT_LT((s.Q - Q_vl).cwiseAbs().maxCoeff(), 2e-15) << "h = " << h;
    EXPECT_LT((s.Q - Q_vl).cwiseAbs().maxCoeff() / Q_vl.cwiseAbs().minCoeff(), 1e-10) << "h = " << h;
    EXPECT_LT((s.L * s.L.transpose() - s.Q).cwiseAbs().maxCoeff(), 1e-16) << "h = " << h;
    // Stationarity: Phi P Phi^T + Q = P (the discrete Lyapunov equation).
    EXPECT_LT((s.Phi * P * s.Phi.transpose() + s.Q - P).cwiseAbs().maxCoeff(), 1e-15) << "h = " << h;
  }
  // a h -> 0: Q = [y - y^2, y^2/2 - 2y^3/3; ., y^3/3 - y^4/2] + O(y^3, y^4, y^5) (Taylor series of the
  // integral); Schur complement Q22 - Q12^2/Q11 = y^3/12 + O(y^4). A naive 1 - e^{-z}(...) loses all digits here.
  for (double y : {1e-8, 1e-6, 1e-4}) {
    const aero::DrydenTransverseStep s = aero::dryden_transverse_step(y);
    const double tol2 = 2 * y * y + 1e-15;  // next Taylor term, or rounding
    EXPECT_NEAR(s.Q(0, 0) / (y - y * y), 1.0, tol2) << y;
    EXPECT_NEAR(s.Q(0, 1) / (y * y / 2 - 2 * y * y * y / 3), 1.0, tol2) << y;
    EXPECT_NEAR(s.Q(1, 1) / (y * y * y / 3 - y * y * y * y / 2), 1.0, tol2) << y;
    EXPECT_NEAR(s.L(1, 1) * s.L(1, 1) / (y * y * y / 12), 1.0, 2 * y + 1e-12) << y;
  }
  const aero::DrydenTransverseStep zero = aero::dryden_transverse_step(0.0);  // V = 0: frozen
  EXPECT_EQ(zero.Phi, Eigen::Matrix2d::Identity());
  EXPECT_EQ(zero.L, Eigen::Matrix2d::Zero());
  EXPECT_THROW(aero::dryden_transverse_step(-1.0), std::invalid_argument);
  EXPECT_THROW(aero::dryden_longitudinal_step(kNaNValue), std::invalid_argument);
}

TEST(DrydenStep, DiscreteModelsReproduceTheDrydenAutocovariancesExactlyAtEverySampleLag) {
  // The sampled model's autocovariance is C Phi^k P C^T (transverse) and phi^k (longitudinal);
  // both must equal the closed forms of the continuous spectra at tau = k h, for any h.
  const Eigen::Matrix2d P = aero::dryden_transverse_stationary_covariance();
  const Eigen::RowVector2d C = aero::dryden_transverse_output();
  EXPECT_NEAR((C * P * C.transpose())(0, 0), 1.0, 1e-15);  // unit variance
  for (double ah : {0.01, 0.25, 1.3}) {
    const aero::DrydenTransverseStep s = aero::dryden_transverse_step(ah);
    const aero::DrydenLongitudinalStep l = aero::dryden_longitudinal_step(ah);
    EXPECT_NEAR(l.phi * l.phi + l.noise_gain * l.noise_gain, 1.0, 1e-15);
    Eigen::Matrix2d Phik = Eigen::Matrix2d::Identity();
    double phik = 1.0;
    for (int k = 0; k <= 40; ++k) {
      EXPECT_NEAR((C * Phik * P * C.transpose())(0, 0), rho_vw(ah * k), 1e-14) << "a h = " << ah << ", k = " << k;
      EXPECT_NEAR(phik, rho_u(ah * k), 1e-14) << "a h = " << ah << ", k = " << k;
      Phik = s.Phi * Phik;
      phik *= l.phi;
    }
  }
}

// ---------------------------------------------------------------- random numbers

TEST(PortableNormal, UsesTheStandardsMt19937_64AndHasNormalMoments) {
  std::mt19937_64 e;  // [rand.predef]: the 10000th output of a default-constructed engine
  for (int i = 1; i < 10000; ++i) e();
  EXPECT_EQ(e(), 9981545732273789042ULL);

  aero::PortableNormal n(12345);
  const int N = 400000;
  double s1 = 0, s2 = 0, s4 = 0, within1 = 0, within2 = 0;
  for (int i = 0; i < N; ++i) {
    const double z = n.next();
    s1 += z;
    s2 += z * z;
    s4 += z * z * z * z;
    within1 += std::fabs(z) < 1.0;
    within2 += std::fabs(z) < 2.0;
  }
  const double p1 = std::erf(1.0 / std::sqrt(2.0)), p2 = std::erf(2.0 / std::sqrt(2.0));
  EXPECT_NEAR(s1 / N, 0.0, 4.0 / std::sqrt(N));                          // sd of the mean 1/sqrt(N)
  EXPECT_NEAR(s2 / N, 1.0, 4.0 * std::sqrt(2.0 / N));                    // var of z^2 = 2
  EXPECT_NEAR(s4 / N, 3.0, 4.0 * std::sqrt(96.0 / N));                   // var of z^4 = 105 - 9
  EXPECT_NEAR(within1 / N, p1, 4.0 * std::sqrt(p1 * (1 - p1) / N));      // binomial
  EXPECT_NEAR(within2 / N, p2, 4.0 * std::sqrt(p2 * (1 - p2) / N));
}

TEST(PortableNormal, PinnedFirstValuesOfTheDocumentedAlgorithm) {
  // A pin, so that a change of the algorithm (or a platform whose std::log rounds
  // differently) shows here. The values were reproduced digit for digit by a
  // separate Python implementation of the documented algorithm (top 53 bits ->
  // (2v + 1 - 2^53) / 2^53, Marsaglia polar) fed the first std::mt19937_64(1) words.
  aero::PortableNormal n(1);
  const double expected[4] = {-0.039399956754155335, -0.38683176162104016, -0.24894784633514491,
                              0.68682363917932487};
  for (double x : expected) EXPECT_NEAR(n.next(), x, 1e-15 * std::max(1.0, std::fabs(x)));
}

// ---------------------------------------------------------------- the generated process

TEST(DrydenTurbulence, VarianceOfEachComponentIsSigmaSquaredForDt10msAnd1msAnd100ms) {
  const DrydenScales s = test_scales();
  const double sig[3] = {s.sigma_u_m_s, s.sigma_v_m_s, s.sigma_w_m_s};
  const double a[3] = {kV / s.L_u_m, kV / s.L_v_m, kV / s.L_w_m};
  for (double dt : {0.1, 0.01, 0.001}) {
    const double duration = dt == 0.001 ? 4000.0 : dt * 200000;  // N = 2e5 (4e6 at 1 ms)
    const Moments m = run(dt, duration, 1, 7);
    for (int c = 0; c < 3; ++c) {
      const auto rho = c == 0 ? std::function<double(double)>(rho_u) : std::function<double(double)>(rho_vw);
      const double rel_se = std::sqrt(bartlett_sum(rho, a[c] * dt, 0) / static_cast<double>(m.n));
      const double rel = m.R(c, 0) / (sig[c] * sig[c]) - 1.0;
      std::printf("[ info ] dt = %5.3f s, N = %7zu, %c: var/sigma^2 - 1 = %+.4f, rel. s.e. %.4f (z = %+.2f)\n", dt, m.n,
                  "uvw"[c], rel, rel_se, rel / rel_se);
      EXPECT_LT(std::fabs(rel), 4.0 * rel_se) << "component " << "uvw"[c] << ", dt = " << dt;
    }
  }
}

TEST(DrydenTurbulence, AutocovarianceMatchesTheDrydenClosedFormsAndComponentsAreUncorrelated) {
  const DrydenScales s = test_scales();
  const double sig[3] = {s.sigma_u_m_s, s.sigma_v_m_s, s.sigma_w_m_s};
  const double a[3] = {kV / s.L_u_m, kV / s.L_v_m, kV / s.L_w_m};
  const double dt = 0.01;
  const Moments m = run(dt, 3000.0, 31, 99);
  for (int c = 0; c < 3; ++c) {
    const auto rho = c == 0 ? std::function<double(double)>(rho_u) : std::function<double(double)>(rho_vw);
    for (int k : {5, 10, 16, 30}) {
      const double truth = sig[c] * sig[c] * rho(a[c] * k * dt);
      const double se = sig[c] * sig[c] * std::sqrt(bartlett_sum(rho, a[c] * dt, k) / static_cast<double>(m.n - k));
      std::printf("[ info ] %c: tau = %.2f s (a tau = %.2f): R = %+.5f, closed form %+.5f, s.e. %.5f (z = %+.2f)\n",
                  "uvw"[c], k * dt, a[c] * k * dt, m.R(c, k), truth, se, (m.R(c, k) - truth) / se);
      EXPECT_NEAR(m.R(c, k), truth, 4.0 * se) << "component " << "uvw"[c] << ", lag " << k;
    }
  }
  // Cross-covariance of u and w at lag 0: zero, s.e.^2 = sigma_u^2 sigma_w^2 sum_m rho_u(m) rho_w(m) / N.
  double S = 0.0;
  for (int k = -3000; k <= 3000; ++k) S += rho_u(a[0] * k * dt) * rho_vw(a[2] * k * dt);
  const double se = sig[0] * sig[2] * std::sqrt(S / static_cast<double>(m.n));
  EXPECT_NEAR(m.cross_uw / static_cast<double>(m.n), 0.0, 4.0 * se);
}

TEST(DrydenTurbulence, VarianceStaysSigmaSquaredWhenTheAirspeedChangesEveryStep) {
  // The normalized state's stationary covariance does not depend on a = V/L, so
  // alternating V between 20 and 80 m/s keeps every sample at variance sigma^2.
  // Tolerance: the Bartlett bound of the slower filter (V = 20 m/s) is conservative.
  DrydenTurbulence t(DrydenParams::fixed_scales(test_scales()), 3);
  const double dt = 0.01;
  const long steps = 200000;
  Eigen::Vector3d sum2 = Eigen::Vector3d::Zero();
  for (long i = 0; i < steps; ++i) sum2 += t.step(dt, i % 2 ? 80.0 : 20.0, 100.0).cwiseAbs2();
  const DrydenScales s = test_scales();
  const double rel_se = std::sqrt(bartlett_sum(rho_u, 20.0 / s.L_u_m * dt, 0) / steps);
  EXPECT_NEAR(sum2(0) / steps / (s.sigma_u_m_s * s.sigma_u_m_s), 1.0, 4.0 * rel_se);
  EXPECT_NEAR(sum2(1) / steps / (s.sigma_v_m_s * s.sigma_v_m_s), 1.0, 4.0 * rel_se);
  EXPECT_NEAR(sum2(2) / steps / (s.sigma_w_m_s * s.sigma_w_m_s), 1.0, 4.0 * rel_se);
}

TEST(DrydenTurbulence, StartsInTheStationaryDistribution) {
  // Over many seeds, the gust before any step and after one step has variance sigma^2
  // (independent samples: s.e. of var/sigma^2 is sqrt(2/N)).
  const int N = 4000;
  const DrydenScales s = test_scales();
  Eigen::Vector3d at0 = Eigen::Vector3d::Zero(), at1 = Eigen::Vector3d::Zero();
  for (int seed = 0; seed < N; ++seed) {
    DrydenTurbulence t(DrydenParams::fixed_scales(s), 1000 + seed);
    at0 += t.gust_B_m_s(100.0).cwiseAbs2();
    at1 += t.step(0.01, kV, 100.0).cwiseAbs2();
  }
  const Eigen::Vector3d sig2(s.sigma_u_m_s * s.sigma_u_m_s, s.sigma_v_m_s * s.sigma_v_m_s, s.sigma_w_m_s * s.sigma_w_m_s);
  for (int c = 0; c < 3; ++c) {
    EXPECT_NEAR(at0(c) / N / sig2(c), 1.0, 4.0 * std::sqrt(2.0 / N)) << "uvw"[c];
    EXPECT_NEAR(at1(c) / N / sig2(c), 1.0, 4.0 * std::sqrt(2.0 / N)) << "uvw"[c];
  }
}

TEST(DrydenTurbulence, SameSeedSameSequenceDifferentSeedDifferentSequence) {
  const DrydenParams p = DrydenParams::mil_f_8785c(aero::TurbulenceSeverity::Moderate);
  DrydenTurbulence a(p, 2024), b(p, 2024), c(p, 2025);
  std::vector<Eigen::Vector3d> first;
  int equal_to_c = 0;
  for (int i = 0; i < 2000; ++i) {
    const double h = 50.0 + i;  // climbing through the low-altitude and blending layers
    const Eigen::Vector3d ga = a.step(0.01, 60.0, h), gb = b.step(0.01, 60.0, h), gc = c.step(0.01, 60.0, h);
    EXPECT_EQ(ga, gb) << "step " << i;
    equal_to_c += ga == gc;
    first.push_back(ga);
  }
  EXPECT_EQ(equal_to_c, 0);
  a.reset(2024);  // reset = fresh construction
  for (int i = 0; i < 2000; ++i) ASSERT_EQ(a.step(0.01, 60.0, 50.0 + i), first[i]) << "after reset, step " << i;
  EXPECT_EQ(a.step(0.0, 60.0, 100.0), a.gust_B_m_s(100.0));  // dt = 0 does not advance
}

// ---------------------------------------------------------------- MIL-F-8785C scales

TEST(MilF8785c, LowAltitudeScaleLengthsAndIntensitiesFollowFigures10And11) {
  const double W20 = 15.0;  // m/s
  for (double h_ft : {10.0, 50.0, 100.0, 300.0, 700.0, 1000.0}) {
    const DrydenScales s = aero::mil_f_8785c_scales(h_ft * kFt, W20, Exceedance::P1e_3);
    const double d = 0.177 + 0.000823 * h_ft;
    EXPECT_NEAR(s.L_w_m, h_ft * kFt, 1e-9) << h_ft;
    EXPECT_NEAR(s.L_u_m, h_ft / std::pow(d, 1.2) * kFt, 1e-9) << h_ft;
    EXPECT_EQ(s.L_v_m, s.L_u_m);
    EXPECT_NEAR(s.sigma_w_m_s, 1.5, 1e-12);
    EXPECT_NEAR(s.sigma_u_m_s, 1.5 / std::pow(d, 0.4), 1e-12) << h_ft;
    EXPECT_EQ(s.sigma_v_m_s, s.sigma_u_m_s);
  }
  // Spot values worked by hand: h = 100 ft: d = 0.2593, L_u = 100 / 0.2593^1.2 = 505.1 ft,
  // sigma_u / sigma_w = 0.2593^-0.4 = 1.716. h = 1000 ft: d = 1, everything equal.
  const DrydenScales s100 = aero::mil_f_8785c_scales(100 * kFt, W20, Exceedance::P1e_3);
  EXPECT_NEAR(s100.L_u_m / kFt, 505.1, 0.1);
  EXPECT_NEAR(s100.sigma_u_m_s / s100.sigma_w_m_s, 1.716, 0.001);
  const DrydenScales s1000 = aero::mil_f_8785c_scales(1000 * kFt, W20, Exceedance::P1e_3);
  EXPECT_NEAR(s1000.L_u_m, 1000 * kFt, 1e-9);
  EXPECT_NEAR(s1000.sigma_u_m_s, 1.5, 1e-12);
  // Below 10 ft (and below ground) the 10 ft values.
  const DrydenScales s0 = aero::mil_f_8785c_scales(0.0, W20, Exceedance::P1e_3);
  const DrydenScales s10 = aero::mil_f_8785c_scales(10 * kFt, W20, Exceedance::P1e_3);
  EXPECT_EQ(s0.L_w_m, s10.L_w_m);
  EXPECT_EQ(aero::mil_f_8785c_scales(-5.0, W20, Exceedance::P1e_3).sigma_u_m_s, s10.sigma_u_m_s);
}

TEST(MilF8785c, HighAltitudeUses1750FtAndFigure7AndTheBlendIsLinear) {
  // Figure 7 at digitized breakpoints (ft/s): light (1e-2) 7.4 at 3750 ft, moderate (1e-3) 10.1 at
  // 7500 ft, severe (1e-5) 22.1 at 15000 ft, 1e-6 31.0 at 25000 ft, 2e-1 0 at 7500 ft.
  struct Row { Exceedance e; double h_ft, sigma_ft_s; };
  for (const Row& r : {Row{Exceedance::P1e_2, 3750, 7.4}, Row{Exceedance::P1e_3, 7500, 10.1},
                       Row{Exceedance::P1e_5, 15000, 22.1}, Row{Exceedance::P1e_6, 25000, 31.0},
                       Row{Exceedance::P2e_1, 7500, 0.0}, Row{Exceedance::P1e_4, 80000, 2.1}}) {
    const DrydenScales s = aero::mil_f_8785c_scales(r.h_ft * kFt, 10.0, r.e);
    EXPECT_NEAR(s.sigma_u_m_s, r.sigma_ft_s * kFt, 1e-12) << r.h_ft;
    EXPECT_EQ(s.sigma_v_m_s, s.sigma_u_m_s);
    EXPECT_EQ(s.sigma_w_m_s, s.sigma_u_m_s);
    EXPECT_NEAR(s.L_u_m, 1750 * kFt, 1e-9);
    EXPECT_NEAR(s.L_w_m, 1750 * kFt, 1e-9);
  }
  // Between breakpoints, linear: moderate at 5625 ft (midway 3750-7500): (10.6 + 10.1)/2 = 10.35 ft/s.
  EXPECT_NEAR(aero::mil_f_8785c_high_altitude_sigma_m_s(5625 * kFt, Exceedance::P1e_3), 10.35 * kFt, 1e-12);
  // Above 80000 ft: the last value.
  EXPECT_NEAR(aero::mil_f_8785c_high_altitude_sigma_m_s(90000 * kFt, Exceedance::P1e_6), 7.2 * kFt, 1e-12);
  // Severity levels at 2000 ft: 1750-3750 ft interpolation, 1/8 of the way.
  const double light = 6.9 + 0.125 * (7.4 - 6.9), moderate = 9.6 + 0.125 * (10.6 - 9.6),
               severe = 17.6 + 0.125 * (23.0 - 17.6);
  const double at2000[3] = {light, moderate, severe};
  const aero::TurbulenceSeverity sev[3] = {aero::TurbulenceSeverity::Light, aero::TurbulenceSeverity::Moderate,
                                           aero::TurbulenceSeverity::Severe};
  for (int i = 0; i < 3; ++i) {
    const DrydenParams p = DrydenParams::mil_f_8785c(sev[i]);
    const DrydenScales s = DrydenTurbulence(p, 1).scales_at(2000 * kFt);
    EXPECT_NEAR(s.sigma_w_m_s, at2000[i] * kFt, 1e-12) << i;
    std::printf("[ info ] severity %d: W20 = %.3f m/s, sigma(2000 ft) = %.3f ft/s\n", i, p.W20_m_s, at2000[i]);
  }
  EXPECT_NEAR(aero::severity_W20_m_s(aero::TurbulenceSeverity::Moderate), 30 * 1852.0 / 3600.0, 1e-12);
  // The blend, 1000-2000 ft: linear in h from the low model at 1000 ft to the high model at 2000 ft.
  const double W20 = 12.0;
  const DrydenScales lo = aero::mil_f_8785c_scales(1000 * kFt, W20, Exceedance::P1e_3);
  const DrydenScales hi = aero::mil_f_8785c_scales(2000 * kFt, W20, Exceedance::P1e_3);
  for (double f : {0.0, 0.3, 0.5, 0.99}) {
    const DrydenScales m = aero::mil_f_8785c_scales((1000 + 1000 * f) * kFt, W20, Exceedance::P1e_3);
    EXPECT_NEAR(m.L_u_m, lo.L_u_m + f * (hi.L_u_m - lo.L_u_m), 1e-9) << f;
    EXPECT_NEAR(m.L_w_m, lo.L_w_m + f * (hi.L_w_m - lo.L_w_m), 1e-9) << f;
    EXPECT_NEAR(m.sigma_u_m_s, lo.sigma_u_m_s + f * (hi.sigma_u_m_s - lo.sigma_u_m_s), 1e-12) << f;
    EXPECT_NEAR(m.sigma_w_m_s, lo.sigma_w_m_s + f * (hi.sigma_w_m_s - lo.sigma_w_m_s), 1e-12) << f;
  }
  EXPECT_NEAR(hi.sigma_u_m_s, moderate * kFt, 1e-12);
  EXPECT_NEAR(lo.sigma_u_m_s, 1.2, 1e-12);
}

TEST(DrydenTurbulence, UsesTheIntensitiesAtTheAltitudeItIsGiven) {
  // Same state, two altitudes: the gust scales with sigma(h).
  DrydenTurbulence t(DrydenParams::mil_f_8785c(aero::TurbulenceSeverity::Severe), 5);
  t.step(0.01, 100.0, 5000 * kFt);
  const Eigen::Vector3d g1 = t.gust_B_m_s(5000 * kFt), g2 = t.gust_B_m_s(15000 * kFt);
  const double r = aero::mil_f_8785c_high_altitude_sigma_m_s(15000 * kFt, Exceedance::P1e_5) /
                   aero::mil_f_8785c_high_altitude_sigma_m_s(5000 * kFt, Exceedance::P1e_5);
  EXPECT_LT((g2 - r * g1).norm(), 1e-12 * g1.norm());
}

TEST(DrydenTurbulence, InvalidInputsThrowNamingTheField) {
  auto message = [](const std::function<void()>& f) -> std::string {
    try {
      f();
    } catch (const std::invalid_argument& e) {
      return e.what();
    }
    return "(no throw)";
  };
  DrydenScales s = test_scales();
  s.sigma_v_m_s = -1.0;
  EXPECT_NE(message([&] { DrydenTurbulence(DrydenParams::fixed_scales(s), 1); }).find("sigma_v_m_s = -1"),
            std::string::npos);
  s = test_scales();
  s.L_w_m = 0.0;
  EXPECT_NE(message([&] { DrydenTurbulence(DrydenParams::fixed_scales(s), 1); }).find("L_w_m = 0"), std::string::npos);
  s = test_scales();
  s.L_u_m = kNaNValue;
  EXPECT_NE(message([&] { DrydenTurbulence(DrydenParams::fixed_scales(s), 1); }).find("L_u_m = nan"), std::string::npos);
  EXPECT_NE(message([&] { DrydenTurbulence(DrydenParams::mil_f_8785c(-3.0, Exceedance::P1e_2), 1); }).find("W20_m_s = -3"),
            std::string::npos);
  DrydenTurbulence t(DrydenParams::fixed_scales(test_scales()), 1);
  EXPECT_NE(message([&] { t.step(-0.01, 50.0, 100.0); }).find("dt_s = -0.01"), std::string::npos);
  EXPECT_NE(message([&] { t.step(0.01, -5.0, 100.0); }).find("V_m_s = -5"), std::string::npos);
  EXPECT_NE(message([&] { t.step(0.01, 50.0, kNaNValue); }).find("altitude_m = nan"), std::string::npos);
  EXPECT_NO_THROW(t.step(0.01, 0.0, 100.0));  // V = 0: frozen
  const Eigen::Vector3d frozen = t.gust_B_m_s(100.0);
  EXPECT_EQ(t.step(0.5, 0.0, 100.0), frozen);
}

// ---------------------------------------------------------------- wind.h

TEST(Wind, AirRelativeVelocitySubtractsTheSteadyWindInBAndTheGust) {
  // Heading 90 deg (nose east), level: x_B = east, y_B = south, z_B = down.
  const Eigen::Quaterniond q_NB(Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitZ()));
  aero::WindSample w;
  w.steady_N_m_s = Eigen::Vector3d(0.0, -10.0, 0.0);  // air moving west: a 10 m/s headwind
  w.gust_B_m_s = Eigen::Vector3d(1.0, 2.0, -0.5);     // gust: +x_B (tailward), +y_B, upward
  const Eigen::Vector3d v_B(60.0, 0.0, 0.0);
  const Eigen::Vector3d v_rel = aero::air_relative_velocity_B(v_B, q_NB, w);
  EXPECT_LT((v_rel - Eigen::Vector3d(60.0 + 10.0 - 1.0, -2.0, 0.5)).norm(), 1e-12);
  // Level axes at heading psi_T = pi/2 coincide with B here: the rotation is the identity.
  const Eigen::Vector3d g_T(1.0, 2.0, 3.0);
  EXPECT_LT((aero::gust_B_from_level_axes(g_T, M_PI / 2, q_NB.toRotationMatrix()) - g_T).norm(), 1e-12);
  // Mean wind toward north (psi_T = 0), aircraft heading east: u_g (north) is -y_B, v_g (east) is +x_B.
  EXPECT_LT((aero::gust_B_from_level_axes(g_T, 0.0, q_NB.toRotationMatrix()) - Eigen::Vector3d(2.0, -1.0, 3.0)).norm(),
            1e-12);
}

}  // namespace
