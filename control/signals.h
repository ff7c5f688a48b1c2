#pragma once
// Measured signals of the aircraft, by name, for controllers (SAS loops, LQR):
// what a sensor would read, computed from the rigid-body state.
//
//   u, v, w [m/s]            v_B, velocity over the ground in body axes
//   p, q, r [rad/s]          w_B, body rates
//   theta, phi, psi [rad]    3-2-1 Euler angles of R_NB (aero/linearize.h euler_state_of)
//   north, east, down [m]    p_N
//   altitude [m]             -down
//   airspeed [m/s]           |v_B - R_NB^T wind_N|      (steady wind only; gusts are not "measured")
//   alpha, beta [rad]        aero/air_data.h of the air-relative velocity
//
// The first twelve are the linearization's state order (aero/linearize.h), so a
// gain designed on the linear model applies to the same numbers in flight.
#include <Eigen/Core>
#include <string>
#include <vector>

#include "aero/six_dof.h"

namespace control {

enum class Signal { U, V, W, P, Q, R, Theta, Phi, Psi, North, East, Down, Altitude, Airspeed, Alpha, Beta };

/// The names above, in the enum's order.
const std::vector<std::string>& signal_names();
/// Throws std::invalid_argument naming the unknown signal and listing the known ones.
Signal parse_signal(const std::string& name);
const char* to_string(Signal s);
const char* si_unit(Signal s);  ///< "m/s", "rad/s", "rad", "m"
/// True for theta, phi, psi, alpha, beta: angles whose differences wrap (see signal_difference).
bool is_angle(Signal s);

/// All signals of one state, read once per controller sample.
struct SignalFrame {
  Eigen::Matrix<double, 12, 1> x;  ///< [u v w p q r theta phi psi north east down]
  double airspeed_m_s = 0.0, alpha_rad = 0.0, beta_rad = 0.0;

  double value(Signal s) const;
};

/// Reads the signals; wind_N_m_s is the steady wind (NED).
SignalFrame read_signals(const aero::RigidBodyState& s, const Eigen::Vector3d& wind_N_m_s);

/// z - z_ref, with psi (and phi) differences wrapped to (-pi, pi] so a heading
/// loop turns the short way round.
double signal_difference(Signal s, double z, double z_ref);

}  // namespace control
