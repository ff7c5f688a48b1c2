// Tests for control/flying_qualities.h.
// Independent truth: the limits of MIL-F-8785C (5 Nov 1980), transcribed here
// a second time from the standard's paragraphs and tables (3.2.1.2 phugoid,
// table IV short-period damping, table VI Dutch roll, table VII roll mode,
// table VIII spiral); every cell is probed with a hand-built mode exactly at
// (or, for quantities the code derives from the eigenvalue, 1e-9 relative
// inside) the limit and just beyond it.  Real cases: the F-4C
// (worlds/aircraft/f4c.yaml, thesis example 5.4, class IV) and the Navion
// (worlds/aircraft/navion.yaml, Nelson, class I), trimmed and linearized,
// whose mode values are read against the tables by hand in the comments.
#include "control/flying_qualities.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>

#ifndef AEROBULLET_SOURCE_DIR
#define AEROBULLET_SOURCE_DIR "."
#endif

#include "aero/aero_model_factory.h"
#include "aero/aircraft_loader.h"
#include "aero/linearize.h"
#include "aero/trim.h"

namespace {

using control::AircraftClass;
using control::FlightPhase;
using control::FlyingQualitiesOptions;

constexpr double kInf = std::numeric_limits<double>::infinity();
double below(double x) { return std::nextafter(x, -kInf); }
double above(double x) { return std::nextafter(x, kInf); }

// A conjugate pair with the given wn and zeta (|zeta| < 1), as modes.h stores it.  For
// zeta >= 1 (an equivalent second-order system: table IV's maxima) the eigenvalue is the
// real part -zeta wn; modal_analysis() itself never labels such a mode.
aero::Mode pair(const std::string& name, double wn, double zeta) {
  aero::Mode m;
  m.name = name;
  m.oscillatory = true;
  m.wn_rad_s = wn;
  m.zeta = zeta;
  m.eigenvalue = {-zeta * wn, std::abs(zeta) < 1.0 ? wn * std::sqrt(1.0 - zeta * zeta) : 0.0};
  return m;
}

// A real root lambda, as modes.h stores it (zeta = +-1, wn = |lambda|).
aero::Mode real_root(const std::string& name, double lambda) {
  aero::Mode m;
  m.name = name;
  m.eigenvalue = {lambda, 0.0};
  m.wn_rad_s = std::abs(lambda);
  m.zeta = lambda < 0 ? 1.0 : (lambda > 0 ? -1.0 : 0.0);
  if (lambda < 0) m.t_half_s = std::numbers::ln2 / -lambda;
  if (lambda > 0) m.t_double_s = std::numbers::ln2 / lambda;
  return m;
}

int level_of(const aero::Mode& m, AircraftClass c, FlightPhase p, const FlyingQualitiesOptions& o = {}) {
  const control::ModeQualities q = control::assess_mode(m, c, p, o);
  if (!q.level) throw std::runtime_error("no level for " + m.name);
  return *q.level;
}

const AircraftClass kClasses[] = {AircraftClass::I, AircraftClass::II, AircraftClass::III, AircraftClass::IV};
const FlightPhase kPhases[] = {FlightPhase::A, FlightPhase::B, FlightPhase::C};

TEST(FlyingQualitiesParse, ClassesAndCategories) {
  EXPECT_EQ(control::parse_aircraft_class("I"), AircraftClass::I);
  EXPECT_EQ(control::parse_aircraft_class("II"), AircraftClass::II);
  EXPECT_EQ(control::parse_aircraft_class("III"), AircraftClass::III);
  EXPECT_EQ(control::parse_aircraft_class("IV"), AircraftClass::IV);
  EXPECT_EQ(control::parse_flight_phase("A"), FlightPhase::A);
  EXPECT_EQ(control::parse_flight_phase("B"), FlightPhase::B);
  EXPECT_EQ(control::parse_flight_phase("C"), FlightPhase::C);
  for (AircraftClass c : kClasses) EXPECT_EQ(control::parse_aircraft_class(control::to_string(c)), c);
  for (FlightPhase p : kPhases) EXPECT_EQ(control::parse_flight_phase(control::to_string(p)), p);
  try {
    control::parse_aircraft_class("V");
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("'V'"), std::string::npos) << e.what();
  }
  try {
    control::parse_flight_phase("D");
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("'D'"), std::string::npos) << e.what();
  }
  EXPECT_THROW(control::parse_aircraft_class("4"), std::invalid_argument);
  EXPECT_THROW(control::parse_flight_phase("a"), std::invalid_argument);
}

