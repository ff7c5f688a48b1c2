// Readers of an aircraft's input signals and actuator settings in a scenario
// (format in aero/scenario_loader.h and worlds/README.md).
#include <yaml-cpp/yaml.h>

#include <optional>
#include <string>
#include <vector>

#include "aero/scenario_loader_detail.h"
#include "aero/yaml_fields.h"

namespace aero {
namespace scenario_detail {

using namespace yaml_fields;

namespace {

// ---- unit alternatives --------------------------------------------------------------------------

const Alts kAmpSurface = {{"amplitude_rad", 1.0}, {"amplitude_deg", kDeg}};
const Alts kAmpThrust = {{"amplitude_N", 1.0}, {"amplitude_lb", kLbf}};
const Alts kPointsSurface = {{"points_rad", 1.0}, {"points_deg", kDeg}};
const Alts kPointsThrust = {{"points_N", 1.0}, {"points_lb", kLbf}};

}  // namespace

// ---- inputs --------------------------------------------------------------------------------------------

namespace {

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

}  // namespace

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


}  // namespace scenario_detail
}  // namespace aero
