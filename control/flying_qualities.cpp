#include "control/flying_qualities.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <iomanip>
#include <numbers>
#include <sstream>
#include <stdexcept>

namespace control {
namespace {

// %.<p>g of x.
std::string g_format(double x, int p) {
  std::ostringstream s;
  s << std::setprecision(p) << x;
  return s.str();
}

// The shortest of 3..p significant digits that reads back as x, else p digits:
// table limits print as written ("0.35", not "0.34999999999999998").
std::string number(double x, int p) {
  for (int q = 3; q < p; ++q) {
    std::string s = g_format(x, q);
    if (std::strtod(s.c_str(), nullptr) == x) return s;
  }
  return g_format(x, p);
}

struct Context {
  AircraftClass cls;
  FlightPhase phase;
  const FlyingQualitiesOptions& options;
};

// II-C / II-L only where the tables tell them apart (Category C).
std::string class_name(const Context& c) {
  if (c.cls == AircraftClass::II && c.phase == FlightPhase::C) return c.options.carrier_based ? "II-C" : "II-L";
  return to_string(c.cls);
}

// One limit: met = value >= bound (Minimum) or value <= bound (Maximum).
// The text prints value and bound with enough digits to tell them apart.
RequirementCheck make_check(const std::string& paragraph, const std::string& quantity, const std::string& label,
                            const std::string& unit, double value, double bound, LimitKind kind, int level,
                            const std::string& where) {
  RequirementCheck c;
  c.paragraph = paragraph;
  c.quantity = quantity;
  c.value = value;
  c.bound = bound;
  c.kind = kind;
  c.level = level;
  c.met = kind == LimitKind::Minimum ? value >= bound : value <= bound;
  int p = 3;
  while (p < 17 && value != bound && number(value, p) == number(bound, p)) ++p;
  const char* op = kind == LimitKind::Minimum ? (c.met ? " >= " : " < ") : (c.met ? " <= " : " > ");
  c.text = label + " " + number(value, p) + unit + op + number(bound, p) + unit + " (Level " + std::to_string(level) +
           (kind == LimitKind::Minimum ? " minimum" : " maximum") + (where.empty() ? "" : ", " + where) + ", " +
           "MIL-F-8785C " + paragraph + ")";
  return c;
}

// Signed margin relative to the bound: >= 0 met, < 0 violated.
double relative_margin(const RequirementCheck& c) {
  const double d = c.kind == LimitKind::Minimum ? c.value - c.bound : c.bound - c.value;
  return c.bound != 0.0 ? d / std::abs(c.bound) : d;
}

// Level: the best L in 1..3 whose limits (at least one) are all met, else 4;
// the deciding limit as documented in the header.
void settle(ModeQualities& q) {
  int level = 4;
  for (int L = 1; L <= 3 && level == 4; ++L) {
    bool any = false, all = true;
    for (const auto& c : q.checks) {
      if (c.level != L) continue;
      any = true;
      all = all && c.met;
    }
    if (any && all) level = L;
  }
  const int from = level == 1 ? 1 : level - 1;
  const RequirementCheck* best = nullptr;
  for (const auto& c : q.checks) {
    if (c.level != from || (level > 1 && c.met)) continue;
    if (!best || relative_margin(c) < relative_margin(*best)) best = &c;
  }
  q.level = level;
  if (best) {
    q.deciding = *best;
    q.deciding_requirement = best->text;
  }
}

std::string category(const Context& c) { return "Category " + to_string(c.phase); }

// 3.2.1.2 phugoid stability (all classes and categories).
void phugoid(const aero::Mode& m, ModeQualities& q) {
  const std::string p = "3.2.1.2";
  q.checks.push_back(make_check(p, "zeta_p", "phugoid zeta", "", m.zeta, 0.04, LimitKind::Minimum, 1, ""));
  q.checks.push_back(make_check(p, "zeta_p", "phugoid zeta", "", m.zeta, 0.0, LimitKind::Minimum, 2, ""));
  const double re = m.eigenvalue.real();
  if (re > 0.0) {
    const double T2 = std::numbers::ln2 / re;
    q.checks.push_back(make_check(p, "T2_s", "phugoid time to double", " s", T2, 55.0, LimitKind::Minimum, 3, ""));
  }
}

// 3.2.2.1.2 short-period damping, table IV.
void short_period(const aero::Mode& m, const Context& c, ModeQualities& q) {
  const std::string p = "3.2.2.1.2";
  const bool B = c.phase == FlightPhase::B;
  const double min1 = B ? 0.30 : 0.35, max1 = B ? 2.00 : 1.30, min2 = B ? 0.20 : 0.25, max2 = 2.00, min3 = 0.15;
  const std::string w = category(c);
  q.checks.push_back(make_check(p, "zeta_sp", "short-period zeta", "", m.zeta, min1, LimitKind::Minimum, 1, w));
  q.checks.push_back(make_check(p, "zeta_sp", "short-period zeta", "", m.zeta, max1, LimitKind::Maximum, 1, w));
  q.checks.push_back(make_check(p, "zeta_sp", "short-period zeta", "", m.zeta, min2, LimitKind::Minimum, 2, w));
  q.checks.push_back(make_check(p, "zeta_sp", "short-period zeta", "", m.zeta, max2, LimitKind::Maximum, 2, w));
  q.checks.push_back(make_check(p, "zeta_sp", "short-period zeta", "", m.zeta, min3, LimitKind::Minimum, 3, w));
  q.notes.emplace_back("short-period frequency and n/alpha (3.2.2.1.1, figures 1-3) not checked");
  q.notes.emplace_back("table IV footnote (Level 3 minimum reducible above 20,000 ft by the procuring activity) not applied");
}

// 3.3.1.1 Dutch roll, table VI.  A negative entry means "no limit" (the table's "-").
void dutch_roll(const aero::Mode& m, const Context& c, ModeQualities& q) {
  const std::string p = "3.3.1.1";
  const bool land = c.cls == AircraftClass::III || (c.cls == AircraftClass::II && !c.options.carrier_based);
  struct Row { double zeta, zeta_wn, wn; };
  Row r1{};
  std::string row1;
  switch (c.phase) {
    case FlightPhase::A:
      if (c.cls == AircraftClass::IV && c.options.combat_or_ground_attack) {
        r1 = {0.4, -1.0, 1.0};
        row1 = "Category A (CO, GA), Class IV";
      } else if (c.cls == AircraftClass::I || c.cls == AircraftClass::IV) {
        r1 = {0.19, 0.35, 1.0};
        row1 = "Category A, Class " + class_name(c);
      } else {
        r1 = {0.19, 0.35, 0.4};
        row1 = "Category A, Class " + class_name(c);
      }
      break;
    case FlightPhase::B:
      r1 = {0.08, 0.15, 0.4};
      row1 = "Category B, all classes";
      break;
    case FlightPhase::C:
      r1 = land ? Row{0.08, 0.10, 0.4} : Row{0.08, 0.15, 1.0};
      row1 = "Category C, Class " + class_name(c);
      break;
  }
  const Row rows[3] = {r1, {0.02, 0.05, 0.4}, {0.0, -1.0, 0.4}};
  const std::string where[3] = {row1, "all categories and classes", "all categories and classes"};
  // wn_d^2 |phi/beta|_d > 20: zeta_d wn_d minimum raised by k_L (x - 20).
  const double k_raise[3] = {0.014, 0.009, 0.005};
  double raise_x = 0.0;
  if (c.options.dutch_roll_phi_over_beta) {
    const double x = m.wn_rad_s * m.wn_rad_s * *c.options.dutch_roll_phi_over_beta;
    if (x > 20.0) raise_x = x - 20.0;
  } else {
    q.notes.emplace_back("|phi/beta|_d not given: the wn_d^2 |phi/beta|_d > 20 increase of the zeta_d wn_d minimum "
                      "(3.3.1.1) not checked");
  }
  const double zeta_wn = m.zeta * m.wn_rad_s;
  for (int i = 0; i < 3; ++i) {
    const int L = i + 1;
    q.checks.push_back(make_check(p, "zeta_d", "Dutch roll zeta", "", m.zeta, rows[i].zeta, LimitKind::Minimum, L,
                                  where[i]));
    const double zw_min = std::max(rows[i].zeta_wn, 0.0) + k_raise[i] * raise_x;
    if (rows[i].zeta_wn >= 0.0 || raise_x > 0.0) {
      RequirementCheck zw = make_check(p, "zeta_d*wn_d_rad_s", "Dutch roll zeta*wn", " rad/s", zeta_wn, zw_min,
                                       LimitKind::Minimum, L, where[i] + (raise_x > 0.0 ? ", raised for wn^2|phi/beta| > 20" : ""));
      if (!zw.met && c.cls == AircraftClass::III && m.zeta >= 0.7) {
        zw.met = true;  // table VI footnote *: zeta_d = 0.7 is the most required of class III
        zw.text += "; met by zeta " + number(m.zeta, 3) + " >= 0.7, the most table VI requires of Class III";
      }
      q.checks.push_back(zw);
    }
    q.checks.push_back(make_check(p, "wn_d_rad_s", "Dutch roll wn", " rad/s", m.wn_rad_s, rows[i].wn,
                                  LimitKind::Minimum, L, where[i]));
  }
  if (c.cls == AircraftClass::III)
    q.notes.emplace_back("Class III exemption from the minimum wn_d (table VI footnote **) not applied");
}

// 3.3.1.2 roll mode, table VII.
void roll_mode(const aero::Mode& m, const Context& c, ModeQualities& q) {
  const std::string p = "3.3.1.2";
  const bool fast = c.cls == AircraftClass::I || c.cls == AircraftClass::IV ||
                    (c.phase == FlightPhase::C && c.cls == AircraftClass::II && c.options.carrier_based);
  const bool strict = c.phase != FlightPhase::B && fast;  // Cat A, C rows for I, IV (and II-C in C)
  const double lim[3] = {strict ? 1.0 : 1.4, strict ? 1.4 : 3.0, 10.0};
  const std::string where = category(c) + ", Class " + class_name(c);
  const double re = m.eigenvalue.real();
  if (re < 0.0) {
    const double tau = -1.0 / re;
    for (int i = 0; i < 3; ++i)
      q.checks.push_back(make_check(p, "tau_R_s", "roll-mode tau_R", " s", tau, lim[i], LimitKind::Maximum, i + 1,
                                    where));
    return;
  }
  RequirementCheck k;
  k.paragraph = p;
  k.quantity = "lambda_R_rad_s";
  k.value = re;
  k.bound = 0.0;
  k.kind = LimitKind::Maximum;
  k.level = 3;
  k.met = false;
  k.text = "roll mode not convergent (root " + number(re, 3) + " 1/s >= 0): no time constant, Level 3 needs tau_R <= 10 s (" +
           where + ", MIL-F-8785C " + p + ")";
  q.checks.push_back(k);
}

// 3.3.1.3 spiral stability, table VIII.
void spiral(const aero::Mode& m, const Context& c, ModeQualities& q) {
  const std::string p = "3.3.1.3";
  const double re = m.eigenvalue.real();
  const std::string where = category(c);
  if (re <= 0.0) {
    RequirementCheck k;
    k.paragraph = p;
    k.quantity = "lambda_S_rad_s";
    k.value = re;
    k.bound = 0.0;
    k.kind = LimitKind::Maximum;
    k.level = 1;
    k.met = true;
    k.text = "spiral not divergent (root " + number(re, 3) + " 1/s <= 0): Level 1, table VIII limits only a divergent "
             "spiral (" + where + ", MIL-F-8785C " + p + ")";
    q.checks.push_back(k);
    return;
  }
  const double T2 = std::numbers::ln2 / re;
  const double lim[3] = {c.phase == FlightPhase::B ? 20.0 : 12.0, 8.0, 4.0};
  for (int i = 0; i < 3; ++i)
    q.checks.push_back(make_check(p, "T2_s", "spiral time to double", " s", T2, lim[i], LimitKind::Minimum, i + 1,
                                  where));
}

}  // namespace

AircraftClass parse_aircraft_class(const std::string& text) {
  if (text == "I") return AircraftClass::I;
  if (text == "II") return AircraftClass::II;
  if (text == "III") return AircraftClass::III;
  if (text == "IV") return AircraftClass::IV;
  throw std::invalid_argument("aircraft class: '" + text +
                              "' is not one of I, II, III, IV (MIL-F-8785C 1.3; for II-C / II-L use II and "
                              "carrier_based)");
}

FlightPhase parse_flight_phase(const std::string& text) {
  if (text == "A") return FlightPhase::A;
  if (text == "B") return FlightPhase::B;
  if (text == "C") return FlightPhase::C;
  throw std::invalid_argument("flight phase category: '" + text + "' is not one of A, B, C (MIL-F-8785C 1.5)");
}

std::string to_string(AircraftClass c) {
  switch (c) {
    case AircraftClass::I: return "I";
    case AircraftClass::II: return "II";
    case AircraftClass::III: return "III";
    case AircraftClass::IV: return "IV";
  }
  return "?";
}

std::string to_string(FlightPhase p) {
  switch (p) {
    case FlightPhase::A: return "A";
    case FlightPhase::B: return "B";
    case FlightPhase::C: return "C";
  }
  return "?";
}

ModeQualities assess_mode(const aero::Mode& mode, AircraftClass aircraft_class, FlightPhase phase,
                          const FlyingQualitiesOptions& options) {
  if (options.combat_or_ground_attack && phase != FlightPhase::A)
    throw std::invalid_argument("assess_mode: combat_or_ground_attack set with Category " + to_string(phase) +
                                "; CO and GA are Category A flight phases (MIL-F-8785C 1.5)");
  if (options.dutch_roll_phi_over_beta &&
      !(std::isfinite(*options.dutch_roll_phi_over_beta) && *options.dutch_roll_phi_over_beta >= 0.0))
    throw std::invalid_argument("assess_mode: dutch_roll_phi_over_beta must be finite and >= 0, got " +
                                std::to_string(*options.dutch_roll_phi_over_beta));
  if (!std::isfinite(mode.eigenvalue.real()) || !std::isfinite(mode.eigenvalue.imag()) ||
      !std::isfinite(mode.wn_rad_s) || !std::isfinite(mode.zeta))
    throw std::invalid_argument("assess_mode: mode '" + mode.name + "' has a non-finite eigenvalue, wn or zeta");

  ModeQualities q;
  q.mode = mode.name;
  const Context c{aircraft_class, phase, options};
  const bool real_only = mode.name == "roll_subsidence" || mode.name == "spiral";
  if (real_only && mode.oscillatory) {
    q.deciding_requirement = "'" + mode.name +
                             "' is an oscillatory pair: a coupled roll-spiral oscillation (MIL-F-8785C 3.3.1.4), "
                             "not checked";
    q.notes.push_back(q.deciding_requirement);
    return q;
  }
  if (mode.name == "phugoid") phugoid(mode, q);
  else if (mode.name == "short_period") short_period(mode, c, q);
  else if (mode.name == "dutch_roll") dutch_roll(mode, c, q);
  else if (mode.name == "roll_subsidence") roll_mode(mode, c, q);
  else if (mode.name == "spiral") spiral(mode, c, q);
  else {
    q.deciding_requirement = "'" + mode.name +
                             "': no MIL-F-8785C modal requirement (checked are short_period, phugoid, dutch_roll, "
                             "roll_subsidence, spiral)";
    return q;
  }
  settle(q);
  return q;
}

std::vector<ModeQualities> assess_modes(const std::vector<aero::Mode>& modes, AircraftClass aircraft_class,
                                        FlightPhase phase, const FlyingQualitiesOptions& options) {
  std::vector<ModeQualities> out;
  out.reserve(modes.size());
  for (const auto& m : modes) out.push_back(assess_mode(m, aircraft_class, phase, options));
  return out;
}

std::optional<int> worst_level(const std::vector<ModeQualities>& qualities) {
  std::optional<int> worst;
  for (const auto& q : qualities)
    if (q.level && (!worst || *q.level > *worst)) worst = q.level;
  return worst;
}

double dutch_roll_phi_over_beta(const aero::Mode& dutch_roll, const std::vector<std::string>& state_names,
                                double V_ref_m_s) {
  if (static_cast<std::size_t>(dutch_roll.eigenvector.size()) != state_names.size())
    throw std::invalid_argument("dutch_roll_phi_over_beta: eigenvector has " +
                                std::to_string(dutch_roll.eigenvector.size()) + " entries but " +
                                std::to_string(state_names.size()) + " state names were given");
  const auto index = [&](const std::string& n) -> long {
    const auto it = std::find(state_names.begin(), state_names.end(), n);
    return it == state_names.end() ? -1 : static_cast<long>(it - state_names.begin());
  };
  const long i_phi = index("phi"), i_beta = index("beta"), i_v = index("v");
  if (i_phi < 0) throw std::invalid_argument("dutch_roll_phi_over_beta: no state named 'phi'");
  double beta = 0.0;
  if (i_beta >= 0) {
    beta = std::abs(dutch_roll.eigenvector(i_beta));
  } else if (i_v >= 0) {
    if (!(V_ref_m_s > 0.0) || !std::isfinite(V_ref_m_s))
      throw std::invalid_argument("dutch_roll_phi_over_beta: V_ref_m_s must be > 0 and finite, got " +
                                  std::to_string(V_ref_m_s));
    beta = std::abs(dutch_roll.eigenvector(i_v)) / V_ref_m_s;
  } else {
    throw std::invalid_argument("dutch_roll_phi_over_beta: no state named 'beta' or 'v'");
  }
  if (!(beta > 0.0))
    throw std::invalid_argument("dutch_roll_phi_over_beta: the sideslip component of mode '" + dutch_roll.name +
                                "' is zero");
  return std::abs(dutch_roll.eigenvector(i_phi)) / beta;
}

}  // namespace control
