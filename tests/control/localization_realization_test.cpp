// Tests of control/localization/realization_error.h on signals whose
// realization error x'' - F(x', x, x0) of (15) is known in closed form:
//  - x = the closed-form step response of (15) (desired_dynamics.h): Delta^F = 0 up to
//    the central differences' truncation h^2/12 x'''' (here < 1e-6 |F|max);
//  - x = that response + eps sin(w t): Delta^F = eps (e'' + 2a/tau e' + e/tau^2) is linear in
//    e, with the central differences of sin exactly -w^2 (sin(w h/2)/(w h/2))^2 sin and
//    w sin(w h)/(w h) cos, so its amplitude is
//      eps sqrt((1/tau^2 - w^2 s2)^2 + (2 a w s1 / tau)^2),  s1 = sin(wh)/(wh), s2 = (sin(wh/2)/(wh/2))^2.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "control/localization/realization_error.h"

namespace {

using namespace control::localization;

struct Record {
  std::vector<double> t, x, x0;
};

Record response(const DesiredDynamics& dd, double A, double eps, double w, double h = 0.01) {
  Record r;
  for (int k = 0; k <= 3000; ++k) {
    const double t = k * h;
    r.t.push_back(t);
    const double s = t - 2.0;
    r.x.push_back(s < 0 ? 0.0 : desired_step_response(dd, A, s)(0) + eps * std::sin(w * s));
    r.x0.push_back(s < 0 ? 0.0 : A);
  }
  return r;
}

TEST(LocalizationRealizationError, ZeroOnTheDesiredResponse) {
  const DesiredDynamics dd{5.0, 0.7};
  const Record r = response(dd, 0.5, 0.0, 1.0);
  const RealizationError e = realization_error(r.t, r.x, r.x0, dd, 2.0, 30.0, 0.5);
  EXPECT_DOUBLE_EQ(e.F_max_rad_s2, 0.5 / 25.0);
  EXPECT_LT(e.max_rel, 1e-6);
  EXPECT_EQ(e.samples, 2798);  // k with t_k-1 >= 2 and t_k+1 < 30: k = 201 .. 2998
}

TEST(LocalizationRealizationError, ClosedFormAmplitudeOnASinusoidalPerturbation) {
  const DesiredDynamics dd{5.0, 0.7};
  const double h = 0.01, A = 0.2, eps = 1e-3;
  for (double w : {0.5, 3.0, 12.0}) {
    const Record r = response(dd, A, eps, w, h);
    const double s1 = std::sin(w * h) / (w * h), s2 = std::pow(std::sin(w * h / 2) / (w * h / 2), 2);
    const double amp = eps * std::hypot(1 / 25.0 - w * w * s2, 2 * dd.a * w * s1 / dd.tau_s);
    const RealizationError e = realization_error(r.t, r.x, r.x0, dd, 2.0, 30.0, A, 5.0);
    // the sampled maximum lies within a factor cos(w h / 2) of the amplitude; the (15) part adds < 1e-6 |F|max
    EXPECT_LE(e.max_abs_rad_s2, amp * (1 + 1e-6) + 1e-6 * e.F_max_rad_s2) << w;
    EXPECT_GE(e.max_abs_rad_s2, amp * std::cos(w * h / 2) - 1e-6 * e.F_max_rad_s2) << w;
    EXPECT_NEAR(e.max_rel, e.max_abs_rad_s2 / (A / 25.0), 1e-15);
    EXPECT_NEAR(e.max_rel_after, e.max_rel, 0.01 * e.max_rel) << w;  // a stationary sinusoid: the same after 5 s
    // rms of a sinusoid over 28 s: amp / sqrt(2) to 1 / (4 w 28 s) relative (whole periods aside)
    if (w > 1.0) {
      EXPECT_NEAR(e.rms_rel, amp / std::sqrt(2.0) / (A / 25.0), 0.02 * e.rms_rel) << w;
    }
  }
}

TEST(LocalizationRealizationError, ExcursionAndBadInput) {
  std::vector<double> t, x;
  for (int k = 0; k <= 100; ++k) {
    t.push_back(0.1 * k);
    x.push_back(k < 20 ? 0.3 : 0.3 - 0.05 * std::sin(0.1 * k));
  }
  // max of |0.05 sin(s)| over s = 2.0 .. 10.0: 0.05 (sin(1.6 pi / 2 ..) reaches 1 at s = pi/2 + pi = 4.712...: sample 4.7)
  EXPECT_NEAR(max_excursion(t, x, 2.0, 10.01), 0.05 * std::abs(std::sin(4.7)), 1e-15);
  const DesiredDynamics dd{5.0, 0.7};
  EXPECT_THROW(realization_error(t, x, std::vector<double>(3), dd, 0, 1, 0.1), std::invalid_argument);
  EXPECT_THROW(realization_error(t, x, x, dd, 0, 10, 0.0), std::invalid_argument);
  EXPECT_THROW(realization_error(t, x, x, dd, 5, 5, 0.1), std::invalid_argument);
  EXPECT_THROW(realization_error(t, x, x, dd, 20, 30, 0.1), std::invalid_argument);  // no sample in the window
  std::vector<double> t2 = t;
  t2[50] += 0.01;  // not uniform
  EXPECT_THROW(realization_error(t2, x, x, dd, 0, 10, 0.1), std::invalid_argument);
  EXPECT_THROW(max_excursion(t, x, 3, 2), std::invalid_argument);
}

}  // namespace