// 3.2.1.2: Level 1 zeta_p >= 0.04, Level 2 zeta_p >= 0, Level 3 T2 >= 55 s; any class, any category.
TEST(FlyingQualitiesPhugoid, LimitsOf3212) {
  for (AircraftClass c : kClasses) {
    for (FlightPhase p : kPhases) {
      EXPECT_EQ(level_of(pair("phugoid", 0.1, 0.04), c, p), 1);
      EXPECT_EQ(level_of(pair("phugoid", 0.1, below(0.04)), c, p), 2);
      EXPECT_EQ(level_of(pair("phugoid", 0.1, 0.0), c, p), 2);
      // Divergent: Re = ln 2 / T2.
      aero::Mode m = pair("phugoid", 0.1, -0.01);
      m.eigenvalue.real(std::numbers::ln2 / (55.0 * (1 + 1e-9)));
      m.zeta = -m.eigenvalue.real() / 0.1;
      EXPECT_EQ(level_of(m, c, p), 3);
      m.eigenvalue.real(std::numbers::ln2 / (55.0 * (1 - 1e-9)));
      EXPECT_EQ(level_of(m, c, p), 4);
    }
  }
  const auto q = control::assess_mode(pair("phugoid", 0.08, 0.02), AircraftClass::IV, FlightPhase::A);
  ASSERT_TRUE(q.deciding);
  EXPECT_EQ(q.deciding->quantity, "zeta_p");
  EXPECT_EQ(q.deciding->bound, 0.04);
  EXPECT_EQ(q.deciding->level, 1);
  EXPECT_FALSE(q.deciding->met);
  EXPECT_EQ(q.deciding->paragraph, "3.2.1.2");
  EXPECT_EQ(q.deciding_requirement, "phugoid zeta 0.02 < 0.04 (Level 1 minimum, MIL-F-8785C 3.2.1.2)");
}

// Table IV: Cat A and C: L1 0.35..1.30, L2 0.25..2.00, L3 >= 0.15; Cat B: L1 0.30..2.00, L2 0.20..2.00, L3 >= 0.15.
TEST(FlyingQualitiesShortPeriod, TableIV) {
  struct Cell {
    FlightPhase p;
    double min1, max1, min2, max2, min3;
  };
  const Cell cells[] = {{FlightPhase::A, 0.35, 1.30, 0.25, 2.00, 0.15},
                        {FlightPhase::B, 0.30, 2.00, 0.20, 2.00, 0.15},
                        {FlightPhase::C, 0.35, 1.30, 0.25, 2.00, 0.15}};
  for (const Cell& k : cells) {
    for (AircraftClass c : kClasses) {
      SCOPED_TRACE("Category " + control::to_string(k.p) + ", class " + control::to_string(c));
      const auto L = [&](double zeta) { return level_of(pair("short_period", 3.0, zeta), c, k.p); };
      EXPECT_EQ(L(k.min1), 1);
      EXPECT_EQ(L(below(k.min1)), 2);
      EXPECT_EQ(L(k.max1), 1);
      EXPECT_EQ(L(above(k.max1)), k.max1 == k.max2 ? 3 : 2);
      EXPECT_EQ(L(k.min2), 2);
      EXPECT_EQ(L(below(k.min2)), 3);
      EXPECT_EQ(L(k.max2), k.max1 == k.max2 ? 1 : 2);
      EXPECT_EQ(L(above(k.max2)), 3);  // Level 3 has no maximum
      EXPECT_EQ(L(k.min3), 3);
      EXPECT_EQ(L(below(k.min3)), 4);
      EXPECT_EQ(L(-0.1), 4);  // divergent
    }
  }
  // Above the Level 1 maximum the deciding limit is that maximum.
  const auto q = control::assess_mode(pair("short_period", 3.0, 1.5), AircraftClass::IV, FlightPhase::C);
  ASSERT_TRUE(q.deciding && q.level);
  EXPECT_EQ(*q.level, 2);
  EXPECT_EQ(q.deciding->kind, control::LimitKind::Maximum);
  EXPECT_EQ(q.deciding->bound, 1.30);
  EXPECT_EQ(q.deciding_requirement,
            "short-period zeta 1.5 > 1.3 (Level 1 maximum, Category C, MIL-F-8785C 3.2.2.1.2)");
  // Just below a limit the text shows enough digits to tell value and limit apart.
  const auto near = control::assess_mode(pair("short_period", 3.0, below(0.35)), AircraftClass::IV, FlightPhase::A);
  EXPECT_EQ(near.deciding_requirement.find("0.35 < 0.35"), std::string::npos) << near.deciding_requirement;
  // Level 1 with margin: the tightest Level 1 limit is reported.
  const auto ok = control::assess_mode(pair("short_period", 3.0, 0.4), AircraftClass::IV, FlightPhase::A);
  EXPECT_EQ(*ok.level, 1);
  EXPECT_EQ(ok.deciding->bound, 0.35);
  EXPECT_TRUE(ok.deciding->met);
  EXPECT_EQ(ok.checks.size(), 5u);  // L1 min, max; L2 min, max; L3 min
}

