#pragma once
// A small test renderer, independent of the estimators (tests only): sky and
// ground split at the analytic horizon (pinhole_camera.h horizon_line(): a pixel
// is ground when l . [u v 1] > 0, its centre's ray points down), the ground a
// checkerboard of two fields (both dark in the blue channel, as vegetation and
// soil are), looked up through the inverse ground homography, and ArUco markers
// (DICT_4X4_50, cv::aruco::drawMarker, with a one-bit white quiet zone) warped
// onto the image by their plane's homography: pixels of the marker image ->
// ground (n, e) (cv::getPerspectiveTransform on the four corners) -> image
// (ground_homography()), cv::warpPerspective with a transparent border.
#include <Eigen/Core>  // before opencv2/core/eigen.hpp
#include <Eigen/LU>
#include <array>
#include <opencv2/aruco.hpp>
#include <opencv2/core.hpp>
#include <opencv2/core/eigen.hpp>
#include <opencv2/imgproc.hpp>
#include <random>
#include <vector>

#include "control/vision/ground_marker.h"
#include "control/vision/pinhole_camera.h"

namespace vision::test {

struct SyntheticScene {
  cv::Vec3b sky{235, 206, 135};      ///< BGR, light blue
  cv::Vec3b field_a{34, 139, 34};    ///< green
  cv::Vec3b field_b{19, 69, 139};    ///< brown
  double field_m = 60.0;             ///< checkerboard square side on the ground
  double ground_down_m = 0.0;
  std::vector<GroundMarker> markers;
};

inline cv::Mat render_view(const Intrinsics& k, const CameraPose& pose, const SyntheticScene& scene) {
  cv::Mat img(k.height_px, k.width_px, CV_8UC3);
  const Eigen::Vector3d l = horizon_line(k, pose);
  const Eigen::Matrix3d H = ground_homography(k, pose, scene.ground_down_m);
  const Eigen::Matrix3d Hinv = H.inverse();
  for (int v = 0; v < k.height_px; ++v) {
    auto* row = img.ptr<cv::Vec3b>(v);
    for (int u = 0; u < k.width_px; ++u) {
      const Eigen::Vector3d m(u, v, 1.0);
      if (!(l.dot(m) > 0.0)) {
        row[u] = scene.sky;
        continue;
      }
      const Eigen::Vector3d g = Hinv * m;
      const double n = g.x() / g.z(), e = g.y() / g.z();
      const bool a = !std::isfinite(n) || !std::isfinite(e) || std::abs(n) > 1e12 || std::abs(e) > 1e12 ||
                     ((static_cast<long long>(std::floor(n / scene.field_m)) +
                       static_cast<long long>(std::floor(e / scene.field_m))) & 1) == 0;
      row[u] = a ? scene.field_a : scene.field_b;
    }
  }
  if (scene.markers.empty()) return img;
  const auto dict = cv::aruco::getPredefinedDictionary(cv::aruco::DICT_4X4_50);
  const int bit_px = 16, side_px = 6 * bit_px, margin_px = bit_px;  // 4x4 bits + 1-bit black border each side
  for (const auto& mk : scene.markers) {
    cv::Mat code, tag(side_px + 2 * margin_px, side_px + 2 * margin_px, CV_8UC1, cv::Scalar(255));
    cv::aruco::drawMarker(dict, mk.id, side_px, code, 1);
    code.copyTo(tag(cv::Rect(margin_px, margin_px, side_px, side_px)));
    cv::Mat tag_bgr;
    cv::cvtColor(tag, tag_bgr, cv::COLOR_GRAY2BGR);
    // the black square's corners in the tag image (pixel edges), ArUco order TL, TR, BR, BL
    const float lo = static_cast<float>(margin_px) - 0.5f, hi = lo + static_cast<float>(side_px);
    const std::array<cv::Point2f, 4> src{{{lo, lo}, {hi, lo}, {hi, hi}, {lo, hi}}};
    const auto c_N = mk.corners_N_m();
    std::array<cv::Point2f, 4> dst;
    for (int i = 0; i < 4; ++i) dst[i] = cv::Point2f(static_cast<float>(c_N[i].x()), static_cast<float>(c_N[i].y()));
    cv::Mat A = cv::getPerspectiveTransform(src.data(), dst.data());  // tag px -> (n, e)
    A.convertTo(A, CV_64F);
    Eigen::Matrix3d A_e;
    cv::cv2eigen(A, A_e);
    const Eigen::Matrix3d T = H * A_e;  // tag px -> image px
    // draw only when the whole tag is in front of the lens (then no ray behind maps onto it)
    bool in_front = true;
    const double far = side_px + 2.0 * margin_px - 0.5;
    for (const Eigen::Vector3d& q : {Eigen::Vector3d(-0.5, -0.5, 1), Eigen::Vector3d(far, -0.5, 1),
                                    Eigen::Vector3d(far, far, 1), Eigen::Vector3d(-0.5, far, 1)})
      in_front = in_front && (T * q).z() / (A_e * q).z() > 1e-6;
    if (!in_front) continue;
    cv::Mat T_cv;
    cv::eigen2cv(T, T_cv);
    cv::warpPerspective(tag_bgr, img, T_cv, img.size(), cv::INTER_LINEAR, cv::BORDER_TRANSPARENT);
  }
  return img;
}

/// Adds N(0, sigma^2) to every channel of every pixel (saturating), seeded.
inline void add_gaussian_noise(cv::Mat& bgr, double sigma, unsigned seed) {
  cv::Mat noise(bgr.size(), CV_32FC3);
  cv::RNG rng(seed);
  rng.fill(noise, cv::RNG::NORMAL, 0.0, sigma);
  cv::Mat f;
  bgr.convertTo(f, CV_32FC3);
  f += noise;
  f.convertTo(bgr, CV_8UC3);
}

}  // namespace vision::test
