#pragma once
// The synthetic camera's image of the world (issue 6, "Synthetic camera"):
// a pinhole view (control/vision/pinhole_camera.h) of a flat Earth under a sky,
// with a textured ground, a runway, ArUco ground markers and other bodies,
// plus sensor effects. Output: cv::Mat CV_8UC3, BGR, width x height of the
// intrinsics. Deterministic: the same scene, pose, bodies, seed and frame
// index give the same image, bit for bit, whatever cv::setNumThreads says
// (every pixel is computed independently, and every random number comes from
// a cv::RNG seeded from the seeds and the frame index, never from cv::theRNG()).
//
// What is drawn, in this order (later layers cover earlier ones):
//  1. Sky and ground split by the TRUE horizon l = horizon_line(K, pose)
//     (H&Z eq. 8.17): a pixel (u, v) is ground when l . [u v 1] > 0. The sky is
//     a gradient from sky_horizon_rgb at the horizon to sky_top_rgb one focal
//     length above it (in l's pixel distance d; tabulated in steps of
//     1 / kSkyLutPerPx px: before rounding to a level the colour is within
//     half a step of the exact ramp, 0.026 level for the default colours at
//     f = 554 px, so a pixel differs from it by at most one level). The ground is the
//     mean ground_rgb times 1 + contrast (m - 128) / 128, m the texture
//     modulation of plugin/ground_texture.h: the seeded periodic tile mapped
//     by the ground homography H = ground_homography(K, pose, down) (H&Z
//     eq. 8.1; exact for a plane), faded to the mean colour with the slant
//     range, rendered at 1 / kGroundTextureDown of the resolution and
//     interpolated up (the texture is a cue, its resolution no contract).
//     The horizon stays a sharp, full-resolution edge: each pixel within half
//     a pixel of l is blended by its ground coverage clamp(d + 0.5, 0, 1).
//  2. Ground patches: the runway (asphalt, edge lines, centreline dashes,
//     threshold bars) and each GroundMarker (cv::aruco::drawMarker of
//     DICT_4X4_50 with a white quiet zone of one module around the black
//     square). Each patch is a quadrilateral on the ground; its polygon is
//     clipped to z_C >= near_m in the camera frame BEFORE projection
//     (Sutherland-Hodgman against one plane), so a patch partly behind the
//     camera is drawn exactly where it is in front of it; the patch image is
//     warped by H A (A: patch pixels -> ground (north, east, 1)) into the
//     clipped polygon's bounding box only, and copied through the polygon's mask.
//     The marker's black-square corners land on project(corners_N_m()).
//  3. Other bodies (painter's order, far first): boxes by their faces (each
//     face clipped to z_C >= near_m, back faces culled, shaded by the face
//     normal against a light from above; OpenCV's polygon fill reaches about
//     half a pixel beyond the outline) and spheres as discs of radius
//     f R / sqrt(z^2 - R^2) (the silhouette cone) at the projected centre.
//  4. Sensor effects: Gaussian blur (sigma in pixels), exposure gain (all
//     channels times the gain, saturated), then additive Gaussian noise
//     (sigma in 8-bit levels, independent per pixel and channel within a
//     frame; drawn from a precomputed pool at a seeded offset per frame, see
//     plugin/image_noise.h for its statistics across frames), in that order.
//
// Ground beyond the horizon and points behind the camera: only pixels with
// l . [u v 1] > 0 see the ground; a camera at or below the ground plane
// (h <= 0) sees no ground (all sky), a camera looking straight down has no
// horizon in view (l = (0, 0, 1): all ground).
//
// Cost (tests/bench/camera_bench.cpp, one thread): see README "Benchmarks".
//
// Source: Hartley & Zisserman, "Multiple View Geometry", 2nd ed., eqs. 6.8,
// 8.1, 8.17; OpenCV 4.6 warpPerspective, resize and aruco::drawMarker.
#include <opencv2/core.hpp>

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <cstdint>
#include <vector>

#include "control/vision/ground_marker.h"
#include "control/vision/pinhole_camera.h"
#include "plugin/image_noise.h"