// Table VI, Level 1 rows (minimum zeta_d, zeta_d wn_d [rad/s] (< 0: none), wn_d [rad/s]).
struct DutchRollRow {
  FlightPhase p;
  AircraftClass c;
  bool carrier, co_ga;
  double zeta, zeta_wn, wn;
};
const DutchRollRow kDutchRollLevel1[] = {
    {FlightPhase::A, AircraftClass::IV, false, true, 0.4, -1.0, 1.0},  // CO and GA
    {FlightPhase::A, AircraftClass::I, false, false, 0.19, 0.35, 1.0},
    {FlightPhase::A, AircraftClass::IV, false, false, 0.19, 0.35, 1.0},
    {FlightPhase::A, AircraftClass::II, false, false, 0.19, 0.35, 0.4},
    {FlightPhase::A, AircraftClass::II, true, false, 0.19, 0.35, 0.4},
    {FlightPhase::A, AircraftClass::III, false, false, 0.19, 0.35, 0.4},
    {FlightPhase::B, AircraftClass::I, false, false, 0.08, 0.15, 0.4},
    {FlightPhase::B, AircraftClass::II, false, false, 0.08, 0.15, 0.4},
    {FlightPhase::B, AircraftClass::II, true, false, 0.08, 0.15, 0.4},
    {FlightPhase::B, AircraftClass::III, false, false, 0.08, 0.15, 0.4},
    {FlightPhase::B, AircraftClass::IV, false, false, 0.08, 0.15, 0.4},
    {FlightPhase::C, AircraftClass::I, false, false, 0.08, 0.15, 1.0},
    {FlightPhase::C, AircraftClass::II, true, false, 0.08, 0.15, 1.0},  // II-C
    {FlightPhase::C, AircraftClass::IV, false, false, 0.08, 0.15, 1.0},
    {FlightPhase::C, AircraftClass::II, false, false, 0.08, 0.10, 0.4},  // II-L
    {FlightPhase::C, AircraftClass::III, false, false, 0.08, 0.10, 0.4},
};

TEST(FlyingQualitiesDutchRoll, TableVILevel1Rows) {
  for (const DutchRollRow& r : kDutchRollLevel1) {
    SCOPED_TRACE("Category " + control::to_string(r.p) + ", class " + control::to_string(r.c) +
                 (r.carrier ? " (carrier)" : "") + (r.co_ga ? " CO/GA" : ""));
    FlyingQualitiesOptions o;
    o.carrier_based = r.carrier;
    o.combat_or_ground_attack = r.co_ga;
    const auto L = [&](double wn, double zeta) { return level_of(pair("dutch_roll", wn, zeta), r.c, r.p, o); };
    const double zw = std::max(r.zeta_wn, 0.0);
    // zeta_d limit, with wn and zeta wn far inside.
    const double W = 2.0 * std::max(r.wn, zw / r.zeta);
    EXPECT_EQ(L(W, r.zeta), 1);
    EXPECT_EQ(L(W, below(r.zeta)), 2);
    // zeta_d wn_d limit (zw / zeta > wn in every row, so W2 sits between them).
    if (r.zeta_wn > 0) {
      ASSERT_GT(zw / r.zeta, r.wn);
      const double W2 = 0.5 * (r.wn + zw / r.zeta);
      EXPECT_EQ(L(W2, zw / W2 * (1 + 1e-9)), 1);
      // Class III with zeta >= 0.7 would meet it anyway (footnote), not here: zeta < 0.7.
      EXPECT_EQ(L(W2, zw / W2 * (1 - 1e-9)), 2);
    }
    // wn_d limit, zeta halfway between the needed value and 1.
    const double Z = 0.5 * (std::max(r.zeta, zw / r.wn) + 1.0);
    EXPECT_EQ(L(r.wn, Z), 1);
    EXPECT_EQ(L(below(r.wn), Z), r.wn > 0.4 ? 2 : 4);  // Levels 2 and 3 need wn >= 0.4 too
  }
}

