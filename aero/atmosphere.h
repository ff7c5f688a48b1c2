#pragma once
// U.S. Standard Atmosphere 1976 (NOAA-S/T 76-1562, NASA-TM-X-74335), from
// -5 km to 86 km geometric altitude: the part of the standard in which air is a
// homogeneously mixed perfect gas in hydrostatic equilibrium. SI units inside.
//
// Altitudes. Z is geometric altitude (what the rest of aero/ calls altitude_m),
// H is geopotential altitude. The two are related through the standard's
// inverse-square gravity, g(Z) = g0 (r0 / (r0 + Z))^2 (eq. 17), whose
// integral g0 dH = g dZ gives (eqs. 18-19)
//     H = r0 Z / (r0 + Z),            r0 = 6 356 766 m, g0 = 9.80665 m/s^2.
//
// Layers (the standard's Table 4, in geopotential altitude):
//     b   H_b [m']   L_M,b [K/m']   T_M,b [K]
//     0        0     -0.0065        288.15
//     1    11000      0.0           216.65
//     2    20000     +0.0010        216.65
//     3    32000     +0.0028        228.65
//     4    47000      0.0           270.65
//     5    51000     -0.0028        270.65
//     6    71000     -0.0020        214.65     (layer 6 ends at H = 84852 m', Z = 86 km)
// T_M,b and the base pressures P_b are not tabulated in the code: they are
// computed once from P_0 = 101325 Pa with the equations below, as the standard
// does (the tests compare them to Table 4's P_b).
//
// Equations (numbers are those of the standard):
//   (23)  molecular-scale temperature   T_M = T_M,b + L_M,b (H - H_b)
//   (33a) L_M,b != 0:  P = P_b [T_M,b / T_M]^(g0 M0 / (R* L_M,b))
//   (33b) L_M,b == 0:  P = P_b exp(-g0 M0 (H - H_b) / (R* T_M,b))
//   (42)  density       rho = P M0 / (R* T_M)
//   kinetic temperature T = T_M (M / M0), with M/M0 from Table 8 (below)
//   (50)  speed of sound a = sqrt(gamma R* T_M / M0)   (= sqrt(gamma R* T / M))
//   (51)  dynamic viscosity (Sutherland)  mu = beta T^(3/2) / (T + S)
//   (52)  kinematic viscosity  nu = mu / rho           (kinematic_viscosity_m2_s)
// with R* = 8314.32 J/(kmol K), M0 = 28.9644 kg/kmol, gamma = 1.4,
// beta = 1.458e-6 kg/(m s K^1/2), S = 110.4 K.
//
// Mean molecular weight above 80 km. Between Z = 80 km and 86 km dissociation
// lowers M below M0 (Table 8: M/M0 = 1 at 80 km, 0.999579 at 86 km, tabulated
// every 0.5 km of geometric altitude; interpolated linearly here). Pressure,
// density and speed of sound depend on T_M only and are unaffected; the
// correction changes only the kinetic temperature T (and mu through it), by at
// most 0.042 % (0.079 K at 86 km). Below 80 km M = M0 and T = T_M.
//
// Cost: no allocation, one pow or exp and one sqrt per call (plus one more
// sqrt for mu); the layer constants are computed once, on first use
// (a thread-safe function-local static).

