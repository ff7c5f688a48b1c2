#pragma once
// The camera as an attitude sensor in the loop (issue 6, "In the loop"; the API
// agreed in /work/stage/vision-api.md): frames at a fixed rate, each estimated
// (horizon, landmarks, or both) and made available after a latency; the
// controllers see the true signals with theta, phi, psi replaced by the latest
// available estimate, and, while there is none, what the OnLoss policy says.
//
// Timing (all times in s, t the argument of measure()):
//   frames are captured at t_k = k / rate_hz (k integer, from the first call on):
//   the first call with t >= t_k captures frame k: FrameSource(t_k, state at that
//   call) (so the caller's steps should land on the frame instants for the
//   image to show the state at t_k exactly; otherwise it shows the state up to
//   one step later). When a call skips several frame instants only the newest
//   is captured. The estimate is computed at capture and becomes available at
//   t_k + latency_s: the first call with t >= t_k + latency_s - 1e-6 / rate_hz
//   sees it. Between frames the seen values are held (zero-order hold).
// Channels: roll/pitch (attitude) and heading are two channels, each with its own
//   last valid estimate. A channel is "in loss" while the latest available
//   estimate is not valid for it; then:
//     Hold            the last valid values;
//     IntegrateRates  dead reckoning with the true body rates (an ideal gyro):
//                     the last valid estimate (captured at t_k) plus the
//                     integral of the Euler rates from t_k to t (thesis (2.22),
//                     aero::euler_rates at the seen angles; forward Euler
//                     between calls, the rates of the earlier call), so the
//                     latency is bridged too;
//     Truth           the true values (a fallback sensor).
//   A channel not valid for max_hold_s since its last valid estimate became
//   available is lost (attitude_lost(), heading_lost()); the policy goes on.
//   Before the first estimate is available, the last valid values are the truth
//   at the first call (alignment at start), counted as valid at that time.
//   The horizon gives no heading: with EstimatorKind::Horizon psi is the truth
//   (an ideal compass) and the heading channel is never lost.
// Estimators: Horizon (horizon_estimator.h), Landmarks (landmark_estimator.h),
//   Combined: landmarks when they give a valid estimate, else the horizon (roll
//   and pitch only; status then names both). When both are valid, roll and
//   pitch come from the horizon (a line across the whole image is better
//   conditioned than markers tens of pixels wide: in the tests 0.07 deg against
//   0.3 deg for two 30 m markers at 150-200 m), heading from the landmarks, and
//   the position is re-solved for that attitude
//   (LandmarkEstimator::position_given_attitude); quality = min of the two.
#include <deque>
#include <functional>
#include <opencv2/core.hpp>
#include <optional>
#include <vector>

#include "aero/six_dof.h"
#include "control/signals.h"
#include "control/vision/attitude_estimate.h"
#include "control/vision/ground_marker.h"
#include "control/vision/horizon_estimator.h"
#include "control/vision/landmark_estimator.h"
#include "control/vision/pinhole_camera.h"

namespace vision {

enum class EstimatorKind { Horizon, Landmarks, Combined };  ///< combined: landmarks when seen, else horizon
enum class OnLoss { Hold, IntegrateRates, Truth };          ///< what the controllers see without a valid estimate

/// Parse "horizon" / "landmarks" / "combined" and "hold" / "integrate_rates" /
/// "truth"; throw std::invalid_argument naming the value and the choices.
EstimatorKind parse_estimator_kind(const std::string& name);
OnLoss parse_on_loss(const std::string& name);
const char* to_string(EstimatorKind k);
const char* to_string(OnLoss p);

struct VisionSensorSettings {
  double rate_hz = 30.0;      ///< frames per second (> 0)
  double latency_s = 0.05;    ///< capture -> estimate available (>= 0)
  EstimatorKind estimator = EstimatorKind::Combined;
  OnLoss on_loss = OnLoss::Hold;
  double max_hold_s = 2.0;    ///< after this without a valid estimate the sensor reports lost (> 0)
  HorizonSettings horizon;    ///< the horizon estimator's tuning
  LandmarkSettings landmarks; ///< the landmark estimator's tuning

  /// Throws std::invalid_argument naming the bad field.
  void validate() const;
};

/// The camera's image at time t for the true state (the plugin's renderer supplies it).
using FrameSource = std::function<cv::Mat(double t_s, const aero::RigidBodyState& true_state)>;

class VisionAttitudeSensor {
 public:
  /// Throws std::invalid_argument for bad settings or intrinsics, an empty
  /// FrameSource, or bad markers (as LandmarkEstimator; markers may be empty for
  /// the horizon estimator, not for Landmarks).
  VisionAttitudeSensor(Intrinsics k, CameraMount mount, std::vector<GroundMarker> markers, double ground_down_m,
                       VisionSensorSettings settings, FrameSource frames);

  /// The signals the controllers see at t: `truth` with theta, phi, psi replaced
  /// by the latest estimate available at t (captured at t_k = k / rate, available
  /// at t_k + latency), per the OnLoss policy (header comment). Calls must not go
  /// back in time (std::invalid_argument); repeated calls at one t are fine.
  control::SignalFrame measure(double t_s, const aero::RigidBodyState& s, const control::SignalFrame& truth);

  /// The latest available estimate (valid or not; status "no estimate yet"
  /// before the first one), for logging phi_est_rad, theta_est_rad, psi_est_rad.
  const AttitudeEstimate& latest() const { return latest_; }
  /// The configured estimator on one image (no timing): what a frame yields.
  AttitudeEstimate estimate(const cv::Mat& bgr) const;

  bool attitude_lost() const { return attitude_lost_; }  ///< as of the last measure()
  bool heading_lost() const { return heading_lost_; }
  long frames_captured() const { return frames_captured_; }
  const VisionSensorSettings& settings() const { return settings_; }

 private:
  struct Channel {  // last valid values and when they became available
    double a = 0.0, b = 0.0;  // attitude: phi, theta; heading: psi, unused
    double valid_since_s = 0.0;
    Eigen::Vector3d rates_integral_at_capture = Eigen::Vector3d::Zero();
  };
  struct Pending {
    AttitudeEstimate estimate;
    Eigen::Vector3d rates_integral_at_capture;
  };
  Intrinsics k_;
  CameraMount mount_;
  VisionSensorSettings settings_;
  FrameSource frames_;
  std::optional<LandmarkEstimator> landmarks_;
  bool started_ = false;
  double last_t_s_ = 0.0;
  long next_frame_ = 0;
  long frames_captured_ = 0;
  std::deque<Pending> pending_;
  Eigen::Vector3d rates_integral_ = Eigen::Vector3d::Zero();  // int of (phi, theta, psi) rates since the start
  Eigen::Vector3d last_w_B_rad_s_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d seen_ = Eigen::Vector3d::Zero();              // phi, theta, psi last output
  AttitudeEstimate latest_;
  Channel attitude_, heading_;
  bool attitude_lost_ = false, heading_lost_ = false;
};

}  // namespace vision