// Table VI, Levels 2 (0.02 / 0.05 / 0.4) and 3 (0 / - / 0.4), all categories and classes.
TEST(FlyingQualitiesDutchRoll, TableVILevels2And3) {
  for (const DutchRollRow& r : kDutchRollLevel1) {
    FlyingQualitiesOptions o;
    o.carrier_based = r.carrier;
    o.combat_or_ground_attack = r.co_ga;
    const auto L = [&](double wn, double zeta) { return level_of(pair("dutch_roll", wn, zeta), r.c, r.p, o); };
    // Level 2 zeta 0.02 (zeta wn = 0.1, wn 5: only zeta fails Level 1).
    EXPECT_EQ(L(5.0, 0.02), 2);
    EXPECT_EQ(L(5.0, below(0.02)), 3);
    // Level 2 zeta wn 0.05 at wn 1.45: zeta = 0.0345 (fails every Level 1 zeta minimum).
    EXPECT_EQ(L(1.45, 0.05 / 1.45 * (1 + 1e-9)), 2);
    EXPECT_EQ(L(1.45, 0.05 / 1.45 * (1 - 1e-9)), 3);
    // Level 2 wn 0.4 at zeta 0.2 (zeta wn 0.08 < every Level 1 zeta wn minimum).
    EXPECT_EQ(L(0.4, 0.2), 2);
    EXPECT_EQ(L(below(0.4), 0.2), 4);
    // Level 3 zeta 0: neutral is Level 3, divergent worse.
    EXPECT_EQ(L(2.0, 0.0), 3);
    EXPECT_EQ(L(2.0, below(0.0)), 4);
    EXPECT_EQ(L(2.0, -0.05), 4);
    // Level 3 wn 0.4 with zeta 0.01 (no zeta wn limit at Level 3).
    EXPECT_EQ(L(0.4, 0.01), 3);
    EXPECT_EQ(L(below(0.4), 0.01), 4);
  }
}

// Table VI footnote *: zeta_d = 0.7 is the most required of class III.
TEST(FlyingQualitiesDutchRoll, ClassIIIZetaCap) {
  // wn 0.45, zeta 0.7: zeta wn = 0.315 < 0.35 (Cat A Level 1).
  EXPECT_EQ(level_of(pair("dutch_roll", 0.45, 0.7), AircraftClass::III, FlightPhase::A), 1);
  EXPECT_EQ(level_of(pair("dutch_roll", 0.45, below(0.7)), AircraftClass::III, FlightPhase::A), 2);
  EXPECT_EQ(level_of(pair("dutch_roll", 0.45, 0.7), AircraftClass::II, FlightPhase::A), 2);
  const auto q = control::assess_mode(pair("dutch_roll", 0.45, 0.7), AircraftClass::III, FlightPhase::A);
  bool found = false;
  for (const auto& c : q.checks)
    if (c.level == 1 && c.quantity == "zeta_d*wn_d_rad_s") {
      found = true;
      EXPECT_TRUE(c.met);
      EXPECT_LT(c.value, c.bound);
      EXPECT_NE(c.text.find("0.7"), std::string::npos) << c.text;
    }
  EXPECT_TRUE(found);
}

// 3.3.1.1: for wn_d^2 |phi/beta|_d > 20 the zeta_d wn_d minimum rises by
// 0.014 / 0.009 / 0.005 (wn_d^2 |phi/beta|_d - 20) at Levels 1 / 2 / 3.
TEST(FlyingQualitiesDutchRoll, PhiOverBetaRaisesZetaWnMinimum) {
  // Cat B class IV, wn 2, |phi/beta| 10: x = 40, minima 0.15 + 0.28 = 0.43, 0.05 + 0.18 = 0.23, 0 + 0.10.
  FlyingQualitiesOptions o;
  o.dutch_roll_phi_over_beta = 10.0;
  const auto L = [&](double zeta, const FlyingQualitiesOptions& opt) {
    return level_of(pair("dutch_roll", 2.0, zeta), AircraftClass::IV, FlightPhase::B, opt);
  };
  EXPECT_EQ(L(0.43 / 2 * (1 + 1e-9), o), 1);
  EXPECT_EQ(L(0.43 / 2 * (1 - 1e-9), o), 2);
  EXPECT_EQ(L(0.2, {}), 1);  // zeta wn 0.4: Level 1 without the increase
  EXPECT_EQ(L(0.23 / 2 * (1 + 1e-9), o), 2);
  EXPECT_EQ(L(0.23 / 2 * (1 - 1e-9), o), 3);
  EXPECT_EQ(L(0.10 / 2 * (1 + 1e-9), o), 3);
  EXPECT_EQ(L(0.10 / 2 * (1 - 1e-9), o), 4);
  EXPECT_EQ(L(0.04, {}), 2);  // zeta wn 0.08: Level 2 without the increase
  // zeta 0.08, zeta wn = 0.16: x = 20 (|phi/beta| 5) is not "greater than 20", Level 1; x = 22
  // (|phi/beta| 5.5) raises the Level 1 minimum to 0.15 + 0.014 * 2 = 0.178: Level 2.
  FlyingQualitiesOptions at20, at22;
  at20.dutch_roll_phi_over_beta = 5.0;
  at22.dutch_roll_phi_over_beta = 5.5;
  EXPECT_EQ(L(0.08, at20), 1);
  EXPECT_EQ(L(0.08, at22), 2);
  // Without |phi/beta| a note says the increase was not checked.
  const auto q = control::assess_mode(pair("dutch_roll", 2.0, 0.2), AircraftClass::IV, FlightPhase::B);
  ASSERT_FALSE(q.notes.empty());
  EXPECT_NE(q.notes.front().find("phi/beta"), std::string::npos);
  // The CO/GA row has no zeta wn column; the increase gives it one.  wn 2, zeta 0.4 (zeta wn 0.8),
  // |phi/beta| 20: x = 80, Level 1 minimum 0 + 0.014 * 60 = 0.84 (missed), Level 2 0.05 + 0.54 = 0.59 (met).
  FlyingQualitiesOptions coga;
  coga.combat_or_ground_attack = true;
  EXPECT_EQ(level_of(pair("dutch_roll", 2.0, 0.4), AircraftClass::IV, FlightPhase::A, coga), 1);
  coga.dutch_roll_phi_over_beta = 20.0;
  EXPECT_EQ(level_of(pair("dutch_roll", 2.0, 0.4), AircraftClass::IV, FlightPhase::A, coga), 2);
}

