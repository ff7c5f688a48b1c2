// Tests of control/localization/euler_kinematics.h and control_moments.h:
//  - T_omega against central differences of the 3-2-1 Euler angles
//    (aero::euler_from_quaternion) of a body rotating at a constant body rate,
//    whose attitude is exact: q(t) = q0 (x) exp(w_B t / 2);
//  - the second derivative (the T_omega' w term of (12)) against second differences;
//  - T_omega^-1 T_omega = I;
//  - D_SP: R_BW maps the wind x axis onto the air-velocity direction of aero::velocity_from_air_data;
//  - B1 (M_delta_B) by central differences of the model against the closed forms:
//    the F-4C perturbation model's dimensional derivatives (Cook normalization, thesis ex. 5.4),
//    and the Navion coefficient model's qbar S (b Cl, cbar Cm, b Cn) at a non-reference condition;
//  - euler_affine_form's B (differences of the full 6-DOF) against T_omega J^-1 M_delta_B
//    (they differ only by the implicit w_dot / alpha_dot term, which is bounded here).
#include <gtest/gtest.h>

#include <Eigen/LU>
#include <cmath>

#include "aero/aircraft_loader.h"
#include "aero/air_data.h"
#include "aero/atmosphere.h"
#include "aero/coefficient_model.h"
#include "aero/perturbation_model.h"
#include "aero/rotation.h"
#include "aero/trim.h"
#include "control/localization/control_moments.h"
#include "control/localization/euler_kinematics.h"

#ifndef AEROBULLET_SOURCE_DIR
#define AEROBULLET_SOURCE_DIR "."
#endif

