#include "control/signals.h"

#include <cmath>
#include <stdexcept>

#include "aero/air_data.h"
#include "aero/controller_spec.h"
#include "aero/linearize.h"

namespace control {

const std::vector<std::string>& signal_names() { return aero::measured_signal_names(); }

Signal parse_signal(const std::string& name) {
  const auto& names = signal_names();
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (names[i] == name) return static_cast<Signal>(i);
  }
  std::string known;
  for (const auto& n : names) known += (known.empty() ? "" : ", ") + n;
  throw std::invalid_argument("unknown measured signal '" + name + "' (known: " + known + ")");
}

const char* to_string(Signal s) { return signal_names()[static_cast<std::size_t>(s)].c_str(); }

const char* si_unit(Signal s) {
  switch (s) {
    case Signal::U: case Signal::V: case Signal::W: case Signal::Airspeed: return "m/s";
    case Signal::P: case Signal::Q: case Signal::R: return "rad/s";
    case Signal::Theta: case Signal::Phi: case Signal::Psi: case Signal::Alpha: case Signal::Beta: return "rad";
    case Signal::North: case Signal::East: case Signal::Down: case Signal::Altitude: return "m";
  }
  return "";
}

bool is_angle(Signal s) {
  return s == Signal::Theta || s == Signal::Phi || s == Signal::Psi || s == Signal::Alpha || s == Signal::Beta;
}

double SignalFrame::value(Signal s) const {
  const int i = static_cast<int>(s);
  if (i < 12) return x(i);
  switch (s) {
    case Signal::Altitude: return -x(11);
    case Signal::Airspeed: return airspeed_m_s;
    case Signal::Alpha: return alpha_rad;
    case Signal::Beta: return beta_rad;
    default: return 0.0;  // unreachable: the first twelve returned above
  }
}

SignalFrame read_signals(const aero::RigidBodyState& s, const Eigen::Vector3d& wind_N_m_s) {
  SignalFrame f;
  f.x = aero::euler_state_of(s);
  const Eigen::Matrix3d R_NB = s.q_NB.normalized().toRotationMatrix();
  const aero::AirData a = aero::air_data_from_velocity(s.v_B_m_s - R_NB.transpose() * wind_N_m_s);
  f.airspeed_m_s = a.V_m_s;
  f.alpha_rad = a.alpha_rad;
  f.beta_rad = a.beta_rad;
  return f;
}

double signal_difference(Signal s, double z, double z_ref) {
  const double d = z - z_ref;
  if (s != Signal::Psi && s != Signal::Phi) return d;
  // wrap to (-pi, pi]
  return d - 2.0 * M_PI * std::ceil((d - M_PI) / (2.0 * M_PI));
}

}  // namespace control