TEST(FlyingQualitiesDutchRoll, CombatRowAndErrors) {
  FlyingQualitiesOptions coga;
  coga.combat_or_ground_attack = true;
  // zeta 0.3, wn 2: Level 1 in Cat A generally (0.3 >= 0.19, 0.6 >= 0.35), Level 2 in CO/GA (0.3 < 0.4).
  EXPECT_EQ(level_of(pair("dutch_roll", 2.0, 0.3), AircraftClass::IV, FlightPhase::A), 1);
  EXPECT_EQ(level_of(pair("dutch_roll", 2.0, 0.3), AircraftClass::IV, FlightPhase::A, coga), 2);
  // The CO/GA row is for class IV only.
  EXPECT_EQ(level_of(pair("dutch_roll", 2.0, 0.3), AircraftClass::I, FlightPhase::A, coga), 1);
  EXPECT_THROW(control::assess_mode(pair("dutch_roll", 2.0, 0.3), AircraftClass::IV, FlightPhase::B, coga),
               std::invalid_argument);
  FlyingQualitiesOptions bad;
  bad.dutch_roll_phi_over_beta = -1.0;
  EXPECT_THROW(control::assess_mode(pair("dutch_roll", 2.0, 0.3), AircraftClass::IV, FlightPhase::A, bad),
               std::invalid_argument);
  aero::Mode nan = pair("dutch_roll", 2.0, 0.3);
  nan.eigenvalue = {std::nan(""), 1.0};
  try {
    control::assess_mode(nan, AircraftClass::IV, FlightPhase::A);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("dutch_roll"), std::string::npos);
  }
}

// Table VII: maximum tau_R [s] for Levels 1 / 2 / 3.
TEST(FlyingQualitiesRollMode, TableVII) {
  struct Cell {
    FlightPhase p;
    AircraftClass c;
    bool carrier;
    double l1, l2;
  };
  const Cell cells[] = {
      {FlightPhase::A, AircraftClass::I, false, 1.0, 1.4},   {FlightPhase::A, AircraftClass::IV, false, 1.0, 1.4},
      {FlightPhase::A, AircraftClass::II, false, 1.4, 3.0},  {FlightPhase::A, AircraftClass::II, true, 1.4, 3.0},
      {FlightPhase::A, AircraftClass::III, false, 1.4, 3.0}, {FlightPhase::B, AircraftClass::I, false, 1.4, 3.0},
      {FlightPhase::B, AircraftClass::II, true, 1.4, 3.0},   {FlightPhase::B, AircraftClass::II, false, 1.4, 3.0},
      {FlightPhase::B, AircraftClass::III, false, 1.4, 3.0}, {FlightPhase::B, AircraftClass::IV, false, 1.4, 3.0},
      {FlightPhase::C, AircraftClass::I, false, 1.0, 1.4},   {FlightPhase::C, AircraftClass::II, true, 1.0, 1.4},
      {FlightPhase::C, AircraftClass::IV, false, 1.0, 1.4},  {FlightPhase::C, AircraftClass::II, false, 1.4, 3.0},
      {FlightPhase::C, AircraftClass::III, false, 1.4, 3.0},
  };
  for (const Cell& k : cells) {
    SCOPED_TRACE("Category " + control::to_string(k.p) + ", class " + control::to_string(k.c) +
                 (k.carrier ? " (carrier)" : ""));
    FlyingQualitiesOptions o;
    o.carrier_based = k.carrier;
    const auto L = [&](double tau) { return level_of(real_root("roll_subsidence", -1.0 / tau), k.c, k.p, o); };
    EXPECT_EQ(L(k.l1 * (1 - 1e-9)), 1);
    EXPECT_EQ(L(k.l1 * (1 + 1e-9)), 2);
    EXPECT_EQ(L(k.l2 * (1 - 1e-9)), 2);
    EXPECT_EQ(L(k.l2 * (1 + 1e-9)), 3);
    EXPECT_EQ(L(10.0 * (1 - 1e-9)), 3);
    EXPECT_EQ(L(10.0 * (1 + 1e-9)), 4);
    EXPECT_EQ(level_of(real_root("roll_subsidence", 0.1), k.c, k.p, o), 4);  // divergent roll
    EXPECT_EQ(level_of(real_root("roll_subsidence", 0.0), k.c, k.p, o), 4);  // neutral: tau infinite
  }
  // Exactly representable: tau = 1 / 0.5 = 2 s, Cat B class IV: 1.4 < 2 <= 3 -> Level 2.
  const auto q = control::assess_mode(real_root("roll_subsidence", -0.5), AircraftClass::IV, FlightPhase::B);
  EXPECT_EQ(*q.level, 2);
  EXPECT_EQ(q.deciding->quantity, "tau_R_s");
  EXPECT_EQ(q.deciding->value, 2.0);
  EXPECT_EQ(q.deciding_requirement,
            "roll-mode tau_R 2 s > 1.4 s (Level 1 maximum, Category B, Class IV, MIL-F-8785C 3.3.1.2)");
}