namespace {

using namespace control::localization;

Eigen::Quaterniond rotate(const Eigen::Quaterniond& q0, const Eigen::Vector3d& w_B, double t) {
  const double n = w_B.norm();
  if (n == 0) return q0;
  return q0 * Eigen::Quaterniond(Eigen::AngleAxisd(n * t, w_B / n));
}

Eigen::Vector3d angles_at(const Eigen::Quaterniond& q) { return paper_order(aero::euler_from_quaternion(q)); }

TEST(LocalizationKinematics, EulerRateMatrixMatchesFiniteDifferencesOfARotatingBody) {
  const double h = 1e-5;
  for (const Eigen::Vector3d& e : {Eigen::Vector3d(0.3, -0.7, 1.2), Eigen::Vector3d(-1.1, 2.5, -2.0),
                                  Eigen::Vector3d(1.3, 0.4, 0.1)}) {  // [theta, phi, psi]
    aero::EulerAngles ea;
    ea.theta_rad = e(0);
    ea.phi_rad = e(1);
    ea.psi_rad = e(2);
    const Eigen::Quaterniond q0 = aero::quaternion_from_euler(ea);
    const Eigen::Vector3d w(0.4, -0.25, 0.6);
    const Eigen::Vector3d fd = (angles_at(rotate(q0, w, h)) - angles_at(rotate(q0, w, -h))) / (2 * h);
    EXPECT_LT((euler_rate_matrix(e(0), e(1)) * w - fd).norm(), 1e-8) << e.transpose();
    // second derivative at constant w_B: T_omega' w
    const Eigen::Vector3d fd2 =
        (angles_at(rotate(q0, w, 1e-3)) - 2 * angles_at(q0) + angles_at(rotate(q0, w, -1e-3))) / 1e-6;
    const Eigen::Vector3d acc = euler_accelerations_paper(e(0), e(1), w, Eigen::Vector3d::Zero());
    EXPECT_LT((acc - fd2).norm(), 1e-5 * std::max(1.0, acc.norm())) << e.transpose();
    EXPECT_LT((euler_rate_matrix_inverse(e(0), e(1)) * euler_rate_matrix(e(0), e(1)) - Eigen::Matrix3d::Identity())
                  .norm(),
              1e-13);
    EXPECT_NEAR(euler_rate_matrix(e(0), e(1)).determinant(), -1.0 / std::cos(e(0)), 1e-12);
  }
}

TEST(LocalizationKinematics, WindAxesRotationMapsXOntoTheAirVelocity) {
  const double a = 0.21, b = -0.13;
  const Eigen::Matrix3d D = moment_rotation_to_body(MomentAxes::Wind, a, b);
  const Eigen::Vector3d v = aero::velocity_from_air_data(1.0, a, b);
  EXPECT_LT((D.col(0) - v).norm(), 1e-15);
  EXPECT_LT((D.transpose() * D - Eigen::Matrix3d::Identity()).norm(), 1e-15);
  EXPECT_LT((moment_rotation_to_body(MomentAxes::Stability, a, b).col(0) - aero::velocity_from_air_data(1.0, a, 0)).norm(),
            1e-15);
  EXPECT_EQ(moment_rotation_to_body(MomentAxes::Body, a, b), Eigen::Matrix3d::Identity());
}

struct Trimmed {
  aero::Aircraft ac;
  aero::SixDofParams p;
  aero::TrimResult t;
};

Trimmed trimmed(const aero::Aircraft& ac, const aero::AeroModel& model) {
  Trimmed r{ac, {}, {}};
  r.p.mass = ac.mass;
  r.t = aero::trim(ac, model, r.p, aero::reference_trim_request(ac));
  EXPECT_TRUE(r.t.converged) << r.t.message;
  return r;
}

TEST(LocalizationMoments, F4cFiniteDifferencesEqualTheDimensionalDerivatives) {
  const aero::Aircraft ac = aero::load_aircraft(AEROBULLET_SOURCE_DIR "/worlds/aircraft/f4c.yaml");
  const aero::PerturbationModel model(ac, 9.80665);
  const Trimmed tr = trimmed(ac, model);
  const aero::AeroInputs in = aero::make_aero_inputs(tr.t.point.state, tr.t.controls, tr.p);
  const Eigen::Matrix3d fd = control_moment_derivatives_fd(model, in);
  const Eigen::Matrix3d exact = control_moment_derivatives(ac.derivatives);
  EXPECT_LT((fd - exact).norm(), 1e-9 * exact.norm());
  // Cook's normalization by hand: M_de = M_de' 1/2 rho V^2 S cbar (thesis ex. 5.4: M_de' = -0.5581)
  EXPECT_NEAR(exact(1, 0), -0.5581 * 0.5 * 0.3809 * 178 * 178 * 49.239 * 4.889, 1e-6 * std::abs(exact(1, 0)));
  EXPECT_NEAR(exact(0, 1), 0.0454 * 0.5 * 0.3809 * 178 * 178 * 49.239 * 11.787, 1e-6 * std::abs(exact(0, 1)));
}

TEST(LocalizationMoments, NavionFiniteDifferencesEqualTheCoefficientFormAwayFromTheReference) {
  const aero::Aircraft ac = aero::load_aircraft(AEROBULLET_SOURCE_DIR "/worlds/aircraft/navion.yaml");
  const aero::CoefficientModel model(ac);
  aero::AeroInputs in;
  in.v_rel_B_m_s = aero::velocity_from_air_data(62.0, 0.08, 0.03);
  in.air = aero::air_data_from_velocity(in.v_rel_B_m_s);
  in.w_B_rad_s = Eigen::Vector3d(0.05, -0.02, 0.03);
  in.altitude_m = 3000;
  in.rho_kg_m3 = aero::isa1976(3000).rho_kg_m3;
  in.controls.delta_e_rad = -0.05;
  const double qbar = 0.5 * in.rho_kg_m3 * 62.0 * 62.0;
  const Eigen::Matrix3d exact = control_moment_derivatives(*ac.coefficients, ac.geometry, qbar);
  EXPECT_LT((control_moment_derivatives_fd(model, in) - exact).norm(), 1e-9 * exact.norm());
  // S L B1 = M_delta / qbar is independent of the condition for this model
  const Eigen::Matrix3d slb1 = control_moment_per_dynamic_pressure(exact, in.rho_kg_m3, 62.0);
  EXPECT_NEAR(slb1(1, 0), ac.geometry.S_m2 * ac.geometry.cbar_m * ac.coefficients->Cmde, 1e-12);
}

void check_affine_B(const aero::Aircraft& ac, const aero::AeroModel& model, double tol) {
  const Trimmed tr = trimmed(ac, model);
  aero::RigidBodyState s = tr.t.point.state;
  aero::EulerAngles e = aero::euler_from_quaternion(s.q_NB);
  e.phi_rad = 0.4;  // banked and rolling: T_omega is not trivial
  s.q_NB = aero::quaternion_from_euler(e);
  s.w_B_rad_s = Eigen::Vector3d(0.1, 0.05, -0.04);
  const aero::RigidBodyConstants k(tr.p);
  const EulerAffineForm af = euler_affine_form(model, k, s, tr.t.controls.thrust_N);
  const aero::AeroInputs in = aero::make_aero_inputs(s, tr.t.controls, tr.p);
  const Eigen::Matrix3d expected =
      euler_rate_matrix(e.theta_rad, e.phi_rad) * k.I_B_inv * control_moment_derivatives_fd(model, in);
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) {
      EXPECT_NEAR(af.B(i, j), expected(i, j), tol * expected.cwiseAbs().maxCoeff()) << ac.name << " " << i << j;
    }
  }
  // the law's matching K0 = (S L B1)^-1 J T^-1 gives u^-2 B K0 ~ 1/2 rho (V/u)^2 I, (39) with (16)
  const Eigen::Matrix3d slb1 = control_moment_per_dynamic_pressure(control_moment_derivatives_fd(model, in),
                                                                   in.rho_kg_m3, in.air.V_m_s);
  const Eigen::Matrix3d K0 = slb1.inverse() * k.I_B * euler_rate_matrix_inverse(e.theta_rad, e.phi_rad);
  const Eigen::Matrix3d Kt = af.B * K0 / (af.u_m_s * af.u_m_s);
  const double half_rho_V2_u2 = 0.5 * in.rho_kg_m3 * std::pow(in.air.V_m_s / af.u_m_s, 2);
  EXPECT_LT((Kt - half_rho_V2_u2 * Eigen::Matrix3d::Identity()).norm(), tol * half_rho_V2_u2 * 3) << ac.name;
}

// The implicit term: F-4C M_wdot Z_de / m ~ 0.1 % of M_de; Navion Cmadot CLde cbar / (2 V m) terms ~ 0.5 %.
TEST(LocalizationMoments, AffineFormBEqualsTOmegaJInverseB1UpToTheImplicitTerm) {
  const aero::Aircraft f4c = aero::load_aircraft(AEROBULLET_SOURCE_DIR "/worlds/aircraft/f4c.yaml");
  check_affine_B(f4c, aero::PerturbationModel(f4c, 9.80665), 0.005);
  const aero::Aircraft navion = aero::load_aircraft(AEROBULLET_SOURCE_DIR "/worlds/aircraft/navion.yaml");
  check_affine_B(navion, aero::CoefficientModel(navion), 0.01);
}

}  // namespace
