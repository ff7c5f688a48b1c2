// Readers of a scenario's wind, simulation and output sections (the file
// format is in aero/scenario_loader.h).
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <string>

#include "aero/atmosphere.h"
#include "aero/derived_quantities.h"
#include "aero/scenario_loader_detail.h"
#include "aero/yaml_fields.h"

namespace aero {
namespace scenario_detail {

using namespace yaml_fields;

namespace {

constexpr double kMaxSteps = 1e8;
const Alts kMinAirspeed = {{"min_airspeed_m_s", 1.0}, {"min_airspeed_kt", kKt}};
const Alts kMaxSaturation = {{"max_saturation_s", 1.0}};

GuardSettings read_guards(const Section& sim) {
  GuardSettings g;
  const auto s = sim.sub("guards", keys_of({&kMinAirspeed, &kMaxSaturation}, {"on_validity"}),
                         "the runtime guards (min_airspeed_m_s, on_validity, max_saturation_s)", false);
  if (!s) return g;
  const Reader& r = s->reader();
  const Quantity v = s->quantity(kMinAirspeed, false, g.min_airspeed_m_s, "the airspeed below which the run stops");
  require_at_least(r, v, 0.0, "give the airspeed floor (>= 0; 0: no floor)");
  g.min_airspeed_m_s = v.si;
  g.on_validity = s->choice("on_validity", {"stop", "warn"}, "stop", "validity action") == "stop"
                      ? ValidityAction::Stop
                      : ValidityAction::Warn;
  const Quantity sat = s->quantity(kMaxSaturation, false, 0.0, "how long a command may stay beyond its limits");
  if (sat.present) require_positive(r, sat, "give the longest allowed saturation in s (> 0), or remove the field");
  g.max_saturation_s = sat.si;
  return g;
}

const Alts kWindSpeed = {{"speed_m_s", 1.0}, {"speed_kt", kKt}};
const Alts kWindFrom = {{"from_rad", 1.0}, {"from_deg", kDeg}};
const Alts kW20 = {{"W20_m_s", 1.0}, {"W20_kt", kKt}};
const Alts kSigma = {{"sigma_m_s", 1.0}, {"sigma_ft_s", kFt}};

}  // namespace

// ---- air, run, output ----------------------------------------------------------------------------------------

WindSettings read_wind(const Section& root) {
  WindSettings w;
  const auto s = root.sub("wind", keys_of({&kWindSpeed, &kWindFrom}, {"steady_N_m_s", "turbulence"}),
                          "the wind (steady_N_m_s or speed + from, turbulence)", false);
  if (!s) return w;
  const Reader& r = s->reader();
  const auto* vec = s->find("steady_N_m_s");
  const auto* sp = present(*s, kWindSpeed);
  const auto* from = present(*s, kWindFrom);
  if (vec && (sp || from)) {
    const auto* other = sp ? sp : from;
    r.fail(other->key_node.Mark(), s->field(other->key),
           "cannot be combined with steady_N_m_s (line " + std::to_string(line_of(vec->key_node.Mark())) + ")",
           "give the steady wind either as steady_N_m_s: [n, e, d] or as speed_m_s + from_deg");
  }
  if (vec) {
    const List l = *s->list("steady_N_m_s", true, "three numbers [north, east, down] in m/s", "");
    if (l.size() != 3) {
      r.fail(l.node.Mark(), l.path, "must have 3 entries [north, east, down], got " + std::to_string(l.size()),
             "write steady_N_m_s: [n, e, d] in m/s");
    }
    for (std::size_t i = 0; i < 3; ++i) {
      w.steady_N_m_s(static_cast<Eigen::Index>(i)) =
          read_number(r, l.at(i), l.node.Mark(), l.field(i), "the wind component in m/s");
    }
  } else if (sp || from) {
    const Quantity V = s->quantity(kWindSpeed, true, 0.0, "the wind speed (with from_deg)");
    const Quantity chi = s->quantity(kWindFrom, true, 0.0, "the direction the wind blows from (0 = from north)");
    require_at_least(r, V, 0.0, "give the wind speed (>= 0)");
    require_abs_below(r, chi, 2 * M_PI + 1e-12, "360 deg");
    w.steady_N_m_s = {-V.si * std::cos(chi.si), -V.si * std::sin(chi.si), 0.0};
  }

  const auto t = s->sub("turbulence",
                        keys_of({&kW20, &kSigma, &kLength}, {"model", "intensity", "seed"}),
                        "the turbulence (model, intensity or W20 or sigma + length, seed)", false);
  if (!t) return w;
  TurbulenceSettings& tu = w.turbulence;
  const std::string model = t->choice("model", {"dryden", "none"}, "", "turbulence model");
  tu.model = model == "dryden" ? TurbulenceModel::Dryden : TurbulenceModel::None;
  if (tu.model == TurbulenceModel::None) {
    t->only({"model"}, "model none");
    return w;
  }
  tu.seed = static_cast<std::uint64_t>(t->integer("seed", false, 0, 0, 9007199254740992LL, "the random seed"));
  const auto* in = t->find("intensity");
  const auto* w20 = present(*t, kW20);
  const auto* sig = present(*t, kSigma);
  const auto* len = present(*t, kLength);
  const int given = (in ? 1 : 0) + (w20 ? 1 : 0) + (sig ? 1 : 0);
  if (given == 0) {
    r.fail(t->mark(), t->field("intensity"), "missing (the turbulence needs a strength)",
           "add 'intensity: light' (or moderate, severe), or W20_m_s, or sigma_m_s with length_m");
  }
  if (given > 1) {
    const Section::Entry* a = in ? in : w20;
    const Section::Entry* b = sig ? sig : w20;
    const Section::Entry* second = line_of(a->key_node.Mark()) > line_of(b->key_node.Mark()) ? a : b;
    const Section::Entry* first = second == a ? b : a;
    r.fail(second->key_node.Mark(), t->field(second->key),
           "gives the turbulence strength a second time (also '" + first->key + "', line " +
               std::to_string(line_of(first->key_node.Mark())) + ")",
           "keep exactly one of intensity, W20_m_s, sigma_m_s (+ length_m)");
  }
  if (len && !sig) {
    r.fail(len->key_node.Mark(), t->field(len->key), "needs sigma_m_s (a scale length without an RMS gust speed)",
           "add sigma_m_s, or remove it");
  }
  if (in) {
    tu.spec = TurbulenceSpec::Intensity;
    const std::string level = t->choice("intensity", {"light", "moderate", "severe"}, "", "turbulence intensity");
    tu.intensity = level == "light"      ? TurbulenceIntensity::Light
                   : level == "moderate" ? TurbulenceIntensity::Moderate
                                         : TurbulenceIntensity::Severe;
    tu.W20_m_s = w20_of_intensity_m_s(tu.intensity);
  } else if (w20) {
    tu.spec = TurbulenceSpec::W20;
    const Quantity q = t->quantity(kW20, true, 0.0, "the wind speed at 20 ft");
    require_at_least(r, q, 0.0, "give W20 >= 0");
    tu.W20_m_s = q.si;
  } else {
    tu.spec = TurbulenceSpec::Sigma;
    const Quantity sg = t->quantity(kSigma, true, 0.0, "the RMS gust speed");
    const Quantity L = t->quantity(kLength, true, 0.0, "the turbulence scale length (with sigma_m_s)");
    require_positive(r, sg, "give the RMS gust speed (> 0)");
    require_positive(r, L, "give the scale length (> 0)");
    tu.sigma_m_s = sg.si;
    tu.length_m = L.si;
  }
  return w;
}

SimulationSettings read_simulation(const Section& root) {
  const Section s = *root.sub("simulation",
                              {"duration_s", "dt_s", "substeps", "engine", "integrator", "gravity_m_s2", "world",
                               "guards"},
                              "the run settings (duration_s, dt_s, engine, ...)", true);
  const Reader& r = s.reader();
  SimulationSettings out;
  const Quantity T = s.quantity({{"duration_s", 1.0}}, true, 0.0, "the simulated time in s");
  require_positive(r, T, "give the simulated time in s (> 0)");
  const Quantity dt = s.quantity({{"dt_s", 1.0}}, true, 0.0, "the time step in s");
  require_positive(r, dt, "give the time step in s (> 0), e.g. dt_s: 0.01");
  if (dt.si > T.si) fail_at(r, dt, "is longer than duration_s (" + T.text + ")", "use a step shorter than the run");
  const double ratio = T.si / dt.si;
  if (ratio > kMaxSteps) {
    fail_at(r, dt, "gives " + fmt(ratio) + " steps (duration_s / dt_s), more than the limit 1e8",
            "use a larger dt_s or a shorter duration_s");
  }
  const double nearest = std::round(ratio);
  out.steps = static_cast<long long>(std::abs(ratio - nearest) <= 1e-9 * std::max(1.0, ratio) ? nearest : std::ceil(ratio));
  out.duration_s = T.si;
  out.dt_s = dt.si;
  out.substeps = static_cast<int>(s.integer("substeps", false, 1, 1, 1000000, "the Bullet substeps per step"));
  const std::string engine = s.choice("engine", {"bullet", "native", "linear"}, "bullet", "engine");
  out.engine = engine_kind_from(engine);
  const std::string integ = s.choice("integrator", {"rk4", "dormand_prince", "abm"}, "rk4", "integrator");
  out.integrator = integ == "rk4"              ? IntegratorKind::Rk4
                   : integ == "dormand_prince" ? IntegratorKind::DormandPrince
                                               : IntegratorKind::AdamsBashforthMoulton;
  const Quantity g = s.quantity({{"gravity_m_s2", 1.0}}, false, kG0, "the gravitational acceleration in m/s^2");
  require_at_least(r, g, 0.0, "give g >= 0 (0: no gravity)");
  out.gravity_m_s2 = g.si;
  out.guards = read_guards(s);

  if (const auto w = s.sub("world", {"up_axis", "ground", "on_ground_contact"}, "the Bullet world settings", false)) {
    out.world.up_axis = w->choice("up_axis", {"y", "z"}, "z", "up axis") == "y" ? WorldUpAxis::Y : WorldUpAxis::Z;
    out.world.on_ground_contact =
        w->choice("on_ground_contact", {"stop", "physical"}, "stop", "ground-contact rule") == "stop"
            ? GroundContact::Stop
            : GroundContact::Physical;
    if (const auto gr = w->sub("ground", keys_of({&kAltitude}, {"enabled"}), "the ground plane", false)) {
      out.world.ground.enabled = gr->boolean("enabled", true, "whether the ground plane exists");
      const Quantity h = gr->quantity(kAltitude, false, 0.0, "the ground altitude");
      require_isa(r, h);
      out.world.ground.altitude_m = h.si;
    }
  }
  return out;
}

OutputSettings read_output(const Section& root) {
  OutputSettings out;
  const auto s = root.sub("output", {"log_every", "columns"}, "the log settings (log_every, columns)", false);
  if (!s) return out;
  const Reader& r = s->reader();
  out.log_every = static_cast<int>(s->integer("log_every", false, 1, 1, 1000000000, "the logging interval in steps"));
  if (const auto cols = s->list("columns", false, "column names", "")) {
    for (std::size_t i = 0; i < cols->size(); ++i) {
      const YAML::Node c = cols->at(i);
      if (!c.IsScalar() || !valid_id(c.Scalar()) || c.Scalar().find('-') != std::string::npos) {
        r.fail(c.Mark(), cols->field(i), "must be a column name (letters, digits, _ and .), got " + describe_kind(c),
               "write the column names as plain words, e.g. [alpha_deg, beta_deg]");
      }
      if (!parse_derived_quantity(c.Scalar())) {
        const std::string near = closest(c.Scalar(), derived_quantity_names());
        r.fail(c.Mark(), cols->field(i), "unknown column '" + c.Scalar() + "'",
               (near.empty() ? std::string() : "did you mean '" + near + "'? ") +
                   "the extra columns are: " + join(derived_quantity_names()));
      }
      for (std::size_t j = 0; j < out.columns.size(); ++j) {
        if (out.columns[j] == c.Scalar()) {
          r.fail(c.Mark(), cols->field(i), "'" + c.Scalar() + "' is listed twice (also " + cols->field(j) + ")",
                 "list each column once");
        }
      }
      out.columns.push_back(c.Scalar());
    }
  }
  return out;
}

}  // namespace scenario_detail
}  // namespace aero
