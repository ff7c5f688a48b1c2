#include "control/aircraft_chain.h"

#include <utility>

namespace control {

AircraftChain::AircraftChain(std::shared_ptr<const aero::AeroModel> model, const aero::SixDofParams& params,
                             aero::ActuatorSet actuators, CommandSource command, GustSource gust)
    : model_(std::move(model)),
      k_(params),
      actuators_(std::move(actuators)),
      command_(std::move(command)),
      gust_(std::move(gust)),
      held_(actuators_.position()) {}

void AircraftChain::begin_step(double t_s, double dt_s, const aero::RigidBodyState& s) {
  held_ = actuators_.step(command_(t_s, s), dt_s);
  if (gust_) {
    const Eigen::Matrix3d R_NB = s.q_NB.normalized().toRotationMatrix();
    const double V = (s.v_B_m_s - R_NB.transpose() * k_.params.wind_N_m_s).norm();
    k_.params.gust_B_m_s = gust_(dt_s, V, s.altitude_m());
  }
}

aero::SixDofEvaluation AircraftChain::evaluate(const aero::RigidBodyState& s) const {
  return aero::evaluate_six_dof(s, held_, *model_, k_);
}

aero::StateVector AircraftChain::derivative(const aero::StateVector& x) const {
  return aero::six_dof_derivative(x, held_, *model_, k_);
}

aero::SixDofWrench AircraftChain::wrench(const Eigen::Vector3d& v_B_m_s, const Eigen::Vector3d& w_B_rad_s,
                                         double altitude_m, const Eigen::Matrix3d& R_NB) const {
  return aero::six_dof_wrench(v_B_m_s, w_B_rad_s, altitude_m, R_NB, held_, *model_, k_);
}

}  // namespace control
