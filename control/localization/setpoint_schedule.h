#pragma once
// The setpoints x0(t) = [theta0, phi0, psi0] of the localization controller
// (seed 001, section 3: setpoints that may change in time), from a schedule
// of piecewise-constant offsets from the trim angles (aero/localization_spec.h),
// optionally with the heading following a coordinated turn:
//
//   Hold:             x0(t) = x_trim + offset(t)
//   CoordinatedTurn:  psi0(t) = psi_trim + offset_psi(t) + int_0^t g tan(phi_ref(s)) / V ds
//
// offset(t) = the last entry with t_s <= t (0 before the first).
//
// Where psi' = g tan(phi) / V comes from: the steady turn of the thesis (seed
// 000, section 3.2.3, "Ustalene zataceni": theta' = phi' = 0) with a coordinated
// turn (zero side force Y = 0, zero sideslip: v = 0, V = U), level (theta = 0,
// W = 0, P = 0): its side-force equation 0 = -U R + g cos(theta) sin(phi) gives
// R = g sin(phi) / V, its kinematic row 0 = Q cos(phi) - R sin(phi) gives
// Q = R tan(phi), and psi' = Q sin(phi)/cos(theta) + R cos(phi)/cos(theta) =
// R / cos(phi) = g tan(phi) / V. (Its normal-force equation then asks for the
// load factor n = 1/cos(phi); the same relation in Stevens, Lewis & Johnson,
// Aircraft Control and Simulation, 3rd ed., the coordinated-turn constraint.)
// Holding psi0 constant in a bank instead asks the yaw channel for psi' = 0,
// i.e. a steady sideslip that fights the bank (README: 12.7 deg of 30).
//
// phi_ref(t) is the bank the desired dynamics (15) prescribe: trim bank + the
// superposed closed-form step responses of (15) (desired_dynamics.h) to the
// bank offsets of the schedule (not the stepped setpoint itself, which would
// start the turn before the aircraft banks). V is a fixed reference speed (the
// trim airspeed; a speed_hold loop keeps it), g the model's gravity. The
// integral is Simpson's rule on sub-intervals of at most 5 ms between the
// times advance() is called (error O(h^4), below 1e-12 rad for the F-4C).
//
// Tracking a ramp psi0 = r t, (15) leaves the steady lag psi0 - psi = 2 a tau r
// (x'' = 0 = (-2 a tau r + e) / tau^2), also in the high-gain limit of the
// paper's filtered law (localization_law.h: numerator P(s) removes 2 d mu of the
// denominator's 2 a tau + 2 d mu); F_psi = 0 in the turn, so the yaw channel no
// longer fights the bank.
#include <Eigen/Core>
#include <vector>

#include "aero/localization_spec.h"
#include "control/localization/desired_dynamics.h"

namespace control::localization {

struct SetpointScheduleConfig {
  Eigen::Vector3d trim_angles_rad = Eigen::Vector3d::Zero();  ///< [theta, phi, psi]
  std::vector<aero::LocalizationSetpoint> entries;           ///< times >= 0, strictly increasing
  aero::LocalizationHeadingSetpoint heading = aero::LocalizationHeadingSetpoint::Hold;
  DesiredDynamics bank_dynamics;   ///< (15) of phi, for phi_ref (CoordinatedTurn)
  double V_ref_m_s = 0.0;          ///< CoordinatedTurn: > 0
  double g_m_s2 = 9.80665;         ///< CoordinatedTurn: > 0
};

class SetpointSchedule {
 public:
  /// Throws std::invalid_argument: entry times negative, not strictly increasing or not finite, offsets or
  /// trim angles not finite, |phi_ref| that can reach 90 deg (|trim phi| + sum of |bank steps| * 1.2 >= 90 deg:
  /// tan is singular; 1.2 bounds the overshoot of (15) for a >= 0.5), and, for CoordinatedTurn, V_ref or g
  /// not > 0, or invalid bank dynamics.
  explicit SetpointSchedule(SetpointScheduleConfig config);

  /// The stepped part x_trim + offset(t) (no turn).
  Eigen::Vector3d stepped_at(double t_s) const;
  /// phi_ref(t) of (15) from rest at the trim bank (see the header comment).
  double bank_reference_rad(double t_s) const;
  /// g tan(phi_ref(t)) / V, rad/s (0 for Hold).
  double turn_rate_rad_s(double t_s) const;

  /// x0(t): advances the turn integral from the last call (0 at the first) to t.
  /// Throws std::invalid_argument when t is not finite or earlier than the last call.
  Eigen::Vector3d advance(double t_s);
  /// The turn integral at the last advance() (0 for Hold).
  double turn_heading_rad() const { return psi_turn_rad_; }

  const SetpointScheduleConfig& config() const { return c_; }

 private:
  SetpointScheduleConfig c_;
  double t_last_s_ = 0.0;
  double psi_turn_rad_ = 0.0;
};

}  // namespace control::localization
