// Tests of aero/actuator.h against independent truth: closed-form solutions of
// the continuous actuator dx/dt = sat_r((u - x)/tau) with hard stops, for a
// command held constant (a step, or a staircase whose steps fall on sample times):
//   * lag alone:            x(t) = u + (x0 - u) e^{-t/tau}                (1 - e^{-t/tau} for a unit step)
//   * rate-limited step:    x(t) = x0 + r t for t <= t1 = (|u - x0| - r tau)/r,
//                           x(t) = u - r tau e^{-(t - t1)/tau} after (slope r continuous at t1)
//   * no lag (tau = 0):     x(t) = x0 + min(r t, u - x0)
//   * hard stop:            x(t) = min(unlimited solution, max), and off the stop at once when the command reverses.
// The exact discretization makes each of these hold at every sample for any dt
// (to rounding); the JSBSim-style ClampStepChange model is checked against the
// same closed form (its miss at the end of a ramp is second order in dt).
#include "aero/actuator.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <functional>
#include <limits>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

namespace {

using aero::Actuator;
using aero::ActuatorParams;
using aero::ActuatorSet;
using aero::Controls;
using aero::RateLimitModel;

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

ActuatorParams params(double lag_s, double min, double max, double rate,
                      RateLimitModel model = RateLimitModel::ExactContinuous) {
  ActuatorParams p;
  p.lag_s = lag_s;
  p.min = min;
  p.max = max;
  p.rate_per_s = rate;
  p.rate_model = model;
  return p;
}

/// Steps a constant command for t_end and returns the largest deviation from truth(t) at the samples.
double max_error_constant_command(Actuator& a, double u, double dt, double t_end,
                                  const std::function<double(double)>& truth) {
  double worst = 0.0;
  const int n = static_cast<int>(std::lround(t_end / dt));
  for (int k = 1; k <= n; ++k) worst = std::max(worst, std::fabs(a.step(u, dt) - truth(k * dt)));
  return worst;
}

std::string message_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "(no std::invalid_argument thrown)";
}

// ---------------------------------------------------------------- lag

TEST(Actuator, LagStepResponseIsExactAtEverySampleForAnyDt) {
  const double tau = 0.25;
  for (double dt : {0.01, 0.001, 0.037}) {
    Actuator a(params(tau, -kInf, kInf, kInf), 0.0);
    const double err = max_error_constant_command(a, 1.0, dt, 2.0, [&](double t) { return 1.0 - std::exp(-t / tau); });
    EXPECT_LT(err, 1e-13) << "dt = " << dt;
  }
  // A general start and target: x(t) = u + (x0 - u) e^{-t/tau}.
  Actuator b(params(tau, -1.0, 1.0, kInf), 0.3);
  const double err = max_error_constant_command(b, -0.2, 0.02, 1.5,
                                                [&](double t) { return -0.2 + 0.5 * std::exp(-t / tau); });
  EXPECT_LT(err, 1e-13);
}

TEST(Actuator, StaircaseCommandGivesTheSameSamplesAtDt10msAnd1ms) {
  // The command changes every 50 ms (a multiple of both steps), so both runs hold
  // the same piecewise-constant command and must sample the same continuous solution.
  // Truth: chaining the closed form segment by segment, x_{j+1} = u_j + (x_j - u_j) e^{-T/tau}.
  const double tau = 0.08, T = 0.05;
  const std::vector<double> u = {0.1, -0.05, 0.2, 0.2, 0.0, -0.3, 0.15, 0.05, -0.1, 0.0};
  auto run = [&](double dt) {
    Actuator a(params(tau, -0.5, 0.5, 50.0), 0.0);  // limits never active: |u - x|/tau <= 0.6/0.08 = 7.5 < 50, |x| <= 0.3
    std::vector<double> at_segment_ends;
    const int per = static_cast<int>(std::lround(T / dt));
    for (double uj : u) {
      for (int k = 0; k < per; ++k) a.step(uj, dt);
      at_segment_ends.push_back(a.position());
    }
    return at_segment_ends;
  };
  const std::vector<double> x10 = run(0.01), x1 = run(0.001);
  double x = 0.0;
  for (std::size_t j = 0; j < u.size(); ++j) {
    x = u[j] + (x - u[j]) * std::exp(-T / tau);
    EXPECT_NEAR(x10[j], x, 1e-14) << "segment " << j;
    EXPECT_NEAR(x1[j], x, 1e-14) << "segment " << j;
    EXPECT_NEAR(x10[j], x1[j], 1e-14) << "segment " << j;
  }
}

