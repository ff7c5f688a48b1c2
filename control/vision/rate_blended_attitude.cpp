#include "control/vision/rate_blended_attitude.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "aero/rotation.h"

namespace vision {
namespace {

double wrap_to_pi(double a) {
  a = std::remainder(a, 2.0 * M_PI);  // [-pi, pi]
  return a <= -M_PI ? a + 2.0 * M_PI : a;
}

}  // namespace

RateBlendedAttitude::RateBlendedAttitude(double rate_hz, double latency_s, double correction_time_s,
                                         bool heading_from_camera)
    : heading_from_camera_(heading_from_camera) {
  if (!(rate_hz > 0.0 && std::isfinite(rate_hz)))
    throw std::invalid_argument("RateBlendedAttitude: rate_hz must be > 0 and finite, got " + std::to_string(rate_hz));
  if (!(latency_s >= 0.0 && std::isfinite(latency_s)))
    throw std::invalid_argument("RateBlendedAttitude: latency_s must be >= 0 and finite, got " +
                                std::to_string(latency_s));
  if (!(correction_time_s >= 0.0 && std::isfinite(correction_time_s)))
    throw std::invalid_argument("RateBlendedAttitude: correction_time_s must be >= 0 and finite, got " +
                                std::to_string(correction_time_s));
  h_s_ = 1.0 / rate_hz;
  keep_s_ = latency_s + 3.0 * h_s_;
  gain_ = correction_time_s > 0.0 ? 1.0 - std::exp(-h_s_ / correction_time_s) : 1.0;
  ramp_s_ = correction_time_s > 0.0 ? h_s_ : 0.0;
}

Eigen::Vector3d RateBlendedAttitude::offset_at(double t_s) const {
  if (ramp_s_ <= 0.0) return b_to_;
  const double w = std::clamp((t_s - ramp_start_s_) / ramp_s_, 0.0, 1.0);
  return b_from_ + w * (b_to_ - b_from_);
}

Eigen::Vector3d RateBlendedAttitude::update(double t_s, const Eigen::Vector3d& w_B_rad_s,
                                            const vision::AttitudeEstimate& latest, const Eigen::Vector3d& truth_rad) {
  if (!std::isfinite(t_s)) throw std::invalid_argument("RateBlendedAttitude::update: t_s must be finite");
  const double tol_s = 1e-6 * h_s_;
  if (!started_) {
    started_ = true;
    last_t_s_ = t_s;
    w_prev_ = w_B_rad_s;
    b_from_ = b_to_ = out_ = truth_rad;
    ramp_start_s_ = t_s;
    history_.push_back({t_s, integral_});
  }
  if (t_s < last_t_s_ - tol_s) {
    throw std::invalid_argument("RateBlendedAttitude::update: time went back from " + std::to_string(last_t_s_) +
                                " s to " + std::to_string(t_s) + " s");
  }
  const double dt = t_s - last_t_s_;
  if (dt > 0.0) {
    const aero::EulerAngles e{out_.x(), out_.y(), out_.z()};
    integral_ += aero::euler_rates(e, 0.5 * (w_prev_ + w_B_rad_s)) * dt;
    last_t_s_ = t_s;
    history_.push_back({t_s, integral_});
    while (history_.size() > 1 && history_[1].t_s < t_s - keep_s_) history_.pop_front();
  }
  w_prev_ = w_B_rad_s;

  const bool fresh = latest.t_capture_s > last_capture_s_ + tol_s;
  if (fresh && (latest.attitude_valid || (heading_from_camera_ && latest.heading_valid))) {
    last_capture_s_ = latest.t_capture_s;
    // I at the first call at or after the capture instant: the state the frame was drawn from.
    Eigen::Vector3d I_k = history_.front().integral;
    for (const Past& p : history_) {
      if (p.t_s >= latest.t_capture_s - tol_s) {
        I_k = p.integral;
        break;
      }
    }
    b_from_ = offset_at(t_s);
    ramp_start_s_ = t_s;
    const Eigen::Vector3d z(latest.phi_rad, latest.theta_rad, latest.psi_rad);
    if (latest.attitude_valid) {
      b_to_.x() += gain_ * wrap_to_pi(z.x() - I_k.x() - b_to_.x());
      b_to_.y() += gain_ * (z.y() - I_k.y() - b_to_.y());
      ++n_attitude_;
    }
    if (heading_from_camera_ && latest.heading_valid) {
      b_to_.z() += gain_ * wrap_to_pi(z.z() - I_k.z() - b_to_.z());
      ++n_heading_;
    }
  }
  out_ = integral_ + offset_at(t_s);
  out_.x() = wrap_to_pi(out_.x());
  out_.z() = heading_from_camera_ ? wrap_to_pi(out_.z()) : truth_rad.z();
  return out_;
}

}  // namespace vision
