// Tests of control/localization/parameter_design.h: the paper's requirements of
// seed 001, section 3.11 (tau = 5 s, a = 0.7, d0 = 0.2, |Delta|max = 0.0174 rad)
// run end to end on the F-4C (worlds/aircraft/f4c.yaml, perturbation model,
// trimmed at its reference as tests/aero/linearize_test.cpp does) and on the
// Navion (coefficient model). Independent checks:
//  - (41) mu = 0.1 min tau = 0.5 s, the paper's printed value;
//  - (42) recomputed from the returned k_i, and the paper's own printed numbers:
//    with kbar = (0.8, 4.4, 3.6), k = 100 and ISA sea-level rho = 1.225 kg/m^3,
//    d0 (1 + 0.5 rho k kbar)^1/2 = (1.41, 3.29, 2.98) vs the printed 1.4, 3.3, 3.0;
//  - the returned k_i satisfy (35) and (36) as recomputed from the returned maxima;
//  - the model's K~ = u^-2 B K0 is the paper's 0.5 rho times (V/u)^2 = 1/cos^2 alpha
//    (within the implicit w_dot / alpha_dot term: 1.2 % in the Navion's pitch,
//    Cmadot (-4.36) x CLde: M_de q S cbar Cmadot CLde cbar / (2 m V) / M_de);
//  - |F|max of a 10 deg step is step / tau^2 (the t = 0 value of (15));
//  - the realizability report (21)-(22): 10 deg steps need deflections inside the limits.
#include "control/localization/parameter_design.h"

#include <gtest/gtest.h>

#include <cmath>
#include <iostream>

#include "aero/aircraft_loader.h"
#include "aero/atmosphere.h"
#include "aero/coefficient_model.h"
#include "aero/perturbation_model.h"
#include "aero/rk4.h"
#include "aero/rotation.h"
#include "aero/trim.h"
#include "control/localization/euler_kinematics.h"
#include "control/localization/localization_law.h"

#ifndef AEROBULLET_SOURCE_DIR
#define AEROBULLET_SOURCE_DIR "."
#endif

namespace {

using namespace control::localization;

TEST(LocalizationDesign, PaperPrintedFilterDampingsFollowFromItsOwnGains) {
  const double rho = aero::isa1976(0.0).rho_kg_m3;
  const Eigen::Vector3d kbar(0.8, 4.4, 3.6), printed(1.4, 3.3, 3.0);
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(0.2 * std::sqrt(1 + 0.5 * rho * 100 * kbar(i)), printed(i), 0.03) << i;
  }
  EXPECT_DOUBLE_EQ(0.1 * 5.0, 0.5);  // (41) vs the printed mu ~ 0.5 s
}

void run(const char* file, bool coefficient) {
  const aero::Aircraft ac = aero::load_aircraft(std::string(AEROBULLET_SOURCE_DIR) + "/" + file);
  aero::SixDofParams p;
  p.mass = ac.mass;
  std::unique_ptr<aero::AeroModel> model;
  if (coefficient) {
    model = std::make_unique<aero::CoefficientModel>(ac);
  } else {
    model = std::make_unique<aero::PerturbationModel>(ac, p.g_m_s2);
  }
  const aero::TrimResult t = aero::trim(ac, *model, p, aero::reference_trim_request(ac));
  ASSERT_TRUE(t.converged) << t.message;
  const DesignRequirements req;  // the paper's section 3.11 values are the defaults
  const ParameterDesign d = design_parameters(req, *model, aero::RigidBodyConstants(p), {t.point}, ac.limits);
  EXPECT_TRUE(d.realizability.realizable) << d.realizability.text;
  EXPECT_GT(d.realizability.margin_rad.minCoeff(), 0.0);
  std::cout << ac.name << ":\n" << d.explanation;
  EXPECT_DOUBLE_EQ(d.mu_s, 0.5);
  const double rho = d.rho_max_kg_m3;
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(d.d(i), 0.2 * std::sqrt(1 + 0.5 * rho * d.k_i(i)), 1e-12);
    EXPECT_NEAR(d.k * d.kbar(i), d.k_i(i), 1e-9 * d.k_i(i));
    EXPECT_GE(d.k_i(i), 2 / rho * d.F_minus_f_max(i) / (0.05 * d.F_max(i)) * (1 - 1e-12));
    EXPECT_GE(d.k_i(i), 2 / rho * 25 * d.f_steady(i) / 0.0174 * (1 - 1e-12));
    EXPECT_NEAR(d.F_max(i), 0.1745 / 25, 1e-12);
    // |F - f| >= |F| at t = 0 unless f helps; it cannot be below |F|max - |f|max
    EXPECT_GT(d.F_minus_f_max(i), 0.0);
  }
  const double alpha = t.alpha_rad;
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(d.k_tilde_model(i), 0.5 * rho / std::pow(std::cos(alpha), 2), 0.02 * 0.5 * rho) << ac.name << i;
  }
}

TEST(LocalizationDesign, PaperRequirementsEndToEndOnTheF4c) { run("worlds/aircraft/f4c.yaml", false); }
TEST(LocalizationDesign, PaperRequirementsEndToEndOnTheNavion) { run("worlds/aircraft/navion.yaml", true); }

}  // namespace

