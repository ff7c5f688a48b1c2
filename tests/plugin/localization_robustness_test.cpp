// Robustness of the localization controller (seed 001, section 3; issue 5)
// on the nonlinear F-4C in Bullet, flying worlds/f4c_localization_turn.yaml
// (bank 30 deg at 2 s, pitch +5 deg at 20 s, heading +20 deg at 40 s, the
// heading setpoint following the coordinated turn, control/localization/
// setpoint_schedule.h). Each case changes one thing; the expectations come
// from outside the simulation:
//  - coordinated turn: psi' = g tan(phi)/V (thesis section 3.2.3); a ramp through
//    (15) lags by 2 a tau r; the bank then reaches its setpoint within |Delta^s|max;
//  - model errors: K0 of (16) = (S L B1)^-1 J T_omega^-1 contains no mass and
//    scales by inertia / control_derivatives, so mass errors change nothing,
//    equal inertia and control-derivative errors change nothing (to rounding), and
//    otherwise the loop gain k~ k_i scales by that ratio: the steady errors
//    (disturbance / loop gain) scale by its inverse;
//  - noise and turbulence: stability (the run ends ok, the angles settle) and the
//    steady errors within |Delta^s|max on average (zero-mean inputs);
//  - Bullet against the native integrator (second method).
// Measured numbers are printed (README, "The localization controller") and
// quoted in comments; bounds sit above them with margin.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <functional>
#include <iostream>
#include <map>

#include "aero/linearize.h"
#include "tests/test_constants.h"
#include "aero/scenario_loader.h"
#include "control/localization/desired_dynamics.h"
#include "control/localization/euler_kinematics.h"
#include "control/localization/localization_flight_controller.h"
#include "control/localization/realization_error.h"
#include "control/localization/setpoint_schedule.h"
#include "plugin/scenario_runner.h"

