#pragma once
// Quantities derived from a logged sample (state, held deflections, air data),
// for the scenario's extra log columns (`output: columns: [...]`,
// aero/scenario_loader.h). Each is a closed-form function of the sample:
//   *_deg, *_deg_s        the CSV's radian column times 180 / pi
//   gamma_deg             flight-path angle over the ground, asin(-v_D / |v_N|),
//                         v_N = R_NB v_B (inertial, not air-relative)
//   V_kt, alt_ft          airspeed / 0.514444 (1 kt = 1852 m / 3600 s),
//                         altitude / 0.3048
//   mach, qbar_Pa,        V / a(h), rho(h) V^2 / 2, rho(h) of the US Standard
//   rho_kg_m3             Atmosphere 1976 (aero/atmosphere.h); NaN outside its
//                         range (-5 km .. 86 km), e.g. for a falling rigid body
//   ground_speed_m_s      |(v_N, v_E)|
#include <optional>
#include <string>
#include <vector>

#include "aero/air_data.h"
#include "aero/controls.h"
#include "aero/six_dof.h"

namespace aero {

enum class DerivedQuantity {
  AlphaDeg, BetaDeg, PhiDeg, ThetaDeg, PsiDeg, GammaDeg,
  PDegS, QDegS, RDegS,
  DeltaEDeg, DeltaADeg, DeltaRDeg,
  VKt, AltFt, Mach, QbarPa, RhoKgM3, GroundSpeedMS,
};

/// The column names, in the order of DerivedQuantity (e.g. "alpha_deg", "mach").
const std::vector<std::string>& derived_quantity_names();
/// The quantity of a column name; nullopt for an unknown name.
std::optional<DerivedQuantity> parse_derived_quantity(const std::string& name);

/// The quantity at a sample: the state, the deflections held over its step and
/// the air data of its air-relative velocity.
double derived_quantity(DerivedQuantity q, const RigidBodyState& state, const Controls& deflections,
                        const AirData& air);

}  // namespace aero
