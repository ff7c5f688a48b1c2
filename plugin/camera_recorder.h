#pragma once
// One aircraft's camera during a run: its renderer (plugin/camera_renderer.h)
// built from the scenario (scene:, the aircraft's camera:), the other bodies
// drawn as boxes (plugin/camera_setup.h), and the frame clock. Frame k is
// captured at t_k = k / rate_hz; during a run (observe() as the Bullet
// engine's on_step) frame k is rendered from the first step state at
// t >= t_k - 1e-9 s, i.e. up to one step dt late when dt does not divide 1 / rate
// (the frames stay at the camera's rate: a step that passes several capture
// instants emits the same image for each).
#include <opencv2/core.hpp>

#include <cstdint>
#include <functional>
#include <vector>

#include "aero/scenario.h"
#include "plugin/camera_renderer.h"

namespace plugin {

class CameraRecorder {
 public:
  /// Called for each frame k (captured at t_k), with the image (CV_8UC3, BGR).
  using Sink = std::function<void(std::uint64_t k, double t_k_s, const cv::Mat& frame)>;

  /// Throws std::invalid_argument when aircraft_index is out of range or that
  /// aircraft has no camera, and what CameraRenderer throws.
  CameraRecorder(const aero::Scenario& sc, std::size_t aircraft_index, Sink sink = {});

  /// The image of this camera for the bodies' states (the scenario's order:
  /// aircraft, then rigid bodies; the camera's own body is not drawn), with
  /// the noise of frame `frame_index`.
  cv::Mat render(const std::vector<aero::RigidBodyState>& states, std::uint64_t frame_index) const;
  /// The same with no other body in view (engines that keep no shared world).
  cv::Mat render_alone(const aero::RigidBodyState& own, std::uint64_t frame_index) const;

  /// The frame clock: renders and emits every frame due by t_s (see above).
  void observe(double t_s, const std::vector<aero::RigidBodyState>& states);

  double rate_hz() const { return rate_hz_; }
  std::uint64_t frames_emitted() const { return next_frame_; }
  const CameraRenderer& renderer() const { return renderer_; }
  const vision::CameraMount& mount() const { return mount_; }

 private:
  std::size_t own_;
  vision::CameraMount mount_;
  CameraRenderer renderer_;
  std::vector<RenderBody> shapes_;
  double rate_hz_;
  Sink sink_;
  std::uint64_t next_frame_ = 0;
};

}  // namespace plugin