namespace {

using namespace control::localization;

// The designed controller on the real nonlinear 6-DOF model (RK4, 10 ms,
// control sampled every step): a 2 deg pitch-attitude step from the Navion's
// trim, with the trim deflections as feedforward and constant trim thrust.
// Checks: stable, theta follows (15) (with the paper's filtered law's high-gain
// limit, see localization_law.h) within 15 % of the step over 20 s, bank and
// heading stay within 0.1 deg. Independent truth: the closed-form responses;
// the model is the coefficient model, not the law's.
TEST(LocalizationDesign, NavionClosedLoopWithTheDesignedParametersFollowsAPitchStep) {
  const aero::Aircraft ac = aero::load_aircraft(AEROBULLET_SOURCE_DIR "/worlds/aircraft/navion.yaml");
  aero::SixDofParams p;
  p.mass = ac.mass;
  const aero::CoefficientModel model(ac);
  const aero::RigidBodyConstants kc(p);
  const aero::TrimResult t = aero::trim(ac, model, p, aero::reference_trim_request(ac));
  ASSERT_TRUE(t.converged);
  // The step is a climb at constant thrust: the speed bleeds ~5 % in 20 s, and the
  // trim elevator moves with it. (36) must hold over that region, so the design
  // takes a second condition, the trim at 0.95 V (without it, k_theta = 182 leaves
  // a steady error of ~30 % of the step: (36) at work).
  aero::TrimRequest slow = aero::reference_trim_request(ac);
  slow.V_m_s *= 0.95;
  const aero::TrimResult t2 = aero::trim(ac, model, p, slow);
  ASSERT_TRUE(t2.converged);
  DesignRequirements req;
  req.feedforward_rad = Eigen::Vector3d(t.controls.delta_e_rad, t.controls.delta_a_rad, t.controls.delta_r_rad);
  const ParameterDesign d = design_parameters(req, model, kc, {t.point, t2.point}, ac.limits);
  std::cout << "Navion, conditions V and 0.95 V: k_i = (" << d.k_i.transpose() << "), d = (" << d.d.transpose()
            << ")\n";
  LocalizationLawConfig cfg;
  cfg.SLB1 = d.SLB1;
  cfg.J_B = ac.mass.inertia_B();
  cfg.k = d.k;
  cfg.kbar = d.kbar;
  cfg.limits = ac.limits;
  cfg.thrust_N = t.controls.thrust_N;
  cfg.feedforward_rad = req.feedforward_rad;
  for (FilteredSignals signals : {FilteredSignals::Paper, FilteredSignals::Consistent}) {
    const double dt = 0.01;
    LocalizationController ctl(cfg, Eigen::Vector3d::Constant(d.mu_s), d.d, dt, FilterHold::Linear, signals);
    aero::StateVector x = t.point.state.pack();
    const Eigen::Vector3d e0 = paper_order(aero::euler_from_quaternion(t.point.state.q_NB));
    const double step = 2.0 * M_PI / 180;
    const Eigen::Vector3d sp = e0 + Eigen::Vector3d(step, 0, 0);
    ctl.reset(e0);
    double err = 0, lat = 0;
    for (int n = 0; n < 2000; ++n) {
      const aero::RigidBodyState s = aero::RigidBodyState::unpack(x);
      const aero::AeroInputs in = aero::make_aero_inputs(s, t.controls, p);
      LocalizationController::StepInputs si;
      si.angles_rad = paper_order(aero::euler_from_quaternion(s.q_NB));
      si.setpoints_rad = sp;
      si.u_m_s = in.v_rel_B_m_s.x();
      si.alpha_rad = in.air.alpha_rad;
      si.beta_rad = in.air.beta_rad;
      si.V_m_s = in.air.V_m_s;
      si.rho_kg_m3 = in.rho_kg_m3;
      const aero::Controls u = ctl.step(dt, si).controls;
      x = aero::rk4_step([&](double, const aero::StateVector& y) { return aero::six_dof_derivative(y, u, model, kc); },
                         n * dt, x, dt);
      aero::normalize_quaternion(x);
      const Eigen::Vector3d e = paper_order(aero::euler_from_quaternion(aero::RigidBodyState::unpack(x).q_NB));
      const double tn = (n + 1) * dt;
      double ref;
      if (signals == FilteredSignals::Consistent) {
        ref = desired_step_response(DesiredDynamics{5.0, 0.7}, step, tn)(0);
      } else {
        DesiredDynamics eff{std::sqrt(25.0 + d.mu_s * d.mu_s), 0.0};
        eff.a = (0.7 * 5.0 + d.d(0) * d.mu_s) / eff.tau_s;
        const Eigen::Vector3d y0 = desired_step_response(eff, step, tn);
        ref = y0(0) + 2 * d.d(0) * d.mu_s * y0(1) + d.mu_s * d.mu_s * y0(2);
      }
      err = std::max(err, std::abs(e(0) - e0(0) - ref));
      lat = std::max(lat, std::max(std::abs(e(1) - e0(1)), std::abs(e(2) - e0(2))));
    }
    std::cout << "Navion 2 deg pitch step, " << (signals == FilteredSignals::Paper ? "paper" : "consistent")
              << " law: max |theta - theta_ref| = " << err << " rad, max lateral " << lat << " rad\n";
    EXPECT_LT(err, 0.15 * step);
    EXPECT_LT(lat, 0.1 * M_PI / 180);
  }
}

}  // namespace
