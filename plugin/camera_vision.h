#pragma once
// The camera in the loop (issue 6, "In the loop"): for an aircraft with
// `vision:`, a vision::VisionAttitudeSensor (control/vision/attitude_sensor.h)
// whose FrameSource is this aircraft's camera (plugin/camera_recorder.h)
// drawing the current world's other bodies, and the SignalSource the
// aircraft's command passes the true signals through
// (control/controller.h make_command_source). Each call is recorded for the
// log columns phi_est_rad, theta_est_rad, psi_est_rad, vision_valid,
// vision_heading_valid, vision_t_capture_s. With `between_frames:
// integrate_rates` the angles the controllers see are the sensor's estimates
// blended with the gyro's rates (control/vision/rate_blended_attitude.h) instead of the
// sensor's held values.
#include <memory>
#include <string>
#include <vector>

#include "aero/scenario.h"
#include "control/controller.h"
#include "control/flight_log.h"
#include "control/vision/attitude_sensor.h"
#include "plugin/camera_recorder.h"

namespace plugin {

/// Every body's state at the start of the current step, in the scenario's
/// order (aircraft, then rigid bodies), as the Bullet engine's on_step sets it.
/// Empty on the other engines: the cameras then draw no other bodies.
struct WorldSnapshot {
  std::vector<aero::RigidBodyState> states;
};

/// The latest available estimate at one command evaluation.
struct VisionRecord {
  double t_s = 0.0;
  double t_capture_s = 0.0;  ///< when the estimate's frame was captured
  double phi_rad = 0.0, theta_rad = 0.0, psi_rad = 0.0;
  bool attitude_valid = false, heading_valid = false;
  /// What the controllers were given at t_s: [phi, theta, psi] (rad), the held
  /// estimate (between_frames: hold) or the rate-aided blend.
  double phi_seen_rad = 0.0, theta_seen_rad = 0.0, psi_seen_rad = 0.0;
};

/// The sensor's settings: rate and latency from `camera:`, the rest from `vision:`.
vision::VisionSensorSettings vision_settings(const aero::CameraSpec& camera, const aero::VisionSpec& vision);

struct VisionLink {
  std::shared_ptr<vision::VisionAttitudeSensor> sensor;
  std::shared_ptr<std::vector<VisionRecord>> records;  ///< one per distinct t of measure()
  control::SignalSource source;                         ///< sensor->measure, recorded
};

/// Builds the sensor of aircraft `aircraft_index` (which must have camera and
/// vision; std::invalid_argument otherwise, or what the sensor throws).
/// Frame k is rendered with the noise of frame k, the aircraft at the state
/// the sensor passes, the other bodies at `world` (may be empty). With
/// between_frames integrate_rates the source passes the sensor's output through
/// a RateBlendedAttitude(rate, latency, correction_time_s, estimator != horizon)
/// fed with the true body rates; on_loss then only matters for the sensor's
/// lost flags (a channel without estimates runs on the rates).
VisionLink make_vision_link(const aero::Scenario& sc, std::size_t aircraft_index,
                            const std::shared_ptr<const WorldSnapshot>& world);

/// phi_est_rad, theta_est_rad, psi_est_rad, vision_valid, vision_heading_valid (1 / 0),
/// vision_t_capture_s (the capture time of the estimate's frame).
const std::vector<std::string>& vision_log_columns();

/// Appends the columns to every sample of `log`: the last record at
/// t <= t_sample + 1e-9 (the estimate the command at t_sample was computed
/// with); before the first record, zeros and not valid.
void append_vision_columns(control::FlightLog& log, const std::vector<VisionRecord>& records);

}  // namespace plugin
