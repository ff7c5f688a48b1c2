#include "control/localization/control_moments.h"

#include <cmath>
#include <stdexcept>
#include <string>

#include "aero/rotation.h"
#include "control/localization/euler_kinematics.h"

namespace control::localization {

Eigen::Matrix3d moment_rotation_to_body(MomentAxes axes, double alpha_rad, double beta_rad) {
  switch (axes) {
    case MomentAxes::Body:
      return Eigen::Matrix3d::Identity();
    case MomentAxes::Stability:
      return aero::rotation_body_from_wind(alpha_rad, 0.0);
    case MomentAxes::Wind:
      return aero::rotation_body_from_wind(alpha_rad, beta_rad);
  }
  return Eigen::Matrix3d::Identity();
}

Eigen::Matrix3d control_moment_derivatives(const aero::DimensionalDerivatives& d) {
  using D = aero::DimensionalDerivatives;
  Eigen::Matrix3d M;
  for (int r = 0; r < 3; ++r) {
    M(r, 0) = d.wrt_control(D::L + r, D::DELTA_E);
    M(r, 1) = d.wrt_control(D::L + r, D::DELTA_A);
    M(r, 2) = d.wrt_control(D::L + r, D::DELTA_R);
  }
  return M;
}

Eigen::Matrix3d control_moment_derivatives(const aero::AeroCoefficients& c, const aero::ReferenceGeometry& g,
                                           double qbar_Pa) {
  if (!std::isfinite(qbar_Pa) || qbar_Pa <= 0.0) {
    throw std::invalid_argument("control_moment_derivatives: qbar_Pa must be finite and > 0, got " +
                                std::to_string(qbar_Pa));
  }
  const double k = qbar_Pa * g.S_m2;
  Eigen::Matrix3d M;
  M << 0.0, k * g.b_m * c.Clda, k * g.b_m * c.Cldr,
       k * g.cbar_m * c.Cmde, 0.0, 0.0,
       0.0, k * g.b_m * c.Cnda, k * g.b_m * c.Cndr;
  return M;
}

Eigen::Matrix3d control_moment_derivatives_fd(const aero::AeroModel& model, const aero::AeroInputs& in,
                                              double h_rad) {
  if (!std::isfinite(h_rad) || h_rad <= 0.0) {
    throw std::invalid_argument("control_moment_derivatives_fd: h_rad must be finite and > 0");
  }
  Eigen::Matrix3d M;
  for (int j = 0; j < 3; ++j) {
    aero::AeroInputs plus = in, minus = in;
    double* p[3] = {&plus.controls.delta_e_rad, &plus.controls.delta_a_rad, &plus.controls.delta_r_rad};
    double* m[3] = {&minus.controls.delta_e_rad, &minus.controls.delta_a_rad, &minus.controls.delta_r_rad};
    *p[j] += h_rad;
    *m[j] -= h_rad;
    M.col(j) = (model.evaluate(plus).M_B_N_m - model.evaluate(minus).M_B_N_m) / (2.0 * h_rad);
  }
  return M;
}

Eigen::Matrix3d control_moment_per_dynamic_pressure(const Eigen::Matrix3d& M_delta_B, double rho_kg_m3,
                                                    double V_m_s) {
  if (!std::isfinite(rho_kg_m3) || rho_kg_m3 <= 0.0) {
    throw std::invalid_argument("control_moment_per_dynamic_pressure: rho_kg_m3 must be finite and > 0");
  }
  if (!std::isfinite(V_m_s) || V_m_s <= 0.0) {
    throw std::invalid_argument("control_moment_per_dynamic_pressure: V_m_s must be finite and > 0");
  }
  return M_delta_B / (0.5 * rho_kg_m3 * V_m_s * V_m_s);
}

namespace {

Eigen::Vector3d angle_accelerations(const aero::AeroModel& model, const aero::RigidBodyConstants& k,
                                    const aero::RigidBodyState& x, const aero::Controls& u, double theta,
                                    double phi) {
  const aero::SixDofEvaluation ev = aero::evaluate_six_dof(x, u, model, k);
  return euler_accelerations_paper(theta, phi, x.w_B_rad_s, ev.x_dot.segment<3>(10));
}

}  // namespace

EulerAffineForm euler_affine_form(const aero::AeroModel& model, const aero::RigidBodyConstants& k,
                                  const aero::RigidBodyState& x, double thrust_N, double h_rad) {
  if (!std::isfinite(h_rad) || h_rad <= 0.0) {
    throw std::invalid_argument("euler_affine_form: h_rad must be finite and > 0");
  }
  const aero::EulerAngles e = aero::euler_from_quaternion(x.q_NB);
  if (std::abs(std::cos(e.theta_rad)) < 1e-9) {
    throw std::domain_error("euler_affine_form: theta = +-90 deg, T_omega is singular");
  }
  EulerAffineForm r;
  r.angles_rad = paper_order(e);
  r.rates_rad_s = euler_rates_paper(e.theta_rad, e.phi_rad, x.w_B_rad_s);
  aero::Controls u0;
  u0.thrust_N = thrust_N;
  r.f = angle_accelerations(model, k, x, u0, e.theta_rad, e.phi_rad);
  for (int j = 0; j < 3; ++j) {
    aero::Controls up = u0, um = u0;
    double* p[3] = {&up.delta_e_rad, &up.delta_a_rad, &up.delta_r_rad};
    double* m[3] = {&um.delta_e_rad, &um.delta_a_rad, &um.delta_r_rad};
    *p[j] = h_rad;
    *m[j] = -h_rad;
    r.B.col(j) = (angle_accelerations(model, k, x, up, e.theta_rad, e.phi_rad) -
                  angle_accelerations(model, k, x, um, e.theta_rad, e.phi_rad)) /
                 (2.0 * h_rad);
  }
  const aero::AeroInputs in = aero::make_aero_inputs(x, u0, k.params);
  r.qbar_Pa = 0.5 * in.rho_kg_m3 * in.air.V_m_s * in.air.V_m_s;
  r.u_m_s = in.v_rel_B_m_s.x();
  return r;
}

}  // namespace control::localization
