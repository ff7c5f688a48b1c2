#include "plugin/runway_image.h"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>

namespace plugin {

cv::Mat make_runway_image(const RunwayPaint& r) {
  const double ppm = std::min(2.0, 4096.0 / r.length_m);  // pixels per metre
  const int w = std::max(4, static_cast<int>(std::lround(r.width_m * ppm)));
  const int h = std::max(4, static_cast<int>(std::lround(r.length_m * ppm)));
  cv::Mat img(h, w, CV_8UC3, cv::Scalar(62, 62, 62));
  if (!r.markings) return img;
  const cv::Scalar white(235, 235, 235);
  auto box = [&](double x0_m, double y0_m, double x1_m, double y1_m) {  // metres from the top-left corner
    cv::rectangle(img, cv::Point(static_cast<int>(x0_m * ppm), static_cast<int>(y0_m * ppm)),
                  cv::Point(static_cast<int>(std::ceil(x1_m * ppm)) - 1, static_cast<int>(std::ceil(y1_m * ppm)) - 1),
                  white, cv::FILLED);
  };
  const double W = r.width_m, L = r.length_m;
  const double line = std::max(0.9, 1.5 / ppm);
  box(0.0, 0.0, line, L);          // edge lines
  box(W - line, 0.0, W, L);
  for (double y = 60.0; y + 30.0 < L - 60.0; y += 50.0) box(0.5 * W - 0.5 * line, y, 0.5 * W + 0.5 * line, y + 30.0);
  const int bars = 8;                                   // threshold bars, both ends
  const double bar_w = std::min(1.8, W / (2.5 * bars)), gap = (0.5 * W - 3.0 - bars * bar_w) / bars;
  for (int i = 0; i < bars; ++i) {
    for (int side : {-1, 1}) {
      const double x = 0.5 * W + side * (3.0 + i * (bar_w + gap)) - (side < 0 ? bar_w : 0.0);
      box(x, 6.0, x + bar_w, std::min(36.0, 0.4 * L));
      box(x, L - std::min(36.0, 0.4 * L), x + bar_w, L - 6.0);
    }
  }
  return img;
}

std::array<Eigen::Vector3d, 4> ground_rect_corners(const Eigen::Vector3d& c, double yaw, double along_m, double across_m) {
  const Eigen::Vector3d up(std::cos(yaw), std::sin(yaw), 0.0), right(-std::sin(yaw), std::cos(yaw), 0.0);
  const double a = 0.5 * along_m, b = 0.5 * across_m;
  return {c + a * up - b * right, c + a * up + b * right, c - a * up + b * right, c - a * up - b * right};
}

}  // namespace plugin
