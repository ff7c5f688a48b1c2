#include "aero/derivative_normalization.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace aero {
namespace {

using Dim = DimensionalDerivatives;

void require_positive(double x, const char* what) {
  if (!(std::isfinite(x) && x > 0.0)) {
    throw std::invalid_argument(std::string("derivative normalization: ") + what +
                                " must be finite and > 0 (got " + std::to_string(x) + ")");
  }
}

void check_geometry(const ReferenceGeometry& g, double rho, double V) {
  require_positive(rho, "density rho_kg_m3");
  require_positive(V, "airspeed V_m_s");
  require_positive(g.S_m2, "wing area S_m2");
  require_positive(g.cbar_m, "mean chord cbar_m");
  require_positive(g.b_m, "span b_m");
}

void set_thrust_column(Dim& out, const ThrustModel& t) {
  out.wrt_control(Dim::X, Dim::THRUST) = t.X_per_N;
  out.wrt_control(Dim::Z, Dim::THRUST) = t.Z_per_N;
  out.wrt_control(Dim::M, Dim::THRUST) = t.M_m;
}

}  // namespace

DimensionalDerivatives dimensional_from_cook(const CookDerivatives& d, const ReferenceGeometry& g,
                                             double rho_kg_m3, double V0_m_s, const ThrustModel& thrust) {
  check_geometry(g, rho_kg_m3, V0_m_s);
  const double S = g.S_m2, c = g.cbar_m, b = g.b_m;
  const double qV = 0.5 * rho_kg_m3 * V0_m_s;        // 1/2 rho V0
  const double qbar = 0.5 * rho_kg_m3 * V0_m_s * V0_m_s;
  const double k_vel = qV * S;                        // velocity derivatives, forces
  const double k_acc = 0.5 * rho_kg_m3 * S;           // acceleration derivatives, forces

  Dim out;
  auto& A = out.wrt_state;
  // Longitudinal, Cook Tables 4.1/4.2.
  A(Dim::X, Dim::U) = d.X_u * k_vel;
  A(Dim::X, Dim::W) = d.X_w * k_vel;
  A(Dim::X, Dim::Q) = d.X_q * k_vel * c;
  A(Dim::Z, Dim::U) = d.Z_u * k_vel;
  A(Dim::Z, Dim::W) = d.Z_w * k_vel;
  A(Dim::Z, Dim::Q) = d.Z_q * k_vel * c;
  A(Dim::M, Dim::U) = d.M_u * k_vel * c;
  A(Dim::M, Dim::W) = d.M_w * k_vel * c;
  A(Dim::M, Dim::Q) = d.M_q * k_vel * c * c;
  out.wrt_wdot(Dim::X) = d.X_wdot * k_acc * c;
  out.wrt_wdot(Dim::Z) = d.Z_wdot * k_acc * c;
  out.wrt_wdot(Dim::M) = d.M_wdot * k_acc * c * c;
  // Lateral, Cook Tables 4.4/4.5.
  A(Dim::Y, Dim::V) = d.Y_v * k_vel;
  A(Dim::Y, Dim::P) = d.Y_p * k_vel * b;
  A(Dim::Y, Dim::R) = d.Y_r * k_vel * b;
  A(Dim::L, Dim::V) = d.L_v * k_vel * b;
  A(Dim::L, Dim::P) = d.L_p * k_vel * b * b;
  A(Dim::L, Dim::R) = d.L_r * k_vel * b * b;
  A(Dim::N, Dim::V) = d.N_v * k_vel * b;
  A(Dim::N, Dim::P) = d.N_p * k_vel * b * b;
  A(Dim::N, Dim::R) = d.N_r * k_vel * b * b;
  // Controls.
  auto& B = out.wrt_control;
  B(Dim::X, Dim::DELTA_E) = d.X_de * qbar * S;
  B(Dim::Z, Dim::DELTA_E) = d.Z_de * qbar * S;
  B(Dim::M, Dim::DELTA_E) = d.M_de * qbar * S * c;
  B(Dim::Y, Dim::DELTA_A) = d.Y_da * qbar * S;
  B(Dim::Y, Dim::DELTA_R) = d.Y_dr * qbar * S;
  B(Dim::L, Dim::DELTA_A) = d.L_da * qbar * S * b;
  B(Dim::L, Dim::DELTA_R) = d.L_dr * qbar * S * b;
  B(Dim::N, Dim::DELTA_A) = d.N_da * qbar * S * b;
  B(Dim::N, Dim::DELTA_R) = d.N_dr * qbar * S * b;
  set_thrust_column(out, thrust);
  return out;
}

