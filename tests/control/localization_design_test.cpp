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
//  - |F|max of a 10 deg step is step / tau^2 (the t = 0 value of (15)).
#include "control/localization/parameter_design.h"

#include <gtest/gtest.h>

#include <cmath>
#include <iostream>

#include "aero/aircraft_loader.h"
#include "aero/atmosphere.h"
#include "aero/coefficient_model.h"
#include "aero/perturbation_model.h"
#include "aero/trim.h"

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
  const ParameterDesign d = design_parameters(req, *model, aero::RigidBodyConstants(p), {t.point});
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
