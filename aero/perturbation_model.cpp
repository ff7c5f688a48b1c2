#include "aero/perturbation_model.h"

#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>

namespace aero {

PerturbationModel::PerturbationModel(const Aircraft& aircraft, double g_m_s2)
    : d_(aircraft.derivatives),
      thrust_ref_N_(aircraft.thrust.reference_N),
      altitude_ref_m_(aircraft.reference.altitude_m),
      g_m_s2_(g_m_s2) {
  const ReferenceCondition& ref = aircraft.reference;
  const double mg = aircraft.mass.mass_kg * g_m_s2;
  const double theta_s = ref.theta_rad();
  W_s_ << mg * std::sin(theta_s), 0.0, -mg * std::cos(theta_s), 0.0, 0.0, 0.0;
  v_ref_B_ = velocity_from_air_data(ref.V_m_s, ref.alpha_rad, 0.0);
  // s = w_dot + lambda u_dot: the model has one rate variable, so u_dot
  // derivatives (coefficient-derived, alpha_ref != 0) must be parallel to the w_dot ones.
  const double n2 = d_.wrt_wdot.squaredNorm();
  const double lambda = n2 > 0 ? d_.wrt_udot.dot(d_.wrt_wdot) / n2 : 0.0;
  if ((d_.wrt_udot - lambda * d_.wrt_wdot).norm() > 1e-9 * (d_.wrt_udot.norm() + d_.wrt_wdot.norm())) {
    throw std::invalid_argument("aircraft '" + aircraft.name +
                                "': the u_dot derivatives are not proportional to the w_dot derivatives; "
                                "the perturbation model supports one rate variable");
  }
  ds_dvrel_ = Eigen::Vector3d(lambda, 0.0, 1.0);
  // A linear model says nothing about stall; claim +-15 deg around the reference.
  alpha_min_ = ref.alpha_rad - 0.26;
  alpha_max_ = ref.alpha_rad + 0.26;
}

AeroWrench PerturbationModel::evaluate(const AeroInputs& in) const {
  Eigen::Matrix<double, 6, 1> dx;
  dx.head<3>() = in.v_rel_B_m_s - v_ref_B_;
  dx.tail<3>() = in.w_B_rad_s;
  const Controls& c = in.controls;
  const Eigen::Vector4d du(c.delta_e_rad, c.delta_a_rad, c.delta_r_rad, c.thrust_N - thrust_ref_N_);
  const Eigen::Matrix<double, 6, 1> W = W_s_ + d_.wrt_state * dx + d_.wrt_control * du;
  AeroWrench out;
  out.F_B_N = W.head<3>();
  out.M_B_N_m = W.tail<3>();
  out.dF_B_ds = d_.wrt_wdot.head<3>();
  out.dM_B_ds = d_.wrt_wdot.tail<3>();
  out.ds_dvrel = ds_dvrel_;
  return out;
}

std::string PerturbationModel::condition_outside(double altitude_m, double g_m_s2) const {
  std::ostringstream why;
  if (std::abs(altitude_m - altitude_ref_m_) > 0.5) {
    why << "the perturbation model (thesis 3.5) holds at its reference altitude " << altitude_ref_m_
        << " m and has no density in it: at " << altitude_m
        << " m it would fly the reference's air; trim at the reference altitude, or give the aircraft "
           "coefficient-form aerodynamics";
  } else if (!(std::abs(g_m_s2 - g_m_s2_) <= 1e-12 * g_m_s2_)) {
    why << "the perturbation model was built for g = " << g_m_s2_ << " m/s^2, the flight asks g = " << g_m_s2;
  } else if (!(std::abs(g_m_s2 / 9.80665 - 1.0) <= 0.01)) {
    why << "the perturbation model's steady wrench balances the reference weight m g, so at g = " << g_m_s2
        << " m/s^2 its aerodynamic forces would scale with g; its derivatives are the Earth's (9.80665 m/s^2): "
           "give the aircraft coefficient-form aerodynamics for another gravity";
  }
  return why.str();
}

}  // namespace aero