// ---------------------------------------------------------------- rate limit

TEST(Actuator, LargeStepWithRateLimitIsARampOfSlopeRateThenTheLag) {
  const double tau = 0.05, r = 0.5, u = 0.4;
  const double t1 = (u - r * tau) / r;  // 0.75 s
  auto truth = [&](double t) { return t <= t1 ? r * t : u - r * tau * std::exp(-(t - t1) / tau); };
  for (double dt : {0.01, 0.003}) {  // 0.003 s does not divide t1: the switch falls inside a step
    Actuator a(params(tau, -1.0, 1.0, r), 0.0);
    double prev = 0.0, worst = 0.0, worst_slope = 0.0;
    const int n = static_cast<int>(std::lround(1.2 / dt));
    for (int k = 1; k <= n; ++k) {
      const double t = k * dt, x = a.step(u, dt);
      worst = std::max(worst, std::fabs(x - truth(t)));
      if (t <= t1) worst_slope = std::max(worst_slope, std::fabs((x - prev) / dt - r));
      EXPECT_LE((x - prev) / dt, r * (1 + 1e-12)) << "rate exceeded at t = " << t;
      prev = x;
    }
    EXPECT_LT(worst, 1e-13) << "dt = " << dt;
    EXPECT_LT(worst_slope, 1e-10) << "ramp slope, dt = " << dt;
  }
  // Downward: the mirror image.
  Actuator d(params(tau, -1.0, 1.0, r), 0.1);
  const double t1d = (0.5 - r * tau) / r;
  const double err = max_error_constant_command(d, -0.4, 0.01, 1.5, [&](double t) {
    return t <= t1d ? 0.1 - r * t : -0.4 + r * tau * std::exp(-(t - t1d) / tau);
  });
  EXPECT_LT(err, 1e-13);
}

TEST(Actuator, ClampStepChangeModelRampsAtRateTimesDtAndMissesTheRampEndBySecondOrder) {
  // Closed form of the discrepancy: when the ramp end t1 falls a fraction f into a
  // step, the exact model ramps for f dt and lags for (1 - f) dt, while the clamp
  // model either lags (f < 1/2) or ramps (f > 1/2) for the whole step. Expanding
  // in y = dt/tau, both miss the exact |u - x| by r tau min(f, 1 - f)^2 y^2 / 2, so
  // the worst case (f = 1/2) is r dt^2 / (8 tau): second order in dt; after that
  // both follow the same lag and the difference decays. f = 1/2 is chosen below
  // (dt = t1 / (m + 1/2)); on a grid with f = 0 the two models coincide.
  const double tau = 0.05, r = 0.5, u = 0.4, t1 = (u - r * tau) / r;
  auto truth = [&](double t) { return t <= t1 ? r * t : u - r * tau * std::exp(-(t - t1) / tau); };
  std::vector<double> errors, dts;
  for (int m : {187, 375, 751}) {
    const double dt = t1 / (m + 0.5);
    Actuator a(params(tau, -1.0, 1.0, r, RateLimitModel::ClampStepChange), 0.0);
    double worst = 0.0;
    const int n = static_cast<int>(std::lround(1.2 / dt));
    for (int k = 1; k <= n; ++k) {
      const double t = k * dt, x = a.step(u, dt);
      if (t <= t1) {
        EXPECT_NEAR(x, r * t, 1e-12) << "the ramp is r dt per step, t = " << t;
      }
      worst = std::max(worst, std::fabs(x - truth(t)));
    }
    errors.push_back(worst);
    dts.push_back(dt);
    EXPECT_NEAR(worst / (r * dt * dt / (8 * tau)), 1.0, 0.1) << "dt = " << dt;
  }
  std::printf("[ info ] ClampStepChange max error vs continuous: %.3e %.3e %.3e (dt = %.4g, %.4g, %.4g s; "
              "r dt^2/(8 tau) = %.3e ...)\n",
              errors[0], errors[1], errors[2], dts[0], dts[1], dts[2], r * dts[0] * dts[0] / (8 * tau));
  // On a grid through t1 the two models coincide.
  Actuator g(params(tau, -1.0, 1.0, r, RateLimitModel::ClampStepChange), 0.0);
  EXPECT_LT(max_error_constant_command(g, u, 0.002, 1.2, truth), 1e-13);
  // Rate limit inactive: the two models coincide.
  Actuator e(params(tau, -1.0, 1.0, r), 0.0), c(params(tau, -1.0, 1.0, r, RateLimitModel::ClampStepChange), 0.0);
  for (int k = 0; k < 100; ++k) EXPECT_EQ(e.step(0.02, 0.01), c.step(0.02, 0.01));
}