namespace {

using namespace control::localization;
constexpr double kDeltaMax = 0.0174;  // |Delta^s|max of the paper's section 3.11

struct RobustnessFlight {
  control::FlightLog log;
  FlightControllerConfig config;
  std::vector<double> t;
  std::array<std::vector<double>, 3> x, x0;  // logged angles and the setpoints at the log times
};

aero::LocalizationSpec& loc(aero::Scenario& s) {
  for (auto& c : s.aircraft.at(0).controllers) {
    if (c.kind == aero::ControllerKind::Localization) return c.localization;
  }
  throw std::runtime_error("no localization controller");
}

RobustnessFlight fly_robustness(const std::string& world, const std::function<void(aero::Scenario&)>& edit,
           aero::EngineKind engine = aero::EngineKind::Bullet, bool expect_ok = true) {
  aero::Scenario s = aero::load_scenario(AEROBULLET_SOURCE_DIR "/worlds/" + world);
  if (edit) edit(s);
  plugin::RunOverrides o;
  o.engine = engine;
  plugin::PreparedRun run = plugin::prepare_run(s, o);
  RobustnessFlight f;
  f.log = plugin::run_prepared(run).front();
  if (expect_ok) {
    EXPECT_TRUE(f.log.status.ok) << f.log.status.reason;
  }
  const auto* c = dynamic_cast<const LocalizationFlightController*>(&run.bodies.at(0).controllers.back()->controller());
  EXPECT_NE(c, nullptr);
  if (!c) return f;
  f.config = c->config();
  SetpointSchedule sched(SetpointScheduleConfig{f.config.trim_angles_rad, f.config.setpoints, f.config.heading,
                                                f.config.law.desired.phi, f.config.turn_V_ref_m_s,
                                                f.config.params.g_m_s2});
  for (const auto& smp : f.log.samples) {
    const Eigen::Vector3d a = aero::euler_state_of(smp.state).segment<3>(6);
    const Eigen::Vector3d r = sched.advance(smp.t_s);
    f.t.push_back(smp.t_s);
    for (int i = 0; i < 3; ++i) {
      f.x[i].push_back(i == 0 ? a(i) : f.x[i].empty() ? a(i) : f.x[i].back() + wrap_pi(a(i) - f.x[i].back()));
      f.x0[i].push_back(r(i));
    }
  }
  return f;
}

/// The response of (15) to the logged setpoints x0(t) of angle i from the trim at rest (RK4 on the
/// linear ODE, 1 ms steps, x0 linear between log samples): the "closed-form" (15) response for a
/// setpoint that is not piecewise constant.
std::vector<double> desired_response(const RobustnessFlight& f, int i) {
  const DesiredDynamics dd = f.config.law.desired[i];
  std::vector<double> out{f.x0[i].front()};
  double x = f.x0[i].front(), v = 0.0;
  for (std::size_t k = 0; k + 1 < f.t.size(); ++k) {
    const int n = std::max(1, static_cast<int>(std::round((f.t[k + 1] - f.t[k]) / 1e-3)));
    const double h = (f.t[k + 1] - f.t[k]) / n;
    // a setpoint jump sits at a log sample: x0 is the value at t_k+1 over the interval when it jumps
    const bool jump = std::abs(f.x0[i][k + 1] - f.x0[i][k]) > 1e-3;
    auto x0 = [&](double s) {
      return jump ? f.x0[i][k + 1] : f.x0[i][k] + (f.x0[i][k + 1] - f.x0[i][k]) * (s - f.t[k]) / (f.t[k + 1] - f.t[k]);
    };
    for (int j = 0; j < n; ++j) {
      const double s = f.t[k] + j * h;
      auto acc = [&](double xx, double vv, double ss) { return dd.F(vv, xx, x0(ss)); };
      const double k1x = v, k1v = acc(x, v, s);
      const double k2x = v + 0.5 * h * k1v, k2v = acc(x + 0.5 * h * k1x, v + 0.5 * h * k1v, s + 0.5 * h);
      const double k3x = v + 0.5 * h * k2v, k3v = acc(x + 0.5 * h * k2x, v + 0.5 * h * k2v, s + 0.5 * h);
      const double k4x = v + h * k3v, k4v = acc(x + h * k3x, v + h * k3v, s + h);
      x += h / 6 * (k1x + 2 * k2x + 2 * k3x + k4x);
      v += h / 6 * (k1v + 2 * k2v + 2 * k3v + k4v);
    }
    out.push_back(x);
  }
  return out;
}

struct Measures {
  Eigen::Vector3d steady = Eigen::Vector3d::Zero();     // max |x - x0| at the end of each step's segment
  Eigen::Vector3d steady_mean = Eigen::Vector3d::Zero();// |mean(x - x0)| there
  Eigen::Vector3d dev15 = Eigen::Vector3d::Zero();      // max |x - (15) response|
  bool stable = false;
  double late_rate = 0.0;                               // max |angle rate| over [55, 60) s, rad/s
};

/// Segments: bank [15, 20), pitch [35, 40), heading [55, 60) (10-15 s = 2-3 tau after each step).
Measures measure(const RobustnessFlight& f) {
  Measures m;
  const double seg[3][2] = {{35, 40}, {15, 20}, {55, 60}};  // theta, phi, psi
  for (int i = 0; i < 3; ++i) {
    const std::vector<double> r = desired_response(f, i);
    double sum = 0;
    int n = 0;
    for (std::size_t k = 0; k < f.t.size(); ++k) {
      m.dev15(i) = std::max(m.dev15(i), std::abs(f.x[i][k] - r[k]));
      if (f.t[k] >= seg[i][0] && f.t[k] < seg[i][1]) {
        const double e = f.x[i][k] - f.x0[i][k];
        m.steady(i) = std::max(m.steady(i), std::abs(e));
        sum += e;
        ++n;
      }
      if (f.t[k] >= 55.0 && k + 1 < f.t.size()) {
        m.late_rate = std::max(m.late_rate, std::abs(f.x[i][k + 1] - f.x[i][k]) / (f.t[k + 1] - f.t[k]));
      }
    }
    m.steady_mean(i) = std::abs(sum / std::max(n, 1));
  }
  m.stable = f.log.status.ok && m.late_rate < 0.05;
  return m;
}

void print(const std::string& name, const Measures& m) {
  std::printf("| %-34s | %6.4f %6.4f %6.4f | %6.4f %6.4f %6.4f | %5.2f %5.2f %5.2f | %s (%.4f) |\n", name.c_str(),
              m.steady(0), m.steady(1), m.steady(2), m.steady_mean(0), m.steady_mean(1), m.steady_mean(2),
              m.dev15(0) / kDeg, m.dev15(1) / kDeg, m.dev15(2) / kDeg, m.stable ? "yes" : "NO", m.late_rate);
}

double robustness_max_diff(const RobustnessFlight& a, const RobustnessFlight& b) {
  double m = 0;
  EXPECT_EQ(a.t.size(), b.t.size());
  for (std::size_t k = 0; k < std::min(a.t.size(), b.t.size()); ++k) {
    for (int i = 0; i < 3; ++i) m = std::max(m, std::abs(a.x[i][k] - b.x[i][k]));
  }
  return m;
}

const char* kTurn = "f4c_localization_turn.yaml";

TEST(LocalizationRobustness, CoordinatedTurnHeadingLetsTheBankReachItsSetpoint) {
  // The whole manoeuvre file (steps every 18-20 s), for the README table.
  print("turn manoeuvre, bullet", measure(fly_robustness(kTurn, nullptr)));
  // Bank 30 deg alone, held 88 s, heading following the turn vs held.
  auto bank = [](aero::LocalizationHeadingSetpoint h) {
    return [h](aero::Scenario& s) {
      loc(s).setpoints = {{2, {0, 30 * kDeg, 0}}};
      loc(s).heading_setpoint = h;
      s.simulation.duration_s = 90;
      s.simulation.steps = 9000;
    };
  };
  const RobustnessFlight bullet = fly_robustness(kTurn, bank(aero::LocalizationHeadingSetpoint::CoordinatedTurn));
  const RobustnessFlight native = fly_robustness(kTurn, bank(aero::LocalizationHeadingSetpoint::CoordinatedTurn), aero::EngineKind::Native);
  const RobustnessFlight hold = fly_robustness(kTurn, bank(aero::LocalizationHeadingSetpoint::Hold));
  auto late = [](const RobustnessFlight& f, int i, double t0) {
    double m = 0, mean = 0;
    int n = 0;
    for (std::size_t k = 0; k < f.t.size(); ++k) {
      if (f.t[k] < t0) continue;
      m = std::max(m, std::abs(f.x0[i][k] - f.x[i][k]));
      mean += f.x0[i][k] - f.x[i][k];
      ++n;
    }
    return std::make_pair(m, mean / n);
  };
  const auto pb = late(bullet, 1, 60.0), pn = late(native, 1, 60.0), ph = late(hold, 1, 60.0);
  const double r = bullet.config.params.g_m_s2 * std::tan(30 * kDeg) / bullet.config.turn_V_ref_m_s;
  const double lag_expected = 2 * bullet.config.law.desired.psi.a * bullet.config.law.desired.psi.tau_s * r;
  const double lag = late(bullet, 2, 60.0).second;
  const double bn = robustness_max_diff(bullet, native);
  std::printf("bank 30 over [60, 90) s: max |phi0 - phi| bullet %.4f, native %.4f rad; heading held %.4f rad "
              "(bank %.2f deg)\nturn rate %.5f rad/s; heading lag %.4f rad vs 2 a tau r = %.4f rad; Bullet vs native "
              "%.3g deg\n",
              pb.first, pn.first, ph.first, hold.x[1].back() / kDeg, r, lag, lag_expected, bn / kDeg);
  // Measured: 0.0027 rad on both engines (the bank reaches 30 deg 45 s after the step: the heading's ramp
  // transient through (15) sets the pace); held heading: the bank decays to 3.3 deg (sideslip equilibrium).
  EXPECT_LT(pb.first, kDeltaMax);
  EXPECT_LT(pn.first, kDeltaMax);
  EXPECT_GT(ph.first, 20 * kDeg);
  EXPECT_LT(bn, 0.02 * kDeg);                          // measured 0.004 deg
  EXPECT_NEAR(lag, lag_expected, 0.3 * lag_expected);  // measured +20 %: the yaw channel's own steady error adds
}

TEST(LocalizationRobustness, ModelErrorsInMassInertiaAndControlDerivatives) {
  auto with = [](double m, double i, double c) {
    return [=](aero::Scenario& s) { loc(s).model_error = {m, i, c}; };
  };
  const RobustnessFlight nominal = fly_robustness(kTurn, nullptr);
  struct Case { const char* name; double m, i, c; };
  const Case cases[] = {{"mass 1.2", 1.2, 1, 1},      {"mass 0.8", 0.8, 1, 1},        {"inertia 1.2", 1, 1.2, 1},
                        {"inertia 0.8", 1, 0.8, 1},   {"control derivatives 1.2", 1, 1, 1.2},
                        {"control derivatives 0.8", 1, 1, 0.8}, {"inertia 1.2 + cd 1.2", 1, 1.2, 1.2},
                        {"m 1.2, i 0.8, cd 1.2 (gain x0.67)", 1.2, 0.8, 1.2},
                        {"m 0.8, i 1.2, cd 0.8 (gain x1.5)", 0.8, 1.2, 0.8}};
  const Measures mn = measure(nominal);
  print("nominal", mn);
  for (const Case& c : cases) {
    const RobustnessFlight f = fly_robustness(kTurn, with(c.m, c.i, c.c));
    const Measures m = measure(f);
    const double diff = robustness_max_diff(f, nominal), gain = c.i / c.c;  // loop gain factor: K0 of (16) times i / c
    print(c.name, m);
    std::printf("   loop gain x%.3f, max |x - nominal| = %.3g rad\n", gain, diff);
    EXPECT_TRUE(f.log.status.ok) << c.name;  // bounded by the saturation (43) in every case
    if (gain == 1.0 && c.i == 1.0) {
      EXPECT_EQ(diff, 0.0) << c.name;  // mass is not in the filtered law
    } else if (gain == 1.0) {
      EXPECT_LT(diff, 1e-9) << c.name;  // K0 unchanged to rounding (measured 2.8e-15 rad)
    } else if (gain < 1.0) {
      // lower loop gain: still stable, and each steady error Delta = tau^2 f / (k~ k_i) grows
      EXPECT_TRUE(m.stable) << c.name;
      for (int i = 0; i < 3; ++i) EXPECT_GT(m.steady(i), mn.steady(i)) << c.name << " " << i;
    }
    // gain > 1 (inertia 1.2 or control derivatives 0.8): measured NOT stable, a limit cycle of the fast
    // loop (late rates 0.34-0.64 rad/s): the filter damping d of (42) was designed for the nominal k_i.
  }
}

TEST(LocalizationRobustness, TurbulenceAndAngleNoise) {
  const RobustnessFlight nominal = fly_robustness(kTurn, nullptr);
  print("nominal", measure(nominal));
  for (auto level : {aero::TurbulenceIntensity::Light, aero::TurbulenceIntensity::Moderate, aero::TurbulenceIntensity::Severe}) {
    const RobustnessFlight f = fly_robustness(kTurn, [level](aero::Scenario& s) {
      s.wind.turbulence.model = aero::TurbulenceModel::Dryden;
      s.wind.turbulence.spec = aero::TurbulenceSpec::Intensity;
      s.wind.turbulence.intensity = level;
      s.wind.turbulence.W20_m_s = aero::w20_of_intensity_m_s(level);
      s.wind.turbulence.seed = 42;
    });
    const Measures m = measure(f);
    print(std::string("turbulence ") + aero::to_string(level), m);
    EXPECT_TRUE(f.log.status.ok);
    // Gusts drawn on the 100-Hz step grid (plugin/scenario_runner.cpp): measured stable at every
    // level (late rates 0.021, 0.026, 0.049 rad/s; drawn per Bullet substep before, moderate and
    // severe limit-cycled at 0.46-0.52 rad/s).
    EXPECT_TRUE(m.stable);
    if (level == aero::TurbulenceIntensity::Light) {
      // zero-mean gusts, a loop linear near its path: the steady errors stay those of the nominal flight
      // (measured within 1 %)
      const Measures m0 = measure(nominal);
      for (int i = 0; i < 3; ++i) EXPECT_NEAR(m.steady(i), m0.steady(i), 0.05 * m0.steady(i)) << i;
    }
  }
  for (double sigma_deg : {0.01, 0.05, 0.1, 0.2}) {
    const RobustnessFlight f = fly_robustness(
        kTurn,
        [sigma_deg](aero::Scenario& s) {
          loc(s).measurement_noise.sigma_rad = Eigen::Vector3d::Constant(sigma_deg * kDeg);
          loc(s).measurement_noise.seed = 7;
        },
        aero::EngineKind::Bullet, false);
    char name[64];
    std::snprintf(name, sizeof name, "noise sigma %.2f deg", sigma_deg);
    print(name, measure(f));
    // The filters' x^'' carries the noise with the gain 1/mu^2 = 4 (localization_belief_test.cpp), and the
    // law passes it to the surfaces with K0 K1: measured, already sigma = 0.01 deg drives the heading
    // into a limit cycle (bounded by the saturation); from 0.05 deg on the cycle grows until alpha
    // leaves the model's validity and the run guard stops the flight (measured at 26, 17, 9 s for
    // 0.05, 0.1, 0.2 deg).
    if (f.log.status.ok) {
      std::printf("   max |x - nominal| = %.3g deg\n", robustness_max_diff(f, nominal) / kDeg);
    } else {
      std::printf("   stopped: %s\n", f.log.status.reason.c_str());
      EXPECT_NE(f.log.status.reason.find("validity"), std::string::npos) << f.log.status.reason;
    }
    if (sigma_deg <= 0.01) {
      EXPECT_TRUE(f.log.status.ok) << f.log.status.reason;
    }
    EXPECT_FALSE(measure(f).stable);
  }
  // All at once with a LOWER loop gain (x0.67, the file's model error): measured stable.
  const RobustnessFlight all = fly_robustness("f4c_localization_robustness.yaml", nullptr);
  const Measures ma = measure(all);
  print("robustness.yaml (all)", ma);
  EXPECT_TRUE(ma.stable);
}

TEST(LocalizationRobustness, RealizationErrorAndDecoupling) {
  struct Man { const char* name; std::vector<aero::LocalizationSetpoint> sp; };
  const Man mans[] = {{"bank 30", {{2, {0, 30 * kDeg, 0}}}},
                      {"pitch +5", {{2, {5 * kDeg, 0, 0}}}},
                      {"heading +20", {{2, {0, 0, 20 * kDeg}}}},
                      {"together", {{2, {5 * kDeg, 30 * kDeg, 20 * kDeg}}}}};
  std::map<std::pair<int, int>, double> exact_max;  // (eps index, manoeuvre) -> max over angles of max_rel
  for (auto der : {aero::LocalizationDerivatives::Filters, aero::LocalizationDerivatives::Exact}) {
    int ie = 0;
    for (double eps : {0.05, 0.05 / 3, 0.005}) {
      int im = 0;
      for (const Man& mn : mans) {
        const RobustnessFlight f = fly_robustness(kTurn, [&](aero::Scenario& s) {
          loc(s).setpoints = mn.sp;
          loc(s).derivatives = der;
          loc(s).transient_fraction = eps;
          s.simulation.duration_s = 30;
          s.simulation.steps = 3000;
          s.output.log_every = 1;
        });
        if (f.t.size() < 100) continue;
        std::printf("%s eps %.4f k_i (%.0f %.0f %.0f) %-12s:", der == aero::LocalizationDerivatives::Exact ? "exact  " : "filters",
                    eps, f.config.law.k * f.config.law.kbar(0), f.config.law.k * f.config.law.kbar(1),
                    f.config.law.k * f.config.law.kbar(2), mn.name);
        for (int i = 0; i < 3; ++i) {
          const double A = mn.sp[0].offset_rad(i);
          if (A != 0.0) {
            const RealizationError r = realization_error(f.t, f.x[i], f.x0[i], f.config.law.desired[i], 2.0, 30.0, A, 2.0);
            std::printf("  [%d] max %.3g after2s %.3g rms %.3g", i, r.max_rel, r.max_rel_after, r.rms_rel);
            if (der == aero::LocalizationDerivatives::Exact) {
              exact_max[std::make_pair(ie, im)] = std::max(exact_max[std::make_pair(ie, im)], r.max_rel);
            }
          } else {
            std::vector<double> e(f.t.size());
            for (std::size_t k = 0; k < e.size(); ++k) e[k] = f.x[i][k] - f.x0[i][k];
            std::printf("  [%d] exc %.3g deg", i, max_excursion(f.t, e, 2.0, 30.0) / kDeg);
          }
        }
        std::printf("  %s\n", f.log.status.ok ? "" : f.log.status.reason.c_str());
        ++im;
      }
      ++ie;
    }
  }
  // Exact derivatives (40): x'' - F = (I + K0 K1 B)^-1 (f + B delta_ff - F) shrinks as the loop gain grows;
  // measured for k_i x1, x3, x10 (max over the angles): bank 0.63, 0.41, 0.18; pitch 0.41, 0.17, 0.057;
  // heading 0.49, 0.27, 0.10; together 0.86, 0.35, 0.11. The paper's 5 % is not reached even at x10.
  for (int m = 0; m < 4; ++m) {
    EXPECT_LT(exact_max[std::make_pair(1, m)], exact_max[std::make_pair(0, m)]) << m;
    EXPECT_LT(exact_max[std::make_pair(2, m)], exact_max[std::make_pair(1, m)]) << m;
    EXPECT_GT(exact_max[std::make_pair(2, m)], 0.05) << m;
  }
}

}  // namespace