namespace plugin {

/// A runway on the ground plane (see aero::RunwaySpec): centre, heading from north, length along it.
struct RunwayPaint {
  Eigen::Vector2d center_NE_m = Eigen::Vector2d::Zero();
  double heading_rad = 0.0;
  double length_m = 3000.0, width_m = 45.0;  ///< > 0
  bool markings = true;
};

/// Everything of the world but the bodies. Colours are BGR, 0..255.
struct CameraScene {
  cv::Vec3b sky_top_bgr{200, 120, 70};
  cv::Vec3b sky_horizon_bgr{235, 210, 185};
  cv::Vec3b ground_bgr{60, 110, 90};
  std::uint64_t texture_seed = 1;
  double texture_scale_m = 400.0;  ///< side of the texture tile on the ground, > 0
  double texture_contrast = 0.35;  ///< 0..1
  double ground_down_m = 0.0;      ///< the ground plane: down = ground_down_m (= -altitude)
  std::vector<RunwayPaint> runways;
  std::vector<vision::GroundMarker> markers;  ///< centre_N_m.z() is ignored: markers lie on the ground plane
};

/// A body drawn as a simple shape: a box with half extents in body axes, or a sphere.
struct RenderBody {
  Eigen::Vector3d p_N_m = Eigen::Vector3d::Zero();
  Eigen::Quaterniond q_NB = Eigen::Quaterniond::Identity();
  Eigen::Vector3d half_extents_B_m = Eigen::Vector3d::Constant(1.0);  ///< box; > 0
  bool sphere = false;
  double radius_m = 1.0;  ///< sphere; > 0
  cv::Vec3b colour_bgr{80, 80, 80};
};

/// Sensor effects (all off by default).
struct ImageEffects {
  double noise_sigma = 0.0;    ///< >= 0, 8-bit levels
  double blur_sigma_px = 0.0;  ///< >= 0
  double exposure = 1.0;       ///< > 0
  std::uint64_t seed = 0;
};

class CameraRenderer {
 public:
  /// Builds the texture tile, the marker and runway images once. Throws
  /// std::invalid_argument for bad intrinsics (Intrinsics::validate), a
  /// texture scale, contrast, runway size or marker size/id out of range, or
  /// bad effects (naming the field).
  CameraRenderer(vision::Intrinsics k, CameraScene scene, ImageEffects effects = {});

  /// The image seen from `pose` with `bodies` in view. `frame_index` selects
  /// the noise of this frame (the pool offset drawn with seed mix_seed(effects.seed, frame_index)).
  cv::Mat render(const vision::CameraPose& pose, const std::vector<RenderBody>& bodies = {},
                 std::uint64_t frame_index = 0) const;

  const vision::Intrinsics& intrinsics() const { return k_; }
  const CameraScene& scene() const { return scene_; }
  const ImageEffects& effects() const { return effects_; }

  /// Distance in front of the lens where patches and faces are clipped, m.
  static constexpr double near_m = 0.05;
  /// Side of the texture tile in pixels.
  static constexpr int tile_px = 256;
  /// Steps per pixel of distance of the sky gradient's table (at most 65536 / f for a long focal length f).
  static constexpr double kSkyLutPerPx = 4.0;

 private:
  struct Patch {
    cv::Mat image;                        ///< BGR
    std::array<Eigen::Vector3d, 4> corners_N;  ///< of the image's outer corners: TL, TR, BR, BL
  };
  void draw_patch(cv::Mat& img, const vision::CameraPose& pose, const Patch& patch) const;
  void draw_body(cv::Mat& img, const vision::CameraPose& pose, const RenderBody& b) const;

  vision::Intrinsics k_;
  CameraScene scene_;
  ImageEffects effects_;
  cv::Mat tile_low_;  ///< CV_8UC1 texture tile reduced by kGroundTextureDown (plugin/ground_texture.h); empty: no texture
  NoisePool noise_;   ///< plugin/image_noise.h
  double sky_steps_per_px_ = kSkyLutPerPx;  ///< kSkyLutPerPx, fewer for a very long focal length
  std::vector<cv::Vec3b> sky_lut_;          ///< sky colour by distance above the horizon, sky_steps_per_px_ per px
  std::array<cv::Vec3b, 256> ground_lut_;   ///< ground colour by texture modulation
  std::vector<Patch> patches_;
};

/// splitmix64 of (seed, index): the per-frame noise seed (Steele et al. 2014).
std::uint64_t mix_seed(std::uint64_t seed, std::uint64_t index);

}  // namespace plugin
