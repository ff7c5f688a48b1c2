// Reader of an aircraft entry's `controllers:` list (format: worlds/README.md,
// "Controllers"; data: aero/controller_spec.h).
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "aero/scenario_loader_detail.h"
#include "aero/yaml_fields.h"

namespace aero {
namespace scenario_detail {

using namespace yaml_fields;

namespace {

const std::vector<std::string> kSasPresets = {"pitch_attitude", "pitch_damper", "roll_damper", "yaw_damper",
                                              "heading_hold", "speed_hold"};
const std::vector<std::string> kTypes = {"sas",        "pitch_attitude", "pitch_damper", "roll_damper", "yaw_damper",
                                         "heading_hold", "speed_hold",   "lqr",          "lq_tracker",  "localization"};
constexpr double kDefaultWashoutS = 1.0;

bool angle_signal(const std::string& n) {
  return n == "theta" || n == "phi" || n == "psi" || n == "alpha" || n == "beta";
}

const std::vector<std::string>& state_names() {
  static const std::vector<std::string> s(measured_signal_names().begin(), measured_signal_names().begin() + 12);
  return s;
}

/// offset / offset_deg (angles) in the signal's SI unit.
double read_offset(const Section& s, const std::string& measured) {
  const Alts alts = angle_signal(measured) ? Alts{{"offset_rad", 1.0}, {"offset_deg", kDeg}} : Alts{{"offset", 1.0}};
  return s.quantity(alts, false, 0.0, "the reference offset from the trim value").si;
}

LoopSpec read_loop_fields(const Section& s, const std::string& measured, InputChannel input, bool washout_default) {
  LoopSpec l;
  l.measured = measured;
  l.input = input;
  l.gain = s.quantity({{"gain", 1.0}}, true, 0.0,
                      "K in u = xi - K z, in the input's unit per signal unit (rad/rad, rad/(rad/s), N/(m/s))")
               .si;
  const Quantity w = s.quantity({{"washout_s", 1.0}}, false, washout_default ? kDefaultWashoutS : 0.0,
                                "the washout time constant in s (0: none)");
  require_at_least(s.reader(), w, 0.0, "give a washout time constant >= 0 s (0: no washout)");
  l.washout_s = w.si;
  l.offset = read_offset(s, measured);
  return l;
}

std::vector<std::string> read_names(const Section& s, const std::string& key, const std::vector<std::string>& known,
                                    const std::string& what) {
  std::vector<std::string> out;
  const auto list = s.list(key, false, what, "");
  if (!list) return out;
  const Reader& r = s.reader();
  for (std::size_t i = 0; i < list->size(); ++i) {
    const YAML::Node n = list->at(i);
    if (!n.IsScalar()) r.fail(list->mark_of(i), list->field(i), "is " + describe_kind(n) + ", not a name", "list names: " + join(known));
    const std::string& name = n.Scalar();
    if (std::find(known.begin(), known.end(), name) == known.end()) {
      const std::string near = closest(name, known);
      r.fail(n.Mark(), list->field(i), "unknown name '" + name + "'" + (near.empty() ? "" : " (did you mean '" + near + "'?)"),
             "use one of " + join(known));
    }
    if (std::find(out.begin(), out.end(), name) != out.end()) {
      r.fail(n.Mark(), list->field(i), "'" + name + "' is listed twice", "list each name once");
    }
    out.push_back(name);
  }
  if (out.empty()) r.fail(list->mark, s.field(key), "is an empty list", "list at least one of " + join(known));
  return out;
}

std::vector<std::pair<std::string, double>> read_weights(const Section& s, const std::string& key,
                                                         const std::vector<std::string>& allowed, bool positive) {
  std::vector<std::pair<std::string, double>> out;
  const auto w = s.sub(key, allowed, key == "Q_diag" ? "state weights by name" : "input weights by name", true);
  const Reader& r = s.reader();
  for (const auto& e : w->entries()) {
    const Quantity q = w->quantity({{e.key.c_str(), 1.0}}, true, 0.0, "a weight (SI units squared inverse)");
    if (positive) {
      require_positive(r, q, "every input the controller drives needs a weight > 0 (R > 0)");
    } else {
      require_at_least(r, q, 0.0, "state weights must be >= 0 (Q >= 0)");
    }
    out.emplace_back(e.key, q.si);
  }
  return out;
}

std::vector<std::pair<std::string, double>> read_setpoint(const Section& s, const std::vector<std::string>& states) {
  std::vector<std::pair<std::string, double>> out;
  std::vector<std::string> keys;
  for (const auto& n : states) {
    if (angle_signal(n)) {
      keys.push_back(n + "_rad");
      keys.push_back(n + "_deg");
    } else {
      keys.push_back(n);
    }
  }
  const auto sp = s.sub("setpoint", keys, "offsets from the trim, by state name", false);
  if (!sp) return out;
  for (const auto& n : states) {
    const std::string rad = n + "_rad", deg = n + "_deg";  // Alt keeps the key's pointer: keep them alive
    const Alts alts = angle_signal(n) ? Alts{{rad.c_str(), 1.0}, {deg.c_str(), kDeg}} : Alts{{n.c_str(), 1.0}};
    const Quantity q = sp->quantity(alts, false, 0.0, "the offset of " + n + " from its trim value");
    if (q.present) out.emplace_back(n, q.si);
  }
  return out;
}

ControllerSpec read_lqr(const Section& s, ControllerSpec c) {
  const Reader& r = s.reader();
  const bool has_sub = s.has("subsystem"), has_states = s.has("states");
  if (has_sub == has_states) {
    r.fail(s.mark(), s.path(), has_sub ? "gives both 'subsystem' and 'states'" : "needs 'subsystem' or 'states'",
           "give 'subsystem: longitudinal | lateral | attitude' or 'states: [u, w, q, theta]' with 'inputs: [...]'");
  }
  if (has_sub) {
    const std::string sub = s.choice("subsystem", {"longitudinal", "lateral", "attitude"}, "", "subsystem");
    if (sub == "longitudinal") {
      c.states = {"u", "w", "q", "theta"};
      c.inputs = {"delta_e", "thrust"};
    } else if (sub == "attitude") {  // the LQ tracker's model (control/lq_tracker.h)
      c.states = {"u", "v", "w", "p", "q", "r", "theta", "phi"};
      c.inputs = {"delta_e", "delta_a", "delta_r", "thrust"};
    } else {
      c.states = {"v", "p", "r", "phi", "psi"};
      c.inputs = {"delta_a", "delta_r"};
    }
    if (s.has("inputs")) c.inputs = read_names(s, "inputs", input_channel_names(), "inputs driven");
  } else {
    c.states = read_names(s, "states", state_names(), "states fed back");
    if (!s.has("inputs")) r.fail(s.mark(), s.field("inputs"), "missing (required with 'states')", "add 'inputs: [delta_e, ...]'");
    c.inputs = read_names(s, "inputs", input_channel_names(), "inputs driven");
  }
  c.Q_diag = read_weights(s, "Q_diag", c.states, false);
  c.R_diag = read_weights(s, "R_diag", c.inputs, true);
  for (const auto& in : c.inputs) {
    if (std::none_of(c.R_diag.begin(), c.R_diag.end(), [&](const auto& w) { return w.first == in; })) {
      r.fail(s.key_mark("R_diag"), s.field("R_diag"), "has no weight for input '" + in + "' (R must be > 0)",
             "add '" + in + ": <weight > 0>'");
    }
  }
  if (c.kind == ControllerKind::Lqr) {
    c.discrete = s.boolean("discrete", true, "design on the exact discretization at the sample period");
    c.setpoint = read_setpoint(s, c.states);
    return c;
  }
  const Quantity h = s.quantity({{"horizon_s", 1.0}}, false, 0.0, "the finite horizon in s (absent: steady state (9))");
  if (h.present) require_positive(r, h, "give a horizon > 0 s, or remove it for the steady-state tracker");
  c.horizon_s = h.si;
  const auto list = s.list("reference", true, "reference steps",
                           "add 'reference: [{t_s: 2, theta_deg: 5}]' (offsets from the trim from t_s on)");
  std::vector<std::string> keys = {"t_s"};
  for (const auto& n : c.states) {
    if (angle_signal(n)) {
      keys.push_back(n + "_rad");
      keys.push_back(n + "_deg");
    } else {
      keys.push_back(n);
    }
  }
  double last_t = -1.0;
  for (std::size_t i = 0; i < list->size(); ++i) {
    const Section e(r, list->at(i), list->field(i), list->mark_of(i), keys, "reference step (t_s and state offsets)");
    ReferenceStep step;
    const Quantity t = e.quantity({{"t_s", 1.0}}, true, 0.0, "the time from which the offsets apply, s");
    require_at_least(r, t, 0.0, "give a time >= 0 s");
    if (!(t.si > last_t)) fail_at(r, t, "reference times must strictly increase", "list the steps in time order");
    last_t = t.si;
    step.t_s = t.si;
    for (const auto& n : c.states) {
      const std::string rad = n + "_rad", deg = n + "_deg";  // Alt keeps the key's pointer: keep them alive
      const Alts alts = angle_signal(n) ? Alts{{rad.c_str(), 1.0}, {deg.c_str(), kDeg}} : Alts{{n.c_str(), 1.0}};
      const Quantity q = e.quantity(alts, false, 0.0, "the offset of " + n + " from its trim value");
      if (q.present) step.offsets.emplace_back(n, q.si);
    }
    c.reference.push_back(step);
  }
  if (c.reference.empty()) r.fail(list->mark, list->path, "is an empty list", "give at least one reference step");
  return c;
}

ControllerSpec read_controller(const Reader& r, const YAML::Node& node, const std::string& path) {
  const std::string type = peek(node, "type");
  std::vector<std::string> keys = {"type", "sample_rate_hz"};
  if (type == "sas") {
    keys.emplace_back("loops");
  } else if (type == "lqr") {
    for (const char* k : {"subsystem", "states", "inputs", "Q_diag", "R_diag", "discrete", "setpoint"}) keys.emplace_back(k);
  } else if (type == "lq_tracker") {
    for (const char* k : {"subsystem", "states", "inputs", "Q_diag", "R_diag", "reference", "horizon_s"}) keys.emplace_back(k);
  } else if (type == "localization") {
    keys.insert(keys.end(), localization_keys().begin(), localization_keys().end());
  } else if (type == "speed_hold") {
    for (const char* k : {"gain", "washout_s", "offset"}) keys.emplace_back(k);
  } else {
    for (const char* k : {"gain", "washout_s", "offset_rad", "offset_deg"}) keys.emplace_back(k);
  }
  const Section s(r, node, path, node.Mark(), keys, "controller fields for type '" + type + "'");
  ControllerSpec c;
  c.type = s.choice("type", kTypes, "", "controller type");
  c.where = r.file() + ":" + std::to_string(line_of(node.Mark())) + ": field '" + path + "'";
  const Quantity rate = s.quantity({{"sample_rate_hz", 1.0}}, false, 0.0, "the sample rate in Hz (absent: every step)");
  if (rate.present) require_positive(r, rate, "give a sample rate > 0 Hz, or remove it to sample every step");
  c.sample_rate_hz = rate.si;

  if (c.type == "lqr" || c.type == "lq_tracker") {
    c.kind = c.type == "lqr" ? ControllerKind::Lqr : ControllerKind::LqTracker;
    return read_lqr(s, c);
  }
  if (c.type == "localization") return read_localization(s, c);
  c.kind = ControllerKind::Sas;
  if (c.type == "sas") {
    const auto loops = s.list("loops", true, "SAS loops", "add 'loops: [{measured: theta, input: delta_e, gain: -0.1}]'");
    if (loops->size() == 0) r.fail(loops->mark, loops->path, "is an empty list", "give at least one loop");
    for (std::size_t i = 0; i < loops->size(); ++i) {
      const YAML::Node ln = loops->at(i);
      const std::string measured = peek(ln, "measured");
      const Section l(r, ln, loops->field(i), ln.Mark(),
                      {"measured", "input", "gain", "washout_s", angle_signal(measured) ? "offset_deg" : "offset",
                       angle_signal(measured) ? "offset_rad" : "offset"},
                      "loop fields (measured, input, gain, washout_s, offset)");
      const std::string m = l.choice("measured", measured_signal_names(), "", "measured signal");
      const std::string in = l.choice("input", input_channel_names(), "", "input driven");
      c.loops.push_back(read_loop_fields(l, m, *parse_input_channel(in), false));
    }
    return c;
  }
  // presets
  const auto preset = [&](const char* measured, InputChannel input, bool washout) {
    c.loops.push_back(read_loop_fields(s, measured, input, washout));
  };
  if (c.type == "pitch_attitude") preset("theta", InputChannel::DeltaE, false);
  if (c.type == "pitch_damper") preset("q", InputChannel::DeltaE, false);
  if (c.type == "roll_damper") preset("p", InputChannel::DeltaA, false);
  if (c.type == "yaw_damper") preset("r", InputChannel::DeltaR, true);
  if (c.type == "heading_hold") preset("psi", InputChannel::DeltaA, false);
  if (c.type == "speed_hold") preset("airspeed", InputChannel::Thrust, false);
  if (!angle_signal(c.loops.front().measured) && (s.has("offset_deg") || s.has("offset_rad"))) {
    r.fail(s.mark(), s.path(), "type " + c.type + " measures a rate and takes no offset", "remove the offset");
  }
  return c;
}

}  // namespace

std::vector<ControllerSpec> read_controllers(const Section& aircraft_entry) {
  std::vector<ControllerSpec> out;
  const auto list = aircraft_entry.list("controllers", false, "controllers", "");
  if (!list) return out;
  for (std::size_t i = 0; i < list->size(); ++i) {
    out.push_back(read_controller(aircraft_entry.reader(), list->at(i), list->field(i)));
  }
  return out;
}

}  // namespace scenario_detail
}  // namespace aero
