#pragma once
// The ground texture of the synthetic camera (plugin/camera_renderer.h, layer 1):
// a seeded periodic tile, and its image under the ground homography as a
// single-channel "modulation" m (128 = the mean ground colour), faded with
// the range. The renderer multiplies the ground colour by
// 1 + contrast (m - 128) / 128.
//
// The modulation is rendered at 1 / kGroundTextureDown of the image's
// resolution (the texture is a visual cue: its resolution is no contract) and
// resized to full resolution with bilinear interpolation (cv::resize,
// INTER_LINEAR); the low-resolution image samples the tile's pyramid level of
// the same factor (cv::pyrDown with the tile wrapped), so that tile pixels per
// image pixel, and hence the fade, are those of a full-resolution rendering.
// The horizon, the patches (runway, markers) and the bodies are drawn at full
// resolution by the renderer, unaffected.
//
// Equations (H&Z, "Multiple View Geometry", 2nd ed., eq. 8.1): with H the
// ground homography ((north, east, 1) -> pixels) and T: (north, east) ->
// tile pixels, x = s_tile east, y = -s_tile north (s_tile = tile_px /
// texture_scale_m, wrapped: the tile repeats every texture_scale_m),
// tile = T H^-1 [u v 1]; the slant range of pixel (u, v) is
// r = h |m| / (n . m), m = K^-1 [u v 1], n = down in C, h the height above the
// ground; the tile pixels per image pixel mu = s_tile r^2 / (f h); the weight
// w = clamp((8 - mu) / 6, 0, 1) clamp((2 R - r) / R, 0, 1), R = 8000 tile
// pixels of range (R = 12.5 km for a 400 m tile of 256 px), so the ground
// far beyond never aliases: m = 128 + w (tile - 128).
#include <opencv2/core.hpp>

#include <Eigen/Core>
#include <cstdint>

#include "control/vision/pinhole_camera.h"

namespace plugin {

/// Resolution divisor of the texture modulation (a power of two).
inline constexpr int kGroundTextureDown = 4;

/// A periodic value-noise tile, n x n CV_8UC1: octaves of smoothstep-interpolated
/// random lattices with 4, 8, 16, 32 cells per side (amplitude halving), scaled
/// to mean 128 and spread +-127. Deterministic for `seed`; n >= 32.
cv::Mat make_texture_tile(std::uint64_t seed, int n);

/// The tile reduced by `down` (a power of two) with cv::pyrDown, the tile
/// wrapped around (it repeats, so the reduced tile repeats too).
cv::Mat reduce_tile(const cv::Mat& tile, int down);

/// The ground as the camera sees it, for the modulation.
struct GroundView {
  vision::Intrinsics k;
  vision::CameraPose pose;
  double ground_down_m = 0.0;
  double texture_scale_m = 400.0;  ///< the tile's side on the ground, > 0
  int tile_px = 256;               ///< the full-resolution tile's side
};

/// The modulation m (CV_8UC1, k.width_px x (k.height_px - row0), row 0 = image
/// row row0, row0 >= 0 a multiple of kGroundTextureDown), from `tile_low` =
/// reduce_tile(tile, kGroundTextureDown). Pixels where the ground is not seen
/// (beyond the horizon) or the weight w is 0 hold 128. Precondition: the
/// camera is above the ground (h > 0).
cv::Mat ground_modulation(const GroundView& view, const cv::Mat& tile_low, int row0);

}  // namespace plugin
