#pragma once
// Internal to the scenario loader (scenario_loader.cpp, scenario_run_loader.cpp):
// shared field checks and the section readers. Not part of the public API.
#include <string>
#include <vector>

#include "aero/camera_spec.h"
#include "aero/scenario.h"
#include "aero/yaml_fields.h"

namespace aero::scenario_detail {

/// The altitude keys every scenario section accepts (initial state, trim, ground).
inline const yaml_fields::Alts kAltitude = {{"altitude_m", 1.0}, {"altitude_ft", yaml_fields::kFt}};
/// Position and length keys shared by the initial-state, camera and scene sections.
inline const yaml_fields::Alts kNorth = {{"north_m", 1.0}, {"north_ft", yaml_fields::kFt}};
inline const yaml_fields::Alts kEast = {{"east_m", 1.0}, {"east_ft", yaml_fields::kFt}};
inline const yaml_fields::Alts kLength = {{"length_m", 1.0}, {"length_ft", yaml_fields::kFt}};

std::string fmt(double x);
bool valid_id(const std::string& s);
/// The first present alternative (nullptr when none); no checks.
const yaml_fields::Section::Entry* present(const yaml_fields::Section& s, const yaml_fields::Alts& alts);
/// The one present alternative (nullptr when none); fails when two spellings of a quantity are given.
const yaml_fields::Section::Entry* one_of(const yaml_fields::Section& s, const yaml_fields::Alts& alts);
/// The scalar under `key` of a mapping node, when there is one (a peek before validation).
std::string peek(const YAML::Node& node, const char* key);
void require_at_least(const yaml_fields::Reader& r, const yaml_fields::Quantity& q, double min, const std::string& fix);
void require_abs_below(const yaml_fields::Reader& r, const yaml_fields::Quantity& q, double limit_rad,
                       const std::string& text);
void require_isa(const yaml_fields::Reader& r, const yaml_fields::Quantity& q);

/// An explicit initial state and the controls held with it (aircraft only).
struct StateRead {
  RigidBodyState state;
  Controls controls;
  yaml_fields::Quantity altitude;
};
/// `initial.state`; `ac` null: a rigid body (no controls, nothing required).
StateRead read_state(const yaml_fields::Section& init, const Aircraft* ac);
/// `initial.trim` into out (kind Trim, the request, north/east); returns the trim altitude.
double read_trim(const yaml_fields::Section& init, const Aircraft& ac, AircraftInitial& out);

/// One entry of an aircraft's `inputs:` list.
InputSignal read_input(const yaml_fields::Reader& r, const YAML::Node& node, const std::string& path);
/// An aircraft entry's `actuators:` section (defaults when absent).
ActuatorSettings read_actuators(const yaml_fields::Section& aircraft_entry);

WindSettings read_wind(const yaml_fields::Section& root);
SimulationSettings read_simulation(const yaml_fields::Section& root);
OutputSettings read_output(const yaml_fields::Section& root);
/// `initial.perturbation` (zero when absent).
AircraftInitial::Perturbation read_perturbation(const yaml_fields::Section& initial);
/// An aircraft entry's `controllers:` list (empty when absent).
std::vector<ControllerSpec> read_controllers(const yaml_fields::Section& aircraft_entry);
/// The keys of a `type: localization` entry besides type and sample_rate_hz
/// (scenario_localization_loader.cpp).
const std::vector<std::string>& localization_keys();
/// Fills c.localization from a `type: localization` entry (c.kind set to Localization).
ControllerSpec read_localization(const yaml_fields::Section& s, ControllerSpec c);

// scenario_camera_loader.cpp (aero/camera_spec.h)
/// The top-level `scene:` (defaults when absent); the ground altitude from `ground`.
SceneSpec read_scene(const yaml_fields::Section& root, const GroundSettings& ground);
/// An aircraft entry's `camera:` (present = false when absent).
CameraSpec read_camera(const yaml_fields::Section& aircraft_entry);
/// An aircraft entry's `vision:` (present = false when absent); needs the camera,
/// resolves `feeds` against the aircraft's controllers.
/// A landmarks estimator needs markers in `scene`.
VisionSpec read_vision(const yaml_fields::Section& aircraft_entry, const std::vector<ControllerSpec>& controllers,
                       const CameraSpec& camera, const SceneSpec& scene);

}  // namespace aero::scenario_detail
