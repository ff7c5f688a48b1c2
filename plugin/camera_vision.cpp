#include "plugin/camera_vision.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "plugin/camera_setup.h"
#include "control/vision/rate_blended_attitude.h"

namespace plugin {

vision::VisionSensorSettings vision_settings(const aero::CameraSpec& camera, const aero::VisionSpec& v) {
  vision::VisionSensorSettings s;
  s.rate_hz = camera.rate_hz;
  s.latency_s = camera.latency_s;
  s.estimator = v.estimator == aero::VisionEstimator::Horizon     ? vision::EstimatorKind::Horizon
                : v.estimator == aero::VisionEstimator::Landmarks ? vision::EstimatorKind::Landmarks
                                                                  : vision::EstimatorKind::Combined;
  s.on_loss = v.on_loss == aero::VisionOnLoss::Hold    ? vision::OnLoss::Hold
              : v.on_loss == aero::VisionOnLoss::Truth ? vision::OnLoss::Truth
                                                       : vision::OnLoss::IntegrateRates;
  s.max_hold_s = v.max_hold_s;
  return s;
}

VisionLink make_vision_link(const aero::Scenario& sc, std::size_t i,
                            const std::shared_ptr<const WorldSnapshot>& world) {
  if (i >= sc.aircraft.size() || !sc.aircraft[i].camera.present || !sc.aircraft[i].vision.present) {
    throw std::invalid_argument("make_vision_link: aircraft " + std::to_string(i) + " has no camera and vision");
  }
  const aero::ScenarioAircraft& a = sc.aircraft[i];
  auto camera = std::make_shared<CameraRecorder>(sc, i);
  const double rate = a.camera.rate_hz;
  const std::size_t n_bodies = sc.aircraft.size() + sc.rigid_bodies.size();
  vision::FrameSource frames = [camera, world, rate, i, n_bodies](double t_s, const aero::RigidBodyState& own) {
    const auto frame = static_cast<std::uint64_t>(std::llround(t_s * rate));
    if (!world || world->states.size() != n_bodies) return camera->render_alone(own, frame);
    std::vector<aero::RigidBodyState> states = world->states;
    states[i] = own;
    return camera->render(states, frame);
  };
  VisionLink link;
  link.sensor = std::make_shared<vision::VisionAttitudeSensor>(
      camera_intrinsics(a.camera), camera_mount(a.camera), scene_markers(sc.scene), -sc.scene.ground_altitude_m,
      vision_settings(a.camera, a.vision), std::move(frames));
  link.records = std::make_shared<std::vector<VisionRecord>>();
  std::shared_ptr<vision::RateBlendedAttitude> blend;
  if (a.vision.between_frames == aero::VisionBetweenFrames::IntegrateRates) {
    blend = std::make_shared<vision::RateBlendedAttitude>(a.camera.rate_hz, a.camera.latency_s, a.vision.correction_time_s,
                                                  a.vision.estimator != aero::VisionEstimator::Horizon);
  }
  link.source = [sensor = link.sensor, records = link.records, blend](double t, const aero::RigidBodyState& s,
                                                                      const control::SignalFrame& truth) {
    constexpr int kTheta = static_cast<int>(control::Signal::Theta), kPhi = static_cast<int>(control::Signal::Phi),
                  kPsi = static_cast<int>(control::Signal::Psi);
    control::SignalFrame seen = sensor->measure(t, s, truth);
    const vision::AttitudeEstimate& e = sensor->latest();
    if (blend) {
      const Eigen::Vector3d x =
          blend->update(t, s.w_B_rad_s, e, Eigen::Vector3d(truth.x(kPhi), truth.x(kTheta), truth.x(kPsi)));
      seen.x(kPhi) = x.x();
      seen.x(kTheta) = x.y();
      seen.x(kPsi) = x.z();
    }
    const VisionRecord r{t,          e.t_capture_s,      e.phi_rad,          e.theta_rad,       e.psi_rad,
                         e.attitude_valid, e.heading_valid, seen.x(kPhi), seen.x(kTheta), seen.x(kPsi)};
    if (!records->empty() && records->back().t_s == t) {
      records->back() = r;
    } else {
      records->push_back(r);
    }
    return seen;
  };
  return link;
}

const std::vector<std::string>& vision_log_columns() {
  static const std::vector<std::string> c = {"phi_est_rad", "theta_est_rad", "psi_est_rad", "vision_valid",
                                             "vision_heading_valid", "vision_t_capture_s"};
  return c;
}

void append_vision_columns(control::FlightLog& log, const std::vector<VisionRecord>& records) {
  for (const std::string& c : vision_log_columns()) log.extra_columns.push_back(c);
  std::size_t j = 0;  // records and samples both increase in t
  for (control::FlightSample& s : log.samples) {
    while (j < records.size() && records[j].t_s <= s.t_s + 1e-9) ++j;
    if (j == 0) {
      s.extra.insert(s.extra.end(), {0.0, 0.0, 0.0, 0.0, 0.0, 0.0});
      continue;
    }
    const VisionRecord& r = records[j - 1];
    s.extra.insert(s.extra.end(), {r.phi_rad, r.theta_rad, r.psi_rad, r.attitude_valid ? 1.0 : 0.0,
                                   r.heading_valid ? 1.0 : 0.0, r.t_capture_s});
  }
}

}  // namespace plugin