// Table VIII: minimum time to double of a divergent spiral, Cat A and C 12 / 8 / 4 s, Cat B 20 / 8 / 4 s.
TEST(FlyingQualitiesSpiral, TableVIII) {
  for (AircraftClass c : kClasses) {
    for (FlightPhase p : kPhases) {
      const double l1 = p == FlightPhase::B ? 20.0 : 12.0;
      const auto L = [&](double T2) { return level_of(real_root("spiral", std::numbers::ln2 / T2), c, p); };
      EXPECT_EQ(L(l1 * (1 + 1e-9)), 1);
      EXPECT_EQ(L(l1 * (1 - 1e-9)), 2);
      EXPECT_EQ(L(8.0 * (1 + 1e-9)), 2);
      EXPECT_EQ(L(8.0 * (1 - 1e-9)), 3);
      EXPECT_EQ(L(4.0 * (1 + 1e-9)), 3);
      EXPECT_EQ(L(4.0 * (1 - 1e-9)), 4);
      EXPECT_EQ(level_of(real_root("spiral", -0.01), c, p), 1);  // convergent spiral
      EXPECT_EQ(level_of(real_root("spiral", 0.0), c, p), 1);    // neutral
    }
  }
  // ln 2 / 0.0693147 = 10.0 s: Cat A Level 2 (8 <= 10 < 12), Cat B Level 2 (8 <= 10 < 20).
  const auto q = control::assess_mode(real_root("spiral", std::numbers::ln2 / 10.0), AircraftClass::IV,
                                      FlightPhase::A);
  EXPECT_EQ(*q.level, 2);
  EXPECT_EQ(q.deciding->quantity, "T2_s");
  EXPECT_NEAR(q.deciding->value, 10.0, 1e-12);
  EXPECT_EQ(q.deciding->bound, 12.0);
}

TEST(FlyingQualities, ModesWithoutRequirementsGetNoLevel) {
  for (const char* name : {"heading", "altitude", "position", "unlabelled"}) {
    const auto q = control::assess_mode(real_root(name, 0.0), AircraftClass::IV, FlightPhase::A);
    EXPECT_FALSE(q.level.has_value()) << name;
    EXPECT_FALSE(q.deciding.has_value()) << name;
    EXPECT_TRUE(q.checks.empty()) << name;
    EXPECT_NE(q.deciding_requirement.find(name), std::string::npos) << q.deciding_requirement;
  }
  // An oscillatory "spiral" or "roll_subsidence" is a roll-spiral pair (3.3.1.4), not checked.
  const auto q = control::assess_mode(pair("spiral", 0.5, 0.3), AircraftClass::IV, FlightPhase::B);
  EXPECT_FALSE(q.level.has_value());
  EXPECT_NE(q.deciding_requirement.find("3.3.1.4"), std::string::npos);
  EXPECT_FALSE(control::worst_level({q}).has_value());
}

TEST(FlyingQualities, PhiOverBetaFromEigenvector) {
  // Hand-made lateral vector: v = 10 m/s at V = 100 m/s -> beta = 0.1 rad; phi = 0.05 rad -> 0.5.
  aero::Mode m = pair("dutch_roll", 2.0, 0.1);
  m.eigenvector.resize(5);
  m.eigenvector << std::complex<double>(6.0, 8.0), 0.1, 0.2, std::complex<double>(0.0, 0.05), 0.3;
  const std::vector<std::string> lat = {"v", "p", "r", "phi", "psi"};
  EXPECT_DOUBLE_EQ(control::dutch_roll_phi_over_beta(m, lat, 100.0), 0.5);
  // A "beta" state is used as it is.
  EXPECT_DOUBLE_EQ(control::dutch_roll_phi_over_beta(m, {"beta", "p", "r", "phi", "psi"}, 100.0), 0.005);
  EXPECT_THROW(control::dutch_roll_phi_over_beta(m, {"v", "p", "r", "phi"}, 100.0), std::invalid_argument);
  EXPECT_THROW(control::dutch_roll_phi_over_beta(m, {"v", "p", "r", "theta", "psi"}, 100.0), std::invalid_argument);
  EXPECT_THROW(control::dutch_roll_phi_over_beta(m, {"u", "p", "r", "phi", "psi"}, 100.0), std::invalid_argument);
  EXPECT_THROW(control::dutch_roll_phi_over_beta(m, lat, 0.0), std::invalid_argument);
}

