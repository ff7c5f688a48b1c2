// Tests of aero/atmosphere.h against independent truth:
//  - published numbers of U.S. Standard Atmosphere 1976 (NOAA-S/T 76-1562):
//    Table I (properties at geometric altitude Z), Table 4 (layer base values),
//    Table 8 (M/M0), and the text's kinetic temperature at 86 km;
//  - the physics the closed forms must satisfy: ideal-gas law, a^2 = gamma p / rho,
//    hydrostatic equilibrium dp/dZ = -rho g(Z) (finite differences and an
//    independent numerical integration), continuity across layer boundaries;
//  - the documented exceptions.
// Constants are restated here from the standard rather than taken from the
// header, so a wrong constant in the header cannot hide itself.
#include "aero/atmosphere.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

namespace {

// The standard's adopted constants, restated.
constexpr double kG0 = 9.80665;       // m/s^2
constexpr double kR0 = 6356766.0;     // m
constexpr double kRStar = 8314.32;    // J/(kmol K)
constexpr double kM0 = 28.9644;       // kg/kmol
constexpr double kGamma = 1.4;

double gravity_m_s2(double Z_m) {  // eq. 17
  const double f = kR0 / (kR0 + Z_m);
  return kG0 * f * f;
}

/// Tolerance of a table entry printed with `sig` significant digits: one unit
/// in the last printed digit. (Half a unit would be the rounding bound, but
/// Table I was computed in 1976 and a few entries differ from an exact
/// double-precision evaluation by up to one unit, e.g. p(15 km) printed
/// 1.2111E+04 where the closed form gives 12111.8 Pa.)
double printed_tol(double printed, int sig) {
  const int exponent = static_cast<int>(std::floor(std::log10(std::fabs(printed))));
  return std::pow(10.0, exponent - sig + 1);
}

#define EXPECT_PRINTED(computed, printed, sig, what, Z)                               \
  EXPECT_NEAR((computed), (printed), printed_tol((printed), (sig)))                   \
      << what << " at Z = " << (Z) << " m (table prints " << (printed) << " with "    \
      << (sig) << " significant digits)"

struct TableRow {
  double Z_m;
  double T_K;   int T_sig;
  double p_Pa;  int p_sig;
  double rho;   int rho_sig;
  double a_m_s; int a_sig;
};

// U.S. Standard Atmosphere 1976, Table I (SI), at geometric altitude Z, with the
// number of significant digits the table prints. Temperature: T (kinetic).
// 85 km: T is omitted because there the table's value depends on the
// molecular-weight correction and is tested separately at 86 km.
const std::vector<TableRow>& table_I() {
  static const std::vector<TableRow> rows = {
      //  Z [m]    T [K]      p [Pa]         rho [kg/m3]      a [m/s]
      {-5000.0, 320.676, 6, 1.7776e5, 5, 1.9311e0, 5, 358.99, 5},
      {0.0,     288.150, 6, 1.01325e5, 6, 1.2250e0, 5, 340.29, 5},
      {5000.0,  255.676, 6, 5.4048e4, 5, 7.3643e-1, 5, 320.55, 5},
      {10000.0, 223.252, 6, 2.6500e4, 5, 4.1351e-1, 5, 299.53, 5},
      {11000.0, 216.774, 6, 2.2700e4, 5, 3.6480e-1, 5, 295.15, 5},
      {15000.0, 216.650, 6, 1.2111e4, 5, 1.9476e-1, 5, 295.07, 5},
      {20000.0, 216.650, 6, 5.5293e3, 5, 8.8910e-2, 5, 295.07, 5},
      {25000.0, 221.552, 6, 2.5492e3, 5, 4.0084e-2, 5, 298.39, 5},
      {30000.0, 226.509, 6, 1.1970e3, 5, 1.8410e-2, 5, 301.71, 5},
      {40000.0, 250.350, 6, 2.8714e2, 5, 3.9957e-3, 5, 317.19, 5},
      {50000.0, 270.650, 6, 7.9779e1, 5, 1.0269e-3, 5, 329.80, 5},
      {60000.0, 247.021, 6, 2.1958e1, 5, 3.0968e-4, 5, 315.07, 5},
      {70000.0, 219.585, 6, 5.2209e0, 5, 8.2829e-5, 5, 297.06, 5},
      {75000.0, 208.399, 6, 2.3881e0, 5, 3.9921e-5, 5, 289.40, 5},
      {80000.0, 198.639, 6, 1.0524e0, 5, 1.8458e-5, 5, 282.54, 5},
      {85000.0, 0.0,     0, 4.4568e-1, 5, 8.2196e-6, 5, 275.52, 5},
      {86000.0, 186.87,  5, 3.7338e-1, 5, 6.958e-6,  4, 274.10, 5},
  };
  return rows;
}

TEST(Atmosphere, SeaLevelIsTheStandardsDefiningState) {
  // Table I, Z = 0: T = 288.150 K, p = 101325 Pa (defining values, exact),
  // rho = 1.2250 kg/m3, a = 340.29 m/s, mu = 1.7894e-5 Pa s.
  const aero::AtmosphereState s = aero::isa1976(0.0);
  EXPECT_DOUBLE_EQ(s.T_K, 288.15);
  EXPECT_DOUBLE_EQ(s.p_Pa, 101325.0);
  EXPECT_PRINTED(s.rho_kg_m3, 1.2250, 5, "rho", 0.0);
  EXPECT_PRINTED(s.a_m_s, 340.29, 5, "a", 0.0);
  EXPECT_PRINTED(s.mu_Pa_s, 1.7894e-5, 5, "mu", 0.0);
}

TEST(Atmosphere, MatchesPublishedTableI) {
  for (const TableRow& r : table_I()) {
    const aero::AtmosphereState s = aero::isa1976(r.Z_m);
    if (r.T_sig > 0) {
      EXPECT_PRINTED(s.T_K, r.T_K, r.T_sig, "T", r.Z_m);
    }
    EXPECT_PRINTED(s.p_Pa, r.p_Pa, r.p_sig, "p", r.Z_m);
    EXPECT_PRINTED(s.rho_kg_m3, r.rho, r.rho_sig, "rho", r.Z_m);
    EXPECT_PRINTED(s.a_m_s, r.a_m_s, r.a_sig, "a", r.Z_m);
  }
}

TEST(Atmosphere, ViscosityMatchesPublishedTableI) {
  // Table I dynamic viscosity, 5 significant digits.
  struct Row { double Z_m, mu_Pa_s; };
  for (const Row& r : {Row{0.0, 1.7894e-5}, Row{10000.0, 1.4577e-5}, Row{20000.0, 1.4216e-5},
                       Row{30000.0, 1.4753e-5}, Row{50000.0, 1.7037e-5}}) {
    EXPECT_PRINTED(aero::isa1976(r.Z_m).mu_Pa_s, r.mu_Pa_s, 5, "mu", r.Z_m);
  }
  // Kinematic viscosity nu = mu / rho, eq. 52, at sea level: 1.4607e-5 m^2/s (Table I).
  EXPECT_PRINTED(aero::kinematic_viscosity_m2_s(aero::isa1976(0.0)), 1.4607e-5, 5, "nu", 0.0);
}

TEST(Atmosphere, LayerBaseValuesMatchTable4) {
  // Table 4: geopotential base H_b, T_M,b and P_b (7 significant digits).
  struct Row { double H_b_m, T_M_b_K, P_b_Pa; };
  const Row rows[] = {{11000.0, 216.65, 22632.06},  {20000.0, 216.65, 5474.889},
                      {32000.0, 228.65, 868.0187},  {47000.0, 270.65, 110.9063},
                      {51000.0, 270.65, 66.93887},  {71000.0, 214.65, 3.956420},
                      {84852.0, 186.946, 0.3733836}};
  for (const Row& r : rows) {
    const double Z_b = kR0 * r.H_b_m / (kR0 - r.H_b_m);  // inverse of H(Z)
    EXPECT_NEAR(aero::geopotential_altitude_m(Z_b), r.H_b_m, 1e-6);
    const aero::AtmosphereState s = aero::isa1976(std::min(Z_b, 86000.0));
    const double T_M = s.T_K / aero::molecular_weight_ratio(std::min(Z_b, 86000.0));
    EXPECT_NEAR(T_M, r.T_M_b_K, 1e-3) << "T_M,b at H_b = " << r.H_b_m;
    EXPECT_PRINTED(s.p_Pa, r.P_b_Pa, 7, "P_b", Z_b);
  }
}

TEST(Atmosphere, GeopotentialAltitudeMatchesTableI) {
  // Table I lists H [m'] beside Z [m], rounded to whole metres.
  struct Row { double Z_m, H_m; };
  for (const Row& r : {Row{-5000.0, -5004.0}, Row{11000.0, 10981.0}, Row{20000.0, 19937.0},
                       Row{50000.0, 49610.0}, Row{86000.0, 84852.0}}) {
    EXPECT_NEAR(aero::geopotential_altitude_m(r.Z_m), r.H_m, 0.5) << "Z = " << r.Z_m;
  }
  EXPECT_EQ(aero::geopotential_altitude_m(0.0), 0.0);
  // g dZ = g0 dH (eq. 18): dH/dZ = g(Z)/g0, by central difference.
  for (double Z : {-4000.0, 1000.0, 30000.0, 85000.0}) {
    const double d = 1.0;
    const double dHdZ = (aero::geopotential_altitude_m(Z + d) - aero::geopotential_altitude_m(Z - d)) / (2 * d);
    EXPECT_NEAR(dHdZ, gravity_m_s2(Z) / kG0, 1e-9) << "Z = " << Z;
  }
}

TEST(Atmosphere, MolecularWeightRatioIsTable8AndGivesKineticTemperature) {
  // Table 8 nodes (geometric altitude, every 0.5 km from 80 km).
  const double table8[] = {1.000000, 0.999996, 0.999989, 0.999971, 0.999941, 0.999909, 0.999870,
                           0.999829, 0.999786, 0.999741, 0.999694, 0.999641, 0.999579};
  for (int i = 0; i < 13; ++i) {
    const double Z = 80000.0 + 500.0 * i;
    EXPECT_NEAR(aero::molecular_weight_ratio(Z), table8[i], 1e-12) << "Z = " << Z;
  }
  // Linear between nodes; exactly 1 below 80 km.
  EXPECT_NEAR(aero::molecular_weight_ratio(85250.0), 0.5 * (0.999694 + 0.999641), 1e-12);
  EXPECT_EQ(aero::molecular_weight_ratio(79999.0), 1.0);
  EXPECT_EQ(aero::molecular_weight_ratio(-5000.0), 1.0);
  // The standard's text: kinetic temperature at 86 km T_7 = 186.8673 K, while the
  // molecular-scale temperature there is T_M,7 = 186.946 K (Table 4). Returning
  // T_M would fail the first check by 0.079 K.
  const aero::AtmosphereState s86 = aero::isa1976(86000.0);
  EXPECT_NEAR(s86.T_K, 186.8673, 1e-4);
  EXPECT_NEAR(s86.T_K / aero::molecular_weight_ratio(86000.0), 186.946, 1e-3);
  // Viscosity uses the kinetic temperature (eq. 51, restated here).
  const double T = s86.T_K;
  EXPECT_NEAR(s86.mu_Pa_s, 1.458e-6 * std::pow(T, 1.5) / (T + 110.4), 1e-18);
}

TEST(Atmosphere, IdealGasLawAndSpeedOfSoundHoldEverywhere) {
  // p = rho R* T / M (eq. 42 with M = M0 * M/M0) and a^2 = gamma p / rho (eq. 50),
  // on a 100 m grid over the whole range.
  for (double Z = -5000.0; Z <= 86000.0; Z += 100.0) {
    const aero::AtmosphereState s = aero::isa1976(Z);
    const double M = kM0 * aero::molecular_weight_ratio(Z);
    EXPECT_NEAR(s.p_Pa, s.rho_kg_m3 * kRStar / M * s.T_K, 1e-12 * s.p_Pa) << "Z = " << Z;
    EXPECT_NEAR(s.a_m_s * s.a_m_s, kGamma * s.p_Pa / s.rho_kg_m3, 1e-12 * s.a_m_s * s.a_m_s) << "Z = " << Z;
  }
}

TEST(Atmosphere, HydrostaticEquationHoldsByFiniteDifference) {
  // dp/dZ = -rho g(Z), g from eq. 17; central difference, step 0.5 m
  // (truncation ~ (d / scale height)^2 ~ 1e-8), away from layer boundaries.
  const double d = 0.5;
  for (double Z : {-4500.0, -100.0, 3000.0, 10500.0, 15000.0, 25000.0, 40000.0, 49000.0, 60000.0,
                   75000.0, 80250.0, 83000.0, 85500.0}) {
    const double dpdZ = (aero::isa1976(Z + d).p_Pa - aero::isa1976(Z - d).p_Pa) / (2 * d);
    const aero::AtmosphereState s = aero::isa1976(Z);
    const double expected = -s.rho_kg_m3 * gravity_m_s2(Z);
    EXPECT_NEAR(dpdZ, expected, 1e-6 * std::fabs(expected)) << "Z = " << Z;
  }
}

TEST(Atmosphere, PressureEqualsIndependentIntegrationOfHydrostaticEquation) {
  // Integrate d(ln p)/dZ = -g(Z) M0 / (R* T_M(H(Z))) by RK4 (1 m steps) from
  // p(0) = 101325 Pa up to 86 km and down to -5 km, using only Table 4's
  // temperature profile; the closed forms (33a/b), the geopotential conversion
  // and the chain of base pressures must all agree with it.
  auto T_M = [](double Z) {
    const double H = kR0 * Z / (kR0 + Z);
    const double Hb[] = {0, 11000, 20000, 32000, 47000, 51000, 71000};
    const double Lb[] = {-6.5e-3, 0, 1e-3, 2.8e-3, 0, -2.8e-3, -2e-3};
    double T = 288.15;
    int b = 0;
    for (; b < 6 && H > Hb[b + 1]; ++b) T += Lb[b] * (Hb[b + 1] - Hb[b]);
    return T + Lb[b] * (H - Hb[b]);
  };
  auto f = [&](double Z) { return -gravity_m_s2(Z) * kM0 / (kRStar * T_M(Z)); };
  for (double dir : {+1.0, -1.0}) {
    const double h = 1.0 * dir;
    const double Z_end = dir > 0 ? 86000.0 : -5000.0;
    double Z = 0.0, lnp = std::log(101325.0);
    const int steps = static_cast<int>(std::lround(Z_end / h));
    for (int i = 1; i <= steps; ++i) {
      const double k1 = f(Z), k2 = f(Z + h / 2), k3 = k2, k4 = f(Z + h);
      lnp += h / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
      Z = i * h;
      if (i % 1000 == 0) {  // every km
        EXPECT_NEAR(aero::isa1976(Z).p_Pa / std::exp(lnp), 1.0, 1e-8) << "Z = " << Z;
      }
    }
  }
}

TEST(Atmosphere, ContinuousAcrossLayerBoundaries) {
  // At every layer boundary (Table 4 H_b, converted to Z) and at 80 km (start of
  // the M/M0 correction), the states 1 mm below and above agree to what the
  // gradient allows over 2 mm: p and rho to 1e-6 relative, T to 1e-5 K.
  const double H_b[] = {11000.0, 20000.0, 32000.0, 47000.0, 51000.0, 71000.0};
  std::vector<double> Z_b;
  for (double H : H_b) Z_b.push_back(kR0 * H / (kR0 - H));
  Z_b.push_back(80000.0);
  const double d = 1e-3;
  for (double Z : Z_b) {
    const aero::AtmosphereState lo = aero::isa1976(Z - d), hi = aero::isa1976(Z + d);
    EXPECT_NEAR(hi.p_Pa / lo.p_Pa, 1.0, 1e-6) << "Z = " << Z;
    EXPECT_NEAR(hi.rho_kg_m3 / lo.rho_kg_m3, 1.0, 1e-6) << "Z = " << Z;
    EXPECT_NEAR(hi.T_K, lo.T_K, 1e-5) << "Z = " << Z;
    EXPECT_NEAR(hi.a_m_s, lo.a_m_s, 1e-5) << "Z = " << Z;
  }
  // And p, rho decrease strictly over the whole range (checked every 7 m).
  aero::AtmosphereState prev = aero::isa1976(-5000.0);
  for (double Z = -4993.0; Z <= 86000.0; Z += 7.0) {
    const aero::AtmosphereState s = aero::isa1976(Z);
    ASSERT_LT(s.p_Pa, prev.p_Pa) << "Z = " << Z;
    ASSERT_LT(s.rho_kg_m3, prev.rho_kg_m3) << "Z = " << Z;
    prev = s;
  }
}

// Eq. (33a) is evaluated as p_b exp(k log(T_b / T_M)) (20 % off the scalar
// wrench's time against std::pow). Truth: the same layer-0 power through
// std::pow (correctly rounded to < 1 ulp), from the standard's constants
// restated above and the base pressure of Table 4; allowed: 4 eps relative
// (eps = 2^-52; the exp / log route's bound is about k |log(T_b / T_M)|
// (eps/2 + eps/2) + eps/2 for log, the product by k and exp, ~2 eps here).
TEST(Atmosphere, TroposphericPressureAgreesWithStdPowToAFewUlp) {
  const double L = -6.5e-3, T_b = 288.15, p_b = 101325.0, k = kG0 * kM0 / (kRStar * L);  // eq. (33a)
  double worst = 0.0;
  for (double Z = -5000.0; Z < 11000.0; Z += 0.37) {
    const double H = kR0 * Z / (kR0 + Z), T_M = T_b + L * H;
    const double p = p_b * std::pow(T_b / T_M, k);
    worst = std::max(worst, std::abs(aero::isa1976(Z).p_Pa - p) / p);
  }
  EXPECT_LE(worst, 4.0 * std::numeric_limits<double>::epsilon());
  RecordProperty("worst_difference_eps", std::to_string(worst / std::numeric_limits<double>::epsilon()));
}

void expect_out_of_range(double Z, const std::string& altitude_text) {
  try {
    (void)aero::isa1976(Z);
    ADD_FAILURE() << "no exception for Z = " << Z;
  } catch (const std::out_of_range& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("isa1976"), std::string::npos) << msg;
    EXPECT_NE(msg.find("geometric altitude " + altitude_text + " m"), std::string::npos) << msg;
    EXPECT_NE(msg.find("[-5000 m, 86000 m]"), std::string::npos) << msg;
  }
}

