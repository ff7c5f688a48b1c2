#include "aero/scenario_loader.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <map>
#include <optional>
#include <sstream>
#include <utility>
#include <vector>

#include "aero/aircraft_loader.h"
#include "aero/atmosphere.h"
#include "aero/rotation.h"
#include "aero/scenario_loader_detail.h"
#include "aero/yaml_fields.h"

namespace aero {

namespace scenario_detail {

using namespace yaml_fields;

std::string fmt(double x) {
  std::ostringstream s;
  s.precision(6);
  s << x;
  return s.str();
}

// ---- unit alternatives --------------------------------------------------------------------------

const Alts kNorth = {{"north_m", 1.0}, {"north_ft", kFt}};
const Alts kEast = {{"east_m", 1.0}, {"east_ft", kFt}};
const Alts kAltitude = {{"altitude_m", 1.0}, {"altitude_ft", kFt}};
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

const Alts kAmpSurface = {{"amplitude_rad", 1.0}, {"amplitude_deg", kDeg}};
const Alts kAmpThrust = {{"amplitude_N", 1.0}, {"amplitude_lb", kLbf}};
const Alts kPointsSurface = {{"points_rad", 1.0}, {"points_deg", kDeg}};
const Alts kPointsThrust = {{"points_N", 1.0}, {"points_lb", kLbf}};


bool valid_id(const std::string& s) {
  return !s.empty() && std::all_of(s.begin(), s.end(), [](unsigned char c) {
    return std::isalnum(c) || c == '_' || c == '-' || c == '.';
  });
}

/// The first present alternative (nullptr when none); no checks.
const Section::Entry* present(const Section& s, const Alts& alts) {
  for (const auto& a : alts) {
    if (const auto* e = s.find(a.key)) return e;
  }
  return nullptr;
}

/// The one present alternative (nullptr when none); fails, as Section::quantity
/// does, when two spellings of the same quantity are given.
const Section::Entry* one_of(const Section& s, const Alts& alts) {
  const Section::Entry* used = nullptr;
  for (const auto& a : alts) {
    const Section::Entry* e = s.find(a.key);
    if (!e) continue;
    if (used) {
      s.reader().fail(e->key_node.Mark(), s.field(e->key),
                      "gives the same quantity as '" + s.field(used->key) + "' (line " +
                          std::to_string(line_of(used->key_node.Mark())) + ")",
                      "keep exactly one of " + alt_names(alts));
    }
    used = e;
  }
  return used;
}

void require_at_least(const Reader& r, const Quantity& q, double min, const std::string& fix) {
  if (q.si < min) fail_at(r, q, "must be >= " + fmt(min), fix);
}

void require_abs_below(const Reader& r, const Quantity& q, double limit_rad, const std::string& text) {
  if (!(std::abs(q.si) <= limit_rad)) fail_at(r, q, "must lie between -" + text + " and " + text, "check the unit suffix (_deg or _rad)");
}

void require_isa(const Reader& r, const Quantity& q) {
  if (!isa1976_in_range(q.si)) {
    fail_at(r, q, "is outside the ISA 1976 atmosphere (-5000 m .. 86000 m)",
            "give an altitude inside the standard atmosphere, in the unit the key names");
  }
}

/// Names registered so far (all bodies share one namespace), with their lines.
using NameTable = std::map<std::string, int>;

std::string read_name(const Section& s, NameTable& names) {
  const Reader& r = s.reader();
  const std::string name = s.string("name", true, "add 'name: <id>' (letters, digits, _ . -), unique in the scenario");
  const YAML::Mark m = s.find("name")->value.Mark();
  if (!valid_id(name)) {
    r.fail(m, s.field("name"), "'" + name + "' is not a valid id", "use only letters, digits, '_', '-' and '.'");
  }
  const auto it = names.find(name);
  if (it != names.end()) {
    r.fail(m, s.field("name"), "'" + name + "' is used twice (first on line " + std::to_string(it->second) + ")",
           "give every aircraft and rigid body its own name");
  }
  names.emplace(name, line_of(m));
  return name;
}

// ---- states -------------------------------------------------------------------------------------------

struct StateRead {
  RigidBodyState state;
  Controls controls;
  Quantity altitude;
};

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

// ---- inputs --------------------------------------------------------------------------------------------

std::vector<TablePoint> read_points(const Section& s, const Alts& alts) {
  const Reader& r = s.reader();
  const Section::Entry* e = one_of(s, alts);
  if (!e) {
    r.fail(s.mark(), s.field(alts.front().key), "missing (required for type table)",
           "add '" + std::string(alts.front().key) + ": [[t_s, value], ...]' (or " + alt_names(alts) + ")");
  }
  double to_si = 1.0;
  for (const auto& a : alts) {
    if (e->key == a.key) to_si = a.to_si;
  }
  const List pts = *s.list(e->key, true, "[t_s, value] pairs", "");
  const std::string f = pts.path;
  if (pts.size() == 0) r.fail(pts.node.Mark(), f, "has no points", "give at least one [t_s, value] pair");
  std::vector<TablePoint> out;
  for (std::size_t i = 0; i < pts.size(); ++i) {
    const YAML::Node p = pts.at(i);
    const std::string fi = pts.field(i);
    if (!p.IsSequence() || p.size() != 2) {
      r.fail(p.Mark(), fi, "must be a pair [t_s, value], got " + describe_kind(p) +
                               (p.IsSequence() ? " of " + std::to_string(p.size()) + " entries" : std::string()),
             "write each point as [time in s, value]");
    }
    TablePoint tp;
    tp.t_s = read_number(r, p[0], p.Mark(), fi, "the time in s");
    tp.value = read_number(r, p[1], p.Mark(), fi, "the value") * to_si;
    if (!out.empty() && !(tp.t_s > out.back().t_s)) {
      r.fail(p[0].Mark(), fi, "time " + p[0].Scalar() + " s does not increase (previous point at " +
                                  fmt(out.back().t_s) + " s)",
             "list the points with strictly increasing times");
    }
    out.push_back(tp);
  }
  return out;
}

/// The keys a signal of this type on this channel takes.
std::vector<std::string> signal_keys(std::optional<InputChannel> channel, std::optional<SignalType> type) {
  std::vector<std::string> k = {"channel", "type"};
  const bool thrust = channel == InputChannel::Thrust, surface = channel && !thrust;
  const bool table = type == SignalType::Table, other = type && !table;
  for (const Alts* g : {&kAmpSurface, &kAmpThrust, &kPointsSurface, &kPointsThrust}) {
    const bool is_thrust = g == &kAmpThrust || g == &kPointsThrust;
    const bool is_points = g == &kPointsSurface || g == &kPointsThrust;
    if ((thrust && !is_thrust) || (surface && is_thrust) || (table && !is_points) || (other && is_points)) continue;
    for (const auto& a : *g) k.emplace_back(a.key);
  }
  if (!table) k.emplace_back("t_start_s");
  if (!type || type == SignalType::Doublet) k.emplace_back("width_s");
  if (!type || type == SignalType::Triangle) {
    k.emplace_back("rise_s");
    k.emplace_back("fall_s");
  }
  return k;
}

/// The scalar under `key` of a mapping node, when there is one (a peek before validation).
std::string peek(const YAML::Node& node, const char* key) {
  if (!node.IsMap()) return {};
  for (auto it = node.begin(); it != node.end(); ++it) {
    if (it->first.IsScalar() && it->first.Scalar() == key && it->second.IsScalar()) return it->second.Scalar();
  }
  return {};
}

InputSignal read_input(const Reader& r, const YAML::Node& node, const std::string& path) {
  // Unknown keys are suggested from the keys that fit the entry's channel and type, when those are readable.
  const std::vector<std::string> suggest =
      signal_keys(parse_input_channel(peek(node, "channel")), parse_signal_type(peek(node, "type")));
  const Section s(r, node, path, node.Mark(), signal_keys(std::nullopt, std::nullopt),
                  "signal fields (channel, type, amplitude_rad, ...)", suggest);
  const std::string ch = s.choice("channel", input_channel_names(), "", "control channel");
  const std::string ty = s.choice("type", signal_type_names(), "", "signal type");
  const InputChannel channel = *parse_input_channel(ch);
  const SignalType type = *parse_signal_type(ty);
  const bool thrust = channel == InputChannel::Thrust;
  const Alts& amp = thrust ? kAmpThrust : kAmpSurface;
  const Alts& pts = thrust ? kPointsThrust : kPointsSurface;
  s.only(signal_keys(channel, type), "type " + ty + " on channel " + ch);

  InputSignal sig;
  sig.channel = channel;
  sig.type = type;
  if (type == SignalType::Table) {
    sig.points = read_points(s, pts);
  } else {
    sig.amplitude = s.quantity(amp, true, 0.0, std::string("the signal amplitude (") + si_unit(channel) + ")").si;
    const Quantity t0 = s.quantity({{"t_start_s", 1.0}}, false, 0.0, "the start time in s");
    require_at_least(r, t0, 0.0, "start the signal at t >= 0 s");
    sig.t_start_s = t0.si;
  }
  if (type == SignalType::Doublet) {
    const Quantity w = s.quantity({{"width_s", 1.0}}, true, 0.0, "the length of each half of the doublet in s");
    require_positive(r, w, "give the doublet's half width in s (> 0)");
    sig.width_s = w.si;
  }
  if (type == SignalType::Triangle) {
    const Quantity up = s.quantity({{"rise_s", 1.0}}, true, 0.0, "the ramp-up time in s");
    const Quantity down = s.quantity({{"fall_s", 1.0}}, true, 0.0, "the ramp-down time in s");
    require_at_least(r, up, 0.0, "give the ramp-up time in s (>= 0)");
    require_at_least(r, down, 0.0, "give the ramp-down time in s (>= 0)");
    if (!(up.si + down.si > 0.0)) fail_at(r, down, "rise_s + fall_s must be > 0", "give the triangle a duration");
    sig.rise_s = up.si;
    sig.fall_s = down.si;
  }
  try {
    validate(sig);
  } catch (const std::invalid_argument& e) {
    r.fail(node.Mark(), path, e.what(), "correct the signal");
  }
  return sig;
}

ActuatorSettings read_actuators(const Section& ac) {
  ActuatorSettings out;
  const auto s = ac.sub("actuators", {"lag_s", "use_rate_limits"}, "actuator settings", false);
  if (!s) return out;
  const Reader& r = s->reader();
  out.use_rate_limits = s->boolean("use_rate_limits", true, "apply the aircraft file's rate limits");
  const Section::Entry* e = s->find("lag_s");
  if (!e) return out;
  double* targets[] = {&out.lag_delta_e_s, &out.lag_delta_a_s, &out.lag_delta_r_s, &out.lag_thrust_s};
  if (e->value.IsMap()) {
    const Section lag = *s->sub("lag_s", input_channel_names(), "lag time constants per channel (s)", true);
    for (std::size_t i = 0; i < 4; ++i) {
      const std::string& ch = input_channel_names()[i];
      const Quantity q = lag.quantity({{ch.c_str(), 1.0}}, false, 0.0, "the " + ch + " lag time constant in s");
      require_at_least(r, q, 0.0, "give a time constant >= 0 s (0: no lag)");
      *targets[i] = q.si;
    }
  } else {
    const Quantity q = s->quantity({{"lag_s", 1.0}}, true, 0.0,
                                   "the lag time constant in s (or a mapping per channel: {delta_e: 0.05, ...})");
    require_at_least(r, q, 0.0, "give a time constant >= 0 s (0: no lag)");
    for (double* t : targets) *t = q.si;
  }
  return out;
}

// ---- bodies ------------------------------------------------------------------------------------------------

struct BodyStart {
  std::string field;
  YAML::Mark mark;
  double altitude_m;
};

ScenarioAircraft read_aircraft_entry(const Reader& r, const YAML::Node& node, const std::string& path,
                                     const std::filesystem::path& base_dir, NameTable& names,
                                     std::vector<BodyStart>& starts) {
  const Section s(r, node, path, node.Mark(), {"name", "file", "model", "initial", "inputs", "actuators", "controllers"},
                  "aircraft fields (name, file, model, initial, inputs, actuators, controllers)");
  ScenarioAircraft out;
  out.name = read_name(s, names);
  out.file = s.string("file", true, "add 'file: aircraft/<name>.yaml' (relative to this scenario's directory)");
  const YAML::Mark file_mark = s.find("file")->value.Mark();
  std::filesystem::path p(out.file);
  if (p.is_relative()) p = base_dir / p;
  out.resolved_file = p.lexically_normal().string();
  try {
    out.aircraft = load_aircraft(out.resolved_file);
  } catch (const LoadError& e) {
    std::string where = e.file();
    if (e.line() > 0) where += ":" + std::to_string(e.line());
    where += ": ";
    if (!e.field().empty()) where += "field '" + e.field() + "': ";
    std::string fix = e.fix().empty() ? "correct the aircraft file, or the path" : e.fix();
    if (e.line() == 0 && e.field().empty() && e.file() == out.resolved_file) {  // missing, a directory, unreadable
      fix = "check the path; a relative path starts at the scenario file's directory (" + base_dir.string() + ")";
    }
    r.fail(file_mark, s.field("file"), "the aircraft file does not load: " + where + e.reason(), fix);
  }
  const std::string model = s.choice("model", {"auto", "perturbation", "coefficient"}, "auto", "aero model");
  out.model = parse_aero_model_kind(model);
  if (out.model == AeroModelKind::Coefficient && !out.aircraft.coefficients) {
    r.fail(s.find("model")->value.Mark(), s.field("model"),
           "model coefficient needs an aircraft file with 'form: coefficients' (" + out.resolved_file +
               " has form cook_dimensionless)",
           "use 'model: perturbation' or 'model: auto'");
  }

  // initial
  out.initial.trim = reference_trim_request(out.aircraft);
  double start_alt = out.aircraft.reference.altitude_m;
  YAML::Mark start_mark = s.mark();
  std::string start_field = s.path();
  if (const auto init = s.sub("initial", {"trim", "state", "perturbation"},
                              "the initial condition (trim or state; a perturbation of a trim)", false)) {
    start_mark = init->mark();
    const auto* t = init->find("trim");
    const auto* st = init->find("state");
    if (t && st) {
      r.fail(st->key_node.Mark(), init->field("state"), "cannot be given together with 'trim' (line " +
                                                            std::to_string(line_of(t->key_node.Mark())) + ")",
             "start either from a trim or from an explicit state");
    }
    if (!t && !st) {
      r.fail(init->mark(), init->path(), "needs 'trim:' or 'state:'",
             "add 'trim: {mode: level}' or a 'state:' mapping, or remove 'initial' to trim at the reference");
    }
    if (t) {
      start_alt = read_trim(*init, out.aircraft, out.initial);
      start_field = init->field("trim");
      out.initial.perturbation = read_perturbation(*init);
    } else {
      if (const auto* pe = init->find("perturbation")) {
        r.fail(pe->key_node.Mark(), init->field("perturbation"), "applies to a trim, not to an explicit state",
               "add the offsets to the state itself, or start from 'trim:'");
      }
      const StateRead sr = read_state(*init, &out.aircraft);
      out.initial.kind = InitialKind::State;
      out.initial.state = sr.state;
      out.initial.controls = sr.controls;
      start_alt = sr.altitude.si;
      start_field = sr.altitude.field;
      start_mark = sr.altitude.mark;
    }
  }
  starts.push_back({start_field, start_mark, start_alt});

  if (const auto in = s.list("inputs", false, "input signals", "")) {
    for (std::size_t i = 0; i < in->size(); ++i) out.inputs.signals.push_back(read_input(r, in->at(i), in->field(i)));
  }
  out.actuators = read_actuators(s);
  out.controllers = read_controllers(s);
  return out;
}

ScenarioRigidBody read_rigid_body(const Reader& r, const YAML::Node& node, const std::string& path, NameTable& names,
                                  std::vector<BodyStart>& starts) {
  std::vector<std::string> known = {"name", "initial"};
  for (const auto& m : mass_property_keys()) known.push_back(m);
  const Section s(r, node, path, node.Mark(), known, "rigid-body fields (name, mass_kg, Ixx_kg_m2, ..., initial)");
  ScenarioRigidBody out;
  out.name = read_name(s, names);
  out.mass = read_mass_properties(s, "rigid body");
  if (const auto init = s.sub("initial", {"state"}, "the initial state", false)) {
    const StateRead sr = read_state(*init, nullptr);
    out.initial = sr.state;
    starts.push_back({sr.altitude.present ? sr.altitude.field : init->field("state"),
                      sr.altitude.present ? sr.altitude.mark : init->mark(), sr.altitude.si});
  } else {
    starts.push_back({s.path(), s.mark(), 0.0});
  }
  return out;
}

Scenario read_scenario(const Reader& r, const YAML::Node& doc, const std::filesystem::path& base_dir) {
  const Section root(r, doc, "", doc.Mark(),
                     {"name", "description", "aircraft", "rigid_bodies", "wind", "simulation", "output"},
                     "scenario sections (aircraft, simulation, ...)");
  Scenario sc;
  sc.source_file = r.file();
  sc.name = root.string("name", false, "write the scenario name as text, or remove the field");
  if (sc.name.empty()) sc.name = std::filesystem::path(r.file()).stem().string();
  sc.description = root.string("description", false, "write the description as text, or remove the field");
  sc.simulation = read_simulation(root);
  sc.wind = read_wind(root);
  sc.output = read_output(root);

  NameTable names;
  std::vector<BodyStart> starts;
  const auto ac = root.list("aircraft", false, "aircraft entries", "");
  if (ac) {
    for (std::size_t i = 0; i < ac->size(); ++i) {
      sc.aircraft.push_back(read_aircraft_entry(r, ac->at(i), ac->field(i), base_dir, names, starts));
    }
  }
  const auto rb = root.list("rigid_bodies", false, "rigid-body entries", "");
  if (rb) {
    for (std::size_t i = 0; i < rb->size(); ++i) {
      sc.rigid_bodies.push_back(read_rigid_body(r, rb->at(i), rb->field(i), names, starts));
    }
  }
  if (sc.aircraft.empty() && sc.rigid_bodies.empty()) {
    r.fail(ac ? ac->mark : doc.Mark(), "aircraft", "the scenario has no bodies (no aircraft and no rigid bodies)",
           "add an 'aircraft:' list entry '- {name: f4c, file: aircraft/f4c.yaml}' or a 'rigid_bodies:' entry");
  }
  const GroundSettings& ground = sc.simulation.world.ground;
  if (ground.enabled) {
    for (const auto& b : starts) {
      if (b.altitude_m < ground.altitude_m) {
        r.fail(b.mark, b.field,
               "starts at altitude " + fmt(b.altitude_m) + " m, below the ground (simulation.world.ground.altitude_m = " +
                   fmt(ground.altitude_m) + " m)",
               "start above the ground, or lower or disable the ground");
      }
    }
  }
  return sc;
}

Scenario load_document(const std::string& text, const std::string& file, const std::filesystem::path& base_dir) {
  const Reader r(file, "write the file as a mapping of sections ('aircraft:', 'simulation:', ...), "
                       "see worlds/README.md");
  const YAML::Node doc = parse_document(r, text, "write a scenario (see worlds/README.md)", "keep one scenario per file");
  try {
    return read_scenario(r, doc, base_dir);
  } catch (const LoadError&) {
    throw;
  } catch (const YAML::Exception& e) {
    r.fail(e.mark, "", std::string("unexpected YAML structure: ") + e.what(), "check the file against the format");
  } catch (const std::exception& e) {
    r.fail(YAML::Mark::null_mark(), "", std::string("invalid scenario data: ") + e.what(),
           "check the file against the format");
  }
}

std::filesystem::path directory_of(const std::string& file) {
  std::filesystem::path d = std::filesystem::path(file).parent_path();
  return d.empty() ? std::filesystem::path(".") : d;
}

}  // namespace scenario_detail

using namespace scenario_detail;

Scenario load_scenario_from_string(const std::string& yaml_text, const std::string& file_name,
                                   const std::string& base_dir) {
  return load_document(yaml_text, file_name, base_dir.empty() ? directory_of(file_name) : std::filesystem::path(base_dir));
}

Scenario load_scenario(const std::string& path) {
  return load_document(read_text_file(path, "a scenario file"), path, directory_of(path));
}

}  // namespace aero