struct OpenLoop {
  std::vector<aero::Mode> modes;
  std::vector<std::string> lateral_states;
  double V_m_s = 0.0;
};

// The file's reference trim, linearized, longitudinal and lateral modes (as tools/cmd_modes.cpp).
OpenLoop open_loop(const std::string& file) {
  const aero::Aircraft ac = aero::load_aircraft(std::string(AEROBULLET_SOURCE_DIR) + "/" + file);
  aero::SixDofParams p;
  p.mass = ac.mass;
  const auto model = aero::make_aero_model(ac, aero::AeroModelKind::Auto, p.g_m_s2);
  const aero::TrimRequest req = aero::reference_trim_request(ac);
  const aero::TrimResult t = aero::trim(ac, *model, p, req);
  EXPECT_TRUE(t.converged) << t.message;
  const aero::LinearModel full = aero::linearize(*model, aero::RigidBodyConstants(p), t.point);
  const aero::LinearModel lon = aero::longitudinal(full), lat = aero::lateral(full);
  OpenLoop r;
  r.V_m_s = req.V_m_s;
  r.modes = aero::modal_analysis(lon.A, lon.states, req.V_m_s);
  const auto lat_modes = aero::modal_analysis(lat.A, lat.states, req.V_m_s);
  r.modes.insert(r.modes.end(), lat_modes.begin(), lat_modes.end());
  r.lateral_states = lat.states;
  return r;
}

const control::ModeQualities& get(const std::vector<control::ModeQualities>& qs, const std::string& name) {
  for (const auto& q : qs)
    if (q.mode == name) return q;
  throw std::runtime_error("no assessment for " + name);
}

TEST(FlyingQualitiesRealCase, F4cOpenLoopClassIVCategoryA) {
  const OpenLoop ol = open_loop("worlds/aircraft/f4c.yaml");
  const aero::Mode* sp = aero::find_mode(ol.modes, "short_period");
  const aero::Mode* ph = aero::find_mode(ol.modes, "phugoid");
  const aero::Mode* dr = aero::find_mode(ol.modes, "dutch_roll");
  const aero::Mode* rs = aero::find_mode(ol.modes, "roll_subsidence");
  const aero::Mode* spiral = aero::find_mode(ol.modes, "spiral");
  ASSERT_TRUE(sp && ph && dr && rs && spiral);
  // Mode values of this linearization (printed by `aerobullet modes` for the file).
  EXPECT_NEAR(sp->zeta, 0.258, 5e-4);
  EXPECT_NEAR(ph->zeta, 0.092, 5e-4);
  EXPECT_NEAR(dr->zeta, 0.088, 5e-4);
  EXPECT_NEAR(rs->eigenvalue.real(), -0.650, 5e-4);
  EXPECT_NEAR(spiral->eigenvalue.real(), -0.0172, 5e-5);

  FlyingQualitiesOptions o;
  o.dutch_roll_phi_over_beta = control::dutch_roll_phi_over_beta(*dr, ol.lateral_states, ol.V_m_s);
  const auto qs = control::assess_modes(ol.modes, AircraftClass::IV, FlightPhase::A, o);
  ASSERT_EQ(qs.size(), ol.modes.size());
  // Table IV, Cat A: 0.25 <= 0.258 < 0.35 -> Level 2, decided by the Level 1 minimum.
  const auto& qsp = get(qs, "short_period");
  EXPECT_EQ(qsp.level, 2);
  EXPECT_EQ(qsp.deciding_requirement,
            "short-period zeta 0.258 < 0.35 (Level 1 minimum, Category A, MIL-F-8785C 3.2.2.1.2)");
  // 3.2.1.2: 0.092 >= 0.04 -> Level 1.
  EXPECT_EQ(get(qs, "phugoid").level, 1);
  // Table VI, Cat A class IV: zeta 0.088 < 0.19 fails Level 1; Level 2 needs 0.02, zeta wn 0.05
  // (0.088 wn, with wn about 1.8 rad/s: about 0.16), wn 0.4 -> Level 2 (if wn^2 |phi/beta| stays
  // at or below 20, asserted below).
  const double x = dr->wn_rad_s * dr->wn_rad_s * *o.dutch_roll_phi_over_beta;
  EXPECT_LE(x, 20.0);
  EXPECT_GT(dr->zeta * dr->wn_rad_s, 0.05);
  EXPECT_GT(dr->wn_rad_s, 0.4);
  EXPECT_EQ(get(qs, "dutch_roll").level, 2);
  // Both Level 1 damping minima are missed; the deciding one is the more violated relative to
  // its limit: (0.19 - zeta) / 0.19 against (0.35 - zeta wn) / 0.35.
  const double miss_zeta = (0.19 - dr->zeta) / 0.19, miss_zeta_wn = (0.35 - dr->zeta * dr->wn_rad_s) / 0.35;
  EXPECT_GT(miss_zeta, 0.0);
  EXPECT_GT(miss_zeta_wn, 0.0);
  EXPECT_EQ(get(qs, "dutch_roll").deciding->quantity, miss_zeta > miss_zeta_wn ? "zeta_d" : "zeta_d*wn_d_rad_s");
  // Table VII, Cat A class IV: tau_R = 1 / 0.650 = 1.54 s, 1.4 < 1.54 <= 10 -> Level 3.
  const auto& qroll = get(qs, "roll_subsidence");
  EXPECT_EQ(qroll.level, 3);
  ASSERT_TRUE(qroll.deciding);
  EXPECT_NEAR(qroll.deciding->value, 1.0 / 0.650, 2e-3);
  EXPECT_EQ(qroll.deciding->bound, 1.4);
  // Table VIII: convergent spiral (root -0.0172) -> Level 1.
  EXPECT_EQ(get(qs, "spiral").level, 1);
  // The heading root (lateral psi) gets no level.
  EXPECT_FALSE(get(qs, "heading").level.has_value());
  EXPECT_EQ(control::worst_level(qs), 3);
}

