#pragma once
// The per-step chain shared by every engine (design.md, "One step, as the data
// flows"): command source -> actuators -> deflections; air mass (steady wind +
// turbulence); aero model -> wrench. The same object runs on Bullet, the native
// integrator and the linear model, so a difference between engines is a
// difference of integration, never of physics.
//
// Timing convention (identical on every engine): at the start of a step
// [t, t + dt], begin_step() samples the command at t, advances the actuators
// to t + dt with it, and holds their new positions as the deflections over the
// step (so an ideal actuator applies a command in the very step it is given:
// no one-step delay); then it samples the gust for the step. evaluate() gives the 6-DOF right-hand side at any state inside
// the step with those held values.
#include <functional>
#include <memory>

#include "aero/actuator.h"
#include "aero/aero_model.h"
#include "aero/aircraft.h"
#include "aero/six_dof.h"
#include "aero/six_dof_wrench.h"

namespace control {

/// Commanded controls (before the actuators) at time t, given the state.
using CommandSource = std::function<aero::Controls(double t_s, const aero::RigidBodyState& state)>;
/// Gust velocity of the air mass in B for a step of dt at airspeed V and altitude h.
using GustSource = std::function<Eigen::Vector3d(double dt_s, double V_m_s, double altitude_m)>;

class AircraftChain {
 public:
  /// params carries the mass properties, gravity and steady wind.
  AircraftChain(std::shared_ptr<const aero::AeroModel> model, const aero::SixDofParams& params,
                aero::ActuatorSet actuators, CommandSource command, GustSource gust = {});

  /// Starts the step [t, t + dt] at state s (see the timing convention).
  void begin_step(double t_s, double dt_s, const aero::RigidBodyState& s);

  /// Deflections and thrust held over the current step.
  const aero::Controls& deflections() const { return held_; }
  /// 6-DOF evaluation at a state inside the current step.
  aero::SixDofEvaluation evaluate(const aero::RigidBodyState& s) const;
  aero::StateVector derivative(const aero::StateVector& x) const;
  /// The wrench of evaluate() alone (F_B_N, M_B_N_m, implicit rate term
  /// included) at a state given with its attitude as R_NB (3x3, orthonormal),
  /// for an engine that integrates the motion itself (the Bullet plugin):
  /// aero::six_dof_wrench with the held controls. Throws as evaluate().
  aero::SixDofWrench wrench(const Eigen::Vector3d& v_B_m_s, const Eigen::Vector3d& w_B_rad_s, double altitude_m,
                            const Eigen::Matrix3d& R_NB) const;

  const aero::RigidBodyConstants& constants() const { return k_; }
  const aero::AeroModel& model() const { return *model_; }
  const Eigen::Vector3d& gust_B_m_s() const { return k_.params.gust_B_m_s; }

 private:
  std::shared_ptr<const aero::AeroModel> model_;
  aero::RigidBodyConstants k_;
  aero::ActuatorSet actuators_;
  CommandSource command_;
  GustSource gust_;
  aero::Controls held_;
};

}  // namespace control
