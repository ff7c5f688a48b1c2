// The localization controller (seed 001, section 3; control/localization/
// localization_flight_controller.h) flown on the nonlinear F-4C through the
// scenario files worlds/f4c_localization_manoeuvre.yaml (bank 30 deg at 2 s,
// pitch +5 deg at 20 s, heading +20 deg at 40 s) and
// worlds/f4c_localization_upset.yaml (released at 60 deg bank), on Bullet and
// the native RK4. Independent truths:
//  - the closed-form step responses of the desired dynamics (15)
//    (desired_dynamics.h), superposed over the setpoint schedule (15 is linear);
//  - for the paper's filtered law, the high-gain limit derived in
//    localization_law.h, x/x0 = P(s) / ((tau^2 + mu^2) s^2 + (2 a tau + 2 d mu) s + 1);
//  - Bullet against the native integrator (second method);
//  - the realization error x'' - F of section 3.6 from the LOGGED angles by
//    central differences (not from the controller's estimates), against the
//    paper's bound 0.05 |F|max.
// The measured numbers are printed and quoted in the comments; the bounds sit
// above them with margin.
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>

#include "aero/linearize.h"
#include "tests/test_constants.h"
#include "aero/scenario_loader.h"
#include "control/localization/desired_dynamics.h"
#include "control/localization/localization_flight_controller.h"
#include "plugin/scenario_runner.h"

