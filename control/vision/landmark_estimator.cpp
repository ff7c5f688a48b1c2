#include "control/vision/landmark_estimator.h"

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>
#include <opencv2/aruco.hpp>
#include <opencv2/calib3d.hpp>
#include <opencv2/core/eigen.hpp>
#include <opencv2/imgproc.hpp>
#include <set>
#include <stdexcept>
#include <string>
#include <utility>

#include "aero/rotation.h"
#include "control/vision/planar_pose.h"

namespace vision {

struct LandmarkEstimator::Detector {
  cv::Ptr<cv::aruco::Dictionary> dictionary;
  cv::Ptr<cv::aruco::DetectorParameters> parameters;
};

void LandmarkSettings::validate() const {
  if (min_markers < 1) throw std::invalid_argument("LandmarkSettings.min_markers: must be >= 1");
  if (!(max_reprojection_px > 0.0 && std::isfinite(max_reprojection_px)))
    throw std::invalid_argument("LandmarkSettings.max_reprojection_px: must be > 0 and finite");
  if (corner_window_px < 1) throw std::invalid_argument("LandmarkSettings.corner_window_px: must be >= 1");
  if (threshold_window_px < 3 || threshold_window_px % 2 == 0)
    throw std::invalid_argument("LandmarkSettings.threshold_window_px: must be odd and >= 3");
}

LandmarkEstimator::LandmarkEstimator(Intrinsics k, CameraMount mount, std::vector<GroundMarker> markers,
                                     double ground_down_m, LandmarkSettings settings)
    : k_(k), mount_(std::move(mount)), markers_(std::move(markers)), settings_(settings) {
  k_.validate();
  settings_.validate();
  if (!std::isfinite(ground_down_m)) throw std::invalid_argument("LandmarkEstimator: ground_down_m must be finite");
  std::set<int> ids;
  for (const auto& m : markers_) {
    const std::string which = "LandmarkEstimator: marker id " + std::to_string(m.id) + ": ";
    if (m.id < 0 || m.id > 49) throw std::invalid_argument(which + "id must be in 0..49 (DICT_4X4_50)");
    if (!ids.insert(m.id).second) throw std::invalid_argument(which + "id is used twice");
    if (!(m.size_m > 0.0 && std::isfinite(m.size_m))) throw std::invalid_argument(which + "size_m must be > 0");
    if (!m.center_N_m.allFinite() || !std::isfinite(m.yaw_rad))
      throw std::invalid_argument(which + "centre and yaw must be finite");
    if (std::abs(m.center_N_m.z() - ground_down_m) > 1e-6)
      throw std::invalid_argument(which + "centre down " + std::to_string(m.center_N_m.z()) +
                                  " m is not on the ground plane (down " + std::to_string(ground_down_m) + " m)");
  }
  detector_ = std::make_unique<Detector>();
  detector_->dictionary = cv::aruco::getPredefinedDictionary(cv::aruco::DICT_4X4_50);
  detector_->parameters = cv::aruco::DetectorParameters::create();
  detector_->parameters->adaptiveThreshWinSizeMin = settings_.threshold_window_px;
  detector_->parameters->adaptiveThreshWinSizeMax = settings_.threshold_window_px;
  if (settings_.refine_corners) {
    detector_->parameters->cornerRefinementMethod = cv::aruco::CORNER_REFINE_SUBPIX;
    detector_->parameters->cornerRefinementWinSize = settings_.corner_window_px;
  }
}

LandmarkEstimator::~LandmarkEstimator() = default;
LandmarkEstimator::LandmarkEstimator(LandmarkEstimator&&) noexcept = default;
LandmarkEstimator& LandmarkEstimator::operator=(LandmarkEstimator&&) noexcept = default;

std::vector<MarkerDetection> LandmarkEstimator::detect(const cv::Mat& bgr) const {
  if (bgr.type() != CV_8UC3)
    throw std::invalid_argument("LandmarkEstimator: image must be CV_8UC3 (BGR), got type " +
                                std::to_string(bgr.type()));
  if (bgr.cols != k_.width_px || bgr.rows != k_.height_px)
    throw std::invalid_argument("LandmarkEstimator: image is " + std::to_string(bgr.cols) + " x " +
                                std::to_string(bgr.rows) + " px, the intrinsics say " +
                                std::to_string(k_.width_px) + " x " + std::to_string(k_.height_px));
  cv::Mat gray;
  cv::cvtColor(bgr, gray, cv::COLOR_BGR2GRAY);
  std::vector<std::vector<cv::Point2f>> corners;
  std::vector<int> ids;
  cv::aruco::detectMarkers(gray, detector_->dictionary, corners, ids, detector_->parameters);
  std::vector<MarkerDetection> out;
  std::set<int> seen;
  for (size_t i = 0; i < ids.size(); ++i) {
    bool known = false;
    for (const auto& m : markers_) known = known || m.id == ids[i];
    if (!known || !seen.insert(ids[i]).second) continue;  // unknown, or a second copy: ambiguous, skip
    MarkerDetection d;
    d.id = ids[i];
    for (int c = 0; c < 4; ++c) d.corners_px[c] = Eigen::Vector2d(corners[i][c].x, corners[i][c].y);
    out.push_back(d);
  }
  return out;
}


AttitudeEstimate LandmarkEstimator::estimate_from_detections(const std::vector<MarkerDetection>& detections) const {
  AttitudeEstimate e;
  std::vector<Eigen::Vector3d> obj_N;
  std::vector<cv::Point2d> img;
  for (const auto& d : detections) {
    const GroundMarker* m = nullptr;
    for (const auto& g : markers_)
      if (g.id == d.id) m = &g;
    if (!m) continue;
    const auto c_N = m->corners_N_m();
    for (int c = 0; c < 4; ++c) {
      obj_N.push_back(c_N[c]);
      img.emplace_back(d.corners_px[c].x(), d.corners_px[c].y());
    }
  }
  const int n_seen = static_cast<int>(obj_N.size() / 4);
  if (n_seen < settings_.min_markers) {
    e.status = std::to_string(n_seen) + " markers < " + std::to_string(settings_.min_markers) + " needed";
    return e;
  }
  cv::Mat K;
  cv::eigen2cv(k_.K(), K);  // declared in opencv2/core/eigen.hpp
  // Which markers belong together: one false detection (ArUco reading a
  // distant marker's id: 3900 px off, or a square around a real marker: 33 px)
  // pulled the joint fit off the genuine ones and rejected the frame, or left
  // a badly conditioned pose of two markers (an external review).
  const std::vector<bool> keep = consistent_markers(obj_N, img, K, kOutlierFactor * settings_.max_reprojection_px);
  const int dropped = static_cast<int>(std::count(keep.begin(), keep.end(), false));
  Eigen::Vector3d ref;
  std::vector<cv::Point2d> img_kept;
  const std::vector<cv::Point3d> obj = centred(obj_N, keep, ref, img, img_kept);
  img = std::move(img_kept);
  const int n_markers = n_seen - dropped;
  if (n_markers < settings_.min_markers) {
    e.status = std::to_string(n_markers) + " markers < " + std::to_string(settings_.min_markers) + " needed (" +
               std::to_string(dropped) + " dropped as outliers)";
    return e;
  }
  const PlanarPose pose = fit_planar_pose(obj, img, K);
  if (!pose.ok) {
    e.status = "solvePnP failed";
    return e;
  }
  const double rms = pose.rms_px;
  if (!(rms <= settings_.max_reprojection_px)) {
    e.status = "reprojection error too large: " + std::to_string(rms) + " px > " +
               std::to_string(settings_.max_reprojection_px);
    return e;
  }
  // The planar ambiguity: a second pose that explains the corners within the
  // same threshold leaves the attitude undetermined (one small or distant
  // marker: a review saw roll -170 deg accepted at 0.46 px for a true 0.7 deg).
  if (pose.alternative_rms_px <= settings_.max_reprojection_px) {
    e.status = "ambiguous pose: the planar alternative reprojects within " +
               std::to_string(pose.alternative_rms_px) + " px <= " + std::to_string(settings_.max_reprojection_px) +
               " (" + std::to_string(n_markers) + " markers)";
    return e;
  }
  cv::Mat R_CN_cv;
  cv::Rodrigues(pose.rvec, R_CN_cv);
  Eigen::Matrix3d R_CN;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) R_CN(r, c) = R_CN_cv.at<double>(r, c);
  const Eigen::Vector3d t_C(pose.tvec.at<double>(0), pose.tvec.at<double>(1), pose.tvec.at<double>(2));
  const Eigen::Matrix3d R_NC = R_CN.transpose();
  const Eigen::Vector3d c_N = ref - R_NC * t_C;
  const Eigen::Matrix3d R_NB = R_NC * mount_.R_BC.transpose();
  const aero::EulerAngles eul = aero::euler_from_quaternion(Eigen::Quaterniond(R_NB));
  e.attitude_valid = e.heading_valid = e.position_valid = true;
  e.phi_rad = eul.phi_rad;
  e.theta_rad = eul.theta_rad;
  e.psi_rad = eul.psi_rad;
  e.p_N_m = c_N - R_NB * mount_.r_B_m;
  e.quality = 1.0 - rms / settings_.max_reprojection_px;
  e.status = "ok: landmarks, " + std::to_string(n_markers) + " markers" +
             (dropped > 0 ? " (" + std::to_string(dropped) + " dropped as outliers)" : std::string()) +
             ", reprojection rms " + std::to_string(rms) + " px";
  return e;
}

