#include "aero/scenario.h"

#include "aero/linearize.h"

#include <stdexcept>
#include <string>

namespace aero {

const char* to_string(EngineKind kind) {
  switch (kind) {
    case EngineKind::Bullet: return "bullet";
    case EngineKind::Native: return "native";
    case EngineKind::Linear: return "linear";
  }
  return "?";
}

EngineKind engine_kind_from(const std::string& name) {
  for (const EngineKind k : {EngineKind::Bullet, EngineKind::Native, EngineKind::Linear})
    if (name == to_string(k)) return k;
  throw std::invalid_argument("unknown engine \"" + name + "\" (expected bullet, native or linear)");
}

const char* to_string(IntegratorKind kind) {
  switch (kind) {
    case IntegratorKind::Rk4: return "rk4";
    case IntegratorKind::DormandPrince: return "dormand_prince";
    case IntegratorKind::AdamsBashforthMoulton: return "abm";
  }
  return "?";
}

const char* to_string(WorldUpAxis axis) { return axis == WorldUpAxis::Y ? "y" : "z"; }

const char* to_string(GroundContact contact) { return contact == GroundContact::Stop ? "stop" : "physical"; }

const char* to_string(TurbulenceModel model) { return model == TurbulenceModel::Dryden ? "dryden" : "none"; }

const char* to_string(TurbulenceIntensity level) {
  switch (level) {
    case TurbulenceIntensity::Light: return "light";
    case TurbulenceIntensity::Moderate: return "moderate";
    case TurbulenceIntensity::Severe: return "severe";
  }
  return "?";
}

const char* to_string(InitialKind kind) { return kind == InitialKind::Trim ? "trim" : "state"; }

double w20_of_intensity_m_s(TurbulenceIntensity level) {
  constexpr double kKt = 1852.0 / 3600.0;
  switch (level) {
    case TurbulenceIntensity::Light: return 15.0 * kKt;
    case TurbulenceIntensity::Moderate: return 30.0 * kKt;
    case TurbulenceIntensity::Severe: return 45.0 * kKt;
  }
  return 0.0;
}

}  // namespace aero

namespace aero {

RigidBodyState perturbed(const RigidBodyState& trimmed, const AircraftInitial::Perturbation& p) {
  Eigen::Matrix<double, 12, 1> x = euler_state_of(trimmed);
  x(6) += p.theta_rad;
  x(7) += p.phi_rad;
  x(8) += p.psi_rad;
  x.segment<3>(3) += p.w_B_rad_s;
  return state_from_euler(x);
}

const std::vector<std::string>& measured_signal_names() {
  static const std::vector<std::string> names = {"u",     "v",    "w",     "p",        "q",        "r",
                                                 "theta", "phi",  "psi",   "north",    "east",     "down",
                                                 "altitude", "airspeed", "alpha", "beta"};
  return names;
}

}  // namespace aero