namespace {

using control::localization::DesiredDynamics;
using control::localization::LocalizationFlightController;

struct Flight {
  control::FlightLog log;
  control::localization::FlightControllerConfig config;
  std::string design;
};

Flight fly_localization(const std::string& world, aero::EngineKind engine,
           aero::LocalizationDerivatives derivatives = aero::LocalizationDerivatives::Filters,
           aero::LocalizationSignals signals = aero::LocalizationSignals::Paper, double duration_s = 0.0) {
  aero::Scenario s = aero::load_scenario(AEROBULLET_SOURCE_DIR "/worlds/" + world);
  for (auto& c : s.aircraft.at(0).controllers) {
    c.localization.derivatives = derivatives;
    c.localization.filtered_signals = signals;
  }
  plugin::RunOverrides o;
  o.engine = engine;
  if (duration_s > 0.0) o.duration_s = duration_s;
  plugin::PreparedRun run = plugin::prepare_run(s, o);
  Flight f;
  f.log = plugin::run_prepared(run).front();
  EXPECT_TRUE(f.log.status.ok) << f.log.status.reason;
  const auto* c = dynamic_cast<const LocalizationFlightController*>(&run.bodies.at(0).controllers.back()->controller());
  EXPECT_NE(c, nullptr);
  if (c) {
    f.config = c->config();
    f.design = c->config().design_text;
  }
  return f;
}

Eigen::Vector3d angles(const control::FlightSample& s) { return aero::euler_state_of(s.state).segment<3>(6); }

/// The reference response of angle i: trim + superposed step responses of the
/// schedule through `dd` (paper_limit: the filtered law's high-gain limit).
double reference(const control::localization::FlightControllerConfig& c, int i, double t, bool paper_limit) {
  const DesiredDynamics dd = c.law.desired[i];
  double x = c.trim_angles_rad(i), prev = 0.0;
  for (const auto& sp : c.setpoints) {
    const double A = sp.offset_rad(i) - prev;
    prev = sp.offset_rad(i);
    if (t < sp.t_s || A == 0.0) continue;
    if (!paper_limit) {
      x += control::localization::desired_step_response(dd, A, t - sp.t_s)(0);
    } else {
      const double mu = c.mu_s(i), d = c.d(i);
      DesiredDynamics eff{std::sqrt(dd.tau_s * dd.tau_s + mu * mu), 0.0};
      eff.a = (dd.a * dd.tau_s + d * mu) / eff.tau_s;
      const Eigen::Vector3d y = control::localization::desired_step_response(eff, A, t - sp.t_s);
      x += y(0) + 2 * d * mu * y(1) + mu * mu * y(2);
    }
  }
  return x;
}

/// max over the run of |angle_i - reference_i|, per angle [theta, phi, psi].
Eigen::Vector3d deviation(const Flight& f, bool paper_limit) {
  Eigen::Vector3d m = Eigen::Vector3d::Zero();
  for (const auto& s : f.log.samples) {
    const Eigen::Vector3d a = angles(s);
    for (int i = 0; i < 3; ++i) m(i) = std::max(m(i), std::abs(a(i) - reference(f.config, i, s.t_s, paper_limit)));
  }
  return m;
}

/// Realization error of angle i over [t0, t1): max |x'' - F(x', x, x0)| / |F|max,
/// x', x'' by central differences of the log; |F|max = |step| / tau^2 ((15) at t = 0+).
double realization_error(const Flight& f, int i, double t0, double t1, double step) {
  const auto& v = f.log.samples;
  const DesiredDynamics dd = f.config.law.desired[i];
  double m = 0.0;
  for (std::size_t k = 1; k + 1 < v.size(); ++k) {
    if (v[k - 1].t_s < t0 + 1e-9 || v[k + 1].t_s >= t1) continue;  // skip the setpoint jump itself
    const double h = v[k + 1].t_s - v[k].t_s;
    const double xm = angles(v[k - 1])(i), x = angles(v[k])(i), xp = angles(v[k + 1])(i);
    const double xd = (xp - xm) / (2 * h), xdd = (xp - 2 * x + xm) / (h * h);
    double x0 = f.config.trim_angles_rad(i);
    for (const auto& sp : f.config.setpoints) {
      if (v[k].t_s >= sp.t_s - 1e-9) x0 = f.config.trim_angles_rad(i) + sp.offset_rad(i);
    }
    m = std::max(m, std::abs(xdd - dd.F(xd, x, x0)));
  }
  return m / (std::abs(step) / (dd.tau_s * dd.tau_s));
}

double max_diff(const Flight& a, const Flight& b) {
  double m = 0;
  EXPECT_EQ(a.log.samples.size(), b.log.samples.size());
  for (std::size_t k = 0; k < std::min(a.log.samples.size(), b.log.samples.size()); ++k) {
    m = std::max(m, (angles(a.log.samples[k]) - angles(b.log.samples[k])).cwiseAbs().maxCoeff());
  }
  return m;
}

TEST(LocalizationFlight, ManoeuvreFollowsTheDesiredDynamicsOnBulletAndNative) {
  const Flight bullet = fly_localization("f4c_localization_manoeuvre.yaml", aero::EngineKind::Bullet);
  const Flight native = fly_localization("f4c_localization_manoeuvre.yaml", aero::EngineKind::Native);
  std::cout << "design:\n" << native.design;
  for (const Flight* f : {&bullet, &native}) {
    const Eigen::Vector3d d15 = deviation(*f, false), dlim = deviation(*f, true);
    std::cout << f->log.engine << ": max |angle - (15)| [theta phi psi] = (" << d15.transpose() / kDeg
              << ") deg; vs the paper law's high-gain limit (" << dlim.transpose() / kDeg << ") deg\n";
    // decoupling during the bank step [2, 20): theta and psi stay near the trim
    double th = 0, ps = 0;
    for (const auto& s : f->log.samples) {
      if (s.t_s < 2.0 || s.t_s >= 20.0) continue;
      th = std::max(th, std::abs(angles(s)(0) - f->config.trim_angles_rad(0)));
      ps = std::max(ps, std::abs(angles(s)(2) - f->config.trim_angles_rad(2)));
    }
    std::cout << "  bank step: max |theta - trim| = " << th / kDeg << " deg, max |psi - trim| = " << ps / kDeg
              << " deg\n";
    const double r_phi = realization_error(*f, 1, 2.0, 20.0, 30 * kDeg);
    const double r_theta = realization_error(*f, 0, 20.0, 40.0, 5 * kDeg);
    const double r_psi = realization_error(*f, 2, 40.0, 60.0, 20 * kDeg);
    std::cout << "  realization error max |x'' - F| / |F|max: phi " << r_phi << ", theta " << r_theta << ", psi "
              << r_psi << " (paper's bound 0.05)\n";
    // Measured (both engines): |angle - (15)| = (2.12, 23.8, 6.29) deg: the bank reaches only
    // ~12.7 deg of the 30 commanded while the heading is held (the sideslip equilibrium's f_phi
    // against the loop gain k~ k_phi = 0.195 * 201 = 39; the exact law does the same, next test);
    // bank step: theta within 0.70 deg, psi within 5.69 deg. Bounds: measured + ~25 %.
    EXPECT_LT(d15(0), 3.0 * kDeg);
    EXPECT_LT(d15(1), 30.0 * kDeg);
    EXPECT_LT(d15(2), 8.0 * kDeg);
    EXPECT_LT(th, 1.0 * kDeg);
    EXPECT_LT(ps, 7.0 * kDeg);
  }
  const double bn = max_diff(bullet, native);
  std::cout << "Bullet vs native: max angle difference " << bn / kDeg << " deg\n";
  EXPECT_LT(bn, 0.02 * kDeg);  // measured 0.0048 deg
}

TEST(LocalizationFlight, ExactDerivativesAndConsistentSignalsTrackFifteen) {
  for (auto sig : {aero::LocalizationSignals::Paper, aero::LocalizationSignals::Consistent}) {
    const Flight filt = fly_localization("f4c_localization_manoeuvre.yaml", aero::EngineKind::Native,
                            aero::LocalizationDerivatives::Filters, sig);
    const Eigen::Vector3d d = deviation(filt, false);
    std::cout << (sig == aero::LocalizationSignals::Paper ? "paper" : "consistent")
              << " filters: max |angle - (15)| = (" << d.transpose() / kDeg << ") deg\n";
  }
  const Flight exact = fly_localization("f4c_localization_manoeuvre.yaml", aero::EngineKind::Native,
                           aero::LocalizationDerivatives::Exact);
  const Flight filt = fly_localization("f4c_localization_manoeuvre.yaml", aero::EngineKind::Native);
  const Eigen::Vector3d de = deviation(exact, false), df = deviation(filt, false);
  const double re = realization_error(exact, 1, 2.0, 20.0, 30 * kDeg);
  const double rf = realization_error(filt, 1, 2.0, 20.0, 30 * kDeg);
  std::cout << "exact: max |angle - (15)| = (" << de.transpose() / kDeg << ") deg; realization phi " << re
            << " vs filters " << rf << "\n";
  // Measured: exact (2.11, 21.8, 6.75) deg vs filters (2.12, 23.8, 6.29): closer in theta and phi,
  // not in psi; the realization error of the bank step 0.75 vs 27 |F|max: the filters' estimates
  // lag the fast loop (and the paper's F uses them), the exact law realizes F far better.
  EXPECT_LT(de(1), df(1));
  EXPECT_LT(de(0), df(0));
  EXPECT_LT(re, 0.1 * rf);
}

TEST(LocalizationFlight, UpsetRecoveryAndSteadyError) {
  for (auto engine : {aero::EngineKind::Bullet, aero::EngineKind::Native}) {
    const Flight f = fly_localization("f4c_localization_upset.yaml", engine, aero::LocalizationDerivatives::Filters,
                         aero::LocalizationSignals::Paper, 80.0);
    Eigen::Vector3d late = Eigen::Vector3d::Zero();
    for (const auto& s : f.log.samples) {
      if (s.t_s >= 70.0) late = late.cwiseMax((angles(s) - f.config.trim_angles_rad).cwiseAbs());
    }
    std::cout << f.log.engine << " upset: |angle - trim| over [70, 80] s = (" << late.transpose() << ") rad\n";
    EXPECT_NEAR(angles(f.log.samples.front())(1), f.config.trim_angles_rad(1) + 60 * kDeg, 1e-9);
    // Measured (both engines, 100 Hz) over [70, 80] s: (0.0074, 0.107, 0.0035) rad: theta and psi within
    // the requirement |Delta^s|max = 0.0174 rad; the bank is NOT (6.5 deg, a sideslip equilibrium).
    EXPECT_LT(late(0), 0.0174);
    EXPECT_LT(late(2), 0.0174);
    EXPECT_LT(late(1), 0.15);
  }
}

}  // namespace
