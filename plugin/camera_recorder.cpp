#include "plugin/camera_recorder.h"

#include <cmath>
#include <stdexcept>
#include <string>

#include "plugin/camera_setup.h"

namespace plugin {
namespace {

const aero::CameraSpec& camera_of(const aero::Scenario& sc, std::size_t i) {
  if (i >= sc.aircraft.size()) {
    throw std::invalid_argument("CameraRecorder: aircraft index " + std::to_string(i) + " out of range (" +
                                std::to_string(sc.aircraft.size()) + " aircraft)");
  }
  if (!sc.aircraft[i].camera.present) {
    throw std::invalid_argument("CameraRecorder: aircraft '" + sc.aircraft[i].name + "' has no camera");
  }
  return sc.aircraft[i].camera;
}

}  // namespace

CameraRecorder::CameraRecorder(const aero::Scenario& sc, std::size_t aircraft_index, Sink sink)
    : own_(aircraft_index),
      mount_(camera_mount(camera_of(sc, aircraft_index))),
      renderer_(camera_intrinsics(camera_of(sc, aircraft_index)), camera_scene(sc.scene),
                camera_effects(camera_of(sc, aircraft_index))),
      shapes_(scenario_body_shapes(sc)),
      rate_hz_(camera_of(sc, aircraft_index).rate_hz),
      sink_(std::move(sink)) {}

cv::Mat CameraRecorder::render(const std::vector<aero::RigidBodyState>& states, std::uint64_t frame_index) const {
  if (states.size() != shapes_.size() || own_ >= states.size()) {
    throw std::invalid_argument("CameraRecorder::render: " + std::to_string(states.size()) + " states for " +
                                std::to_string(shapes_.size()) + " bodies");
  }
  std::vector<RenderBody> others;
  for (std::size_t i = 0; i < states.size(); ++i) {
    if (i == own_) continue;
    RenderBody b = shapes_[i];
    b.p_N_m = states[i].p_N_m;
    b.q_NB = states[i].q_NB;
    others.push_back(b);
  }
  return renderer_.render(vision::camera_pose(states[own_], mount_), others, frame_index);
}

cv::Mat CameraRecorder::render_alone(const aero::RigidBodyState& own, std::uint64_t frame_index) const {
  return renderer_.render(vision::camera_pose(own, mount_), {}, frame_index);
}

void CameraRecorder::observe(double t_s, const std::vector<aero::RigidBodyState>& states) {
  cv::Mat frame;
  while (static_cast<double>(next_frame_) / rate_hz_ <= t_s + 1e-9) {
    if (frame.empty()) frame = render(states, next_frame_);
    if (sink_) sink_(next_frame_, static_cast<double>(next_frame_) / rate_hz_, frame);
    ++next_frame_;
  }
}

}  // namespace plugin
