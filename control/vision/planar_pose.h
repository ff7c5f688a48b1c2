#pragma once
// Pose from the corners of coplanar ground markers (control/vision/landmark_estimator.h):
// one planar PnP fit, and which markers of a set agree with each other.
#include <opencv2/core.hpp>

#include <Eigen/Core>
#include <vector>

namespace vision {

/// A marker is a false detection when its own reprojection RMS exceeds this
/// many times LandmarkSettings::max_reprojection_px under the others' pose.
inline constexpr double kOutlierFactor = 4.0;

/// One planar PnP fit of 4 corners per marker: IPPE's two solutions (the planar
/// ambiguity, Collins & Bartoli, IJCV 109(3), 2014), the better one refined by
/// Levenberg-Marquardt (cv::solvePnPRefineLM), and the reprojection RMS of each
/// marker under it.
struct PlanarPose {
  bool ok = false;
  cv::Mat rvec, tvec;
  double rms_px = 0.0;                ///< all corners, refined pose
  double alternative_rms_px = 0.0;    ///< IPPE's other solution (unrefined); inf when there is one
  std::vector<double> marker_rms_px;  ///< per marker (4 corners each, in order)
};
PlanarPose fit_planar_pose(const std::vector<cv::Point3d>& obj, const std::vector<cv::Point2d>& img, const cv::Mat& K);

/// The corners (4 per marker) of the markers with use[m], as object points
/// relative to their centroid (for conditioning; the centroid returned in
/// `ref`), and their pixels appended to img_out in the same order.
std::vector<cv::Point3d> centred(const std::vector<Eigen::Vector3d>& obj_N, const std::vector<bool>& use,
                                 Eigen::Vector3d& ref, const std::vector<cv::Point2d>& img_in,
                                 std::vector<cv::Point2d>& img_out);

/// Marker-level consensus (RANSAC over markers, Fischler & Bolles 1981, with
/// every hypothesis tried: there are few markers): each marker's own IPPE
/// poses (both) are hypotheses; a marker supports one when its corners
/// reproject within 5 tol_px (a single marker's pose is imprecise); the best
/// hypothesis (most support, then the least error) gives a set, which is fitted
/// jointly and then kept without the markers whose own RMS under that fit
/// exceeds tol_px (refitted once more when one was dropped). With fewer than
/// three markers every marker is kept: two cannot outvote each other.
/// obj_N: 4 N positions per marker; img: their pixels, same order.
std::vector<bool> consistent_markers(const std::vector<Eigen::Vector3d>& obj_N, const std::vector<cv::Point2d>& img,
                                     const cv::Mat& K, double tol_px);

}  // namespace vision
