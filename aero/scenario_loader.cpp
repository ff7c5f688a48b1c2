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
  std::string name = s.string("name", true, "add 'name: <id>' (letters, digits, _ . -), unique in the scenario");  // returned (moved)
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

// ---- bodies ------------------------------------------------------------------------------------------------

struct BodyStart {
  std::string field;
  YAML::Mark mark;
  double altitude_m;
};

ScenarioAircraft read_aircraft_entry(const Reader& r, const YAML::Node& node, const std::string& path,
                                     const std::filesystem::path& base_dir, const SceneSpec& scene,
                                     NameTable& names, std::vector<BodyStart>& starts) {
  const Section s(r, node, path, node.Mark(), {"name", "file", "model", "initial", "inputs", "actuators", "controllers", "camera", "vision"},
                  "aircraft fields (name, file, model, initial, inputs, actuators, controllers, camera, vision)");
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
  out.camera = read_camera(s);
  out.vision = read_vision(s, out.controllers, out.camera, scene);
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
                     {"name", "description", "aircraft", "rigid_bodies", "wind", "simulation", "output", "scene"},
                     "scenario sections (aircraft, simulation, ...)");
  Scenario sc;
  sc.source_file = r.file();
  sc.name = root.string("name", false, "write the scenario name as text, or remove the field");
  if (sc.name.empty()) sc.name = std::filesystem::path(r.file()).stem().string();
  sc.description = root.string("description", false, "write the description as text, or remove the field");
  sc.simulation = read_simulation(root);
  sc.wind = read_wind(root);
  sc.output = read_output(root);
  sc.scene = read_scene(root, sc.simulation.world.ground);

  NameTable names;
  std::vector<BodyStart> starts;
  const auto ac = root.list("aircraft", false, "aircraft entries", "");
  if (ac) {
    for (std::size_t i = 0; i < ac->size(); ++i) {
      sc.aircraft.push_back(read_aircraft_entry(r, ac->at(i), ac->field(i), base_dir, sc.scene, names, starts));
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
