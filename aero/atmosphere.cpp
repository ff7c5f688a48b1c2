// U.S. Standard Atmosphere 1976 to 86 km; equations and sources in atmosphere.h.
#include "aero/atmosphere.h"

#include <array>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>

namespace aero {
namespace {

namespace c = isa1976_constants;

constexpr int kLayers = 7;

/// Table 4 of the standard: geopotential base altitudes and molecular-scale
/// temperature gradients of layers b = 0..6.
constexpr std::array<double, kLayers> kH_b_m = {0.0, 11000.0, 20000.0, 32000.0, 47000.0, 51000.0, 71000.0};
constexpr std::array<double, kLayers> kL_b_K_m = {-6.5e-3, 0.0, 1.0e-3, 2.8e-3, 0.0, -2.8e-3, -2.0e-3};

/// g0 M0 / R* [K/m']: the hydrostatic constant of eqs. (33a/b).
constexpr double kGMR_K_m = c::g0_m_s2 * c::M0_kg_kmol / c::R_star_J_kmol_K;

/// Table 8: M/M0 at Z = 80.0, 80.5, ..., 86.0 km (geometric).
constexpr double kMRatioZ0_m = 80000.0;
constexpr double kMRatioStep_m = 500.0;
constexpr std::array<double, 13> kMRatio = {1.000000, 0.999996, 0.999989, 0.999971, 0.999941,
                                            0.999909, 0.999870, 0.999829, 0.999786, 0.999741,
                                            0.999694, 0.999641, 0.999579};

struct Layer {
  double H_b_m;      ///< geopotential base altitude
  double L_K_m;      ///< dT_M/dH
  double T_M_b_K;    ///< molecular-scale temperature at the base
  double p_b_Pa;     ///< pressure at the base
  double k;          ///< L != 0: exponent g0 M0 / (R* L); L == 0: g0 M0 / (R* T_M,b) [1/m']
};

/// The base temperatures and pressures, computed from T_0, P_0 by eqs. (23), (33a/b)
/// layer by layer, as the standard derives its Table 4.
struct Layers {
  std::array<Layer, kLayers> layer{};
  Layers() {
    double T = c::T0_K, p = c::p0_Pa;
    for (int b = 0; b < kLayers; ++b) {
      Layer& l = layer[b];
      l.H_b_m = kH_b_m[b];
      l.L_K_m = kL_b_K_m[b];
      l.T_M_b_K = T;
      l.p_b_Pa = p;
      l.k = l.L_K_m != 0.0 ? kGMR_K_m / l.L_K_m : kGMR_K_m / T;
      if (b + 1 < kLayers) {
        const double dH = kH_b_m[b + 1] - l.H_b_m;
        T = l.T_M_b_K + l.L_K_m * dH;
        p = l.L_K_m != 0.0 ? l.p_b_Pa * std::pow(l.T_M_b_K / T, l.k) : l.p_b_Pa * std::exp(-l.k * dH);
      }
    }
  }
};

const Layers& layers() {
  static const Layers table;
  return table;
}

[[noreturn]] void throw_out_of_range(const char* function, double Z_m) {
  char buf[256];
  std::snprintf(buf, sizeof buf,
                "aero::%s: geometric altitude %.9g m is outside the valid range [%.0f m, %.0f m] "
                "of the U.S. Standard Atmosphere 1976 model",
                function, Z_m, c::min_altitude_m, c::max_altitude_m);
  throw std::out_of_range(buf);
}

/// Table 8 interpolated linearly; precondition Z in range.
double m_ratio_unchecked(double Z_m) {
  if (Z_m <= kMRatioZ0_m) return 1.0;
  const double x = (Z_m - kMRatioZ0_m) / kMRatioStep_m;  // in (0, 12]
  const int i = x >= 12.0 ? 11 : static_cast<int>(x);
  const double f = x - i;
  return kMRatio[i] + f * (kMRatio[i + 1] - kMRatio[i]);
}

}  // namespace

double molecular_weight_ratio(double geometric_altitude_m) {
  if (!isa1976_in_range(geometric_altitude_m)) throw_out_of_range("molecular_weight_ratio", geometric_altitude_m);
  return m_ratio_unchecked(geometric_altitude_m);
}

namespace {

/// T_M and p at geopotential altitude H (eqs. 23, 33a/b); shared by isa1976 and
/// isa1976_density_kg_m3 so both give bit-identical values.
inline void molecular_temperature_and_pressure(double H, double& T_M, double& p) {
  // Layer search: b is the last layer whose base is at or below H. Below 0 m'
  // layer 0 extends down (the standard's tables start at -5 km); at Z = 86 km,
  // H = 84852.05 m' rounds just past the top of layer 6, which is kept.
  const Layers& L = layers();
  int b = 0;
  while (b + 1 < kLayers && H >= L.layer[b + 1].H_b_m) ++b;
  const Layer& l = L.layer[b];

  const double dH = H - l.H_b_m;
  T_M = l.T_M_b_K + l.L_K_m * dH;                                                      // (23)
  // (33a)'s power as exp(k log(T_b / T_M)): the roundings of log and of the
  // product by k, scaled by k |log(T_b / T_M)| <= 2.9 (over the five gradient
  // layers), plus exp's own: bound ~4 eps relative to std::pow, measured
  // <= 3.2 eps (2 10^7 random altitudes; layer 0 tested against std::pow);
  // and the 6-DOF scalar wrench 20 % faster (51.7 -> 41.5 ns,
  // tests/bench/aero_bench.cpp BM_SixDofWrenchScalarX8).
  p = l.L_K_m != 0.0 ? l.p_b_Pa * std::exp(l.k * std::log(l.T_M_b_K / T_M))           // (33a)
                     : l.p_b_Pa * std::exp(-l.k * dH);                                  // (33b)
}

}  // namespace

const Isa1976BaseLayer& isa1976_base_layer() {
  static const Isa1976BaseLayer base = [] {
    const Layer& l = layers().layer[0];
    return Isa1976BaseLayer{layers().layer[1].H_b_m, l.L_K_m, l.T_M_b_K, l.p_b_Pa, l.k};
  }();
  return base;
}

AtmosphereState isa1976(double geometric_altitude_m) {
  const double Z = geometric_altitude_m;
  if (!isa1976_in_range(Z)) throw_out_of_range("isa1976", Z);  // also catches NaN
  const double H = geopotential_altitude_m(Z);
  double T_M, p;
  molecular_temperature_and_pressure(H, T_M, p);
  const double T = T_M * m_ratio_unchecked(Z);                                         // Table 8

  AtmosphereState s;
  s.T_K = T;
  s.p_Pa = p;
  s.rho_kg_m3 = p / (c::R_air_J_kg_K * T_M);                                           // (42)
  s.a_m_s = std::sqrt(c::gamma_air * c::R_air_J_kg_K * T_M);                            // (50)
  s.mu_Pa_s = c::sutherland_beta * T * std::sqrt(T) / (T + c::sutherland_S_K);          // (51)
  return s;
}

double isa1976_density_kg_m3(double geometric_altitude_m) {
  const double Z = geometric_altitude_m;
  if (!isa1976_in_range(Z)) throw_out_of_range("isa1976_density_kg_m3", Z);  // also catches NaN
  double T_M, p;
  molecular_temperature_and_pressure(geopotential_altitude_m(Z), T_M, p);
  return p / (c::R_air_J_kg_K * T_M);                                                  // (42)
}

}  // namespace aero
