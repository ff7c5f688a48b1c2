#pragma once
// From a scenario's camera fields (aero/camera_spec.h) to the renderer's and
// the estimator's inputs: intrinsics, mount, scene, effects, and the other
// bodies of a run as simple shapes. Plain conversions, no state.
#include <string>
#include <vector>

#include "aero/camera_spec.h"
#include "aero/scenario.h"
#include "control/vision/ground_marker.h"
#include "control/vision/pinhole_camera.h"
#include "plugin/camera_renderer.h"

namespace plugin {

/// explicit fx/fy/cx/cy, else Intrinsics::from_horizontal_fov(w, h, hfov).
vision::Intrinsics camera_intrinsics(const aero::CameraSpec& c);
/// r_B = position_B_m; R_BC = Rz(yaw) Ry(pitch) Rx(roll) CameraMount::forward_looking()
/// (aero/camera_spec.h; pitch = -depression gives forward_looking_depressed(depression)).
vision::CameraMount camera_mount(const aero::CameraSpec& c);
/// The markers of the scene on the ground plane (down = -ground_altitude_m).
std::vector<vision::GroundMarker> scene_markers(const aero::SceneSpec& s);
/// Colours RGB -> BGR, ground down = -ground_altitude_m, runway, markers.
CameraScene camera_scene(const aero::SceneSpec& s);
ImageEffects camera_effects(const aero::CameraSpec& c);

/// The shape every body of a run is drawn with: a box of the solid uniform
/// body with the same principal moments (as plugin::AeroWorld's default
/// collision box), half extents a_i^2 = 3 (I_j + I_k - I_i) / (2 m), each at
/// least 1 % of the largest; axes: body axes (the small Ixz tilt of the
/// principal axes is ignored in the picture).
Eigen::Vector3d body_half_extents_m(const aero::MassProperties& m);

/// The shapes of the scenario's bodies (aircraft first, then rigid bodies, the
/// order of the engines' state vectors), at zero pose.
std::vector<RenderBody> scenario_body_shapes(const aero::Scenario& sc);

/// The index of the aircraft whose camera `name` selects: `name` empty: the
/// first aircraft with a camera. Throws std::invalid_argument naming the
/// aircraft (unknown, or without a `camera:`) or saying that none has one.
std::size_t camera_aircraft_index(const aero::Scenario& sc, const std::string& name);

}  // namespace plugin
