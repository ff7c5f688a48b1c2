// Tests of control/localization/differentiating_filter.h, the filter (37) of
// seed 001, against independent truth:
//  - Phi against Eigen's general matrix exponential (unsupported/MatrixFunctions);
//  - sinusoids: after the transient, amplitude and phase of x^, x^', x^'' equal
//    the closed-form frequency response H(jw) = 1/(1 - mu^2 w^2 + 2 j d mu w)
//    times 1, jw, (jw)^2 (linear hold: error O((w h)^2); ZOH: the same times the
//    half-sample delay e^{-j w h/2}, error O((w h)^2));
//  - steps: the closed-form second-order step response (under-, critically and
//    over-damped), exact at the samples for both holds (the input is constant);
//  - ramps: the linear hold is exact, steady state x^ = t - 2 d mu, x^' = 1, x^'' = 0;
//  - white noise: the sample variance of x^'' and x^ (fixed seed) against the
//    steady-state discrete Lyapunov solution, which is itself checked against a
//    numerical Parseval integral of |H_d(e^{jwh})|^2, and the continuous-time
//    formula Var(x^) = S / (4 d mu), S = sigma^2 h (valid for h << mu).
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#endif
#include <Eigen/Core>
#include <Eigen/LU>
#include <unsupported/Eigen/MatrixFunctions>
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic pop
#endif

#include "control/localization/differentiating_filter.h"

#include <gtest/gtest.h>

#include <cmath>
#include <tuple>
#include <complex>
#include <random>
#include <stdexcept>
#include <vector>

