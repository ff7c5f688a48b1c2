#include "control/vision/planar_pose.h"

#include <opencv2/calib3d.hpp>

#include <algorithm>
#include <cmath>
#include <limits>

namespace vision {

PlanarPose fit_planar_pose(const std::vector<cv::Point3d>& obj, const std::vector<cv::Point2d>& img, const cv::Mat& K) {
  PlanarPose p;
  std::vector<cv::Mat> rvecs, tvecs;
  cv::Mat errors;
  if (cv::solvePnPGeneric(obj, img, K, cv::noArray(), rvecs, tvecs, false, cv::SOLVEPNP_IPPE, cv::noArray(),
                          cv::noArray(), errors) < 1) {
    return p;
  }
  p.rvec = rvecs[0];
  p.tvec = tvecs[0];
  p.alternative_rms_px = rvecs.size() > 1 ? errors.at<double>(1) : std::numeric_limits<double>::infinity();
  cv::solvePnPRefineLM(obj, img, K, cv::noArray(), p.rvec, p.tvec);
  std::vector<cv::Point2d> re;
  cv::projectPoints(obj, p.rvec, p.tvec, K, cv::noArray(), re);
  double ss = 0.0;
  for (size_t m = 0; 4 * m < re.size(); ++m) {
    double sm = 0.0;
    for (size_t i = 4 * m; i < 4 * m + 4; ++i) {
      const double dx = re[i].x - img[i].x, dy = re[i].y - img[i].y;
      sm += dx * dx + dy * dy;
    }
    ss += sm;
    p.marker_rms_px.push_back(std::sqrt(sm / 4.0));
  }
  p.rms_px = std::sqrt(ss / static_cast<double>(re.size()));
  p.ok = true;
  return p;
}

std::vector<cv::Point3d> centred(const std::vector<Eigen::Vector3d>& obj_N, const std::vector<bool>& use,
                                 Eigen::Vector3d& ref, const std::vector<cv::Point2d>& img_in,
                                 std::vector<cv::Point2d>& img_out) {
  ref.setZero();
  int n = 0;
  for (size_t i = 0; i < obj_N.size(); ++i)
    if (use[i / 4]) ref += obj_N[i], ++n;
  ref /= std::max(n, 1);
  std::vector<cv::Point3d> obj;
  for (size_t i = 0; i < obj_N.size(); ++i) {
    if (!use[i / 4]) continue;
    obj.emplace_back(obj_N[i].x() - ref.x(), obj_N[i].y() - ref.y(), obj_N[i].z() - ref.z());
    img_out.push_back(img_in[i]);
  }
  return obj;
}

namespace {

/// Per-marker reprojection RMS of all markers under (rvec, tvec) for object points relative to `ref`.
std::vector<double> marker_errors(const std::vector<Eigen::Vector3d>& obj_N, const std::vector<cv::Point2d>& img,
                                  const Eigen::Vector3d& ref, const cv::Mat& rvec, const cv::Mat& tvec,
                                  const cv::Mat& K) {
  std::vector<cv::Point3d> obj;
  obj.reserve(obj_N.size());
  for (const auto& q : obj_N) obj.emplace_back(q.x() - ref.x(), q.y() - ref.y(), q.z() - ref.z());
  std::vector<cv::Point2d> re;
  cv::projectPoints(obj, rvec, tvec, K, cv::noArray(), re);
  std::vector<double> e(obj_N.size() / 4, 0.0);
  for (size_t i = 0; i < re.size(); ++i) {
    const double dx = re[i].x - img[i].x, dy = re[i].y - img[i].y;
    e[i / 4] += (dx * dx + dy * dy) / 4.0;
  }
  for (double& x : e) x = std::isfinite(x) ? std::sqrt(x) : std::numeric_limits<double>::infinity();
  return e;
}

}  // namespace

std::vector<bool> consistent_markers(const std::vector<Eigen::Vector3d>& obj_N, const std::vector<cv::Point2d>& img,
                                     const cv::Mat& K, double tol_px) {
  const size_t n = obj_N.size() / 4;
  std::vector<bool> keep(n, true);
  if (n < 3) return keep;
  // every marker's own poses as hypotheses, scored on all markers
  int best_support = -1;
  double best_error = std::numeric_limits<double>::infinity();
  std::vector<bool> best_set(n, true);
  Eigen::Vector3d ref;
  for (size_t m = 0; m < n; ++m) {
    std::vector<bool> one(n, false);
    one[m] = true;
    std::vector<cv::Point2d> img_m;
    const std::vector<cv::Point3d> obj_m = centred(obj_N, one, ref, img, img_m);
    std::vector<cv::Mat> rvecs, tvecs;
    if (cv::solvePnPGeneric(obj_m, img_m, K, cv::noArray(), rvecs, tvecs, false, cv::SOLVEPNP_IPPE) < 1) continue;
    for (size_t s = 0; s < rvecs.size(); ++s) {
      const std::vector<double> e = marker_errors(obj_N, img, ref, rvecs[s], tvecs[s], K);
      int support = 0;
      double error = 0.0;
      std::vector<bool> set(n, false);
      for (size_t j = 0; j < n; ++j) {
        if (!(e[j] <= 5.0 * tol_px)) continue;
        set[j] = true;
        ++support;
        error += e[j];
      }
      if (support > best_support || (support == best_support && error < best_error)) {
        best_support = support;
        best_error = error;
        best_set = set;
      }
    }
  }
  if (best_support < 2) return keep;  // no two markers agree: leave it to the joint fit's checks
  keep = best_set;
  // the set's joint fit; then without its own outliers (at tol_px), once
  for (int round = 0; round < 2; ++round) {
    std::vector<cv::Point2d> img_k;
    const std::vector<cv::Point3d> obj_k = centred(obj_N, keep, ref, img, img_k);
    const PlanarPose p = fit_planar_pose(obj_k, img_k, K);
    if (!p.ok) break;
    const std::vector<double> e = marker_errors(obj_N, img, ref, p.rvec, p.tvec, K);
    bool changed = false;
    int kept = 0;
    for (size_t j = 0; j < n; ++j) kept += keep[j] ? 1 : 0;
    for (size_t j = 0; j < n && kept > 2; ++j) {
      if (keep[j] && !(e[j] <= tol_px)) {
        keep[j] = false;
        --kept;
        changed = true;
      }
    }
    if (!changed) break;
  }
  return keep;
}

}  // namespace vision