TEST(FlyingQualitiesRealCase, NavionOpenLoopClassI) {
  const OpenLoop ol = open_loop("worlds/aircraft/navion.yaml");
  const aero::Mode* sp = aero::find_mode(ol.modes, "short_period");
  const aero::Mode* ph = aero::find_mode(ol.modes, "phugoid");
  const aero::Mode* dr = aero::find_mode(ol.modes, "dutch_roll");
  const aero::Mode* rs = aero::find_mode(ol.modes, "roll_subsidence");
  const aero::Mode* spiral = aero::find_mode(ol.modes, "spiral");
  ASSERT_TRUE(sp && ph && dr && rs && spiral);
  // Nelson's Navion roots (tests/aero/linearize_test.cpp, 4 %): short period -2.51 +- 2.59i
  // (zeta 0.696), phugoid -0.017 +- 0.213i (zeta 0.080), Dutch roll -0.487 +- 2.335i
  // (zeta 0.204, wn 2.39, zeta wn 0.487), roll -8.435 (tau_R 0.119 s), spiral -0.0088.
  EXPECT_NEAR(sp->zeta, 0.696, 0.03);
  EXPECT_NEAR(ph->zeta, 0.080, 0.01);
  EXPECT_NEAR(dr->zeta, 0.204, 0.01);
  EXPECT_NEAR(dr->wn_rad_s, 2.39, 0.1);
  EXPECT_NEAR(rs->eigenvalue.real(), -8.435, 0.35);
  EXPECT_LT(spiral->eigenvalue.real(), 0.0);
  FlyingQualitiesOptions o;
  o.dutch_roll_phi_over_beta = control::dutch_roll_phi_over_beta(*dr, ol.lateral_states, ol.V_m_s);
  EXPECT_LE(dr->wn_rad_s * dr->wn_rad_s * *o.dutch_roll_phi_over_beta, 20.0);
  // Class I, every category: sp 0.696 inside 0.35..1.30 (A, C) and 0.30..2.00 (B); phugoid
  // 0.08 >= 0.04; Dutch roll 0.204 >= 0.19, 0.487 >= 0.35, 2.39 >= 1.0 (the strictest, Cat A);
  // tau_R 0.12 <= 1.0; convergent spiral: Level 1 throughout.
  for (FlightPhase p : kPhases) {
    const auto qs = control::assess_modes(ol.modes, AircraftClass::I, p, o);
    for (const char* name : {"short_period", "phugoid", "dutch_roll", "roll_subsidence", "spiral"})
      EXPECT_EQ(get(qs, name).level, 1) << name << " Category " << control::to_string(p);
    EXPECT_EQ(control::worst_level(qs), 1);
  }
  // In Cat A the Dutch roll's tightest Level 1 limit is zeta_d >= 0.19 (margin 7 %; zeta wn 39 %, wn 139 %).
  const auto qa = control::assess_modes(ol.modes, AircraftClass::I, FlightPhase::A, o);
  EXPECT_EQ(get(qa, "dutch_roll").deciding->quantity, "zeta_d");
  EXPECT_EQ(get(qa, "dutch_roll").deciding->bound, 0.19);
}

}  // namespace