TEST(Actuator, ZeroLagMovesAtTheFullRateAndStopsAtTheCommand) {
  Actuator a(params(0.0, -1.0, 1.0, 2.0), 0.0);
  EXPECT_LT(max_error_constant_command(a, 0.3, 0.01, 0.5, [](double t) { return std::min(2.0 * t, 0.3); }), 1e-15);
  Actuator b(params(0.0, -1.0, 1.0, 2.0, RateLimitModel::ClampStepChange), 0.0);
  EXPECT_LT(max_error_constant_command(b, 0.3, 0.01, 0.5, [](double t) { return std::min(2.0 * t, 0.3); }), 1e-15);
  // No lag, no rate limit: the command at once, clipped at the stop.
  Actuator c(params(0.0, -0.5, 0.5, kInf), 0.0);
  EXPECT_EQ(c.step(0.3, 0.01), 0.3);
  EXPECT_EQ(c.step(0.9, 0.01), 0.5);
  EXPECT_EQ(c.step(-0.9, 0.01), -0.5);
}

// ---------------------------------------------------------------- position limits

TEST(Actuator, PositionSaturatesAtTheStopAndLeavesItAtOnceWhenTheCommandReverses) {
  const double tau = 0.1, max = 0.2;
  Actuator a(params(tau, -0.3, max, kInf), 0.0);
  EXPECT_LT(max_error_constant_command(a, 0.5, 0.01, 1.0,
                                       [&](double t) { return std::min(0.5 * (1.0 - std::exp(-t / tau)), max); }),
            1e-14);
  EXPECT_EQ(a.position(), max);
  // No wind-up: from the stop the lag decays toward the new command immediately.
  EXPECT_LT(max_error_constant_command(a, 0.0, 0.01, 0.5, [&](double t) { return max * std::exp(-t / tau); }), 1e-14);
  // Rate limited into a stop: min(r t, max).
  Actuator b(params(0.0, -0.3, max, 0.5), 0.0);
  EXPECT_LT(max_error_constant_command(b, 1.0, 0.01, 1.0, [&](double t) { return std::min(0.5 * t, max); }), 1e-15);
  Actuator c(params(0.02, -0.3, max, 0.5), 0.0);
  for (int k = 0; k < 200; ++k) c.step(-5.0, 0.01);
  EXPECT_EQ(c.position(), -0.3);
}

// ---------------------------------------------------------------- errors

