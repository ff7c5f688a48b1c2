// Tests for aero/derivative_normalization.h.
//
// Independent truths used:
//  * the thesis's example 5.4 (seed 000): the F-4C state matrices it prints,
//    which follow from Cook's dimensionless derivatives through Cook's
//    normalization and the concise-derivative formulas (Cook, Flight Dynamics
//    Principles, ch. 4);
//  * Cook's normalization table, spelled out factor by factor;
//  * central finite differences of an implementation of the coefficient model
//    written here, independently of derivative_normalization.cpp;
//  * Nelson's stability-axis closed forms (Flight Stability and Automatic
//    Control, 2nd ed., Tables 3.x/4.x) and the rotation to body axes.
#include "aero/derivative_normalization.h"

#include <gtest/gtest.h>

#include <cmath>

namespace aero {
namespace {

using D = DimensionalDerivatives;

// ---- thesis example 5.4: F-4C Phantom, Mach 0.6, 10668 m -------------------------------------
constexpr double kRho = 0.3809, kV0 = 178.0, kMass = 17642.0, kG = 9.81, kAlpha = 0.164;
constexpr double kIxx = 33898.0, kIzz = 189496.0, kIxz = 2952.0;  // Iyy = 165669 is not needed here
const ReferenceGeometry kF4cGeometry{49.239, 4.889, 11.787};

CookDerivatives f4c_cook() {
  CookDerivatives d;
  d.X_u = 0.0076; d.X_w = 0.0483; d.X_wdot = 0; d.X_q = 0; d.X_de = 0.0618;
  d.Z_u = -0.7273; d.Z_w = -3.1245; d.Z_wdot = -0.3997; d.Z_q = -1.2109; d.Z_de = -0.3741;
  d.M_u = 0.0340; d.M_w = -0.2169; d.M_wdot = -0.5910; d.M_q = -1.2732; d.M_de = -0.5581;
  d.Y_v = -0.5974; d.Y_p = 0; d.Y_r = 0; d.Y_da = -0.0159; d.Y_dr = 0.1193;
  d.L_v = -0.1048; d.L_p = -0.1164; d.L_r = 0.0455; d.L_da = 0.0454; d.L_dr = 0.0086;
  d.N_v = 0.0987; d.N_p = -0.0045; d.N_r = -0.1132; d.N_da = 0.00084; d.N_dr = -0.0741;
  return d;
}

// Half a unit of the 4th decimal: "reproduces the printed digits".
constexpr double kPrinted = 0.5e-4 + 1e-12;

TEST(CookNormalization, ThesisExample54LongitudinalRows) {
  // GIVEN the thesis's F-4C data  WHEN normalized with Cook's factors
  const D d = dimensional_from_cook(f4c_cook(), kF4cGeometry, kRho, kV0);
  const double m = kMass, Us = kV0 * std::cos(kAlpha);
  const double Zwd = d.wrt_wdot(D::Z);
  ASSERT_DOUBLE_EQ(d.wrt_wdot(D::X), 0.0);
  const double mz = m - Zwd;  // (m - Z_wdot), the w-equation's effective mass
  // THEN the concise derivatives are the thesis's printed A_lon and B_lon entries:
  // x row: x_u = X_u/m, x_w = X_w/m, x_de = X_de/m
  EXPECT_NEAR(d.wrt_state(D::X, D::U) / m, 0.0007, kPrinted);
  EXPECT_NEAR(d.wrt_state(D::X, D::W) / m, 0.0046, kPrinted);
  EXPECT_NEAR(d.wrt_control(D::X, D::DELTA_E) / m, 1.0408, kPrinted);
  // z row: z_u = Z_u/(m - Z_wdot), z_w = Z_w/(m - Z_wdot), z_theta = -m g sin(theta_s)/(m - Z_wdot)
  EXPECT_NEAR(d.wrt_state(D::Z, D::U) / mz, -0.0687, kPrinted);
  EXPECT_NEAR(d.wrt_state(D::Z, D::W) / mz, -0.2953, kPrinted);
  EXPECT_NEAR(-m * kG * std::sin(kAlpha) / mz, -1.6000, kPrinted);
  // z_de = Z_de/(m - Z_wdot): computed -6.29389, printed -6.2940 (1.1 units of the
  // last digit, 1.7e-5 relative; the thesis copies Cook's matrix, which was
  // evidently computed from less rounded derivatives).
  EXPECT_NEAR(d.wrt_control(D::Z, D::DELTA_E) / mz, -6.2940, 1.2e-4);
  // z_q = (Z_q + m U_s)/(m - Z_wdot). With U_s = V0 cos(0.164) = 175.6116 m/s
  // this is 174.86984 (printed 174.8680, 1.1e-5 relative). The thesis's own
  // y_r = -175.6100 shows it used U_s = 175.61 m/s; with that, 174.86823.
  const double Zq = d.wrt_state(D::Z, D::Q);
  EXPECT_NEAR((Zq + m * Us) / mz, 174.8680, 2e-3);
  EXPECT_NEAR((Zq + m * 175.61) / mz, 174.8680, 3e-4);
  // The thesis's q-dot row (m_u 0.0025, m_w -0.0083, m_q -1.7055, m_theta 0.0128,
  // m_de -4.8442) does not follow from M_wdot = -0.5910 with Cook's 1/2 rho S cbar^2
  // (that gives 0.0017, -0.0104, -0.4465, 0.0013, -4.8885); not asserted here.
}

TEST(CookNormalization, ThesisExample54LateralRows) {
  const D d = dimensional_from_cook(f4c_cook(), kF4cGeometry, kRho, kV0);
  const double den = kIxx * kIzz - kIxz * kIxz;
  // p_dot = (Izz L + Ixz N)/(Ixx Izz - Ixz^2), r_dot = (Ixz L + Ixx N)/(...), thesis 3.3.1.
  auto pdot = [&](int col, bool control) {
    const double L = control ? d.wrt_control(D::L, col) : d.wrt_state(D::L, col);
    const double N = control ? d.wrt_control(D::N, col) : d.wrt_state(D::N, col);
    return (kIzz * L + kIxz * N) / den;
  };
  auto rdot = [&](int col, bool control) {
    const double L = control ? d.wrt_control(D::L, col) : d.wrt_state(D::L, col);
    const double N = control ? d.wrt_control(D::N, col) : d.wrt_state(D::N, col);
    return (kIxz * L + kIxx * N) / den;
  };
  // v row
  EXPECT_NEAR(d.wrt_state(D::Y, D::V) / kMass, -0.0565, kPrinted);
  EXPECT_NEAR(d.wrt_control(D::Y, D::DELTA_A) / kMass, -0.2678, kPrinted);
  EXPECT_NEAR(d.wrt_control(D::Y, D::DELTA_R) / kMass, 2.0092, kPrinted);
  // p row: l_p and both control entries reproduce the printed digits.
  EXPECT_NEAR(pdot(D::P, false), -0.7979, kPrinted);
  EXPECT_NEAR(pdot(D::DELTA_A, true), 4.6982, kPrinted);
  EXPECT_NEAR(pdot(D::DELTA_R, true), 0.7703, kPrinted);
  // l_v: computed -0.06002, printed -0.0601 (0.14 %).
  EXPECT_NEAR(pdot(D::V, false), -0.0601, 1e-4);
  // l_r: the data give +0.2996; the thesis prints -0.2996. Its r row
  // (n_r = -0.1339, reproduced below) needs L_r = +0.0455 as tabulated (with
  // L_r = -0.0455, n_r would be -0.1436), so the printed sign is a typo.
  EXPECT_NEAR(pdot(D::R, false), +0.2996, kPrinted);
  // r row
  EXPECT_NEAR(rdot(D::P, false), -0.0179, kPrinted);
  EXPECT_NEAR(rdot(D::R, false), -0.1339, kPrinted);
  EXPECT_NEAR(rdot(D::DELTA_A, true), 0.0887, kPrinted);
  EXPECT_NEAR(rdot(D::DELTA_R, true), -1.3575, kPrinted);
  // n_v: computed 0.00931, printed 0.0092 (1.2 %).
  EXPECT_NEAR(rdot(D::V, false), 0.0092, 1.5e-4);
}

TEST(CookNormalization, EveryFactorOfCooksTables) {
  // GIVEN all dimensionless derivatives = 1 and simple numbers
  CookDerivatives one;
  for (double* p : {&one.X_u, &one.X_w, &one.X_wdot, &one.X_q, &one.X_de, &one.Z_u, &one.Z_w, &one.Z_wdot,
                    &one.Z_q, &one.Z_de, &one.M_u, &one.M_w, &one.M_wdot, &one.M_q, &one.M_de, &one.Y_v,
                    &one.Y_p, &one.Y_r, &one.Y_da, &one.Y_dr, &one.L_v, &one.L_p, &one.L_r, &one.L_da,
                    &one.L_dr, &one.N_v, &one.N_p, &one.N_r, &one.N_da, &one.N_dr}) {
    *p = 1.0;
  }
  const double rho = 1.2, V = 50, S = 10, c = 2, b = 8;
  ThrustModel t;
  t.X_per_N = 0.99;
  t.Z_per_N = -0.1;
  t.M_m = 0.3;
  const D d = dimensional_from_cook(one, {S, c, b}, rho, V, t);
  const double h = 0.5 * rho;  // 1/2 rho
  D e;                         // expected, written from Cook Tables 4.1/4.2/4.4/4.5
  e.wrt_state(D::X, D::U) = h * V * S;
  e.wrt_state(D::X, D::W) = h * V * S;
  e.wrt_state(D::X, D::Q) = h * V * S * c;
  e.wrt_state(D::Z, D::U) = h * V * S;
  e.wrt_state(D::Z, D::W) = h * V * S;
  e.wrt_state(D::Z, D::Q) = h * V * S * c;
  e.wrt_state(D::M, D::U) = h * V * S * c;
  e.wrt_state(D::M, D::W) = h * V * S * c;
  e.wrt_state(D::M, D::Q) = h * V * S * c * c;
  e.wrt_wdot(D::X) = h * S * c;
  e.wrt_wdot(D::Z) = h * S * c;
  e.wrt_wdot(D::M) = h * S * c * c;
  e.wrt_state(D::Y, D::V) = h * V * S;
  e.wrt_state(D::Y, D::P) = h * V * S * b;
  e.wrt_state(D::Y, D::R) = h * V * S * b;
  e.wrt_state(D::L, D::V) = h * V * S * b;
  e.wrt_state(D::N, D::V) = h * V * S * b;
  e.wrt_state(D::L, D::P) = h * V * S * b * b;
  e.wrt_state(D::L, D::R) = h * V * S * b * b;
  e.wrt_state(D::N, D::P) = h * V * S * b * b;
  e.wrt_state(D::N, D::R) = h * V * S * b * b;
  e.wrt_control(D::X, D::DELTA_E) = h * V * V * S;
  e.wrt_control(D::Z, D::DELTA_E) = h * V * V * S;
  e.wrt_control(D::M, D::DELTA_E) = h * V * V * S * c;
  e.wrt_control(D::Y, D::DELTA_A) = h * V * V * S;
  e.wrt_control(D::Y, D::DELTA_R) = h * V * V * S;
  e.wrt_control(D::L, D::DELTA_A) = h * V * V * S * b;
  e.wrt_control(D::L, D::DELTA_R) = h * V * V * S * b;
  e.wrt_control(D::N, D::DELTA_A) = h * V * V * S * b;
  e.wrt_control(D::N, D::DELTA_R) = h * V * V * S * b;
  e.wrt_control(D::X, D::THRUST) = 0.99;
  e.wrt_control(D::Z, D::THRUST) = -0.1;
  e.wrt_control(D::M, D::THRUST) = 0.3;
  // THEN every entry (including the ones Cook does not list, which stay 0) matches
  for (int i = 0; i < 6; ++i) {
    for (int j = 0; j < 6; ++j) EXPECT_DOUBLE_EQ(d.wrt_state(i, j), e.wrt_state(i, j)) << i << "," << j;
    for (int j = 0; j < 4; ++j) EXPECT_DOUBLE_EQ(d.wrt_control(i, j), e.wrt_control(i, j)) << i << "," << j;
    EXPECT_DOUBLE_EQ(d.wrt_wdot(i), e.wrt_wdot(i)) << i;
    EXPECT_DOUBLE_EQ(d.wrt_udot(i), 0.0) << i;
  }
}

TEST(CookNormalization, RejectsNonPositiveConditions) {
  EXPECT_THROW(dimensional_from_cook({}, kF4cGeometry, 0.0, kV0), std::invalid_argument);
  EXPECT_THROW(dimensional_from_cook({}, kF4cGeometry, kRho, -1.0), std::invalid_argument);
  EXPECT_THROW(dimensional_from_cook({}, {0.0, 1.0, 1.0}, kRho, kV0), std::invalid_argument);
  EXPECT_THROW(dimensional_from_cook({}, kF4cGeometry, NAN, kV0), std::invalid_argument);
}

// ---- coefficient form ----------------------------------------------------------------------------

/// The coefficient model, written here from its definition (aircraft.h, derivative_normalization.h),
/// as a function of body velocity, rates, body acceleration (for alpha_dot) and controls.
Eigen::Matrix<double, 6, 1> model_wrench(const AeroCoefficients& k, const ReferenceGeometry& g, double rho,
                                         const ThrustModel& t, const Eigen::Vector3d& v, const Eigen::Vector3d& w,
                                         const Eigen::Vector3d& vdot, const Controls& u) {
  const double V = v.norm();
  const double alpha = std::atan2(v.z(), v.x());
  const double beta = std::asin(v.y() / V);
  const double alpha_dot = (v.x() * vdot.z() - v.z() * vdot.x()) / (v.x() * v.x() + v.z() * v.z());
  const double ph = w.x() * g.b_m / (2 * V), qh = w.y() * g.cbar_m / (2 * V), rh = w.z() * g.b_m / (2 * V);
  const double ah = alpha_dot * g.cbar_m / (2 * V);
  const double CL = k.CL0 + k.CLa * alpha + k.CLq * qh + k.CLadot * ah + k.CLde * u.delta_e_rad;
  const double CD = k.CD0 + k.CDa * alpha + k.CDa2 * alpha * alpha + k.CDde * u.delta_e_rad;
  const double CY = k.CYb * beta + k.CYp * ph + k.CYr * rh + k.CYda * u.delta_a_rad + k.CYdr * u.delta_r_rad;
  const double Cl = k.Clb * beta + k.Clp * ph + k.Clr * rh + k.Clda * u.delta_a_rad + k.Cldr * u.delta_r_rad;
  const double Cm = k.Cm0 + k.Cma * alpha + k.Cmq * qh + k.Cmadot * ah + k.Cmde * u.delta_e_rad;
  const double Cn = k.Cnb * beta + k.Cnp * ph + k.Cnr * rh + k.Cnda * u.delta_a_rad + k.Cndr * u.delta_r_rad;
  // Wind-to-body rotation R_BW = Ry(alpha)^T-ish, written out (thesis 2.16).
  const double ca = std::cos(alpha), sa = std::sin(alpha), cb = std::cos(beta), sb = std::sin(beta);
  Eigen::Matrix3d R_BW;
  R_BW << ca * cb, -ca * sb, -sa, sb, cb, 0, sa * cb, -sa * sb, ca;
  const double qS = 0.5 * rho * V * V * g.S_m2;
  Eigen::Matrix<double, 6, 1> out;
  out.head<3>() = R_BW * Eigen::Vector3d(-CD, CY, -CL) * qS + u.thrust_N * Eigen::Vector3d(t.X_per_N, 0, t.Z_per_N);
  out.tail<3>() = qS * Eigen::Vector3d(g.b_m * Cl, g.cbar_m * Cm, g.b_m * Cn) + Eigen::Vector3d(0, u.thrust_N * t.M_m, 0);
  return out;
}

AeroCoefficients generic_coefficients() {
  AeroCoefficients k;  // every term non-zero, so that every formula is exercised
  k.CL0 = 0.25; k.CLa = 5.1; k.CLq = 4.2; k.CLadot = 1.7; k.CLde = 0.43;
  k.CD0 = 0.03; k.CDa = 0.12; k.CDa2 = 0.9; k.CDde = 0.02;
  k.Cm0 = 0.04; k.Cma = -0.8; k.Cmq = -12.0; k.Cmadot = -5.0; k.Cmde = -1.1;
  k.CYb = -0.6; k.CYp = 0.05; k.CYr = 0.3; k.CYda = 0.01; k.CYdr = 0.17;
  k.Clb = -0.09; k.Clp = -0.45; k.Clr = 0.12; k.Clda = 0.15; k.Cldr = 0.01;
  k.Cnb = 0.08; k.Cnp = -0.04; k.Cnr = -0.15; k.Cnda = -0.006; k.Cndr = -0.07;
  return k;
}

void expect_matches_finite_differences(double alpha_ref, const Controls& u0) {
  const AeroCoefficients k = generic_coefficients();
  const ReferenceGeometry g{16.2, 1.5, 11.0};
  ReferenceCondition ref;
  ref.V_m_s = 60.0;
  ref.alpha_rad = alpha_ref;
  ref.density_kg_m3 = 1.1;
  ThrustModel t;
  t.X_per_N = std::cos(0.05);
  t.Z_per_N = -std::sin(0.05);
  t.M_m = 0.2;
  const D d = dimensional_from_coefficients(k, g, ref, t, u0);

  const Eigen::Vector3d v0(ref.V_m_s * std::cos(alpha_ref), 0, ref.V_m_s * std::sin(alpha_ref));
  auto W = [&](const Eigen::Matrix<double, 6, 1>& x, const Eigen::Vector3d& vdot, const Controls& u) {
    return model_wrench(k, g, ref.density_kg_m3, t, v0 + x.head<3>(), x.tail<3>(), vdot, u);
  };
  const Eigen::Matrix<double, 6, 1> x0 = Eigen::Matrix<double, 6, 1>::Zero();
  const double hs = 1e-4;
  for (int j = 0; j < 6; ++j) {
    Eigen::Matrix<double, 6, 1> xp = x0, xm = x0;
    xp(j) += hs;
    xm(j) -= hs;
    const Eigen::Matrix<double, 6, 1> fd = (W(xp, {0, 0, 0}, u0) - W(xm, {0, 0, 0}, u0)) / (2 * hs);
    for (int i = 0; i < 6; ++i) {
      EXPECT_NEAR(d.wrt_state(i, j), fd(i), 1e-6 * (1 + std::abs(fd(i)))) << "row " << i << " col " << j;
    }
  }
  for (int axis : {0, 2}) {  // u_dot, w_dot
    Eigen::Vector3d ap = Eigen::Vector3d::Zero(), am = Eigen::Vector3d::Zero();
    ap(axis) = hs;
    am(axis) = -hs;
    const Eigen::Matrix<double, 6, 1> fd = (W(x0, ap, u0) - W(x0, am, u0)) / (2 * hs);
    const auto& col = axis == 0 ? d.wrt_udot : d.wrt_wdot;
    for (int i = 0; i < 6; ++i) EXPECT_NEAR(col(i), fd(i), 1e-6 * (1 + std::abs(fd(i)))) << "accel " << axis;
  }
  for (int j = 0; j < 4; ++j) {
    const double hu = j == 3 ? 1.0 : 1e-5;
    Eigen::Vector4d up = u0.as_vector(), um = u0.as_vector();
    up(j) += hu;
    um(j) -= hu;
    const Eigen::Matrix<double, 6, 1> fd =
        (W(x0, {0, 0, 0}, Controls::from_vector(up)) - W(x0, {0, 0, 0}, Controls::from_vector(um))) / (2 * hu);
    for (int i = 0; i < 6; ++i) {
      EXPECT_NEAR(d.wrt_control(i, j), fd(i), 1e-6 * (1 + std::abs(fd(i)))) << "row " << i << " control " << j;
    }
  }
}

TEST(CoefficientNormalization, MatchesFiniteDifferencesAtZeroAlpha) { expect_matches_finite_differences(0.0, {}); }

TEST(CoefficientNormalization, MatchesFiniteDifferencesAtNonZeroAlpha) {
  expect_matches_finite_differences(0.12, {});
  expect_matches_finite_differences(-0.05, {});
}

TEST(CoefficientNormalization, MatchesFiniteDifferencesWithDeflectedReference) {
  // Non-zero reference deflections make C_Y*, C_l*, C_n*, C_m* non-zero: the terms
  // rho V S C_Y* (Y_u), -qV S C_Y* (X_v), rho V S b C_l* (L_u) ... must all be there.
  Controls u0;
  u0.delta_e_rad = -0.05;
  u0.delta_a_rad = 0.03;
  u0.delta_r_rad = -0.02;
  u0.thrust_N = 1500;
  expect_matches_finite_differences(0.08, u0);
}

TEST(CoefficientNormalization, StabilityAxisClosedFormsRotatedToBody) {
  // GIVEN Nelson's stability-axis closed forms, with the coefficients and the
  // drag-polar slope evaluated at alpha_ref
  const AeroCoefficients k = generic_coefficients();
  const ReferenceGeometry g{16.2, 1.5, 11.0};
  ReferenceCondition ref;
  ref.V_m_s = 60.0;
  ref.alpha_rad = 0.15;
  ref.density_kg_m3 = 1.1;
  const double rho = ref.density_kg_m3, V = ref.V_m_s, S = g.S_m2, a = ref.alpha_rad;
  const double CL = k.CL0 + k.CLa * a, CD = k.CD0 + k.CDa * a + k.CDa2 * a * a, CDa = k.CDa + 2 * k.CDa2 * a;
  Eigen::Matrix3d D_S;  // rows X Y Z, cols u v w, stability axes
  D_S << -rho * V * S * CD, 0, 0.5 * rho * V * S * (CL - CDa),
         0, 0.5 * rho * V * S * (k.CYb - CD), 0,
         -rho * V * S * CL, 0, -0.5 * rho * V * S * (k.CLa + CD);
  // WHEN rotated to body axes by alpha_ref (F_B = R_BS F_S, v_S = R_SB v_B)
  Eigen::Matrix3d R_BS;
  R_BS << std::cos(a), 0, -std::sin(a), 0, 1, 0, std::sin(a), 0, std::cos(a);
  const Eigen::Matrix3d D_B = R_BS * D_S * R_BS.transpose();
  // THEN the force-velocity block equals the body-axis derivatives
  const D d = dimensional_from_coefficients(k, g, ref);
  const Eigen::Matrix3d got = d.wrt_state.block<3, 3>(0, 0);
  EXPECT_TRUE(got.isApprox(D_B, 1e-12)) << got << "\n" << D_B;
  // and Z_q rotates as a vector: (X_q, Z_q)_B = R_BS (0, -1/4 rho V S cbar CLq)
  const double Zq_S = -0.25 * rho * V * S * g.cbar_m * k.CLq;
  EXPECT_NEAR(d.wrt_state(D::X, D::Q), -std::sin(a) * Zq_S, 1e-9);
  EXPECT_NEAR(d.wrt_state(D::Z, D::Q), std::cos(a) * Zq_S, 1e-9);
}

TEST(CoefficientNormalization, NelsonClosedFormsAtZeroAlpha) {
  // Navion data (Nelson 2nd ed., Appendix B), SI, alpha_ref = 0 (body = stability axes).
  AeroCoefficients k;
  k.CL0 = 0.41; k.CLa = 4.44; k.CLq = 3.8; k.CLadot = 0; k.CLde = 0.355;
  k.CD0 = 0.05; k.CDa = 0.33;
  k.Cma = -0.683; k.Cmq = -9.96; k.Cmadot = -4.36; k.Cmde = -0.923;
  k.CYb = -0.564; k.Clb = -0.074; k.Cnb = 0.071; k.Clp = -0.410; k.Cnp = -0.0575;
  k.Clr = 0.107; k.Cnr = -0.125; k.Clda = -0.134; k.Cnda = -0.0035; k.CYdr = 0.157;
  k.Cldr = 0.107; k.Cndr = -0.072;
  const ReferenceGeometry g{184 * 0.09290304, 5.7 * 0.3048, 33.4 * 0.3048};
  ReferenceCondition ref;
  ref.V_m_s = 176 * 0.3048;
  ref.density_kg_m3 = 1.225;
  const double rho = ref.density_kg_m3, V = ref.V_m_s, S = g.S_m2, c = g.cbar_m, b = g.b_m;
  const double Q = 0.5 * rho * V * V;
  const D d = dimensional_from_coefficients(k, g, ref);
  const double tol = 1e-9;
  auto near = [&](double got, double want) { EXPECT_NEAR(got, want, tol * (1 + std::abs(want))); };
  near(d.wrt_state(D::X, D::U), -rho * V * S * k.CD0);
  near(d.wrt_state(D::X, D::W), 0.5 * rho * V * S * (k.CL0 - k.CDa));
  near(d.wrt_state(D::Z, D::U), -rho * V * S * k.CL0);
  near(d.wrt_state(D::Z, D::W), -0.5 * rho * V * S * (k.CLa + k.CD0));
  near(d.wrt_state(D::Z, D::Q), -0.25 * rho * V * S * c * k.CLq);
  near(d.wrt_wdot(D::Z), -0.25 * rho * S * c * k.CLadot);
  near(d.wrt_state(D::M, D::U), 0.0);  // C_m* = 0: the reference is a moment trim
  near(d.wrt_state(D::M, D::W), 0.5 * rho * V * S * c * k.Cma);
  near(d.wrt_wdot(D::M), 0.25 * rho * S * c * c * k.Cmadot);
  near(d.wrt_state(D::M, D::Q), 0.25 * rho * V * S * c * c * k.Cmq);
  // Y_v: Nelson's 1/2 rho V S CYb plus -1/2 rho V S C_D* from the drag along x_W.
  near(d.wrt_state(D::Y, D::V), 0.5 * rho * V * S * (k.CYb - k.CD0));
  near(d.wrt_state(D::L, D::V), 0.5 * rho * V * S * b * k.Clb);
  near(d.wrt_state(D::N, D::V), 0.5 * rho * V * S * b * k.Cnb);
  near(d.wrt_state(D::L, D::P), 0.25 * rho * V * S * b * b * k.Clp);
  near(d.wrt_state(D::N, D::P), 0.25 * rho * V * S * b * b * k.Cnp);
  near(d.wrt_state(D::L, D::R), 0.25 * rho * V * S * b * b * k.Clr);
  near(d.wrt_state(D::N, D::R), 0.25 * rho * V * S * b * b * k.Cnr);
  near(d.wrt_control(D::Z, D::DELTA_E), -Q * S * k.CLde);
  near(d.wrt_control(D::X, D::DELTA_E), 0.0);
  near(d.wrt_control(D::M, D::DELTA_E), Q * S * c * k.Cmde);
  near(d.wrt_control(D::Y, D::DELTA_R), Q * S * k.CYdr);
  near(d.wrt_control(D::L, D::DELTA_A), Q * S * b * k.Clda);
  near(d.wrt_control(D::N, D::DELTA_A), Q * S * b * k.Cnda);
  near(d.wrt_control(D::L, D::DELTA_R), Q * S * b * k.Cldr);
  near(d.wrt_control(D::N, D::DELTA_R), Q * S * b * k.Cndr);
  EXPECT_EQ(d.wrt_udot, (Eigen::Matrix<double, 6, 1>::Zero()));  // alpha_ref = 0
}

TEST(CoefficientNormalization, RejectsBadReference) {
  ReferenceCondition ref;
  ref.V_m_s = 50;
  ref.density_kg_m3 = 1.2;
  ref.alpha_rad = 2.0;
  EXPECT_THROW(dimensional_from_coefficients({}, {10, 1, 10}, ref), std::invalid_argument);
  ref.alpha_rad = 0;
  ref.density_kg_m3 = 0;
  EXPECT_THROW(dimensional_from_coefficients({}, {10, 1, 10}, ref), std::invalid_argument);
}

}  // namespace
}  // namespace aero