std::optional<Eigen::Vector3d> LandmarkEstimator::position_given_attitude(
    const std::vector<MarkerDetection>& detections, const Eigen::Matrix3d& R_NB) const {
  const Eigen::Matrix3d R_NC = R_NB * mount_.R_BC;
  const Eigen::Matrix3d K_inv = k_.K().inverse();
  Eigen::Matrix3d A = Eigen::Matrix3d::Zero();
  Eigen::Vector3d b = Eigen::Vector3d::Zero();
  int n = 0;
  for (const auto& d : detections) {
    const GroundMarker* m = nullptr;
    for (const auto& g : markers_)
      if (g.id == d.id) m = &g;
    if (!m) continue;
    const auto c_N = m->corners_N_m();
    for (int c = 0; c < 4; ++c) {
      const Eigen::Vector3d r = (R_NC * K_inv * Eigen::Vector3d(d.corners_px[c].x(), d.corners_px[c].y(), 1.0)).normalized();
      const Eigen::Matrix3d P = Eigen::Matrix3d::Identity() - r * r.transpose();
      A += P;
      b += P * c_N[c];
      ++n;
    }
  }
  if (n < 2) return std::nullopt;
  const Eigen::Vector3d c = A.ldlt().solve(b);
  return c - R_NB * mount_.r_B_m;
}

AttitudeEstimate LandmarkEstimator::estimate(const cv::Mat& bgr) const {
  return estimate_from_detections(detect(bgr));
}

}  // namespace vision
