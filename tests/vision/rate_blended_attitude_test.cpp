// vision::RateBlendedAttitude (control/vision/rate_blended_attitude.h), the rate-aided
// camera attitude, against closed forms: a constant roll rate integrates to
// p t exactly (trapezoid on a constant rate); with T = 0 the output is the
// estimate at its capture time carried forward by the rates; with T > 0 a
// constant estimate bias b is taken up as b (1 - (1 - g)^k) after k frames,
// g = 1 - exp(-h / T); white frame errors of s.d. sigma leave an offset of
// s.d. sigma (g / (2 - g))^1/2 (the stationary variance of the first-order
// recursion b_k = (1 - g) b_{k-1} + g e_k); the output is continuous under
// T > 0 (ramped offset) and jumps under T = 0.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "control/vision/rate_blended_attitude.h"
#include "tests/test_constants.h"

namespace {


vision::AttitudeEstimate estimate(double t_capture, double phi, double theta, double psi, bool heading = true) {
  vision::AttitudeEstimate e;
  e.t_capture_s = t_capture;
  e.attitude_valid = true;
  e.heading_valid = heading;
  e.phi_rad = phi;
  e.theta_rad = theta;
  e.psi_rad = psi;
  return e;
}

TEST(VisionBlend, ConstantRollRateIntegratesExactlyBetweenFrames) {
  // Wings level, theta = 0: phi_dot = p (thesis (2.22)); no estimate yet: dead reckoning from the alignment.
  vision::RateBlendedAttitude b(30.0, 0.05, 1.0, true);
  const Eigen::Vector3d w(0.1, 0.0, 0.0);
  vision::AttitudeEstimate none;
  Eigen::Vector3d x;
  for (int k = 0; k <= 100; ++k) x = b.update(0.01 * k, w, none, Eigen::Vector3d(0.02, 0.01, 0.3));
  EXPECT_NEAR(x.x(), 0.02 + 0.1 * 1.0, 1e-12);
  // theta_dot = q cos phi - r sin phi = 0 with q = r = 0; psi_dot = 0.
  EXPECT_NEAR(x.y(), 0.01, 1e-12);
  EXPECT_NEAR(x.z(), 0.3, 1e-12);
  EXPECT_EQ(b.attitude_corrections(), 0);
}

TEST(VisionBlend, ZeroTimeConstantCarriesTheEstimateForwardFromItsCaptureTime) {
  // Truth phi(t) = 0.1 t (p = 0.1 at theta = 0). A frame captured at t_k = 0.2 s that says phi = 0.05
  // (0.03 rad above the truth 0.02), available at 0.25 s: from then on x = 0.05 + 0.1 (t - 0.2).
  vision::RateBlendedAttitude b(30.0, 0.05, 0.0, true);
  EXPECT_DOUBLE_EQ(b.gain(), 1.0);
  const Eigen::Vector3d w(0.1, 0.0, 0.0);
  vision::AttitudeEstimate latest;
  Eigen::Vector3d x;
  for (int k = 0; k <= 40; ++k) {
    const double t = 0.01 * k;
    if (k == 25) latest = estimate(0.2, 0.05, 0.0, 0.0);
    x = b.update(t, w, latest, Eigen::Vector3d(0.1 * t, 0.0, 0.0));
    if (k == 24) {
      EXPECT_NEAR(x.x(), 0.024, 1e-12);  // before it arrives: the rates alone
    }
    if (k == 25) {
      EXPECT_NEAR(x.x(), 0.05 + 0.1 * 0.05, 1e-12);
    }
  }
  EXPECT_NEAR(x.x(), 0.05 + 0.1 * (0.4 - 0.2), 1e-12);
  EXPECT_EQ(b.attitude_corrections(), 1);
}

TEST(VisionBlend, ABiasIsTakenUpAtTheFirstOrderRate) {
  // At rest, every frame says phi = 1 deg more than the truth 0: after k frames the offset is
  // (1 - (1 - g)^k) deg, g = 1 - exp(-h / T), here h = 0.1 s, T = 0.5 s (frames on the 0.01-s grid).
  const double h = 0.1, T = 0.5, g = 1.0 - std::exp(-h / T);
  vision::RateBlendedAttitude b(1.0 / h, 0.0, T, true);
  EXPECT_NEAR(b.gain(), g, 1e-15);
  vision::AttitudeEstimate latest;
  int frames = 0;
  for (int k = 0; k <= 1000; ++k) {
    const double t = 0.01 * k;
    if (k % 10 == 0) {
      latest = estimate(t, 1.0 * kDeg, 0.0, 0.0);
      ++frames;
    }
    const Eigen::Vector3d x = b.update(t, Eigen::Vector3d::Zero(), latest, Eigen::Vector3d::Zero());
    // As frame k arrives, the ramp of the previous correction (spread over h) has just completed.
    if (k % 10 == 0 && frames <= 30) {
      EXPECT_NEAR(x.x(), (1.0 - std::pow(1.0 - g, frames - 1)) * kDeg, 1e-12) << "at frame " << frames;
    }
  }
}

TEST(VisionBlend, WhiteFrameErrorsAreAttenuatedAsTheRecursionSays) {
  // sigma = 0.1 deg per frame, 30 Hz, T = 1 s: offset s.d. sigma (g / (2 - g))^1/2 = 0.0128 deg.
  const double rate = 30.0, T = 1.0, sigma = 0.1 * kDeg;
  vision::RateBlendedAttitude b(rate, 0.0, T, true);
  const double g = b.gain(), expected = sigma * std::sqrt(g / (2.0 - g));
  std::mt19937_64 rng(5);
  std::normal_distribution<double> n(0.0, sigma);
  double sum2 = 0.0;
  long count = 0;
  const int frames = 30000;
  for (int k = 0; k < frames; ++k) {
    const double t = k / rate;
    const Eigen::Vector3d x =
        b.update(t, Eigen::Vector3d::Zero(), estimate(t, n(rng), n(rng), n(rng)), Eigen::Vector3d::Zero());
    if (k > 300) {  // past 10 T of the start
      sum2 += x.x() * x.x();
      ++count;
    }
  }
  const double sd = std::sqrt(sum2 / count);
  // ~30000 values with a correlation time of 1/g = 30 frames: ~500 independent ones, so the sample
  // s.d. has a relative s.d. of about (1 / (2 * 500))^1/2 = 3 %; the bound is 3 of those.
  EXPECT_NEAR(sd / expected, 1.0, 0.1) << "measured " << sd / kDeg << " deg, expected " << expected / kDeg;
}

TEST(VisionBlend, OutputIsContinuousWithATimeConstantAndJumpsWithout) {
  // A 0.5 deg error in one frame: T = 0 jumps by 0.5 deg at its arrival; T = 1 s moves by at most
  // g * 0.5 deg in total, spread over h = 1/30 s (per 0.01-s step at most g * 0.5 * 0.01 / h).
  for (const double T : {0.0, 1.0}) {
    vision::RateBlendedAttitude b(30.0, 0.05, T, true);
    vision::AttitudeEstimate latest;
    double prev = 0.0, largest_step = 0.0;
    for (int k = 0; k <= 30; ++k) {
      const double t = 0.01 * k;
      if (k == 15) latest = estimate(0.1, 0.5 * kDeg, 0.0, 0.0);
      const double x = b.update(t, Eigen::Vector3d::Zero(), latest, Eigen::Vector3d::Zero()).x();
      if (k > 0) largest_step = std::max(largest_step, std::abs(x - prev));
      prev = x;
    }
    if (T == 0.0) {
      EXPECT_NEAR(largest_step, 0.5 * kDeg, 1e-12);
    } else {
      EXPECT_NEAR(largest_step, b.gain() * 0.5 * kDeg * 0.01 * 30.0, 1e-9);
      EXPECT_NEAR(prev, b.gain() * 0.5 * kDeg, 1e-12);
    }
  }
}

TEST(VisionBlend, HeadingFromTheHorizonIsTheTruthAndBadArgumentsThrow) {
  vision::RateBlendedAttitude b(30.0, 0.05, 1.0, false);
  const Eigen::Vector3d x = b.update(0.0, Eigen::Vector3d(0, 0, 0.1), {}, Eigen::Vector3d(0, 0, 1.0));
  EXPECT_EQ(x.z(), 1.0);
  EXPECT_EQ(b.update(0.5, Eigen::Vector3d(0, 0, 0.1), {}, Eigen::Vector3d(0, 0, 1.2)).z(), 1.2);
  EXPECT_THROW(b.update(0.4, Eigen::Vector3d::Zero(), {}, Eigen::Vector3d::Zero()), std::invalid_argument);
  EXPECT_THROW(vision::RateBlendedAttitude(0.0, 0.05, 1.0, true), std::invalid_argument);
  EXPECT_THROW(vision::RateBlendedAttitude(30.0, -0.01, 1.0, true), std::invalid_argument);
  EXPECT_THROW(vision::RateBlendedAttitude(30.0, 0.05, -1.0, true), std::invalid_argument);
  EXPECT_THROW(vision::RateBlendedAttitude(30.0, 0.05, std::nan(""), true), std::invalid_argument);
}

}  // namespace