TEST(Actuator, NonFiniteCommandThrowsNamingTheChannelAndLeavesTheStateUnchanged) {
  Actuator a(params(0.1, -0.5, 0.5, 1.0), 0.1, "elevator");
  a.step(0.2, 0.01);
  const double before = a.position();
  const std::string m = message_of([&] { a.step(kNaN, 0.01); });
  EXPECT_NE(m.find("elevator"), std::string::npos) << m;
  EXPECT_NE(m.find("nan"), std::string::npos) << m;
  EXPECT_EQ(a.position(), before);
  EXPECT_THROW(a.step(kInf, 0.01), std::invalid_argument);
  EXPECT_THROW(a.step(-kInf, 0.01), std::invalid_argument);
  EXPECT_EQ(a.position(), before);
  EXPECT_THROW(a.step(0.0, -0.01), std::invalid_argument);
  EXPECT_THROW(a.step(0.0, kNaN), std::invalid_argument);
  EXPECT_THROW(a.step(0.0, kInf), std::invalid_argument);
  EXPECT_EQ(a.step(0.4, 0.0), before);  // dt = 0: no motion
  EXPECT_GT(a.step(0.4, 0.01), before);  // and it still works afterwards
}

TEST(Actuator, InvalidParametersThrowNamingTheChannelAndTheValue) {
  auto msg = [](const ActuatorParams& p, double x0 = 0.0) {
    return message_of([&] { Actuator a(p, x0, "rudder"); });
  };
  struct Case {
    ActuatorParams p;
    double x0;
    std::string expect;
  };
  const std::vector<Case> cases = {
      {params(kNaN, -1, 1, 1), 0.0, "lag_s = nan"},
      {params(-0.1, -1, 1, 1), 0.0, "lag_s = -0.1"},
      {params(kInf, -1, 1, 1), 0.0, "lag_s = inf"},
      {params(0.1, kNaN, 1, 1), 0.0, "min is NaN"},
      {params(0.1, -1, kNaN, 1), 0.0, "max is NaN"},
      {params(0.1, 0.5, -0.5, 1), 0.0, "min (0.5) > max (-0.5)"},
      {params(0.1, kInf, kInf, 1), 0.0, "no finite position"},
      {params(0.1, -1, 1, 0.0), 0.0, "rate_per_s = 0"},
      {params(0.1, -1, 1, -2.0), 0.0, "rate_per_s = -2"},
      {params(0.1, -1, 1, kNaN), 0.0, "rate_per_s = nan"},
      {params(0.1, -1, 1, 1), 1.5, "initial position 1.5 is outside the limits [-1, 1]"},
      {params(0.1, -1, 1, 1), kNaN, "initial position nan is not finite"},
  };
  for (const Case& c : cases) {
    const std::string m = msg(c.p, c.x0);
    EXPECT_NE(m.find("actuator 'rudder'"), std::string::npos) << m;
    EXPECT_NE(m.find(c.expect), std::string::npos) << "expected '" << c.expect << "' in: " << m;
  }
  Actuator ok(params(0.1, -1, 1, 1), 0.0, "rudder");
  EXPECT_NE(message_of([&] { ok.reset(2.0); }).find("reset position 2"), std::string::npos);
  EXPECT_NO_THROW(Actuator(params(0.0, 0.2, 0.2, 1.0), 0.2));  // a fixed surface (min = max) is allowed
}

// ---------------------------------------------------------------- the set of four

aero::Aircraft test_aircraft(double thrust_min_N, double thrust_max_N) {
  aero::Aircraft ac;
  ac.name = "test";
  ac.limits.elevator = {-0.4, 0.3, 1.0};
  ac.limits.aileron = {-0.35, 0.35, 2.0};
  ac.limits.rudder = {-0.5, 0.5, 0.8};
  ac.thrust.min_N = thrust_min_N;
  ac.thrust.max_N = thrust_max_N;
  return ac;
}

