#include "control/localization/setpoint_schedule.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace control::localization {

SetpointSchedule::SetpointSchedule(SetpointScheduleConfig config) : c_(std::move(config)) {
  if (!c_.trim_angles_rad.allFinite()) throw std::invalid_argument("setpoint schedule: trim angles not finite");
  double bank_sum = std::abs(c_.trim_angles_rad(1)), prev = 0.0;
  for (std::size_t i = 0; i < c_.entries.size(); ++i) {
    const double t = c_.entries[i].t_s;
    if (!std::isfinite(t) || t < 0.0 || (i > 0 && !(t > c_.entries[i - 1].t_s)) ||
        !c_.entries[i].offset_rad.allFinite()) {
      throw std::invalid_argument("setpoint schedule: entry " + std::to_string(i) +
                                  ": times must be >= 0 and strictly increasing, offsets finite");
    }
    bank_sum += 1.2 * std::abs(c_.entries[i].offset_rad(1) - prev);
    prev = c_.entries[i].offset_rad(1);
  }
  if (c_.heading == aero::LocalizationHeadingSetpoint::CoordinatedTurn) {
    c_.bank_dynamics.validate("setpoint schedule: bank dynamics");
    if (!std::isfinite(c_.V_ref_m_s) || c_.V_ref_m_s <= 0.0) {
      throw std::invalid_argument("setpoint schedule: coordinated_turn needs V_ref_m_s > 0, got " +
                                  std::to_string(c_.V_ref_m_s));
    }
    if (!std::isfinite(c_.g_m_s2) || c_.g_m_s2 <= 0.0) {
      throw std::invalid_argument("setpoint schedule: coordinated_turn needs g_m_s2 > 0");
    }
    if (bank_sum >= 0.5 * M_PI) {
      throw std::invalid_argument("setpoint schedule: coordinated_turn with bank steps whose reference can reach "
                                  "90 deg (tan phi_ref is singular): keep |trim bank| + 1.2 sum |bank steps| < 90 deg");
    }
  }
}

Eigen::Vector3d SetpointSchedule::stepped_at(double t_s) const {
  Eigen::Vector3d off = Eigen::Vector3d::Zero();
  for (const auto& s : c_.entries) {
    if (t_s >= s.t_s - 1e-9) off = s.offset_rad;
  }
  return c_.trim_angles_rad + off;
}

double SetpointSchedule::bank_reference_rad(double t_s) const {
  double phi = c_.trim_angles_rad(1), prev = 0.0;
  for (const auto& s : c_.entries) {
    const double A = s.offset_rad(1) - prev;
    prev = s.offset_rad(1);
    if (t_s < s.t_s || A == 0.0) continue;
    phi += desired_step_response(c_.bank_dynamics, A, t_s - s.t_s)(0);
  }
  return phi;
}

double SetpointSchedule::turn_rate_rad_s(double t_s) const {
  if (c_.heading != aero::LocalizationHeadingSetpoint::CoordinatedTurn) return 0.0;
  return c_.g_m_s2 * std::tan(bank_reference_rad(t_s)) / c_.V_ref_m_s;
}

Eigen::Vector3d SetpointSchedule::advance(double t_s) {
  if (!std::isfinite(t_s) || t_s < t_last_s_ - 1e-12) {
    throw std::invalid_argument("setpoint schedule: advance(t) needs a finite t not before the last call");
  }
  if (c_.heading == aero::LocalizationHeadingSetpoint::CoordinatedTurn && t_s > t_last_s_) {
    // Simpson on n (even) sub-intervals of at most 5 ms. phi_ref has a kink (x'' jumps) at each
    // entry time, so the rule is applied piecewise between the entry times inside the interval.
    std::vector<double> cuts{t_last_s_};
    for (const auto& s : c_.entries) {
      if (s.t_s > t_last_s_ && s.t_s < t_s) cuts.push_back(s.t_s);
    }
    cuts.push_back(t_s);
    for (std::size_t j = 0; j + 1 < cuts.size(); ++j) {
      const double a = cuts[j], b = cuts[j + 1];
      int n = static_cast<int>(std::ceil((b - a) / 0.005));
      n = std::max(2, n + (n % 2));
      const double h = (b - a) / n;
      double sum = turn_rate_rad_s(a) + turn_rate_rad_s(b);
      for (int i = 1; i < n; ++i) sum += (i % 2 ? 4.0 : 2.0) * turn_rate_rad_s(a + i * h);
      psi_turn_rad_ += sum * h / 3.0;
    }
  }
  t_last_s_ = std::max(t_last_s_, t_s);
  Eigen::Vector3d x0 = stepped_at(t_s);
  x0(2) += psi_turn_rad_;
  return x0;
}

}  // namespace control::localization
