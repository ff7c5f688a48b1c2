#include "aero/derived_quantities.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "aero/atmosphere.h"
#include "aero/rotation.h"

namespace aero {

const std::vector<std::string>& derived_quantity_names() {
  static const std::vector<std::string> names = {
      "alpha_deg", "beta_deg",    "phi_deg",     "theta_deg",   "psi_deg", "gamma_deg",
      "p_deg_s",   "q_deg_s",     "r_deg_s",     "delta_e_deg", "delta_a_deg", "delta_r_deg",
      "V_kt",      "alt_ft",      "mach",        "qbar_Pa",     "rho_kg_m3",   "ground_speed_m_s"};
  return names;
}

std::optional<DerivedQuantity> parse_derived_quantity(const std::string& name) {
  const auto& names = derived_quantity_names();
  for (std::size_t i = 0; i < names.size(); ++i)
    if (names[i] == name) return static_cast<DerivedQuantity>(i);
  return std::nullopt;
}

namespace {

constexpr double kDegPerRad = 180.0 / std::numbers::pi;
constexpr double kMPerSPerKt = 1852.0 / 3600.0;  // the international knot
constexpr double kMPerFt = 0.3048;               // the international foot

// The atmosphere at the sample's altitude, or NaN outside the model's range.
double atmosphere_or_nan(double altitude_m, double AtmosphereState::*field) {
  if (!isa1976_in_range(altitude_m)) return std::nan("");
  return isa1976(altitude_m).*field;
}

}  // namespace

double derived_quantity(DerivedQuantity q, const RigidBodyState& s, const Controls& d, const AirData& air) {
  switch (q) {
    case DerivedQuantity::AlphaDeg: return air.alpha_rad * kDegPerRad;
    case DerivedQuantity::BetaDeg: return air.beta_rad * kDegPerRad;
    case DerivedQuantity::PhiDeg: return euler_from_quaternion(s.q_NB).phi_rad * kDegPerRad;
    case DerivedQuantity::ThetaDeg: return euler_from_quaternion(s.q_NB).theta_rad * kDegPerRad;
    case DerivedQuantity::PsiDeg: return euler_from_quaternion(s.q_NB).psi_rad * kDegPerRad;
    case DerivedQuantity::GammaDeg: {
      const Eigen::Vector3d v_N = s.q_NB.normalized() * s.v_B_m_s;
      const double speed = v_N.norm();
      return speed > 0 ? std::asin(std::clamp(-v_N.z() / speed, -1.0, 1.0)) * kDegPerRad : 0.0;
    }
    case DerivedQuantity::PDegS: return s.w_B_rad_s.x() * kDegPerRad;
    case DerivedQuantity::QDegS: return s.w_B_rad_s.y() * kDegPerRad;
    case DerivedQuantity::RDegS: return s.w_B_rad_s.z() * kDegPerRad;
    case DerivedQuantity::DeltaEDeg: return d.delta_e_rad * kDegPerRad;
    case DerivedQuantity::DeltaADeg: return d.delta_a_rad * kDegPerRad;
    case DerivedQuantity::DeltaRDeg: return d.delta_r_rad * kDegPerRad;
    case DerivedQuantity::VKt: return air.V_m_s / kMPerSPerKt;
    case DerivedQuantity::AltFt: return s.altitude_m() / kMPerFt;
    case DerivedQuantity::Mach: return air.V_m_s / atmosphere_or_nan(s.altitude_m(), &AtmosphereState::a_m_s);
    case DerivedQuantity::QbarPa:
      return 0.5 * atmosphere_or_nan(s.altitude_m(), &AtmosphereState::rho_kg_m3) * air.V_m_s * air.V_m_s;
    case DerivedQuantity::RhoKgM3: return atmosphere_or_nan(s.altitude_m(), &AtmosphereState::rho_kg_m3);
    case DerivedQuantity::GroundSpeedMS: {
      const Eigen::Vector3d v_N = s.q_NB.normalized() * s.v_B_m_s;
      return std::hypot(v_N.x(), v_N.y());
    }
  }
  return std::nan("");  // not reached: every enumerator is handled
}

}  // namespace aero
