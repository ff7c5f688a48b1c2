#include "control/aircraft_chain.h"

#include <cmath>
#include <sstream>
#include <stdexcept>
#include <utility>

#include "aero/air_data.h"

namespace control {

namespace {

constexpr const char* kChannel[4] = {"delta_e", "delta_a", "delta_r", "thrust"};
constexpr double kDeg = 180.0 / M_PI;

// A channel's value in its display unit: deg for surfaces, N for thrust.
std::string shown(int channel, double x) {
  std::ostringstream o;
  o.precision(6);
  if (channel == 3) {
    o << x << " N";
  } else {
    o << x * kDeg << " deg";
  }
  return o.str();
}

std::string deg(double rad) {
  std::ostringstream o;
  o.precision(5);
  o << rad * kDeg << " deg";
  return o.str();
}

std::string num(double x) {
  std::ostringstream o;
  o.precision(6);
  o << x;
  return o.str();
}

}  // namespace

const char* to_string(ValidityAction action) { return action == ValidityAction::Stop ? "stop" : "warn"; }

AircraftChain::AircraftChain(std::shared_ptr<const aero::AeroModel> model, const aero::SixDofParams& params,
                             aero::ActuatorSet actuators, CommandSource command, GustSource gust)
    : model_(std::move(model)),
      k_(params),
      actuators_(std::move(actuators)),
      command_(std::move(command)),
      gust_(std::move(gust)),
      held_(actuators_.position()) {}

void AircraftChain::begin_step(double t_s, double dt_s, const aero::RigidBodyState& s) {
  const aero::Controls command = command_(t_s, s);
  const Eigen::Vector4d c = command.as_vector();
  const aero::Actuator* act[4] = {&actuators_.elevator, &actuators_.aileron, &actuators_.rudder, &actuators_.thrust};
  for (int i = 0; i < 4; ++i) {
    if (!std::isfinite(c(i))) {
      throw std::domain_error("controller output not finite: command " + std::string(kChannel[i]) + " = " +
                              num(c(i)) + " at t = " + num(t_s) + " s");
    }
    const aero::ActuatorParams& p = act[i]->params();
    const bool out = c(i) > p.max || c(i) < p.min;
    if (!out) {
      saturated_s_[static_cast<size_t>(i)] = 0.0;
      continue;
    }
    if (saturated_s_[static_cast<size_t>(i)] == 0.0) saturated_since_s_[static_cast<size_t>(i)] = t_s;
    saturated_s_[static_cast<size_t>(i)] += dt_s;
    // 1e-9 relative: a saturation of exactly max_saturation_s (a whole number of steps) does not trip.
    if (saturated_s_[static_cast<size_t>(i)] > guards_.max_saturation_s * (1.0 + 1e-9)) {
      const bool hi = c(i) > p.max;
      throw std::domain_error("controller output saturated: command " + std::string(kChannel[i]) + " = " +
                              shown(i, c(i)) + " beyond the " + (hi ? "max " : "min ") + shown(i, hi ? p.max : p.min) +
                              " since t = " + num(saturated_since_s_[static_cast<size_t>(i)]) +
                              " s, longer than max_saturation_s = " + num(guards_.max_saturation_s) + " s, at t = " +
                              num(t_s) + " s");
    }
  }
  held_ = actuators_.step(command, dt_s);
  if (gust_) {
    const Eigen::Matrix3d R_NB = s.q_NB.normalized().toRotationMatrix();
    const double V = (s.v_B_m_s - R_NB.transpose() * k_.params.wind_N_m_s).norm();
    k_.params.gust_B_m_s = gust_(dt_s, V, s.altitude_m());
  }
}

std::string AircraftChain::check_guards(double t_s, const aero::RigidBodyState& s) {
  if (!model_->uses_air_data()) return {};
  const Eigen::Vector3d v_rel = s.v_B_m_s - s.q_NB.normalized().toRotationMatrix().transpose() * k_.params.wind_N_m_s -
                                k_.params.gust_B_m_s;
  const double V = v_rel.norm();
  const std::string at = " at t = " + num(t_s) + " s";
  if (V < guards_.min_airspeed_m_s) {
    return "airspeed " + num(V) + " m/s below the floor min_airspeed_m_s = " + num(guards_.min_airspeed_m_s) +
           " m/s" + at;
  }
  if (!(V > 0.0)) return {};
  const aero::AirData a = aero::air_data_from_velocity(v_rel);
  struct Check {
    bool crossed;
    std::string what;
  };
  const Check checks[3] = {
      {a.alpha_rad < guards_.alpha_min_rad,
       "alpha " + deg(a.alpha_rad) + " below the model's validity alpha_min " + deg(guards_.alpha_min_rad)},
      {a.alpha_rad > guards_.alpha_max_rad,
       "alpha " + deg(a.alpha_rad) + " above the model's validity alpha_max " + deg(guards_.alpha_max_rad)},
      {std::abs(a.beta_rad) > guards_.beta_max_rad,
       "beta " + deg(a.beta_rad) + " beyond the model's validity beta_max " + deg(guards_.beta_max_rad)},
  };
  for (size_t i = 0; i < 3; ++i) {
    if (!checks[i].crossed) continue;
    if (guards_.on_validity == ValidityAction::Stop) return checks[i].what + at;
    if (!warned_[i]) {
      warned_[i] = true;
      warnings_.push_back(checks[i].what + at + " (on_validity: warn, the run went on)");
    }
  }
  return {};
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
