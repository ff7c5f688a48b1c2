#pragma once
// Full attitude (with heading) and position from known ground markers in one
// BGR image (issue 6, "Estimation").
//
// 1. Detection: ArUco markers of DICT_4X4_50 (cv::aruco::detectMarkers,
//    Garrido-Jurado et al., Pattern Recognition 47(6), 2014), corners refined to
//    sub-pixel (CORNER_REFINE_SUBPIX, window corner_window_px); ids not in the known list are ignored.
// 2. Pose: cv::solvePnP on all corners of the known markers seen, object points
//    their N coordinates (GroundMarker::corners_N_m(), ArUco's corner order),
//    shifted by their centroid p_ref for conditioning. All points are coplanar:
//    SOLVEPNP_IPPE (Collins & Bartoli, IJCV 109(3), 2014; the better of its two
//    planar solutions by reprojection error), then Levenberg-Marquardt refinement
//    (cv::solvePnPRefineLM). It gives x_C = R_CN (p_N - p_ref) + t_C, so
//        R_NC = R_CN^T,  c_N = p_ref - R_NC t_C           (the lens centre)
//        R_NB = R_NC R_BC^T,  p_N(body) = c_N - R_NB r_B  (inverting camera_pose()).
//    Euler angles: aero::euler_from_quaternion(R_NB) (3-2-1). Near gimbal lock
//    (theta -> +-90 deg) phi and psi are individually ill-conditioned (only
//    psi -+ phi is determined); at |sin theta| >= 1 - 1e-12 phi is set to 0 and
//    psi carries the rotation (aero/rotation.h). An aircraft looking at the ground
//    with a forward camera is far from there; nothing else is special-cased.
//    Before the fit the markers vote (control/vision/planar_pose.h,
//    consistent_markers): a false detection (ArUco reading a distant marker's
//    id on a near square) whose corners the others' pose misses by more than
//    4 max_reprojection_px is dropped; with fewer than three markers none can be.
//    A pose whose planar alternative (IPPE's second solution) also reprojects
//    within max_reprojection_px is not valid ("ambiguous pose": one small or
//    distant marker seen nearly face-on).
// 3. Quality: reprojection RMS e over all corners used:
//        quality = 1 - e / max_reprojection_px  (in (0, 1]);
//    e > max_reprojection_px is not valid ("reprojection error too large").
//    Fewer than min_markers known markers seen is not valid ("0 markers < 1 needed").
// Conditioning: one marker of side s at range d fixes its plane's tilt only to
// about (1 px / f) (d / s) rad; several markers spread over the view are much
// better conditioned (the tests measure both).
#include <array>
#include <memory>
#include <optional>
#include <opencv2/core.hpp>
#include <vector>

#include "control/vision/attitude_estimate.h"
#include "control/vision/ground_marker.h"
#include "control/vision/pinhole_camera.h"

namespace vision {

struct LandmarkSettings {
  int min_markers = 1;                 ///< known markers needed (>= 1; one marker gives 4 corners)
  double max_reprojection_px = 2.0;    ///< reprojection RMS above which the pose is rejected (> 0)
  bool refine_corners = true;          ///< sub-pixel corner refinement (slower, more precise)
  /// Half-side of cv::cornerSubPix's window (cornerRefinementWinSize, >= 1). ArUco's
  /// default 5 (an 11 px window) reaches the inner bits of a marker under ~50 px and
  /// biases its corners by up to 2 px; 3 measured best on the test grid.
  int corner_window_px = 3;
  /// Adaptive-threshold window (odd, >= 3) of ArUco's candidate search. ArUco's default
  /// tries 3, 13 and 23 px (three passes); one 13 px window finds the tests' markers
  /// (40..100 px wide) at a third of the cost.
  int threshold_window_px = 13;

  /// Throws std::invalid_argument naming the bad field.
  void validate() const;
};

/// A detected marker's corners in pixels, ArUco's order (as corners_N_m()).
struct MarkerDetection {
  int id = 0;
  std::array<Eigen::Vector2d, 4> corners_px;
};

class LandmarkEstimator {
 public:
  /// Throws std::invalid_argument for bad intrinsics or settings, a marker id
  /// outside 0..49 or repeated, a size <= 0, or a marker whose centre is not on
  /// the ground plane (|center down - ground_down_m| > 1e-6 m).
  LandmarkEstimator(Intrinsics k, CameraMount mount, std::vector<GroundMarker> markers, double ground_down_m,
                    LandmarkSettings settings = {});
  ~LandmarkEstimator();
  LandmarkEstimator(LandmarkEstimator&&) noexcept;
  LandmarkEstimator& operator=(LandmarkEstimator&&) noexcept;

  /// The known markers found in a CV_8UC3 BGR image of the intrinsics' size
  /// (throws std::invalid_argument for another type or size).
  std::vector<MarkerDetection> detect(const cv::Mat& bgr) const;
  /// Steps 1-3: attitude, heading and position all valid, or none (status says why).
  AttitudeEstimate estimate(const cv::Mat& bgr) const;
  /// Step 2-3 on given detections (for tests: the pose from exact corners).
  AttitudeEstimate estimate_from_detections(const std::vector<MarkerDetection>& detections) const;

  /// The body position for a known attitude R_NB from the detected corners: each
  /// corner i of known N position P_i lies on the ray c + lambda_i r_i,
  /// r_i = R_NC K^-1 [u v 1]^T / |.|, R_NC = R_NB R_BC; the lens centre c minimizes
  /// sum_i |(I - r_i r_i^T)(P_i - c)|^2 (the perpendicular distances to the rays),
  ///   c = [sum_i (I - r_i r_i^T)]^-1 sum_i (I - r_i r_i^T) P_i   (linear least squares),
  /// and p_N = c - R_NB r_B. Used by the combined estimator with the horizon's roll
  /// and pitch. Returns nullopt for fewer than 2 corners of known markers.
  std::optional<Eigen::Vector3d> position_given_attitude(const std::vector<MarkerDetection>& detections,
                                                         const Eigen::Matrix3d& R_NB) const;

  const std::vector<GroundMarker>& markers() const { return markers_; }

 private:
  struct Detector;
  Intrinsics k_;
  CameraMount mount_;
  std::vector<GroundMarker> markers_;
  LandmarkSettings settings_;
  std::unique_ptr<Detector> detector_;
};

}  // namespace vision
