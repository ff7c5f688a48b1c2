#pragma once
// The runway patch of the synthetic camera (plugin/camera_renderer.h, layer 2):
// its image and its corners on the ground.
#include <opencv2/core.hpp>

#include <Eigen/Core>
#include <array>

#include "plugin/camera_renderer.h"

namespace plugin {

/// The runway as a BGR image: rows along the runway (row 0 at the end the
/// heading points to), columns across; asphalt (62 grey) with, when
/// r.markings, white edge lines, centreline dashes (30 m every 50 m) and eight
/// threshold bars each side at both ends. min(2, 4096 / length) px per metre.
/// Precondition: r's length and width > 0 (the renderer checks them).
cv::Mat make_runway_image(const RunwayPaint& r);

/// Corners TL, TR, BR, BL of a rectangle on the ground centred at c (N), its
/// long side along_m at heading yaw from north, across_m across it.
std::array<Eigen::Vector3d, 4> ground_rect_corners(const Eigen::Vector3d& c, double yaw, double along_m,
                                                   double across_m);

}  // namespace plugin
