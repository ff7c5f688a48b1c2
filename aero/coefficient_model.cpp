#include "aero/coefficient_model.h"

#include <cmath>
#include <stdexcept>

#include "aero/atmosphere.h"
#include "aero/rotation.h"

namespace aero {

CoefficientModel::CoefficientModel(const Aircraft& aircraft)
    : g_(aircraft.geometry), t_(aircraft.thrust) {
  if (!aircraft.coefficients) {
    throw std::invalid_argument("aircraft '" + aircraft.name + "' (" + aircraft.source_file +
                                ") gives no aerodynamic coefficients: the coefficient model needs "
                                "aerodynamics.form: coefficients");
  }
  c_ = *aircraft.coefficients;
  const Isa1976BaseLayer& a = isa1976_base_layer();
  kernel_ = {c_.CL0,  c_.CLa,  c_.CLq,  c_.CLadot, c_.CLde, c_.CD0,  c_.CDa,  c_.CDa2, c_.CDde, c_.Cm0,
             c_.Cma,  c_.Cmq,  c_.Cmadot, c_.Cmde, c_.CYb,  c_.CYp,  c_.CYr,  c_.CYda, c_.CYdr, c_.Clb,
             c_.Clp,  c_.Clr,  c_.Clda, c_.Cldr,   c_.Cnb,  c_.Cnp,  c_.Cnr,  c_.Cnda, c_.Cndr, g_.S_m2,
             g_.cbar_m, g_.b_m, t_.X_per_N, t_.Z_per_N, t_.M_m, a.H_top_m, a.L_K_m, a.T_M_b_K, a.p_b_Pa, a.k,
             isa1976_constants::r0_m, isa1976_constants::min_altitude_m, isa1976_constants::R_air_J_kg_K};
}

AeroWrench CoefficientModel::evaluate(const AeroInputs& in) const {
  const double V = in.air.V_m_s, a = in.air.alpha_rad, b = in.air.beta_rad;
  const double qbarS = 0.5 * in.rho_kg_m3 * V * V * g_.S_m2;
  const double half_inv_V = 0.5 / V;
  const double k_lon = g_.cbar_m * half_inv_V, k_lat = g_.b_m * half_inv_V;  // cbar / 2V, b / 2V
  const double ph = in.w_B_rad_s.x() * k_lat, qh = in.w_B_rad_s.y() * k_lon, rh = in.w_B_rad_s.z() * k_lat;
  const Controls& u = in.controls;

  const double CL = c_.CL0 + c_.CLa * a + c_.CLq * qh + c_.CLde * u.delta_e_rad;
  const double CD = c_.CD0 + c_.CDa * a + c_.CDa2 * a * a + c_.CDde * u.delta_e_rad;
  const double CY = c_.CYb * b + c_.CYp * ph + c_.CYr * rh + c_.CYda * u.delta_a_rad + c_.CYdr * u.delta_r_rad;
  const double Cl = c_.Clb * b + c_.Clp * ph + c_.Clr * rh + c_.Clda * u.delta_a_rad + c_.Cldr * u.delta_r_rad;
  const double Cm = c_.Cm0 + c_.Cma * a + c_.Cmq * qh + c_.Cmde * u.delta_e_rad;
  const double Cn = c_.Cnb * b + c_.Cnp * ph + c_.Cnr * rh + c_.Cnda * u.delta_a_rad + c_.Cndr * u.delta_r_rad;

  // R_BW (thesis 2.16) of v_rel_B without trigonometry, as rotation_body_from_wind_of
  // (air_data.h), applied to the wind-axis force without forming the matrix:
  //   R_BW (X, Y, Z) = (ca (cb X - sb Y) - sa Z,  sb X + cb Y,  sa (cb X - sb Y) + ca Z).
  const double ur = in.v_rel_B_m_s.x(), vr = in.v_rel_B_m_s.y(), wr = in.v_rel_B_m_s.z();
  const double uw2 = ur * ur + wr * wr;
  const double uw = std::sqrt(uw2), inv_Vr = 1.0 / std::sqrt(uw2 + vr * vr);
  double ca = 1.0, sa = 0.0;  // alpha = 0 when u = w = 0 (beta = +-90 deg)
  if (uw > 0) {
    const double inv_uw = 1.0 / uw;
    ca = ur * inv_uw;
    sa = wr * inv_uw;
  }
  const double cb = uw * inv_Vr, sb = vr * inv_Vr;
  const double X = -CD * qbarS, Y = CY * qbarS, Z = -CL * qbarS;  // wind-axis force
  const double h = cb * X - sb * Y;

  AeroWrench out;
  out.F_B_N = Eigen::Vector3d(ca * h - sa * Z + u.thrust_N * t_.X_per_N, sb * X + cb * Y,
                              sa * h + ca * Z + u.thrust_N * t_.Z_per_N);
  out.M_B_N_m = Eigen::Vector3d(qbarS * (g_.b_m * Cl), qbarS * (g_.cbar_m * Cm) + u.thrust_N * t_.M_m,
                                qbarS * (g_.b_m * Cn));
  // R_BW (0, 0, -CLadot k_lon qbarS): the third column (-sa, 0, ca) of R_BW
  const double dZ = -c_.CLadot * k_lon * qbarS;
  out.dF_B_ds = Eigen::Vector3d(-sa * dZ, 0.0, ca * dZ);
  out.dM_B_ds = Eigen::Vector3d(0.0, qbarS * g_.cbar_m * c_.Cmadot * k_lon, 0.0);
  // grad alpha (air_data.h alpha_gradient) = (-w, 0, u) / (u^2 + w^2)
  const double inv_uw2 = 1.0 / uw2;
  out.ds_dvrel = Eigen::Vector3d(-wr * inv_uw2, 0.0, ur * inv_uw2);
  return out;
}

}  // namespace aero
