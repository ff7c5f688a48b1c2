#pragma once
// Rate-aided camera attitude (`vision: {between_frames: integrate_rates}`,
// worlds/README.md "Camera and vision"): what the controllers see between the
// camera's frames when a zero-order hold of the delayed estimate is not good
// enough for them (the localization law's differentiating filters: README
// "Vision in the loop", tests/plugin/vision_localization_test.cpp).
//
// A complementary filter in offset form. The gyro (an ideal one: the true body
// rates, as vision::OnLoss::IntegrateRates) carries the high frequencies, the
// camera the low ones:
//   I(t)  = int_0^t E(x(s)) w_B(s) ds       Euler-rate integral, thesis (2.22)
//           (aero::euler_rates at the output angles; trapezoid in w_B between calls)
//   x(t)  = I(t) + b(t)                     the angles seen, [phi, theta, psi]
//   at each new valid estimate z_k of the frame captured at t_k (available at
//   t_k + latency; I(t_k) = I at the first call at or after t_k, the state the
//   frame was rendered from, plugin/camera_vision.cpp):
//     b_k = b_{k-1} + g (z_k - I(t_k) - b_{k-1}),   g = 1 - exp(-h / T),  h = 1 / rate_hz
//   T = correction_time_s. T = 0 (g = 1): x(t) = z_k + I(t) - I(t_k), the
//   estimate at its capture time carried forward by the rates (the latency and
//   the frame interval bridged, the estimate's error passed on whole, a jump at
//   every frame). T > 0: the estimate's error is low-passed with time constant
//   T (for white frame errors of s.d. sigma the offset's s.d. is
//   sigma (g / (2 - g))^1/2, = sigma (h / 2T)^1/2 for h << T) and the step of b
//   is spread linearly over the next h, so x is continuous (its second
//   derivative, which the filters (37) pass with gain 1/mu^2, has no impulses).
//   Roll and pitch are corrected by estimates with attitude_valid, heading by
//   those with heading_valid; without a valid estimate a channel runs on the
//   rates alone (dead reckoning; with the ideal gyro only the integration
//   error accumulates). The first call aligns b to the truth (as the sensor).
//   heading_from_camera = false (horizon estimator): psi is the truth (an ideal
//   compass, as vision::VisionAttitudeSensor).
// phi and psi are wrapped to [-pi, pi]; innovations are wrapped before the gain.
#include <Eigen/Core>
#include <deque>

#include "control/vision/attitude_estimate.h"

namespace vision {

class RateBlendedAttitude {
 public:
  /// Throws std::invalid_argument naming the argument: rate_hz not > 0,
  /// latency_s or correction_time_s not >= 0, or any of them not finite.
  RateBlendedAttitude(double rate_hz, double latency_s, double correction_time_s, bool heading_from_camera);

  /// The angles seen at t_s, [phi, theta, psi] (rad). `latest` is the sensor's
  /// latest available estimate (a new one is recognised by its t_capture_s);
  /// `truth_rad` the true [phi, theta, psi] (used at the first call, and for psi
  /// without heading_from_camera). Calls must not go back in time
  /// (std::invalid_argument); repeated calls at one t return the same angles.
  Eigen::Vector3d update(double t_s, const Eigen::Vector3d& w_B_rad_s, const vision::AttitudeEstimate& latest,
                         const Eigen::Vector3d& truth_rad);

  /// The gain g = 1 - exp(-h / T) (1 for T = 0).
  double gain() const { return gain_; }
  /// Estimates consumed so far (valid for roll and pitch, for heading).
  long attitude_corrections() const { return n_attitude_; }
  long heading_corrections() const { return n_heading_; }

 private:
  Eigen::Vector3d offset_at(double t_s) const;
  double h_s_, keep_s_, gain_;
  bool heading_from_camera_;
  bool started_ = false;
  double last_t_s_ = 0.0, last_capture_s_ = -1e300;
  Eigen::Vector3d integral_ = Eigen::Vector3d::Zero();  // I(t) at last_t_s_
  Eigen::Vector3d w_prev_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d out_ = Eigen::Vector3d::Zero();       // x at last_t_s_
  Eigen::Vector3d b_from_ = Eigen::Vector3d::Zero(), b_to_ = Eigen::Vector3d::Zero();
  double ramp_start_s_ = 0.0, ramp_s_ = 0.0;
  struct Past {
    double t_s;
    Eigen::Vector3d integral;
  };
  std::deque<Past> history_;
  long n_attitude_ = 0, n_heading_ = 0;
};

}  // namespace vision
