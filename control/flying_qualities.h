#pragma once
// Flying-qualities levels of the linear modes by MIL-F-8785C, "Flying
// Qualities of Piloted Airplanes" (5 November 1980), from the eigenvalues
// that aero::modal_analysis() labels (aero/modes.h).
//
// Level 1: adequate for the mission Flight Phase; Level 2: adequate, with
// some increase in pilot workload or degradation of mission effectiveness;
// Level 3: the airplane can be controlled safely (1.5, 3.1.10).  Here level 4
// means "worse than Level 3" (some Level 3 limit is not met).
// Classes (1.3): I small light, II medium weight / low-to-medium
// manoeuvrability, III large heavy, IV high manoeuvrability (fighters: the
// F-4C).  Flight Phase Categories (1.5): A non-terminal, rapid manoeuvring or
// precision tracking (combat, ground attack, refuelling receiver...);
// B non-terminal, gradual (climb, cruise, descent...); C terminal (takeoff,
// approach, landing).
//
// A mode is at level L (1..3) when every limit of level L below is met, and
// at 4 when a Level 3 limit is missed.  "At least" / "at most" limits are
// inclusive: zeta exactly 0.35 meets the Level 1 minimum.
//
// Requirements checked (paragraph numbers of MIL-F-8785C):
//  * 3.2.1.2 phugoid stability: Level 1 zeta_p >= 0.04, Level 2 zeta_p >= 0,
//    Level 3 T2 >= 55 s (time to double, ln 2 / Re(lambda), only when
//    the phugoid diverges).
//  * 3.2.2.1.2 short-period damping, table IV (equivalent zeta_sp):
//      Category A and C: Level 1 0.35..1.30, Level 2 0.25..2.00, Level 3 >= 0.15;
//      Category B:       Level 1 0.30..2.00, Level 2 0.20..2.00, Level 3 >= 0.15.
//    Table IV's footnote (the Level 3 minimum "may be reduced at altitudes
//    above 20,000 ft if approved by the procuring activity") is not modelled.
//    The maxima bite only for zeta_sp > 1, which modal_analysis() never
//    labels (an overdamped short period is two real "unlabelled" roots); a
//    hand-made equivalent-system Mode with zeta > 1 is assessed as given.
//  * 3.3.1.1 lateral-directional (Dutch roll) oscillation, table VI, minimum
//    zeta_d, zeta_d wn_d [rad/s], wn_d [rad/s]:
//      Level 1, Cat A, flight phases CO and GA, class IV:  0.4  / -    / 1.0
//      Level 1, Cat A, classes I, IV:                      0.19 / 0.35 / 1.0
//      Level 1, Cat A, classes II, III:                    0.19 / 0.35 / 0.4
//      Level 1, Cat B, all classes:                        0.08 / 0.15 / 0.4
//      Level 1, Cat C, classes I, II-C, IV:                0.08 / 0.15 / 1.0
//      Level 1, Cat C, classes II-L, III:                  0.08 / 0.10 / 0.4
//      Level 2, all:                                       0.02 / 0.05 / 0.4
//      Level 3, all:                                       0    / -    / 0.4
//    Footnote: the governing damping requirement is the one giving the larger
//    zeta_d, except that zeta_d = 0.7 is the most required of class III: a
//    class III mode with zeta_d >= 0.7 meets the zeta_d wn_d minimum.
//    When wn_d^2 |phi/beta|_d > 20 rad^2/s^2 the zeta_d wn_d minimum rises by
//    0.014 / 0.009 / 0.005 x (wn_d^2 |phi/beta|_d - 20) at Level 1 / 2 / 3
//    (applied only when |phi/beta|_d is given, see FlyingQualitiesOptions).
//    The class III exemption from the wn_d minimum (footnote **, subject to
//    approval and to 3.3.2-3.3.9.4) is not applied.
//  * 3.3.1.2 roll mode, table VII, maximum tau_R = -1 / lambda_R [s]:
//      Cat A, classes I, IV: 1.0 / 1.4 / 10;  Cat A, classes II, III: 1.4 / 3.0 / 10;
//      Cat B, all classes:   1.4 / 3.0 / 10;
//      Cat C, classes I, II-C, IV: 1.0 / 1.4 / 10;  Cat C, II-L, III: 1.4 / 3.0 / 10.
//    A roll root with Re >= 0 has no time constant: worse than Level 3.
//  * 3.3.1.3 spiral stability, table VIII, minimum time to double amplitude
//    of a divergent spiral: Cat A and C 12 / 8 / 4 s, Cat B 20 / 8 / 4 s.
//    A convergent or neutral spiral (Re <= 0) meets Level 1.
//
// Not checked: 3.2.2.1.1 short-period frequency and n/alpha (figures 1-3,
// needs n/alpha, which a mode does not carry), 3.3.1.4 coupled roll-spiral
// oscillation (modes.h leaves such a pair "unlabelled"), all time-response,
// control-power and stick-force requirements.  Modes named anything other
// than the five above ("heading", "altitude", "position", "unlabelled") get
// no level and say so.
#include <optional>
#include <string>
#include <vector>