TEST(Atmosphere, ThrowsOutsideRangeAndForNaNNamingAltitudeAndRange) {
  expect_out_of_range(86000.5, "86000.5");
  expect_out_of_range(-5001.0, "-5001");
  expect_out_of_range(1.0e6, "1000000");
  expect_out_of_range(std::numeric_limits<double>::quiet_NaN(), "nan");
  expect_out_of_range(std::numeric_limits<double>::infinity(), "inf");
  expect_out_of_range(-std::numeric_limits<double>::infinity(), "-inf");
  EXPECT_THROW((void)aero::isa1976(std::nextafter(86000.0, 1e9)), std::out_of_range);
  EXPECT_THROW((void)aero::isa1976(std::nextafter(-5000.0, -1e9)), std::out_of_range);
  EXPECT_THROW((void)aero::molecular_weight_ratio(std::numeric_limits<double>::quiet_NaN()), std::out_of_range);
  // Both ends are inside.
  EXPECT_NO_THROW((void)aero::isa1976(86000.0));
  EXPECT_NO_THROW((void)aero::isa1976(-5000.0));
  EXPECT_TRUE(aero::isa1976_in_range(0.0));
  EXPECT_FALSE(aero::isa1976_in_range(std::numeric_limits<double>::quiet_NaN()));
  EXPECT_FALSE(aero::isa1976_in_range(86001.0));
}

}  // namespace
