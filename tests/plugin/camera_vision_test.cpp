// The camera in the loop (plugin/camera_vision.h wired in plugin/scenario_runner):
// the shipped vision scenarios fly on Bullet with the controllers fed by the
// camera's estimates. Checked against the simulation's own truth: the logged
// estimate against the true angle at its frame's capture time (linear
// interpolation of the logged true state), the targets (roll and pitch
// RMS error <= 0.5 deg, heading <= 1 deg while landmarks are in view), and
// the closed loop against its truth-fed twin.
#include <gtest/gtest.h>

#include <cmath>

#include "aero/rotation.h"
#include "tests/test_constants.h"
#include "aero/scenario_loader.h"
#include "plugin/scenario_runner.h"

namespace {


control::FlightLog fly(const std::string& world) {
  const aero::Scenario s = aero::load_scenario(AEROBULLET_SOURCE_DIR "/worlds/" + world);
  control::FlightLog log = plugin::run_scenario(s).front();
  EXPECT_TRUE(log.status.ok) << log.status.reason;
  return log;
}

int column(const control::FlightLog& log, const std::string& name) {
  for (std::size_t i = 0; i < log.extra_columns.size(); ++i) {
    if (log.extra_columns[i] == name) return static_cast<int>(i);
  }
  ADD_FAILURE() << "no column " << name;
  return 0;
}

/// True Euler angles at time t, linearly interpolated between logged samples.
aero::EulerAngles truth_at(const control::FlightLog& log, double t) {
  std::size_t k = 0;
  while (k + 2 < log.samples.size() && log.samples[k + 1].t_s <= t) ++k;
  const auto& a = log.samples[k];
  const auto& b = log.samples[k + 1];
  const double w = std::clamp((t - a.t_s) / (b.t_s - a.t_s), 0.0, 1.0);
  const aero::EulerAngles ea = aero::euler_from_quaternion(a.state.q_NB), eb = aero::euler_from_quaternion(b.state.q_NB);
  return {ea.phi_rad + w * (eb.phi_rad - ea.phi_rad), ea.theta_rad + w * (eb.theta_rad - ea.theta_rad),
          ea.psi_rad + w * std::remainder(eb.psi_rad - ea.psi_rad, 2 * M_PI)};
}

struct Errors {
  double phi_rms = 0, theta_rms = 0, psi_rms = 0;
  double valid_fraction = 0, heading_fraction = 0;
};

Errors estimate_errors(const control::FlightLog& log) {
  const int phi = column(log, "phi_est_rad"), theta = column(log, "theta_est_rad"), psi = column(log, "psi_est_rad");
  const int valid = column(log, "vision_valid"), hv = column(log, "vision_heading_valid");
  const int tc = column(log, "vision_t_capture_s");
  Errors e;
  int n = 0, nh = 0, total = 0;
  for (const auto& s : log.samples) {
    if (s.t_s < 0.2) continue;  // the first frame's estimate is available at the latency
    ++total;
    if (s.extra[static_cast<std::size_t>(valid)] != 1.0) continue;
    const aero::EulerAngles t = truth_at(log, s.extra[static_cast<std::size_t>(tc)]);
    e.phi_rms += std::pow(s.extra[static_cast<std::size_t>(phi)] - t.phi_rad, 2);
    e.theta_rms += std::pow(s.extra[static_cast<std::size_t>(theta)] - t.theta_rad, 2);
    ++n;
    if (s.extra[static_cast<std::size_t>(hv)] == 1.0) {
      e.psi_rms += std::pow(std::remainder(s.extra[static_cast<std::size_t>(psi)] - t.psi_rad, 2 * M_PI), 2);
      ++nh;
    }
  }
  e.phi_rms = std::sqrt(e.phi_rms / std::max(n, 1));
  e.theta_rms = std::sqrt(e.theta_rms / std::max(n, 1));
  e.psi_rms = std::sqrt(e.psi_rms / std::max(nh, 1));
  e.valid_fraction = static_cast<double>(n) / std::max(total, 1);
  e.heading_fraction = static_cast<double>(nh) / std::max(total, 1);
  return e;
}

double max_abs_phi_after(const control::FlightLog& log, double t0) {
  double m = 0;
  for (const auto& s : log.samples) {
    if (s.t_s >= t0) m = std::max(m, std::abs(aero::euler_from_quaternion(s.state.q_NB).phi_rad));
  }
  return m;
}

TEST(CameraVision, AttitudeHoldFedByTheCameraMeetsTheTargets) {
  const control::FlightLog v = fly("f4c_vision_attitude_hold.yaml");
  const control::FlightLog t = fly("f4c_vision_attitude_hold_truth.yaml");
  ASSERT_EQ(v.extra_columns.size(), 6u);
  EXPECT_TRUE(t.extra_columns.empty());
  const Errors e = estimate_errors(v);
  std::cout << "attitude hold: phi RMS " << e.phi_rms / kDeg << " deg, theta RMS " << e.theta_rms / kDeg
            << " deg, psi RMS " << e.psi_rms / kDeg << " deg; valid " << e.valid_fraction << ", heading "
            << e.heading_fraction << "\n";
  EXPECT_GT(e.valid_fraction, 0.95);
  EXPECT_LE(e.phi_rms, 0.5 * kDeg);
  EXPECT_LE(e.theta_rms, 0.5 * kDeg);
  EXPECT_LE(e.psi_rms, 1.0 * kDeg);
  // The loop closes on the camera as on the truth: wings level (< 1 deg) after 15 s on both.
  EXPECT_LT(max_abs_phi_after(v, 15.0), 1.0 * kDeg);
  EXPECT_LT(max_abs_phi_after(t, 15.0), 1.0 * kDeg);
}

TEST(CameraVision, BankAndReturnFedByTheCameraMeetsTheTargets) {
  const control::FlightLog v = fly("f4c_vision_bank_and_return.yaml");
  const control::FlightLog t = fly("f4c_vision_bank_and_return_truth.yaml");
  const Errors e = estimate_errors(v);
  std::cout << "bank and return: phi RMS " << e.phi_rms / kDeg << " deg, theta RMS " << e.theta_rms / kDeg
            << " deg, psi RMS " << e.psi_rms / kDeg << " deg; valid " << e.valid_fraction << ", heading "
            << e.heading_fraction << "\n";
  EXPECT_GT(e.valid_fraction, 0.95);
  EXPECT_LE(e.phi_rms, 0.5 * kDeg);
  EXPECT_LE(e.theta_rms, 0.5 * kDeg);
  EXPECT_LE(e.psi_rms, 1.0 * kDeg);
  // Same manoeuvre as the truth-fed twin: bank within 1 deg of it throughout.
  ASSERT_EQ(v.samples.size(), t.samples.size());
  double worst = 0;
  for (std::size_t k = 0; k < v.samples.size(); ++k) {
    worst = std::max(worst, std::abs(aero::euler_from_quaternion(v.samples[k].state.q_NB).phi_rad -
                                     aero::euler_from_quaternion(t.samples[k].state.q_NB).phi_rad));
  }
  std::cout << "bank and return: largest bank difference to the truth-fed twin " << worst / kDeg << " deg\n";
  EXPECT_LT(worst, 1.0 * kDeg);
}

}  // namespace