#include "aero/modes.h"

namespace control {

enum class AircraftClass { I, II, III, IV };
enum class FlightPhase { A, B, C };

/// "I", "II", "III", "IV" (case-sensitive, as the standard writes them);
/// throws std::invalid_argument naming the bad value.  Class II-C / II-L: use
/// "II" and FlyingQualitiesOptions::carrier_based.
AircraftClass parse_aircraft_class(const std::string& text);
/// "A", "B", "C"; throws std::invalid_argument naming the bad value.
FlightPhase parse_flight_phase(const std::string& text);
std::string to_string(AircraftClass c);  ///< "I" .. "IV"
std::string to_string(FlightPhase p);    ///< "A" .. "C"

struct FlyingQualitiesOptions {
  /// Class II only: carrier-based (II-C) rather than land-based (II-L); it
  /// changes the Category C rows of tables VI and VII.  Ignored otherwise.
  bool carrier_based = false;
  /// Category A flight phase is air-to-air combat (CO) or ground attack (GA):
  /// table VI's first row for class IV.  Throws if set with Category B or C.
  bool combat_or_ground_attack = false;
  /// |phi/beta|_d: ratio of the bank-angle and sideslip envelopes in the
  /// Dutch roll (dutch_roll_phi_over_beta() below computes it from the
  /// eigenvector).  When absent the wn_d^2 |phi/beta|_d > 20 increase of the
  /// zeta_d wn_d minimum is not applied and a note says so.  Must be >= 0.
  std::optional<double> dutch_roll_phi_over_beta;
};

enum class LimitKind { Minimum, Maximum };

/// One limit of one level, evaluated.
struct RequirementCheck {
  std::string paragraph;  ///< MIL-F-8785C paragraph, e.g. "3.2.2.1.2"
  std::string quantity;   ///< "zeta_p", "T2_s", "zeta_sp", "zeta_d", "zeta_d*wn_d_rad_s", "wn_d_rad_s",
                          ///< "tau_R_s", "lambda_R_rad_s", "lambda_S_rad_s"
  double value = 0.0;     ///< the mode's value of `quantity`
  double bound = 0.0;     ///< the limit
  LimitKind kind = LimitKind::Minimum;  ///< Minimum: value >= bound meets it; Maximum: value <= bound
  int level = 1;          ///< the level (1..3) this limit belongs to
  bool met = false;
  std::string text;       ///< e.g. "short-period zeta 0.258 < 0.35 (Level 1 minimum, Category A)"
};

struct ModeQualities {
  std::string mode;                ///< aero::Mode::name
  /// 1, 2, 3, or 4 (worse than Level 3); nullopt for a mode these
  /// requirements do not cover.
  std::optional<int> level;
  /// The limit that sets the level: for level L > 1 the most violated
  /// (relative to its bound) Level L-1 limit, for level 1 the Level 1 limit
  /// with the least relative margin.  Absent when level is absent.
  std::optional<RequirementCheck> deciding;
  std::string deciding_requirement;  ///< deciding->text, or why no level is given
  std::vector<RequirementCheck> checks;  ///< every limit evaluated, Level 1 first
  std::vector<std::string> notes;        ///< what was not checked, and why
};

/// Level of one mode by the requirements in the header comment, chosen by
/// mode.name ("short_period", "phugoid", "dutch_roll", "roll_subsidence",
/// "spiral"); uses mode.eigenvalue, wn_rad_s and zeta.
/// Throws std::invalid_argument for a non-finite eigenvalue (naming the mode),
/// combat_or_ground_attack outside Category A, or a negative or non-finite
/// dutch_roll_phi_over_beta.
ModeQualities assess_mode(const aero::Mode& mode, AircraftClass aircraft_class, FlightPhase phase,
                          const FlyingQualitiesOptions& options = {});

/// assess_mode() for each mode, in the given order.
std::vector<ModeQualities> assess_modes(const std::vector<aero::Mode>& modes, AircraftClass aircraft_class,
                                        FlightPhase phase, const FlyingQualitiesOptions& options = {});

/// Worst (largest) level among the assessed modes; nullopt if none has a level.
std::optional<int> worst_level(const std::vector<ModeQualities>& qualities);

/// |phi/beta|_d = |x_phi| / |x_beta| from the Dutch roll eigenvector x (in
/// the order of state_names), with beta = x_"beta" if that state exists, else
/// the linearised sideslip x_"v" / V_ref_m_s (beta = asin(v / V), d beta / d v
/// = 1 / V at beta = 0).  Both in rad, so the ratio has no unit.
/// Throws std::invalid_argument when the vector and names differ in size,
/// "phi" or both "beta" and "v" are missing, V_ref_m_s <= 0 (needed with v), or the sideslip
/// component is zero.
double dutch_roll_phi_over_beta(const aero::Mode& dutch_roll, const std::vector<std::string>& state_names,
                                double V_ref_m_s);

}  // namespace control
