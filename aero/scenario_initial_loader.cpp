// Readers of an aircraft's initial condition in a scenario: an explicit state
// (with the controls held at t = 0) or a trim request (format in
// aero/scenario_loader.h).
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <string>
#include <vector>

#include "aero/atmosphere.h"
#include "aero/rotation.h"
#include "aero/scenario_loader_detail.h"
#include "aero/yaml_fields.h"

namespace aero {
namespace scenario_detail {

using namespace yaml_fields;

namespace {

const Alts kU = {{"u_m_s", 1.0}, {"u_ft_s", kFt}, {"u_kt", kKt}};
const Alts kV = {{"v_m_s", 1.0}, {"v_ft_s", kFt}, {"v_kt", kKt}};
const Alts kW = {{"w_m_s", 1.0}, {"w_ft_s", kFt}, {"w_kt", kKt}};
const Alts kP = {{"p_rad_s", 1.0}, {"p_deg_s", kDeg}};
const Alts kQ = {{"q_rad_s", 1.0}, {"q_deg_s", kDeg}};
const Alts kR = {{"r_rad_s", 1.0}, {"r_deg_s", kDeg}};
const Alts kPhi = {{"phi_rad", 1.0}, {"phi_deg", kDeg}};
const Alts kTheta = {{"theta_rad", 1.0}, {"theta_deg", kDeg}};
const Alts kPsi = {{"psi_rad", 1.0}, {"psi_deg", kDeg}};

const Alts kDe = {{"delta_e_rad", 1.0}, {"delta_e_deg", kDeg}};
const Alts kDa = {{"delta_a_rad", 1.0}, {"delta_a_deg", kDeg}};
const Alts kDr = {{"delta_r_rad", 1.0}, {"delta_r_deg", kDeg}};
const Alts kThrust = {{"thrust_N", 1.0}, {"thrust_lb", kLbf}};

const Alts kSpeed = {{"speed_m_s", 1.0}, {"speed_kt", kKt}, {"speed_ft_s", kFt}, {"speed_km_h", 1.0 / 3.6},
                     {"mach", kMachMarker}};
const Alts kGamma = {{"gamma_rad", 1.0}, {"gamma_deg", kDeg}};
const Alts kBank = {{"bank_rad", 1.0}, {"bank_deg", kDeg}};
const Alts kTurnRate = {{"turn_rate_rad_s", 1.0}, {"turn_rate_deg_s", kDeg}};
const Alts kHeading = {{"heading_rad", 1.0}, {"heading_deg", kDeg}};

}  // namespace

// ---- states -------------------------------------------------------------------------------------------

namespace {

Controls read_controls(const Section& s, const Aircraft& ac) {
  const Reader& r = s.reader();
  Controls c{0.0, 0.0, 0.0, ac.thrust.reference_N};
  const std::pair<const Alts*, std::pair<double Controls::*, const SurfaceLimits*>> surfaces[] = {
      {&kDe, {&Controls::delta_e_rad, &ac.limits.elevator}},
      {&kDa, {&Controls::delta_a_rad, &ac.limits.aileron}},
      {&kDr, {&Controls::delta_r_rad, &ac.limits.rudder}}};
  for (const auto& [alts, target] : surfaces) {
    const Quantity q = s.quantity(*alts, false, 0.0, "the deflection held at t = 0");
    const SurfaceLimits& lim = *target.second;
    if (q.si < lim.min_rad - 1e-12 || q.si > lim.max_rad + 1e-12) {
      fail_at(r, q,
              "lies outside the aircraft file's limits [" + fmt(lim.min_rad / kDeg) + ", " + fmt(lim.max_rad / kDeg) +
                  "] deg",
              "give a deflection inside the limits of " + ac.source_file);
    }
    c.*(target.first) = q.si;
  }
  const Quantity T = s.quantity(kThrust, false, ac.thrust.reference_N, "the thrust held at t = 0");
  if (T.present && ac.thrust.max_N > ac.thrust.min_N && (T.si < ac.thrust.min_N || T.si > ac.thrust.max_N)) {
    fail_at(r, T, "lies outside the aircraft file's thrust range [" + fmt(ac.thrust.min_N) + ", " + fmt(ac.thrust.max_N) + "] N",
            "give a thrust inside the range of " + ac.source_file);
  }
  c.thrust_N = T.si;
  return c;
}

}  // namespace

/// `ac` null: a rigid body (no controls, nothing required).
StateRead read_state(const Section& init, const Aircraft* ac) {
  std::vector<std::string> known =
      keys_of({&kNorth, &kEast, &kAltitude, &kU, &kV, &kW, &kP, &kQ, &kR, &kPhi, &kTheta, &kPsi});
  if (ac) known.emplace_back("controls");
  const Section s = *init.sub("state", known, "the initial state (position, velocity, rates, attitude)", true);
  const Reader& r = s.reader();
  StateRead out;
  const Quantity n = s.quantity(kNorth, false, 0.0, "the north position");
  const Quantity e = s.quantity(kEast, false, 0.0, "the east position");
  out.altitude = s.quantity(kAltitude, ac != nullptr, 0.0, "the altitude");
  if (ac) require_isa(r, out.altitude);
  const Quantity u = s.quantity(kU, ac != nullptr, 0.0, "the body-axis velocity u (forward)");
  if (ac && !(u.si > 0.0)) fail_at(r, u, "must be > 0 for an aircraft (it flies forward)", "give the forward speed u_m_s > 0");
  const Quantity v = s.quantity(kV, false, 0.0, "the body-axis velocity v (right)");
  const Quantity w = s.quantity(kW, false, 0.0, "the body-axis velocity w (down)");
  const Quantity p = s.quantity(kP, false, 0.0, "the roll rate");
  const Quantity q = s.quantity(kQ, false, 0.0, "the pitch rate");
  const Quantity rr = s.quantity(kR, false, 0.0, "the yaw rate");
  const Quantity phi = s.quantity(kPhi, false, 0.0, "the bank angle");
  const Quantity theta = s.quantity(kTheta, false, 0.0, "the pitch angle");
  const Quantity psi = s.quantity(kPsi, false, 0.0, "the heading");
  require_abs_below(r, phi, M_PI + 1e-12, "180 deg");
  require_abs_below(r, theta, M_PI / 2 + 1e-12, "90 deg");
  require_abs_below(r, psi, 2 * M_PI + 1e-12, "360 deg");
  out.state.p_N_m = {n.si, e.si, -out.altitude.si};
  out.state.q_NB = quaternion_from_euler({phi.si, theta.si, psi.si});
  out.state.v_B_m_s = {u.si, v.si, w.si};
  out.state.w_B_rad_s = {p.si, q.si, rr.si};
  if (ac) {
    out.controls = Controls{0.0, 0.0, 0.0, ac->thrust.reference_N};
    if (const auto c = s.sub("controls", keys_of({&kDe, &kDa, &kDr, &kThrust}), "the controls held at t = 0", false)) {
      out.controls = read_controls(*c, *ac);
    }
  }
  return out;
}

// ---- trim ------------------------------------------------------------------------------------------------

/// Returns the trim altitude quantity (for the ground check).
double read_trim(const Section& init, const Aircraft& ac, AircraftInitial& out) {
  const Section s = *init.sub("trim",
                              keys_of({&kSpeed, &kAltitude, &kGamma, &kBank, &kTurnRate, &kHeading, &kNorth, &kEast},
                                      {"mode"}),
                              "the trim request (mode, speed, altitude, ...)", true);
  const Reader& r = s.reader();
  TrimRequest t = reference_trim_request(ac);
  const bool has_turn = present(s, kBank) || present(s, kTurnRate);
  const bool has_gamma = present(s, kGamma) != nullptr;
  const std::string inferred = has_turn ? "turn" : (has_gamma || ac.reference.gamma_rad != 0.0) ? "climb" : "level";
  const std::string mode = s.choice("mode", {"level", "climb", "turn"}, inferred, "trim mode");
  t.mode = parse_trim_mode(mode);
  const YAML::Mark mode_mark = s.key_mark("mode");

  const Quantity h = s.quantity(kAltitude, false, ac.reference.altitude_m, "the trim altitude");
  require_isa(r, h);
  t.altitude_m = h.si;
  Quantity V = s.quantity(kSpeed, false, ac.reference.V_m_s, "the true airspeed of the trim");
  if (V.present) {
    require_positive(r, V, "give the true airspeed (> 0)");
    if (V.to_si == kMachMarker) V.si *= isa1976(h.si).a_m_s;
  }
  t.V_m_s = V.si;

  const Quantity g = s.quantity(kGamma, false, 0.0, "the flight-path angle");
  if (g.present) require_abs_below(r, g, M_PI / 2 - 1e-9, "90 deg");
  if (t.mode == TrimMode::Level) {
    if (g.present) {
      fail_at(r, g, "does not apply to mode level (level flight has gamma = 0)", "use 'mode: climb', or remove it");
    }
    t.gamma_rad = 0.0;
  } else if (t.mode == TrimMode::Climb) {
    if (!g.present && ac.reference.gamma_rad == 0.0) {
      r.fail(mode_mark, s.field("gamma_deg"), "missing (mode climb needs the flight-path angle)",
             "add 'gamma_deg: <angle>' (positive = climbing), or use 'mode: level'");
    }
    t.gamma_rad = g.present ? g.si : ac.reference.gamma_rad;
  } else {
    t.gamma_rad = g.si;  // a turn: level unless a spiral is asked for
  }

  const Quantity bank = s.quantity(kBank, false, 0.0, "the bank angle of the turn");
  const Quantity rate = s.quantity(kTurnRate, false, 0.0, "the turn rate (psi_dot, positive = right)");
  if (t.mode != TrimMode::Turn) {
    const Quantity& q = bank.present ? bank : rate;
    if (q.present) fail_at(r, q, "does not apply to mode " + mode + " (only a turn has a bank or turn rate)", "use 'mode: turn', or remove it");
  } else {
    if (bank.present && rate.present) {
      const Quantity& second = line_of(bank.mark) > line_of(rate.mark) ? bank : rate;
      fail_at(r, second, "a turn is given by its bank angle or its turn rate, not both", "keep one of them");
    }
    if (!bank.present && !rate.present) {
      r.fail(mode_mark, s.field("bank_deg"), "missing (mode turn needs bank_deg or turn_rate_deg_s)",
             "add 'bank_deg: 30' or 'turn_rate_deg_s: 3'");
    }
    t.turn_by_bank = bank.present;
    if (bank.present) require_abs_below(r, bank, M_PI / 2 - 1e-3, "90 deg");
    if (rate.present) require_abs_below(r, rate, 1.0, "1 rad/s (57 deg/s)");
    t.bank_rad = bank.si;
    t.turn_rate_rad_s = rate.si;
  }
  const Quantity hdg = s.quantity(kHeading, false, 0.0, "the heading of the trimmed aircraft");
  require_abs_below(r, hdg, 2 * M_PI + 1e-12, "360 deg");
  t.heading_rad = hdg.si;
  out.north_m = s.quantity(kNorth, false, 0.0, "the north position of the trimmed aircraft").si;
  out.east_m = s.quantity(kEast, false, 0.0, "the east position of the trimmed aircraft").si;
  out.kind = InitialKind::Trim;
  out.trim = t;
  return h.si;
}


}  // namespace scenario_detail
}  // namespace aero
