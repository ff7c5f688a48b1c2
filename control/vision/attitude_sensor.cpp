#include "control/vision/attitude_sensor.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>

#include "aero/rotation.h"

namespace vision {

namespace {

double wrap_pi(double a) {
  a = std::remainder(a, 2.0 * M_PI);  // [-pi, pi]
  return a <= -M_PI ? a + 2.0 * M_PI : a;
}

constexpr int kTheta = static_cast<int>(control::Signal::Theta);
constexpr int kPhi = static_cast<int>(control::Signal::Phi);
constexpr int kPsi = static_cast<int>(control::Signal::Psi);

}  // namespace

EstimatorKind parse_estimator_kind(const std::string& name) {
  if (name == "horizon") return EstimatorKind::Horizon;
  if (name == "landmarks") return EstimatorKind::Landmarks;
  if (name == "combined") return EstimatorKind::Combined;
  throw std::invalid_argument("vision estimator: unknown '" + name + "' (known: horizon, landmarks, combined)");
}

OnLoss parse_on_loss(const std::string& name) {
  if (name == "hold") return OnLoss::Hold;
  if (name == "integrate_rates") return OnLoss::IntegrateRates;
  if (name == "truth") return OnLoss::Truth;
  throw std::invalid_argument("vision on_loss: unknown '" + name + "' (known: hold, integrate_rates, truth)");
}

const char* to_string(EstimatorKind k) {
  switch (k) {
    case EstimatorKind::Horizon: return "horizon";
    case EstimatorKind::Landmarks: return "landmarks";
    case EstimatorKind::Combined: return "combined";
  }
  return "?";
}

const char* to_string(OnLoss p) {
  switch (p) {
    case OnLoss::Hold: return "hold";
    case OnLoss::IntegrateRates: return "integrate_rates";
    case OnLoss::Truth: return "truth";
  }
  return "?";
}

void VisionSensorSettings::validate() const {
  if (!(rate_hz > 0.0 && std::isfinite(rate_hz)))
    throw std::invalid_argument("vision rate_hz: must be > 0 and finite, got " + std::to_string(rate_hz));
  if (!(latency_s >= 0.0 && std::isfinite(latency_s)))
    throw std::invalid_argument("vision latency_s: must be >= 0 and finite, got " + std::to_string(latency_s));
  if (!(max_hold_s > 0.0 && std::isfinite(max_hold_s)))
    throw std::invalid_argument("vision max_hold_s: must be > 0 and finite, got " + std::to_string(max_hold_s));
  horizon.validate();
  landmarks.validate();
}

VisionAttitudeSensor::VisionAttitudeSensor(Intrinsics k, CameraMount mount, std::vector<GroundMarker> markers,
                                           double ground_down_m, VisionSensorSettings settings, FrameSource frames)
    : k_(k), mount_(std::move(mount)), settings_(settings), frames_(std::move(frames)) {
  k_.validate();
  settings_.validate();
  if (!frames_) throw std::invalid_argument("VisionAttitudeSensor: the FrameSource is empty");
  if (settings_.estimator == EstimatorKind::Landmarks && markers.empty())
    throw std::invalid_argument("VisionAttitudeSensor: estimator 'landmarks' needs at least one ground marker");
  if (settings_.estimator != EstimatorKind::Horizon)
    landmarks_.emplace(k_, mount_, std::move(markers), ground_down_m, settings_.landmarks);
  latest_.status = "no estimate yet";
}

AttitudeEstimate VisionAttitudeSensor::estimate(const cv::Mat& bgr) const {
  if (bgr.empty()) {
    AttitudeEstimate e;
    e.status = "no frame";
    return e;
  }
  switch (settings_.estimator) {
    case EstimatorKind::Horizon: return estimate_from_horizon(bgr, k_, mount_, settings_.horizon);
    case EstimatorKind::Landmarks: return landmarks_->estimate(bgr);
    case EstimatorKind::Combined: {
      if (landmarks_->markers().empty()) return estimate_from_horizon(bgr, k_, mount_, settings_.horizon);
      const auto detections = landmarks_->detect(bgr);
      AttitudeEstimate e = landmarks_->estimate_from_detections(detections);
      AttitudeEstimate h = estimate_from_horizon(bgr, k_, mount_, settings_.horizon);
      if (!e.attitude_valid) {
        h.status = "landmarks: " + e.status + "; horizon: " + h.status;
        return h;
      }
      if (!h.attitude_valid) {
        e.status = "landmarks: " + e.status + "; horizon: " + h.status;
        return e;
      }
      // both: roll and pitch from the horizon, heading from the landmarks, position re-solved
      const Eigen::Matrix3d R_NB =
          aero::quaternion_from_euler({h.phi_rad, h.theta_rad, e.psi_rad}).toRotationMatrix();
      if (const auto p = landmarks_->position_given_attitude(detections, R_NB)) e.p_N_m = *p;
      e.phi_rad = h.phi_rad;
      e.theta_rad = h.theta_rad;
      e.quality = std::min(e.quality, h.quality);
      e.status = "landmarks: " + e.status + "; horizon: " + h.status + "; roll and pitch from the horizon";
      return e;
    }
  }
  return {};
}

control::SignalFrame VisionAttitudeSensor::measure(double t_s, const aero::RigidBodyState& s,
                                                   const control::SignalFrame& truth) {
  if (!std::isfinite(t_s)) throw std::invalid_argument("VisionAttitudeSensor::measure: t_s must be finite");
  const double tol_s = 1e-6 / settings_.rate_hz;
  const bool horizon_only = settings_.estimator == EstimatorKind::Horizon;
  if (!started_) {
    started_ = true;
    last_t_s_ = t_s;
    next_frame_ = static_cast<long>(std::ceil(t_s * settings_.rate_hz - 1e-6));
    attitude_ = {truth.x(kPhi), truth.x(kTheta), t_s, Eigen::Vector3d::Zero()};
    heading_ = {truth.x(kPsi), 0.0, t_s, Eigen::Vector3d::Zero()};
    seen_ = {truth.x(kPhi), truth.x(kTheta), truth.x(kPsi)};
    last_w_B_rad_s_ = s.w_B_rad_s;
  }
  if (t_s < last_t_s_ - tol_s)
    throw std::invalid_argument("VisionAttitudeSensor::measure: time went back from " + std::to_string(last_t_s_) +
                                " s to " + std::to_string(t_s) + " s");
  // The integral of the Euler rates (forward Euler: the seen angles and the rates of the earlier call).
  const double dt = t_s - last_t_s_;
  if (dt > 0.0) {
    const aero::EulerAngles e{seen_.x(), seen_.y(), seen_.z()};
    rates_integral_ += aero::euler_rates(e, last_w_B_rad_s_) * dt;
    last_t_s_ = t_s;
  }
  last_w_B_rad_s_ = s.w_B_rad_s;
  // Capture the newest frame instant reached (older skipped ones are dropped).
  const long k_now = static_cast<long>(std::floor(t_s * settings_.rate_hz + 1e-6));
  if (k_now >= next_frame_) {
    const double t_k = static_cast<double>(k_now) / settings_.rate_hz;
    AttitudeEstimate e = estimate(frames_(t_k, s));
    e.t_capture_s = t_k;
    pending_.push_back({std::move(e), rates_integral_});
    ++frames_captured_;
    next_frame_ = k_now + 1;
  }
  // Estimates whose latency has passed become the latest.
  while (!pending_.empty() && pending_.front().estimate.t_capture_s + settings_.latency_s <= t_s + tol_s) {
    Pending p = std::move(pending_.front());
    pending_.pop_front();
    latest_ = std::move(p.estimate);
    const double t_avail = latest_.t_capture_s + settings_.latency_s;
    if (latest_.attitude_valid)
      attitude_ = {latest_.phi_rad, latest_.theta_rad, t_avail, p.rates_integral_at_capture};
    if (latest_.heading_valid) heading_ = {latest_.psi_rad, 0.0, t_avail, p.rates_integral_at_capture};
  }
  control::SignalFrame z = truth;
  const auto channel_value = [&](bool valid, const Channel& c, double truth_a, double truth_b, int i_a,
                                 int i_b) -> Eigen::Vector2d {
    if (valid || settings_.on_loss == OnLoss::Hold) return {c.a, c.b};
    if (settings_.on_loss == OnLoss::Truth) return {truth_a, truth_b};
    const Eigen::Vector3d d = rates_integral_ - c.rates_integral_at_capture;  // IntegrateRates
    return {c.a + d(i_a), c.b + (i_b >= 0 ? d(i_b) : 0.0)};
  };
  const Eigen::Vector2d att =
      channel_value(latest_.attitude_valid, attitude_, truth.x(kPhi), truth.x(kTheta), 0, 1);
  z.x(kPhi) = wrap_pi(att.x());
  z.x(kTheta) = att.y();
  if (!horizon_only) z.x(kPsi) = wrap_pi(channel_value(latest_.heading_valid, heading_, truth.x(kPsi), 0.0, 2, -1).x());
  seen_ = {z.x(kPhi), z.x(kTheta), z.x(kPsi)};
  attitude_lost_ = !latest_.attitude_valid && t_s - attitude_.valid_since_s > settings_.max_hold_s;
  heading_lost_ = !horizon_only && !latest_.heading_valid && t_s - heading_.valid_since_s > settings_.max_hold_s;
  return z;
}

}  // namespace vision