namespace {

using control::localization::DifferentiatingFilter;
using control::localization::FilterHold;
using cd = std::complex<double>;

cd H(double mu, double d, double w) { return 1.0 / cd(1.0 - mu * mu * w * w, 2.0 * d * mu * w); }

TEST(LocalizationFilter, PhiEqualsTheMatrixExponential) {
  for (double d : {0.3, 0.999999, 1.0, 1.000001, 1.4, 3.3}) {
    for (double h : {1e-3, 0.01, 0.3}) {
      const double mu = 0.5;
      Eigen::Matrix2d A;
      A << 0, 1, -1 / (mu * mu), -2 * d / mu;
      const Eigen::Matrix2d expected = (A * h).exp();
      const auto D = control::localization::discretize_filter(mu, d, h, FilterHold::Zero);
      EXPECT_LT((D.Phi - expected).norm(), 1e-12) << "d " << d << " h " << h;
      // G0 = int_0^h e^{As} ds b (numerical quadrature of the definition, Simpson, 2000 panels)
      Eigen::Vector2d b(0, 1 / (mu * mu)), G = Eigen::Vector2d::Zero();
      const int n = 2000;
      for (int i = 0; i <= n; ++i) {
        const double s = h * i / n, wgt = (i == 0 || i == n) ? 1 : (i % 2 ? 4 : 2);
        G += wgt * (A * s).exp() * b;
      }
      G *= h / (3 * n);
      EXPECT_LT((D.G0 - G).norm(), 1e-10 * std::max(1.0, G.norm()));
    }
  }
}

// A stiff, overdamped filter over a long step (q h > 710): Phi finite and equal
// to Sylvester's formula on the real eigenvalues l1 > l2 of A,
//   e^{Ah} = (e^{l1 h} (A - l2 I) - e^{l2 h} (A - l1 I)) / (l1 - l2),
// where e^{l2 h} underflows to 0 harmlessly. e^{sh} cosh(qh) as two factors
// was 0 * inf: NaN in Phi, G0, G1 and every estimate (an external review).
TEST(LocalizationFilter, AStiffOverdampedFilterOverALongStepStaysFinite) {
  for (const auto& [mu, d, h] : {std::tuple{0.05, 50.0, 1.0}, std::tuple{0.01, 10.0, 1.0}, std::tuple{0.5, 3.3, 120.0}}) {
    Eigen::Matrix2d A;
    A << 0, 1, -1 / (mu * mu), -2 * d / mu;
    const double r = std::sqrt(d * d - 1), l1 = (-d + r) / mu, l2 = (-d - r) / mu;
    const Eigen::Matrix2d I = Eigen::Matrix2d::Identity();
    const Eigen::Matrix2d expected = (std::exp(l1 * h) * (A - l2 * I) - std::exp(l2 * h) * (A - l1 * I)) / (l1 - l2);
    for (const FilterHold hold : {FilterHold::Zero, FilterHold::Linear}) {
      const auto D = control::localization::discretize_filter(mu, d, h, hold);
      ASSERT_TRUE(D.Phi.allFinite() && D.G0.allFinite() && D.G1.allFinite()) << "mu " << mu << " d " << d << " h " << h;
      EXPECT_LT((D.Phi - expected).norm(), 1e-12 * std::max(1.0, expected.norm())) << "mu " << mu << " d " << d;
      control::localization::DifferentiatingFilter f(mu, d, h, hold);
      f.reset(0.0);
      f.step(1.0);
      const auto e = f.step(1.0);
      EXPECT_TRUE(std::isfinite(e.x) && std::isfinite(e.x_dot));
    }
  }
}

// Complex amplitude G of y_k = Im(G e^{j w t_k}) by least squares on a sin + b cos.
cd fit(const std::vector<double>& t, const std::vector<double>& y, double w) {
  Eigen::MatrixXd M(static_cast<long>(t.size()), 2);
  Eigen::VectorXd Y(static_cast<long>(t.size()));
  for (size_t i = 0; i < t.size(); ++i) {
    M(static_cast<long>(i), 0) = std::sin(w * t[i]);
    M(static_cast<long>(i), 1) = std::cos(w * t[i]);
    Y(static_cast<long>(i)) = y[i];
  }
  const Eigen::Vector2d c = (M.transpose() * M).ldlt().solve(M.transpose() * Y);
  return {c(0), c(1)};
}

void check_sinusoid(double mu, double d, double h, double w, FilterHold hold, bool check_ddot, double tol) {
  DifferentiatingFilter f(mu, d, h, hold);
  f.reset(0.0);
  // transient: slowest pole (d - sqrt(d^2 - 1))/mu for d > 1, d/mu otherwise; wait 25 time constants
  const double slow = d > 1 ? (d - std::sqrt(d * d - 1)) / mu : d / mu;
  const double t_settle = 25.0 / slow;
  const double period = 2 * M_PI / w;
  const int n_settle = static_cast<int>(std::ceil(t_settle / h));
  const int n_fit = static_cast<int>(std::round(4 * period / h));
  std::vector<double> t, x, xd, xdd;
  for (int k = 0; k < n_settle + n_fit; ++k) {
    const double tk = k * h;
    const auto e = f.step(std::sin(w * tk));
    if (k >= n_settle) {
      t.push_back(tk);
      x.push_back(e.x);
      xd.push_back(e.x_dot);
      xdd.push_back(e.x_ddot);
    }
  }
  const cd delay = hold == FilterHold::Zero ? std::exp(cd(0, -w * h / 2)) : cd(1, 0);
  const cd jw(0, w);
  const cd G0 = H(mu, d, w) * delay, G1 = jw * G0, G2 = jw * jw * H(mu, d, w) * delay;
  EXPECT_LT(std::abs(fit(t, x, w) - G0), tol * std::abs(G0)) << "x^, w " << w << " d " << d;
  EXPECT_LT(std::abs(fit(t, xd, w) - G1), tol * std::abs(G1)) << "x^', w " << w << " d " << d;
  // amplitude and phase separately, as the paper's filter response
  EXPECT_NEAR(std::abs(fit(t, xd, w)), std::abs(G1), tol * std::abs(G1));
  EXPECT_NEAR(std::arg(fit(t, xd, w)), std::arg(G1), tol);
  if (check_ddot) {
    EXPECT_LT(std::abs(fit(t, xdd, w) - G2), tol * std::abs(G2)) << "x^'', w " << w << " d " << d;
    EXPECT_NEAR(std::abs(fit(t, xdd, w)), std::abs(G2), tol * std::abs(G2));
    EXPECT_NEAR(std::arg(fit(t, xdd, w)), std::arg(G2), tol);
  }
}

TEST(LocalizationFilter, SinusoidLinearHoldMatchesContinuousFrequencyResponse) {
  // h = 2 ms, w h <= 0.02: interpolation error of the hold (w h)^2 / 8 < 1e-4.
  for (double d : {0.5, 1.0, 1.4, 3.3}) {
    for (double w : {0.3, 2.0, 10.0}) check_sinusoid(0.5, d, 2e-3, w, FilterHold::Linear, true, 2e-4);
  }
}

TEST(LocalizationFilter, SinusoidZeroHoldIsTheContinuousResponseDelayedHalfASample) {
  for (double d : {0.5, 1.4, 3.3}) {
    for (double w : {0.3, 2.0, 10.0}) check_sinusoid(0.5, d, 2e-3, w, FilterHold::Zero, false, 2e-4);
  }
}

// Closed-form unit-step response of mu^2 y'' + 2 d mu y' + y = 1 from rest, w0 = 1/mu:
// returns y, y'.
Eigen::Vector2d step_response(double mu, double d, double t) {
  const double w = 1 / mu;
  if (d < 1) {
    const double wd = w * std::sqrt(1 - d * d), e = std::exp(-d * w * t);
    return {1 - e * (std::cos(wd * t) + d * w / wd * std::sin(wd * t)), e * w * w / wd * std::sin(wd * t)};
  }
  if (d == 1) {
    const double e = std::exp(-w * t);
    return {1 - e * (1 + w * t), w * w * t * e};
  }
  const double s = std::sqrt(d * d - 1), r1 = -w * (d - s), r2 = -w * (d + s);
  return {1 - (r2 * std::exp(r1 * t) - r1 * std::exp(r2 * t)) / (r2 - r1),
          r1 * r2 * (std::exp(r2 * t) - std::exp(r1 * t)) / (r2 - r1)};
}

TEST(LocalizationFilter, StepMatchesClosedFormSecondOrderResponse) {
  const double mu = 0.5, h = 0.01;
  for (FilterHold hold : {FilterHold::Zero, FilterHold::Linear}) {
    for (double d : {0.4, 1.0, 1.4, 3.3}) {
      DifferentiatingFilter f(mu, d, h, hold);
      f.reset(0.0);
      for (int k = 0; k < 1000; ++k) {
        const auto e = f.step(1.0);
        const Eigen::Vector2d y = step_response(mu, d, k * h);
        const double ydd = (1 - y(0) - 2 * d * mu * y(1)) / (mu * mu);
        ASSERT_NEAR(e.x, y(0), 1e-11) << "k " << k << " d " << d;
        ASSERT_NEAR(e.x_dot, y(1), 1e-11);
        ASSERT_NEAR(e.x_ddot, ydd, 1e-10);
      }
    }
  }
}

TEST(LocalizationFilter, LinearHoldIsExactForRamps) {
  const double mu = 0.5, d = 1.4, h = 0.02;
  DifferentiatingFilter f(mu, d, h, FilterHold::Linear);
  f.reset(-2 * d * mu, 1.0);  // the ramp's steady state at t = 0: the response stays on it
  for (int k = 0; k < 2000; ++k) {
    const double t = k * h;
    const auto e = f.step(t);
    ASSERT_NEAR(e.x, t - 2 * d * mu, 1e-10);
    ASSERT_NEAR(e.x_dot, 1.0, 1e-10);
    ASSERT_NEAR(e.x_ddot, 0.0, 1e-9);
  }
}

TEST(LocalizationFilter, WhiteNoiseVarianceMatchesLyapunovAndParseval) {
  const double mu = 0.5, d = 1.4, h = 0.01, sigma = 0.01;
  DifferentiatingFilter f(mu, d, h, FilterHold::Linear);
  const auto D = f.discretization();
  // FOH as a state-space system without feedthrough into the state:
  // xi_k = z_k - G1 u_k, xi_{k+1} = Phi xi_k + g u_k, g = Phi G1 + G0 - G1; y = C xi + (C G1 + Dy) u.
  const Eigen::Vector2d g = D.Phi * D.G1 + D.G0 - D.G1;
  const Eigen::RowVector2d C_x(1, 0), C_dd(-1 / (mu * mu), -2 * d / mu);
  const double D_x = C_x * D.G1, D_dd = C_dd * D.G1 + 1 / (mu * mu);
  // steady-state covariance P = Phi P Phi^T + sigma^2 g g^T (fixed-point iteration to convergence)
  Eigen::Matrix2d P = Eigen::Matrix2d::Zero();
  for (int i = 0; i < 200000; ++i) P = D.Phi * P * D.Phi.transpose() + sigma * sigma * g * g.transpose();
  const double var_x = C_x * P * C_x.transpose() + D_x * D_x * sigma * sigma;
  const double var_dd = C_dd * P * C_dd.transpose() + D_dd * D_dd * sigma * sigma;
  // Parseval: var = sigma^2 (h / pi) int_0^{pi/h} |H_d(e^{jwh})|^2 dw (trapezoid, 20000 panels)
  auto parseval = [&](const Eigen::RowVector2d& C, double Dy) {
    const int n = 20000;
    double s = 0;
    for (int i = 0; i <= n; ++i) {
      const double w = M_PI / h * i / n;
      const cd z = std::exp(cd(0, w * h));
      Eigen::Matrix2cd M = z * Eigen::Matrix2cd::Identity() - D.Phi.cast<cd>();
      const cd Hd = (C.cast<cd>() * M.inverse() * g.cast<cd>())(0) + Dy;
      s += (i == 0 || i == n ? 0.5 : 1.0) * std::norm(Hd);
    }
    return sigma * sigma * s / n;
  };
  EXPECT_NEAR(parseval(C_x, D_x), var_x, 1e-6 * var_x);
  EXPECT_NEAR(parseval(C_dd, D_dd), var_dd, 1e-6 * var_dd);
  // continuous-time limit for the smoothed signal: S / (4 d mu), S = sigma^2 h; O(h / mu) = 2 %
  EXPECT_NEAR(var_x, sigma * sigma * h / (4 * d * mu), 0.03 * var_x);
  // x^'' is dominated by the feedthrough 1/mu^2 of the newest sample: var ~ sigma^2 / mu^4 (1 - O(h/mu))
  EXPECT_NEAR(var_dd, sigma * sigma / std::pow(mu, 4), 0.05 * var_dd);

  std::mt19937_64 rng(20240611);
  std::normal_distribution<double> n01(0.0, sigma);
  f.reset(0.0);
  const int n_skip = 2000, n = 2000000;
  double s_x = 0, s_xx = 0, s_d = 0, s_dd = 0;
  for (int k = 0; k < n_skip + n; ++k) {
    const auto e = f.step(n01(rng));
    if (k < n_skip) continue;
    s_x += e.x;
    s_xx += e.x * e.x;
    s_d += e.x_ddot;
    s_dd += e.x_ddot * e.x_ddot;
  }
  const double v_x = s_xx / n - (s_x / n) * (s_x / n), v_dd = s_dd / n - (s_d / n) * (s_d / n);
  // x^'': nearly white, relative standard error sqrt(2/n) = 0.1 %: tolerance 1 %.
  EXPECT_NEAR(v_dd, var_dd, 0.01 * var_dd);
  // x^: correlation time ~ mu / (d - sqrt(d^2-1)) = 1.2 s = 120 samples, n_eff ~ n/240, rel. s.e. ~ 1.6 %: 8 %.
  EXPECT_NEAR(v_x, var_x, 0.08 * var_x);
}

TEST(LocalizationFilter, RejectsBadParameters) {
  EXPECT_THROW(DifferentiatingFilter(0.0, 1.0, 0.01), std::invalid_argument);
  EXPECT_THROW(DifferentiatingFilter(0.5, -1.0, 0.01), std::invalid_argument);
  EXPECT_THROW(DifferentiatingFilter(0.5, 1.0, 0.0), std::invalid_argument);
  DifferentiatingFilter f(0.5, 1.0, 0.01);
  EXPECT_THROW(f.step(std::nan("")), std::invalid_argument);
}

}  // namespace