namespace aero {

/// Atmospheric state at one altitude. All fields SI.
struct AtmosphereState {
  double T_K = 0.0;          ///< kinetic temperature T (= T_M below 80 km)
  double p_Pa = 0.0;         ///< static pressure
  double rho_kg_m3 = 0.0;    ///< density
  double a_m_s = 0.0;        ///< speed of sound
  double mu_Pa_s = 0.0;      ///< dynamic viscosity
};

/// Defining constants of the standard (its adopted constants and Table 4), for callers
/// that need the same numbers (e.g. Mach number from a non-standard temperature).
namespace isa1976_constants {
inline constexpr double g0_m_s2 = 9.80665;                 ///< standard gravity g0 (and g0')
inline constexpr double r0_m = 6356766.0;                  ///< effective Earth radius for H(Z)
inline constexpr double R_star_J_kmol_K = 8314.32;         ///< universal gas constant R*
inline constexpr double M0_kg_kmol = 28.9644;              ///< sea-level mean molecular weight M0
inline constexpr double R_air_J_kg_K = R_star_J_kmol_K / M0_kg_kmol;  ///< R*/M0 = 287.053 J/(kg K)
inline constexpr double gamma_air = 1.4;                   ///< ratio of specific heats
inline constexpr double sutherland_beta = 1.458e-6;        ///< kg / (m s K^1/2)
inline constexpr double sutherland_S_K = 110.4;            ///< Sutherland's constant
inline constexpr double T0_K = 288.15;                     ///< sea-level temperature
inline constexpr double p0_Pa = 101325.0;                  ///< sea-level pressure
inline constexpr double min_altitude_m = -5000.0;          ///< lowest geometric altitude of the tables
inline constexpr double max_altitude_m = 86000.0;          ///< top of the homogeneous (mixed-gas) region
}  // namespace isa1976_constants

/// True when isa1976(geometric_altitude_m) is defined, i.e. the altitude lies in
/// [-5000 m, 86000 m] (false for NaN). Lets callers that must not throw (inside
/// a Bullet step) test before calling.
constexpr bool isa1976_in_range(double geometric_altitude_m) {
  return geometric_altitude_m >= isa1976_constants::min_altitude_m &&
         geometric_altitude_m <= isa1976_constants::max_altitude_m;
}

/// Standard atmosphere at geometric altitude Z (metres above mean sea level),
/// eqs. (23), (33a/b), (42), (50), (51) and Table 8 as stated at the top of this file.
/// Valid range: -5000 m <= Z <= 86000 m (both ends included).
/// Throws std::out_of_range, naming the altitude and the valid range, for an
/// altitude outside it or NaN.
AtmosphereState isa1976(double geometric_altitude_m);

/// Density only: equal (bit for bit) to isa1976(geometric_altitude_m).rho_kg_m3,
/// without the temperature, speed of sound and viscosity (the 6-DOF hot path).
/// Same valid range; throws std::out_of_range like isa1976 (naming this function).
double isa1976_density_kg_m3(double geometric_altitude_m);

/// The lowest layer (b = 0, the troposphere, H < 11000 m') as
/// isa1976_density_kg_m3 evaluates it, for code that evaluates the density of
/// many altitudes at once (aero/six_dof_wrench_batch.h):
///     T_M = T_M_b + L H,   p = p_b (T_M_b / T_M)^k,   rho = p / (R_air T_M).
struct Isa1976BaseLayer {
  double H_top_m;   ///< geopotential top of the layer (base of layer 1), m'
  double L_K_m;     ///< dT_M/dH
  double T_M_b_K;   ///< T_M at H = 0
  double p_b_Pa;    ///< p at H = 0
  double k;         ///< exponent g0 M0 / (R* L)
};
const Isa1976BaseLayer& isa1976_base_layer();

/// Geopotential altitude H [m'] of geometric altitude Z [m], eqs. (18-19):
///     H = r0 Z / (r0 + Z),   r0 = 6356766 m.
/// Precondition: Z > -r0 (pure formula, no range check; H < Z for Z > 0).
constexpr double geopotential_altitude_m(double geometric_altitude_m) {
  constexpr double r0 = isa1976_constants::r0_m;
  return r0 * geometric_altitude_m / (r0 + geometric_altitude_m);
}

/// Ratio M/M0 of mean molecular weight to its sea-level value at geometric
/// altitude Z: 1 below 80 km, the standard's Table 8 interpolated linearly
/// between 80 and 86 km. Same valid range and exception as isa1976.
/// Molecular-scale temperature: T_M = T / (M/M0).
double molecular_weight_ratio(double geometric_altitude_m);

/// Kinematic viscosity nu = mu / rho [m^2/s], eq. (52).
constexpr double kinematic_viscosity_m2_s(const AtmosphereState& s) { return s.mu_Pa_s / s.rho_kg_m3; }

}  // namespace aero