TEST(ActuatorSet, MapsTheAircraftLimitsAndLagsToTheRightChannels) {
  const aero::ActuatorLags lags{0.05, 0.04, 0.06, 0.5};
  ActuatorSet s(test_aircraft(0.0, 20000.0), lags, Controls{0.0, 0.0, 0.0, 5000.0}, 4000.0);
  EXPECT_EQ(s.params(0).max, 0.3);
  EXPECT_EQ(s.params(0).min, -0.4);
  EXPECT_EQ(s.params(1).rate_per_s, 2.0);
  EXPECT_EQ(s.params(2).lag_s, 0.06);
  EXPECT_EQ(s.params(3).lag_s, 0.5);
  EXPECT_EQ(s.params(3).max, 20000.0);
  EXPECT_EQ(s.params(3).rate_per_s, 4000.0);
  EXPECT_STREQ(ActuatorSet::channel_name(2), "rudder");

  // One small step, each channel against its own closed form (rate limit inactive).
  const double dt = 0.01;
  const Controls out = s.step({0.01, -0.01, 0.02, 5100.0}, dt);
  EXPECT_NEAR(out.delta_e_rad, 0.01 * (1 - std::exp(-dt / 0.05)), 1e-15);
  EXPECT_NEAR(out.delta_a_rad, -0.01 * (1 - std::exp(-dt / 0.04)), 1e-15);
  EXPECT_NEAR(out.delta_r_rad, 0.02 * (1 - std::exp(-dt / 0.06)), 1e-15);
  EXPECT_NEAR(out.thrust_N, 5000.0 + 100.0 * (1 - std::exp(-dt / 0.5)), 1e-9);

  // Large commands for 6 s (thrust: 15000 N at 4000 N/s): each channel ends on its own stop.
  for (int k = 0; k < 600; ++k) s.step({1.0, -1.0, 1.0, 1e6}, dt);
  const Controls p = s.position();
  EXPECT_EQ(p.delta_e_rad, 0.3);
  EXPECT_EQ(p.delta_a_rad, -0.35);
  EXPECT_EQ(p.delta_r_rad, 0.5);
  EXPECT_EQ(p.thrust_N, 20000.0);
}

TEST(ActuatorSet, ThrustIsUnlimitedWhenTheAircraftStatesNoRange) {
  ActuatorSet s(test_aircraft(0.0, 0.0), aero::ActuatorLags{}, Controls{});
  EXPECT_EQ(s.params(3).min, -kInf);
  EXPECT_EQ(s.params(3).max, kInf);
  EXPECT_EQ(s.step({0.0, 0.0, 0.0, -3.0e5}, 0.01).thrust_N, -3.0e5);  // no lag, no rate limit: at once
}

TEST(ActuatorSet, ANonFiniteCommandOnOneChannelMovesNoChannel) {
  ActuatorSet s(test_aircraft(0.0, 20000.0), aero::ActuatorLags{0.05, 0.05, 0.05, 0.5}, Controls{0.1, 0.0, 0.0, 1000.0});
  s.step({0.2, 0.1, 0.1, 2000.0}, 0.01);
  const Controls before = s.position();
  const std::string m = message_of([&] { s.step({0.2, 0.1, kNaN, 2000.0}, 0.01); });
  EXPECT_NE(m.find("rudder"), std::string::npos) << m;
  const Controls after = s.position();
  EXPECT_EQ(after.as_vector(), before.as_vector());
  EXPECT_THROW(s.step({0.2, 0.1, 0.1, 2000.0}, -1.0), std::invalid_argument);
  EXPECT_THROW(s.reset({0.2, 0.1, 0.1, 30000.0}), std::invalid_argument);  // thrust above max
  EXPECT_EQ(s.position().as_vector(), before.as_vector());
  EXPECT_THROW(ActuatorSet(test_aircraft(0.0, 20000.0), aero::ActuatorLags{-1.0, 0, 0, 0}, Controls{}),
               std::invalid_argument);
}


