#include "aero/aircraft_loader.h"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <optional>
#include <sstream>
#include <vector>

#include "aero/atmosphere.h"
#include "aero/derivative_normalization.h"
#include "aero/yaml_fields.h"

namespace aero {

namespace {

using namespace yaml_fields;

// ---- sections -----------------------------------------------------------------------------------

MassProperties read_mass(const Section& root) {
  const Section s = *root.sub("mass", mass_property_keys(), "mass properties", true);
  return read_mass_properties(s, "aircraft");
}

const Alts kS = {{"S_m2", 1.0}, {"S_ft2", kFt * kFt}};
const Alts kCbar = {{"cbar_m", 1.0}, {"cbar_ft", kFt}};
const Alts kB = {{"b_m", 1.0}, {"b_ft", kFt}};

ReferenceGeometry read_geometry(const Section& root) {
  const Section s = *root.sub("geometry", keys_of({&kS, &kCbar, &kB}), "reference geometry", true);
  ReferenceGeometry g;
  const Quantity S = s.quantity(kS, true, 0, "the wing reference area");
  const Quantity c = s.quantity(kCbar, true, 0, "the mean aerodynamic chord");
  const Quantity b = s.quantity(kB, true, 0, "the wing span");
  require_positive(s.reader(), S, "give the wing reference area (> 0)");
  require_positive(s.reader(), c, "give the mean aerodynamic chord (> 0)");
  require_positive(s.reader(), b, "give the wing span (> 0)");
  g.S_m2 = S.si;
  g.cbar_m = c.si;
  g.b_m = b.si;
  return g;
}

const Alts kAlt = {{"altitude_m", 1.0}, {"altitude_ft", kFt}};
const Alts kV = {{"V_m_s", 1.0}, {"V_ft_s", kFt}, {"V_kt", kKt}, {"V_km_h", 1.0 / 3.6}, {"mach", kMachMarker}};
const Alts kAlpha = {{"alpha_rad", 1.0}, {"alpha_deg", kDeg}};
const Alts kGamma = {{"gamma_rad", 1.0}, {"gamma_deg", kDeg}};
const Alts kRho = {{"density_kg_m3", 1.0}, {"density_slug_ft3", kSlugFt3}};

struct ReferenceRead {
  ReferenceCondition ref;
  Quantity alpha;  ///< for later range checks against the coefficient model
};

ReferenceRead read_reference(const Section& root) {
  const Section s = *root.sub("reference", keys_of({&kAlt, &kV, &kAlpha, &kGamma, &kRho}),
                              "the reference (trim) flight condition", true);
  const Reader& r = s.reader();
  ReferenceRead out;
  const Quantity h = s.quantity(kAlt, true, 0, "the geometric altitude of the reference condition");
  if (!isa1976_in_range(h.si)) {
    fail_at(r, h, "is outside the ISA 1976 atmosphere (-5000 m .. 86000 m)",
            "give an altitude inside the standard atmosphere, in the unit the key names");
  }
  const AtmosphereState atm = isa1976(h.si);
  Quantity V = s.quantity(kV, true, 0, "the true airspeed of the reference condition");
  require_positive(r, V, "give the true airspeed of the reference condition (> 0)");
  if (V.to_si == kMachMarker) V.si *= atm.a_m_s;
  const Quantity a = s.quantity(kAlpha, true, 0, "the body-axis angle of attack at the reference");
  if (!(std::abs(a.si) < M_PI / 2)) fail_at(r, a, "must lie strictly between -90 and 90 deg", "check the unit suffix");
  const Quantity g = s.quantity(kGamma, false, 0, "the flight-path angle");
  if (!(std::abs(g.si) <= M_PI / 2)) fail_at(r, g, "must lie between -90 and 90 deg", "check the unit suffix");
  const Quantity rho = s.quantity(kRho, false, atm.rho_kg_m3, "the air density (omit it to use ISA 1976 at the altitude)");
  if (rho.present) require_positive(r, rho, "give the density (> 0), or omit the field to use ISA 1976");
  out.ref.altitude_m = h.si;
  out.ref.V_m_s = V.si;
  out.ref.alpha_rad = a.si;
  out.ref.gamma_rad = g.si;
  out.ref.density_kg_m3 = rho.si;
  out.alpha = a;
  return out;
}

const Alts kTref = {{"reference_N", 1.0}, {"reference_lb", kLbf}};
const Alts kTmin = {{"min_N", 1.0}, {"min_lb", kLbf}};
const Alts kTmax = {{"max_N", 1.0}, {"max_lb", kLbf}};
const Alts kXperN = {{"X_per_N", 1.0}};
const Alts kZperN = {{"Z_per_N", 1.0}};
const Alts kMm = {{"M_m", 1.0}, {"M_ft", kFt}};

ThrustModel read_thrust(const Section& root) {
  ThrustModel t;
  const auto s = root.sub("thrust", keys_of({&kTref, &kTmin, &kTmax, &kXperN, &kZperN, &kMm}), "the thrust model",
                          false);
  if (!s) return t;
  const Reader& r = s->reader();
  const Quantity ref = s->quantity(kTref, false, 0.0, "the thrust at the reference condition (0: thrust is a deviation)");
  const Quantity lo = s->quantity(kTmin, true, 0.0, "the lowest thrust (or deviation) the engine gives");
  const Quantity hi = s->quantity(kTmax, true, 0.0, "the highest thrust (or deviation) the engine gives");
  const Quantity X = s->quantity(kXperN, false, 1.0, "the body x force per newton of thrust");
  const Quantity Z = s->quantity(kZperN, false, 0.0, "the body z force per newton of thrust");
  const Quantity M = s->quantity(kMm, false, 0.0, "the pitching moment per newton of thrust (moment arm)");
  if (lo.si > hi.si) fail_at(r, lo, "must not exceed " + hi.key + " (" + hi.text + ")", "swap min and max");
  if (ref.si < lo.si || ref.si > hi.si) {
    if (ref.present) {
      fail_at(r, ref, "lies outside [" + lo.key + ", " + hi.key + "] = [" + lo.text + ", " + hi.text + "]",
              "keep " + lo.key + " <= " + ref.key + " <= " + hi.key);
    }
    fail_at(r, lo,
            "the default reference thrust 0 (deviation form) lies outside [" + lo.key + ", " + hi.key + "] = [" +
                lo.text + ", " + hi.text + "]",
            "give reference_N, or keep min <= 0 <= max for thrust deviations");
  }
  t.reference_N = ref.si;
  t.min_N = lo.si;
  t.max_N = hi.si;
  t.X_per_N = X.si;
  t.Z_per_N = Z.si;
  t.M_m = M.si;
  return t;
}

const Alts kSmin = {{"min_rad", 1.0}, {"min_deg", kDeg}};
const Alts kSmax = {{"max_rad", 1.0}, {"max_deg", kDeg}};
const Alts kSrate = {{"rate_rad_s", 1.0}, {"rate_deg_s", kDeg}};

SurfaceLimits read_surface(const Section& limits, const std::string& name) {
  SurfaceLimits out;
  const auto s = limits.sub(name, keys_of({&kSmin, &kSmax, &kSrate}), "deflection and rate limits", false);
  if (!s) return out;
  const Reader& r = s->reader();
  const Quantity lo = s->quantity(kSmin, true, 0, "the most negative " + name + " deflection");
  const Quantity hi = s->quantity(kSmax, true, 0, "the most positive " + name + " deflection");
  const Quantity rate = s->quantity(kSrate, true, 0, "the " + name + " rate limit");
  for (const Quantity* q : {&lo, &hi}) {
    if (std::abs(q->si) > M_PI / 2) fail_at(r, *q, "must lie between -90 and 90 deg", "check the unit suffix");
  }
  if (lo.si > hi.si) {
    fail_at(r, lo, "must not exceed " + hi.key + " (" + hi.text + ")", "swap min and max");
  }
  require_positive(r, rate, "give the actuator's maximum rate (> 0)");
  out.min_rad = lo.si;
  out.max_rad = hi.si;
  out.rate_rad_s = rate.si;
  return out;
}

ControlLimits read_limits(const Section& root) {
  ControlLimits l;
  const auto s = root.sub("limits", {"elevator", "aileron", "rudder"}, "control-surface limits", false);
  if (!s) return l;
  l.elevator = read_surface(*s, "elevator");
  l.aileron = read_surface(*s, "aileron");
  l.rudder = read_surface(*s, "rudder");
  return l;
}

// ---- aerodynamics ---------------------------------------------------------------------------

struct CookKey {
  const char* key;
  double CookDerivatives::*member;
  bool required;
};
const std::vector<CookKey> kCookKeys = {
    {"X_u", &CookDerivatives::X_u, true},     {"X_w", &CookDerivatives::X_w, true},
    {"X_wdot", &CookDerivatives::X_wdot, false}, {"X_q", &CookDerivatives::X_q, false},
    {"X_de", &CookDerivatives::X_de, false},  {"Z_u", &CookDerivatives::Z_u, true},
    {"Z_w", &CookDerivatives::Z_w, true},     {"Z_wdot", &CookDerivatives::Z_wdot, false},
    {"Z_q", &CookDerivatives::Z_q, false},    {"Z_de", &CookDerivatives::Z_de, false},
    {"M_u", &CookDerivatives::M_u, true},     {"M_w", &CookDerivatives::M_w, true},
    {"M_wdot", &CookDerivatives::M_wdot, false}, {"M_q", &CookDerivatives::M_q, true},
    {"M_de", &CookDerivatives::M_de, false},  {"Y_v", &CookDerivatives::Y_v, true},
    {"Y_p", &CookDerivatives::Y_p, false},    {"Y_r", &CookDerivatives::Y_r, false},
    {"Y_da", &CookDerivatives::Y_da, false},  {"Y_dr", &CookDerivatives::Y_dr, false},
    {"L_v", &CookDerivatives::L_v, true},     {"L_p", &CookDerivatives::L_p, true},
    {"L_r", &CookDerivatives::L_r, true},     {"L_da", &CookDerivatives::L_da, false},
    {"L_dr", &CookDerivatives::L_dr, false},  {"N_v", &CookDerivatives::N_v, true},
    {"N_p", &CookDerivatives::N_p, true},     {"N_r", &CookDerivatives::N_r, true},
    {"N_da", &CookDerivatives::N_da, false},  {"N_dr", &CookDerivatives::N_dr, false},
};

CookDerivatives read_cook(const Section& aero) {
  std::vector<std::string> known;
  known.reserve(kCookKeys.size());
  for (const auto& k : kCookKeys) known.emplace_back(k.key);
  const Section s = *aero.sub("derivatives", known, "Cook's dimensionless derivatives", true);
  CookDerivatives d;
  for (const auto& k : kCookKeys) {
    d.*(k.member) =
        s.quantity({{k.key, 1.0}}, k.required, 0.0, "Cook's dimensionless body-axis derivative (0 if negligible)").si;
  }
  return d;
}

struct CoefKey {
  Alts alts;
  double AeroCoefficients::*member;
  bool required;
};

const std::vector<CoefKey>& coefficient_keys() {
  using C = AeroCoefficients;
  static const std::vector<CoefKey> keys = {
      {{{"CL0", 1}}, &C::CL0, true},
      {{{"CLa_per_rad", 1}, {"CLa_per_deg", kPerDeg}}, &C::CLa, true},
      {{{"CLq", 1}}, &C::CLq, false},
      {{{"CLadot", 1}}, &C::CLadot, false},
      {{{"CLde_per_rad", 1}, {"CLde_per_deg", kPerDeg}}, &C::CLde, false},
      {{{"CD0", 1}}, &C::CD0, true},
      {{{"CDa_per_rad", 1}, {"CDa_per_deg", kPerDeg}}, &C::CDa, false},
      {{{"CDa2_per_rad2", 1}, {"CDa2_per_deg2", kPerDeg * kPerDeg}}, &C::CDa2, false},
      {{{"CDde_per_rad", 1}, {"CDde_per_deg", kPerDeg}}, &C::CDde, false},
      {{{"Cm0", 1}}, &C::Cm0, false},
      {{{"Cma_per_rad", 1}, {"Cma_per_deg", kPerDeg}}, &C::Cma, true},
      {{{"Cmq", 1}}, &C::Cmq, true},
      {{{"Cmadot", 1}}, &C::Cmadot, false},
      {{{"Cmde_per_rad", 1}, {"Cmde_per_deg", kPerDeg}}, &C::Cmde, false},
      {{{"CYb_per_rad", 1}, {"CYb_per_deg", kPerDeg}}, &C::CYb, true},
      {{{"CYp", 1}}, &C::CYp, false},
      {{{"CYr", 1}}, &C::CYr, false},
      {{{"CYda_per_rad", 1}, {"CYda_per_deg", kPerDeg}}, &C::CYda, false},
      {{{"CYdr_per_rad", 1}, {"CYdr_per_deg", kPerDeg}}, &C::CYdr, false},
      {{{"Clb_per_rad", 1}, {"Clb_per_deg", kPerDeg}}, &C::Clb, true},
      {{{"Clp", 1}}, &C::Clp, true},
      {{{"Clr", 1}}, &C::Clr, true},
      {{{"Clda_per_rad", 1}, {"Clda_per_deg", kPerDeg}}, &C::Clda, false},
      {{{"Cldr_per_rad", 1}, {"Cldr_per_deg", kPerDeg}}, &C::Cldr, false},
      {{{"Cnb_per_rad", 1}, {"Cnb_per_deg", kPerDeg}}, &C::Cnb, true},
      {{{"Cnp", 1}}, &C::Cnp, true},
      {{{"Cnr", 1}}, &C::Cnr, true},
      {{{"Cnda_per_rad", 1}, {"Cnda_per_deg", kPerDeg}}, &C::Cnda, false},
      {{{"Cndr_per_rad", 1}, {"Cndr_per_deg", kPerDeg}}, &C::Cndr, false},
  };
  return keys;
}

const Alts kAmin = {{"alpha_min_rad", 1.0}, {"alpha_min_deg", kDeg}};
const Alts kAmax = {{"alpha_max_rad", 1.0}, {"alpha_max_deg", kDeg}};
const Alts kBmax = {{"beta_max_rad", 1.0}, {"beta_max_deg", kDeg}};

AeroCoefficients read_coefficients(const Section& aero, const ReferenceRead& ref) {
  std::vector<std::string> known;
  for (const auto& k : coefficient_keys()) {
    for (const auto& a : k.alts) known.emplace_back(a.key);
  }
  for (const Alts* g : {&kAmin, &kAmax, &kBmax}) {
    for (const auto& a : *g) known.emplace_back(a.key);
  }
  const Section s = *aero.sub("coefficients", known, "aerodynamic coefficients", true);
  const Reader& r = s.reader();
  AeroCoefficients c;
  for (const auto& k : coefficient_keys()) {
    c.*(k.member) = s.quantity(k.alts, k.required, 0.0, "the coefficient (0 if negligible)").si;
  }
  const Quantity amin = s.quantity(kAmin, false, c.alpha_min_rad, "the lowest angle of attack the model is valid at");
  const Quantity amax = s.quantity(kAmax, false, c.alpha_max_rad, "the highest angle of attack the model is valid at");
  const Quantity bmax = s.quantity(kBmax, false, c.beta_max_rad, "the largest sideslip the model is valid at");
  if (!(amin.si < amax.si)) {
    fail_at(r, amin.present ? amin : amax, "alpha_min must be below alpha_max", "swap or correct the validity range");
  }
  if (std::abs(amin.si) >= M_PI / 2 || std::abs(amax.si) >= M_PI / 2) {
    fail_at(r, std::abs(amin.si) >= M_PI / 2 ? amin : amax, "must lie strictly between -90 and 90 deg",
            "check the unit suffix");
  }
  require_positive(r, bmax, "give the largest valid sideslip (> 0)");
  if (ref.ref.alpha_rad < amin.si || ref.ref.alpha_rad > amax.si) {
    std::ostringstream range;
    range.precision(4);
    range << "[" << amin.si / kDeg << ", " << amax.si / kDeg << "] deg";
    fail_at(r, ref.alpha, "lies outside the coefficient model's validity alpha_min..alpha_max = " + range.str(),
            "widen aerodynamics.coefficients.alpha_min/alpha_max, or correct the reference angle of attack");
  }
  c.alpha_min_rad = amin.si;
  c.alpha_max_rad = amax.si;
  c.beta_max_rad = bmax.si;
  return c;
}

Aircraft read_aircraft(const Reader& r, const YAML::Node& doc) {
  const YAML::Mark top = doc.Mark();
  const Section root(r, doc, "", top,
                     {"name", "description", "mass", "geometry", "reference", "thrust", "limits", "aerodynamics"},
                     "aircraft sections (name, mass, geometry, reference, aerodynamics, ...)");
  Aircraft ac;
  ac.source_file = r.file();
  ac.name = root.string("name", true, "add 'name: <aircraft name>'");
  root.string("description", false, "write the description as text");
  ac.mass = read_mass(root);
  ac.geometry = read_geometry(root);
  const ReferenceRead ref = read_reference(root);
  ac.reference = ref.ref;
  ac.thrust = read_thrust(root);
  ac.limits = read_limits(root);

  const Section aero = *root.sub("aerodynamics", {"form", "derivatives", "coefficients"},
                                 "the aerodynamic data (form and derivatives or coefficients)", true);
  const std::string form = aero.string("form", true, "add 'form: cook_dimensionless' or 'form: coefficients'");
  const Section::Entry* form_entry = aero.find("form");
  if (form == "cook_dimensionless") {
    if (const auto* e = aero.find("coefficients")) {
      r.fail(e->key_node.Mark(), aero.field("coefficients"), "belongs to 'form: coefficients', not to form " + form,
             "remove it, or change form");
    }
    ac.form = AeroForm::CookDimensionless;
    const CookDerivatives d = read_cook(aero);
    ac.derivatives = dimensional_from_cook(d, ac.geometry, ac.reference.density_kg_m3, ac.reference.V_m_s, ac.thrust);
  } else if (form == "coefficients") {
    if (const auto* e = aero.find("derivatives")) {
      r.fail(e->key_node.Mark(), aero.field("derivatives"), "belongs to 'form: cook_dimensionless', not to form " + form,
             "remove it, or change form");
    }
    ac.form = AeroForm::Coefficients;
    ac.coefficients = read_coefficients(aero, ref);
    ac.derivatives = dimensional_from_coefficients(*ac.coefficients, ac.geometry, ac.reference, ac.thrust);
  } else {
    const std::string hint = edit_distance(form, "coefficients") < edit_distance(form, "cook_dimensionless")
                                 ? "coefficients"
                                 : "cook_dimensionless";
    r.fail(form_entry->value.Mark(), aero.field("form"), "unknown form '" + form + "'",
           "use 'cook_dimensionless' or 'coefficients' (did you mean '" + hint + "'?)");
  }
  return ac;
}

Aircraft load_document(const std::string& text, const std::string& file) {
  const Reader r(file, "write the file as a mapping of sections ('name: ...', 'mass:', ...), "
                       "see worlds/aircraft/README.md");
  const YAML::Node doc = parse_document(r, text, "write an aircraft description (see worlds/aircraft/README.md)",
                                        "keep one aircraft per file");
  try {
    return read_aircraft(r, doc);
  } catch (const LoadError&) {
    throw;
  } catch (const YAML::Exception& e) {
    r.fail(e.mark, "", std::string("unexpected YAML structure: ") + e.what(), "check the file against the format");
  } catch (const std::exception& e) {
    r.fail(YAML::Mark::null_mark(), "", std::string("invalid aircraft data: ") + e.what(),
           "check the file against the format");
  }
}

}  // namespace

Aircraft load_aircraft_from_string(const std::string& yaml_text, const std::string& file_name) {
  return load_document(yaml_text, file_name);
}

Aircraft load_aircraft(const std::string& path) {
  return load_document(read_text_file(path, "an aircraft file"), path);
}

}  // namespace aero
