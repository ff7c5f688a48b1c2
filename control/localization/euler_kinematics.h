#pragma once
// Euler-angle kinematics in the ordering of the localization paper (seed 001,
// section 3): the output vector is [theta, phi, psi] (pitch, bank, heading),
// the body rates are [p, q, r] (B axes FRD), and
//
//   [theta' phi' psi']^T = T_omega(theta, phi) [p q r]^T          (paper (2), (23))
//
// The paper's (2) is not printed in seed 001 (it cites its model paper [8]);
// T_omega below is derived for OUR 3-2-1 Euler angles (aero/rotation.h,
// R_NB = Rz(psi) Ry(theta) Rx(phi)) from the thesis's (2.22), rows reordered
// to (theta, phi, psi):
//
//                 | 0   cos phi            -sin phi           |   <- theta'
//   T_omega   =   | 1   sin phi tan theta   cos phi tan theta |   <- phi'
//                 | 0   sin phi / cos th    cos phi / cos th  |   <- psi'
//
//   det T_omega = -1 / cos theta (singular at theta = +-90 deg), and the inverse
//   (always finite; the usual p = phi' - psi' sin th, ...)
//
//                 |  0        1   -sin theta           |
//   T_omega^-1 =  |  cos phi  0    sin phi cos theta   |
//                 | -sin phi  0    cos phi cos theta   |
//
// Second derivatives, the first term of the paper's (12):
//   [theta'' phi'' psi'']^T = { theta' dT/dtheta + phi' dT/dphi } w_B + T_omega w_B'.
#include <Eigen/Core>
#include <cmath>

#include "aero/rotation.h"

namespace control::localization {

/// [theta, phi, psi] (the paper's order) from our EulerAngles.
inline Eigen::Vector3d paper_order(const aero::EulerAngles& e) { return {e.theta_rad, e.phi_rad, e.psi_rad}; }

/// T_omega(theta, phi) above, 3x3. Precondition: cos theta != 0 (not checked:
/// entries become inf at theta = +-90 deg).
inline Eigen::Matrix3d euler_rate_matrix(double theta_rad, double phi_rad) {
  const double sp = std::sin(phi_rad), cp = std::cos(phi_rad);
  const double ct = std::cos(theta_rad), tt = std::tan(theta_rad);
  Eigen::Matrix3d T;
  T << 0.0, cp, -sp,
       1.0, sp * tt, cp * tt,
       0.0, sp / ct, cp / ct;
  return T;
}

/// T_omega^-1(theta, phi) above, 3x3, finite for every angle: w_B = T_omega^-1 [theta' phi' psi'] (paper (23)).
inline Eigen::Matrix3d euler_rate_matrix_inverse(double theta_rad, double phi_rad) {
  const double sp = std::sin(phi_rad), cp = std::cos(phi_rad);
  const double st = std::sin(theta_rad), ct = std::cos(theta_rad);
  Eigen::Matrix3d Ti;
  Ti << 0.0, 1.0, -st,
        cp, 0.0, sp * ct,
        -sp, 0.0, cp * ct;
  return Ti;
}

/// d/dt T_omega = theta' dT/dtheta + phi' dT/dphi (the braces of the paper's (12)).
inline Eigen::Matrix3d euler_rate_matrix_derivative(double theta_rad, double phi_rad, double theta_dot_rad_s,
                                                    double phi_dot_rad_s) {
  const double sp = std::sin(phi_rad), cp = std::cos(phi_rad);
  const double st = std::sin(theta_rad), ct = std::cos(theta_rad), tt = st / ct;
  const double sec2 = 1.0 / (ct * ct);
  Eigen::Matrix3d dT_dtheta, dT_dphi;
  dT_dtheta << 0.0, 0.0, 0.0,
               0.0, sp * sec2, cp * sec2,
               0.0, sp * st * sec2, cp * st * sec2;
  dT_dphi << 0.0, -sp, -cp,
             0.0, cp * tt, -sp * tt,
             0.0, cp / ct, -sp / ct;
  return theta_dot_rad_s * dT_dtheta + phi_dot_rad_s * dT_dphi;
}

/// [theta' phi' psi'] from the body rates.
inline Eigen::Vector3d euler_rates_paper(double theta_rad, double phi_rad, const Eigen::Vector3d& w_B_rad_s) {
  return euler_rate_matrix(theta_rad, phi_rad) * w_B_rad_s;
}

/// [theta'' phi'' psi''] from the body rates and their derivative (first term of (12)).
inline Eigen::Vector3d euler_accelerations_paper(double theta_rad, double phi_rad, const Eigen::Vector3d& w_B_rad_s,
                                                 const Eigen::Vector3d& w_dot_B_rad_s2) {
  const Eigen::Matrix3d T = euler_rate_matrix(theta_rad, phi_rad);
  const Eigen::Vector3d e_dot = T * w_B_rad_s;
  return euler_rate_matrix_derivative(theta_rad, phi_rad, e_dot(0), e_dot(1)) * w_B_rad_s + T * w_dot_B_rad_s2;
}

/// Wraps an angle difference into (-pi, pi].
inline double wrap_pi(double a_rad) {
  double r = std::remainder(a_rad, 2.0 * M_PI);
  if (r <= -M_PI) r += 2.0 * M_PI;
  return r;
}

}  // namespace control::localization