// The set's one-pass step (step_if_within_limits) and its general step
// against four independent Actuators (each tested above against the closed
// forms): the same positions bit for bit, over random commands that cross
// the limits, ramp at the rate limit, sit exactly on the command and hold
// NaN / inf, for lags 0 and > 0, rate limits finite and infinite, limits
// finite and infinite, and both rate models. When the one-pass step declines,
// nothing may have moved, and the general step is taken as the engines do.
TEST(ActuatorSet, TheOnePassStepGivesTheSinglesActuatorsPositionsBitForBit) {
  std::mt19937 rng(20261220);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const double dts[] = {1.0 / 240.0, 1.0 / 60.0, 0.0, 0.02};
  int fast_steps = 0, general_steps = 0;
  for (int trial = 0; trial < 200; ++trial) {
    ActuatorParams p[4];
    for (ActuatorParams& q : p) {
      q.lag_s = unit(rng) < 0.25 ? 0.0 : 0.01 + 0.2 * unit(rng);
      q.rate_per_s = unit(rng) < 0.3 ? kInf : 0.2 + 3.0 * unit(rng);
      const bool limited = unit(rng) < 0.7;
      q.min = limited ? -0.3 : -kInf;
      q.max = limited ? 0.4 : kInf;
      q.rate_model = unit(rng) < 0.2 ? RateLimitModel::ClampStepChange : RateLimitModel::ExactContinuous;
    }
    const Controls x0{0.01, -0.02, 0.0, 0.1};
    ActuatorSet set(p[0], p[1], p[2], p[3], x0);
    Actuator single[4] = {Actuator(p[0], x0.delta_e_rad), Actuator(p[1], x0.delta_a_rad),
                          Actuator(p[2], x0.delta_r_rad), Actuator(p[3], x0.thrust_N)};
    const double dt = dts[trial % 4];
    for (int k = 0; k < 60; ++k) {
      double u[4];
      for (int i = 0; i < 4; ++i) {
        const double r = unit(rng);
        u[i] = r < 0.1 ? single[i].position()             // exactly on the position: e = 0
               : r < 0.2 ? 1.5 * (unit(rng) - 0.5)         // large: the rate limit or the stops
                         : single[i].position() + 0.01 * (unit(rng) - 0.5);  // small: the lag
      }
      if (trial % 10 == 3 && k == 30) u[k % 4] = trial % 20 == 3 ? kNaN : kInf;
      const Controls c{u[0], u[1], u[2], u[3]};
      const Controls before = set.position();
      Controls out{-9.0, -9.0, -9.0, -9.0};
      if (set.step_if_within_limits(c, dt, out)) {
        ++fast_steps;
      } else {
        EXPECT_EQ(set.position().as_vector(), before.as_vector()) << "declined but moved";
        EXPECT_EQ(out.as_vector(), Controls({-9.0, -9.0, -9.0, -9.0}).as_vector()) << "declined but wrote";
        bool finite = true;
        for (double v : u) finite = finite && std::isfinite(v);
        if (!finite) {
          EXPECT_THROW(set.step(c, dt), std::invalid_argument);
          continue;  // the singles would throw too; skip the step on both
        }
        ++general_steps;
        set.step_prechecked(c, dt, out);
      }
      for (int i = 0; i < 4; ++i) {
        const double expected = single[i].step(u[i], dt);
        EXPECT_EQ(out.as_vector()(i), expected) << "trial " << trial << " step " << k << " channel " << i;
        EXPECT_EQ(set.position().as_vector()(i), expected);
      }
    }
  }
  // A bad dt is declined before anything is cached, even at the first step
  // and with every command on its position (where any lag step is a no-op).
  for (const double bad_dt : {-1.0, kNaN, kInf}) {
    ActuatorSet fresh(params(0.05, -1, 1, 2), params(0.05, -1, 1, 2), params(0.0, -1, 1, 2), params(0.5, -kInf, kInf, kInf),
                      Controls{0.1, 0.0, 0.0, 10.0});
    Controls out;
    EXPECT_FALSE(fresh.step_if_within_limits(fresh.position(), bad_dt, out)) << bad_dt;
    EXPECT_THROW(fresh.step(fresh.position(), bad_dt), std::invalid_argument) << bad_dt;
  }
  // Both paths ran often enough for the comparison to mean something.
  EXPECT_GT(fast_steps, 2000);
  EXPECT_GT(general_steps, 2000);
}

}  // namespace