DimensionalDerivatives dimensional_from_coefficients(const AeroCoefficients& k, const ReferenceGeometry& g,
                                                     const ReferenceCondition& ref, const ThrustModel& thrust,
                                                     const Controls& u0) {
  const double rho = ref.density_kg_m3, V = ref.V_m_s, a = ref.alpha_rad;
  check_geometry(g, rho, V);
  if (!(std::isfinite(a) && std::abs(a) < M_PI / 2)) {
    throw std::invalid_argument("dimensional_from_coefficients: |alpha_ref| must be < pi/2 (got " +
                                std::to_string(a) + ")");
  }
  const double S = g.S_m2, c = g.cbar_m, b = g.b_m;
  const double qbar = 0.5 * rho * V * V;
  const double ca = std::cos(a), sa = std::sin(a);
  const double de = u0.delta_e_rad, da = u0.delta_a_rad, dr = u0.delta_r_rad;

  // Coefficients at the reference (beta = 0, rates 0, alpha_dot = 0) and their slopes.
  const double CL = k.CL0 + k.CLa * a + k.CLde * de;
  const double CD = k.CD0 + k.CDa * a + k.CDa2 * a * a + k.CDde * de;
  const double CDa = k.CDa + 2.0 * k.CDa2 * a;
  const double CY = k.CYda * da + k.CYdr * dr;
  const double Cl = k.Clda * da + k.Cldr * dr;
  const double Cm = k.Cm0 + k.Cma * a + k.Cmde * de;
  const double Cn = k.Cnda * da + k.Cndr * dr;

  // Wind axes in B at beta = 0 (columns of R_BW, rotation.h): x_W = x_S, z_W = z_S.
  const Eigen::Vector3d xW(ca, 0.0, sa), yW(0.0, 1.0, 0.0), zW(-sa, 0.0, ca);
  // Gradients of V, alpha, beta with respect to v_B = (u, v, w) at the reference.
  const Eigen::Vector3d& dV = xW;
  const Eigen::Vector3d dalpha = zW / V;
  const Eigen::Vector3d dbeta = yW / V;

  // Force coefficient vector f (F_B = qbar S f) and its partials; d x_W/d alpha = z_W,
  // d z_W/d alpha = -x_W, d x_W/d beta = y_W, d y_W/d beta = -x_W, d y_W/d alpha = d z_W/d beta = 0.
  const Eigen::Vector3d f = -CD * xW + CY * yW - CL * zW;
  const Eigen::Vector3d f_alpha = (CL - CDa) * xW - (k.CLa + CD) * zW;
  const Eigen::Vector3d f_beta = -CY * xW + (k.CYb - CD) * yW;
  // Moment "coefficient" vector m (M_B = qbar S m), lengths included.
  const Eigen::Vector3d m(b * Cl, c * Cm, b * Cn);
  const Eigen::Vector3d m_alpha(0.0, c * k.Cma, 0.0);
  const Eigen::Vector3d m_beta(b * k.Clb, 0.0, b * k.Cnb);

  Dim out;
  // d(qbar S x)/d v_B = rho V S x dV^T + qbar S (x_alpha dalpha^T + x_beta dbeta^T).
  out.wrt_state.block<3, 3>(Dim::X, Dim::U) =
      rho * V * S * f * dV.transpose() + qbar * S * (f_alpha * dalpha.transpose() + f_beta * dbeta.transpose());
  out.wrt_state.block<3, 3>(Dim::L, Dim::U) =
      rho * V * S * m * dV.transpose() + qbar * S * (m_alpha * dalpha.transpose() + m_beta * dbeta.transpose());

  // Rates: p^ = p b / 2V, q^ = q cbar / 2V, r^ = r b / 2V.
  const double kb = qbar * S * b / (2.0 * V), kc = qbar * S * c / (2.0 * V);
  out.wrt_state.block<3, 1>(Dim::X, Dim::P) = kb * k.CYp * yW;
  out.wrt_state.block<3, 1>(Dim::X, Dim::Q) = kc * (-k.CLq) * zW;
  out.wrt_state.block<3, 1>(Dim::X, Dim::R) = kb * k.CYr * yW;
  out.wrt_state.block<3, 1>(Dim::L, Dim::P) = kb * Eigen::Vector3d(b * k.Clp, 0.0, b * k.Cnp);
  out.wrt_state.block<3, 1>(Dim::L, Dim::Q) = kc * Eigen::Vector3d(0.0, c * k.Cmq, 0.0);
  out.wrt_state.block<3, 1>(Dim::L, Dim::R) = kb * Eigen::Vector3d(b * k.Clr, 0.0, b * k.Cnr);

  // alpha_dot^ = alpha_dot cbar / 2V, alpha_dot = dalpha . v_B_dot = (cos a w_dot - sin a u_dot) / V.
  Eigen::Matrix<double, 6, 1> d_dalphadot;
  d_dalphadot.head<3>() = kc * (-k.CLadot) * zW;
  d_dalphadot.tail<3>() = kc * Eigen::Vector3d(0.0, c * k.Cmadot, 0.0);
  out.wrt_wdot = d_dalphadot * dalpha.z();
  out.wrt_udot = d_dalphadot * dalpha.x();

  // Controls.
  out.wrt_control.block<3, 1>(Dim::X, Dim::DELTA_E) = qbar * S * (-k.CDde * xW - k.CLde * zW);
  out.wrt_control.block<3, 1>(Dim::L, Dim::DELTA_E) = qbar * S * Eigen::Vector3d(0.0, c * k.Cmde, 0.0);
  out.wrt_control.block<3, 1>(Dim::X, Dim::DELTA_A) = qbar * S * k.CYda * yW;
  out.wrt_control.block<3, 1>(Dim::L, Dim::DELTA_A) = qbar * S * b * Eigen::Vector3d(k.Clda, 0.0, k.Cnda);
  out.wrt_control.block<3, 1>(Dim::X, Dim::DELTA_R) = qbar * S * k.CYdr * yW;
  out.wrt_control.block<3, 1>(Dim::L, Dim::DELTA_R) = qbar * S * b * Eigen::Vector3d(k.Cldr, 0.0, k.Cndr);
  set_thrust_column(out, thrust);
  return out;
}

}  // namespace aero
