// Reader of a `type: localization` controller entry (format: worlds/README.md,
// "Controllers"; data: aero/localization_spec.h). Every failure names the
// file, the line and the field (yaml_fields.h).
#include <yaml-cpp/yaml.h>

#include <string>
#include <vector>

#include "aero/scenario_loader_detail.h"
#include "aero/yaml_fields.h"

namespace aero {
namespace scenario_detail {

using namespace yaml_fields;

namespace {

const std::vector<std::string> kRequirementKeys = {"tau_s",   "a",       "d0",     "steady_error_max_rad",
                                                   "steady_error_max_deg", "transient_fraction", "step_rad",
                                                   "step_deg", "mu_fraction", "k"};
const std::vector<std::string> kParameterKeys = {"tau_s", "a", "mu_s", "d", "kbar", "k"};

/// A [theta, phi, psi] vector: one number (all three) or a list of three, in
/// one of the spellings `alts`; each entry > 0. `def` when absent.
Eigen::Vector3d read_vec3(const Section& s, const Alts& alts, const Eigen::Vector3d& def, const std::string& what,
                          bool allow_zero = false) {
  const Section::Entry* e = one_of(s, alts);
  if (!e) return def;
  double to_si = 1.0;
  for (const Alt& a : alts) {
    if (e->key == a.key) to_si = a.to_si;
  }
  const Reader& r = s.reader();
  const std::string f = s.field(e->key);
  const std::string bound = allow_zero ? ">= 0" : "> 0";
  const std::string fix =
      "give " + what + " as one number " + bound + " (all three angles) or a list [theta, phi, psi] of three";
  const auto ok = [allow_zero](double x) { return allow_zero ? x >= 0.0 : x > 0.0; };
  Eigen::Vector3d v;
  if (e->value.IsSequence()) {
    if (e->value.size() != 3) {
      r.fail(e->value.Mark(), f, "has " + std::to_string(e->value.size()) + " entries, not 3", fix);
    }
    for (int i = 0; i < 3; ++i) {
      const YAML::Node n = e->value[static_cast<std::size_t>(i)];
      v(i) = read_number(r, n, e->key_node.Mark(), f + "[" + std::to_string(i) + "]", what) * to_si;
      if (!ok(v(i))) {
        r.fail(n.Mark(), f + "[" + std::to_string(i) + "]", "must be " + bound + " (got " + n.Scalar() + ")", fix);
      }
    }
    return v;
  }
  const double x = read_number(r, e->value, e->key_node.Mark(), f, what) * to_si;
  if (!ok(x)) r.fail(e->value.Mark(), f, "must be " + bound + " (got " + e->value.Scalar() + ")", fix);
  return Eigen::Vector3d::Constant(x);
}

double read_positive(const Section& s, const char* key, double def, const std::string& what) {
  const Quantity q = s.quantity({{key, 1.0}}, false, def, what);
  if (q.present) require_positive(s.reader(), q, "give " + what + " > 0");
  return q.si;
}

void read_requirements(const Section& q, LocalizationSpec& l) {
  l.from_requirements = true;
  l.tau_s = read_vec3(q, {{"tau_s", 1.0}}, l.tau_s, "the time constants tau of (15) in s");
  l.a = read_vec3(q, {{"a", 1.0}}, l.a, "the dampings a of (15)");
  l.d0 = read_positive(q, "d0", l.d0, "the fast-subsystem damping d0 of (42)");
  l.steady_error_max_rad = read_vec3(q, {{"steady_error_max_rad", 1.0}, {"steady_error_max_deg", kDeg}},
                                     l.steady_error_max_rad, "the allowed steady errors |Delta^s|max of (36)");
  l.transient_fraction = read_positive(q, "transient_fraction", l.transient_fraction,
                                       "the transient bound eps of (35) (the paper's 0.05)");
  l.step_rad = read_vec3(q, {{"step_rad", 1.0}, {"step_deg", kDeg}}, l.step_rad,
                         "the setpoint steps the transient bound (35) is evaluated on");
  l.mu_fraction = read_positive(q, "mu_fraction", l.mu_fraction, "the filter fraction of (41), mu = fraction min tau");
  l.k_fixed = read_positive(q, "k", 0.0, "the common gain k of (17)");
}

void read_parameters(const Section& q, LocalizationSpec& l) {
  l.from_requirements = false;
  for (const char* key : {"tau_s", "a", "mu_s", "d", "kbar", "k"}) {
    if (!q.has(key)) {
      q.reader().fail(q.mark(), q.field(key), "missing (explicit parameters need all of tau_s, a, mu_s, d, kbar, k)",
                      "add it, or give 'requirements:' instead to have them designed");
    }
  }
  l.tau_s = read_vec3(q, {{"tau_s", 1.0}}, l.tau_s, "the time constants tau of (15) in s");
  l.a = read_vec3(q, {{"a", 1.0}}, l.a, "the dampings a of (15)");
  l.mu_s = read_vec3(q, {{"mu_s", 1.0}}, l.mu_s, "the filter time constants mu of (37) in s");
  l.d = read_vec3(q, {{"d", 1.0}}, l.d, "the filter dampings d of (37)");
  l.kbar = read_vec3(q, {{"kbar", 1.0}}, l.kbar, "the channel gains kbar of (17)");
  l.k = read_positive(q, "k", l.k, "the common gain k of (17)");
}

void read_model_error(const Section& q, LocalizationSpec& l) {
  LocalizationModelError& m = l.model_error;
  const char* keys[3] = {"mass", "inertia", "control_derivatives"};
  double* out[3] = {&m.mass, &m.inertia, &m.control_derivatives};
  for (int i = 0; i < 3; ++i) {
    const Quantity f = q.quantity({{keys[i], 1.0}}, false, 1.0, "the factor on the true value the controller believes");
    if (f.present && !(f.si >= 0.1 && f.si <= 10.0)) {
      fail_at(q.reader(), f, "must lie between 0.1 and 10 (a factor on the true value; got " + fmt(f.si) + ")",
              "give the controller's belief as a factor, e.g. 1.2 for +20 %, 0.8 for -20 %");
    }
    *out[i] = f.si;
  }
}

void read_noise(const Section& q, LocalizationSpec& l) {
  if (!q.has("sigma_rad") && !q.has("sigma_deg")) {
    q.reader().fail(q.mark(), q.field("sigma_deg"), "missing (the noise needs its standard deviation)",
                    "give sigma_deg (or sigma_rad): one number or [theta, phi, psi]");
  }
  l.measurement_noise.sigma_rad = read_vec3(q, {{"sigma_rad", 1.0}, {"sigma_deg", kDeg}}, Eigen::Vector3d::Zero(),
                                            "the noise standard deviations of the angles", true);
  l.measurement_noise.seed =
      static_cast<std::uint64_t>(q.integer("seed", false, 0, 0, 9007199254740992LL, "the random seed"));
}

void read_setpoints(const Section& s, LocalizationSpec& l) {
  const auto list = s.list("setpoints", false, "setpoint schedule", "");
  if (!list) return;
  const Reader& r = s.reader();
  if (list->size() == 0) r.fail(list->mark, list->path, "is an empty list", "give entries {t_s, phi_deg, ...} or remove it");
  for (std::size_t i = 0; i < list->size(); ++i) {
    const YAML::Node n = list->at(i);
    const Section e(r, n, list->field(i), n.Mark(),
                    {"t_s", "theta_deg", "theta_rad", "phi_deg", "phi_rad", "psi_deg", "psi_rad"},
                    "setpoint fields (t_s, theta_deg, phi_deg, psi_deg)");
    LocalizationSetpoint sp;
    const Quantity t = e.quantity({{"t_s", 1.0}}, true, 0.0, "the time the offsets start, in s");
    require_at_least(r, t, 0.0, "give a start time >= 0 s");
    if (!l.setpoints.empty() && !(t.si > l.setpoints.back().t_s)) {
      fail_at(r, t, "must be later than the previous entry's t_s (" + fmt(l.setpoints.back().t_s) + ")",
              "list the entries in strictly increasing time");
    }
    sp.t_s = t.si;
    const char* names[3][2] = {{"theta_rad", "theta_deg"}, {"phi_rad", "phi_deg"}, {"psi_rad", "psi_deg"}};
    for (int k = 0; k < 3; ++k) {
      const Quantity q = e.quantity({{names[k][0], 1.0}, {names[k][1], kDeg}}, false, 0.0,
                                    "the offset of the angle from its trim value");
      if (k == 0) require_abs_below(r, q, 80.0 * kDeg, "80 deg (T_omega is singular at 90 deg)");
      sp.offset_rad(k) = q.si;
    }
    l.setpoints.push_back(sp);
  }
}

}  // namespace

const std::vector<std::string>& localization_keys() {
  static const std::vector<std::string> k = {"requirements", "parameters",  "derivatives", "scheduling",
                                             "filtered_signals", "moment_axes", "feedforward", "setpoints",
                                             "heading_setpoint", "model_error", "measurement_noise"};
  return k;
}

ControllerSpec read_localization(const Section& s, ControllerSpec c) {
  const Reader& r = s.reader();
  c.kind = ControllerKind::Localization;
  LocalizationSpec& l = c.localization;
  if (s.has("requirements") && s.has("parameters")) {
    r.fail(s.key_mark("parameters"), s.field("parameters"), "is given together with 'requirements'",
           "give either 'requirements:' (designed by the paper's rules) or 'parameters:' (explicit), not both");
  }
  if (const auto p = s.sub("parameters", kParameterKeys, "explicit localization parameters", false)) {
    read_parameters(*p, l);
  } else if (const auto q = s.sub("requirements", kRequirementKeys, "localization design requirements", false)) {
    read_requirements(*q, l);
  }  // neither: the paper's section 3.11 requirements (the defaults)
  l.derivatives = s.choice("derivatives", {"filters", "exact"}, "filters", "derivative source") == "exact"
                      ? LocalizationDerivatives::Exact
                      : LocalizationDerivatives::Filters;
  l.scheduling = s.choice("scheduling", {"paper", "dynamic_pressure"}, "paper", "gain scheduling of (17)") == "paper"
                     ? LocalizationScheduling::Paper
                     : LocalizationScheduling::DynamicPressure;
  l.filtered_signals = s.choice("filtered_signals", {"paper", "consistent"}, "paper", "signals F sees") == "paper"
                           ? LocalizationSignals::Paper
                           : LocalizationSignals::Consistent;
  const std::string axes = s.choice("moment_axes", {"body", "stability", "wind"}, "body", "axes of S L B1's moments");
  l.moment_axes = axes == "body" ? LocalizationMomentAxes::Body
                                 : (axes == "stability" ? LocalizationMomentAxes::Stability : LocalizationMomentAxes::Wind);
  l.trim_feedforward = s.choice("feedforward", {"trim", "none"}, "trim", "feedforward deflections") == "trim";
  read_setpoints(s, l);
  l.heading_setpoint = s.choice("heading_setpoint", {"hold", "coordinated_turn"}, "hold", "heading setpoint") == "hold"
                           ? LocalizationHeadingSetpoint::Hold
                           : LocalizationHeadingSetpoint::CoordinatedTurn;
  if (const auto m = s.sub("model_error", {"mass", "inertia", "control_derivatives"},
                           "the controller's model errors (factors on the true values)", false)) {
    read_model_error(*m, l);
  }
  if (const auto n = s.sub("measurement_noise", {"sigma_rad", "sigma_deg", "seed"},
                           "the angle measurement noise (sigma, seed)", false)) {
    read_noise(*n, l);
  }
  return c;
}

}  // namespace scenario_detail
}  // namespace aero
