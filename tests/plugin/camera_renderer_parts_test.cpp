// Tests of the synthetic camera's fast parts: the ground texture rendered at
// reduced resolution (plugin/ground_texture.h) against full-resolution point
// sampling of the tile at each pixel's ground point (a second method), and
// the noise pool (plugin/image_noise.h) against its stated statistics.
#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>

#include <cmath>
#include <cstdio>
#include <set>

#include "aero/rotation.h"
#include "tests/test_constants.h"
#include "plugin/camera_renderer.h"
#include "plugin/ground_texture.h"
#include "plugin/image_noise.h"

namespace {


// Bilinear sample of a periodic tile (side n) at tile coordinates (x, y).
double sample_wrapped(const cv::Mat& tile, double x, double y) {
  const int n = tile.cols;
  const double xf = std::floor(x), yf = std::floor(y), ax = x - xf, ay = y - yf;
  const auto at = [&](long long r, long long c) {
    return static_cast<double>(tile.at<std::uint8_t>(static_cast<int>(((r % n) + n) % n), static_cast<int>(((c % n) + n) % n)));
  };
  const auto r0 = static_cast<long long>(yf), c0 = static_cast<long long>(xf);
  return (at(r0, c0) * (1 - ax) + at(r0, c0 + 1) * ax) * (1 - ay) + (at(r0 + 1, c0) * (1 - ax) + at(r0 + 1, c0 + 1) * ax) * ay;
}

// GIVEN a camera 100 m above the ground looking 70 deg down (every pixel's
// slant range under 300 m: the fade weight is 1, the modulation is the tile),
// WHEN the modulation is rendered at 1/4 resolution from the reduced tile, THEN
// it matches the full-resolution tile sampled at each pixel's ground point
// (the ray R_NC K^-1 [u v 1] met with the plane, H&Z eq. 8.1 inverted by
// hand) to an RMS well under the tile's own spread: the geometry (homography,
// tile origin, wrap, pixel-centre alignment of the reduction) is right, only
// the finest octaves are smoothed. Measured: RMS 2.6 levels against a tile
// standard deviation of 50 (a wrong mapping gives about sqrt(2) x 50); bound 25 %.
TEST(GroundTexture, ReducedModulationMatchesFullResolutionSampling) {
  const vision::Intrinsics k = vision::Intrinsics::from_horizontal_fov(640, 480, 60 * kDeg);
  vision::CameraMount mount;
  mount.R_BC = vision::CameraMount::forward_looking_depressed(70 * kDeg);
  aero::RigidBodyState s;
  s.p_N_m = Eigen::Vector3d(1234.0, -567.0, -100.0);
  s.q_NB = aero::quaternion_from_euler({5 * kDeg, 0.0, 30 * kDeg});
  const vision::CameraPose pose = vision::camera_pose(s, mount);
  constexpr int tile_px = plugin::CameraRenderer::tile_px;
  const cv::Mat tile = plugin::make_texture_tile(7, tile_px);
  const cv::Mat low = plugin::reduce_tile(tile, plugin::kGroundTextureDown);
  ASSERT_EQ(low.cols, tile_px / plugin::kGroundTextureDown);
  const plugin::GroundView view{k, pose, 0.0, 400.0, tile_px};
  const cv::Mat m = plugin::ground_modulation(view, low, 0);
  ASSERT_EQ(m.rows, 480);
  ASSERT_EQ(m.cols, 640);
  const double st = tile_px / 400.0;
  double ss = 0.0;
  int n = 0;
  for (int v = 2; v < 478; v += 3) {
    for (int u = 2; u < 638; u += 3) {
      const Eigen::Vector3d ray = pixel_ray_N(k, pose, Eigen::Vector2d(u, v));
      ASSERT_GT(ray.z(), 0.0);
      const Eigen::Vector3d g = pose.c_N_m + ray * (-pose.c_N_m.z() / ray.z());
      ASSERT_LT((g - pose.c_N_m).norm(), 300.0);
      const double expected = sample_wrapped(tile, st * g.y(), -st * g.x());
      const double d = m.at<std::uint8_t>(v, u) - expected;
      ss += d * d;
      ++n;
    }
  }
  cv::Scalar mean, sd;
  cv::meanStdDev(tile, mean, sd);
  const double rms = std::sqrt(ss / n);
  EXPECT_LT(rms, 0.25 * sd[0]) << "rms " << rms << " tile sd " << sd[0];
  std::printf("[ texture ] reduced vs full-resolution sampling: rms %.2f levels, tile sd %.1f\n", rms, sd[0]);
  // the reduced tile keeps the mean (pyrDown's kernel sums to 1, the tile wraps)
  cv::Scalar mean_low, sd_low;
  cv::meanStdDev(low, mean_low, sd_low);
  EXPECT_NEAR(mean_low[0], mean[0], 0.5);
}

// Above the horizon (rays that never meet the ground) and beyond the fade the
// modulation is exactly the mean, 128: a level camera's upper half.
TEST(GroundTexture, SkyAndFarGroundAreTheMean) {
  const vision::Intrinsics k = vision::Intrinsics::from_horizontal_fov(320, 240, 60 * kDeg);
  aero::RigidBodyState s;
  s.p_N_m = Eigen::Vector3d(0, 0, -300.0);
  const vision::CameraPose pose = vision::camera_pose(s, {});
  const cv::Mat low = plugin::reduce_tile(plugin::make_texture_tile(1, 256), plugin::kGroundTextureDown);
  const cv::Mat m = plugin::ground_modulation({k, pose, 0.0, 400.0, 256}, low, 0);
  cv::Mat top = m.rowRange(0, 118) != 128;  // the horizon is the middle row, 119.5
  EXPECT_EQ(cv::countNonZero(top), 0);
  EXPECT_GT(cv::countNonZero(m.rowRange(200, 240) != 128), 0);  // near ground: textured
  EXPECT_THROW(plugin::ground_modulation({k, pose, 0.0, 400.0, 256}, low, 3), std::invalid_argument);
}

// The pool's statistics (plugin/image_noise.h). A flat mid-grey 64 x 48 image
// (no saturation), sigma 5: N = 9216 samples per frame, a pool of 18432.
// Within a frame: mean 0 and standard deviation sqrt(sigma^2 + 1/12) (the
// rounding to whole levels), neighbouring samples uncorrelated (|rho| under
// 5 / sqrt(N)). Across 400 frames, each pixel's noise has the same sigma
// (its draws are pool samples at uniformly random offsets; the pool's sample
// sigma is within 1 / sqrt(2 P) = 0.5 % of sigma: bound 3 %), frame k and
// k + 1 are uncorrelated pixel by pixel, and the offsets are spread as uniform draws.
TEST(NoisePool, PerPixelSigmaWithinAndAcrossFrames) {
  const int w = 64, h = 48;
  const double sigma = 5.0, expected_sd = std::sqrt(sigma * sigma + 1.0 / 12.0);
  const plugin::NoisePool pool(sigma, 11, static_cast<std::size_t>(w * h * 3));
  EXPECT_EQ(pool.pool_size(), static_cast<std::size_t>(2 * w * h * 3));
  const int frames = 400;
  cv::Mat sum(h, w * 3, CV_64F, cv::Scalar(0)), sum2(h, w * 3, CV_64F, cv::Scalar(0));
  cv::Mat prev;
  double lag_cross = 0.0;
  std::set<std::size_t> offsets;
  for (int k = 0; k < frames; ++k) {
    cv::Mat img(h, w, CV_8UC3, cv::Scalar(128, 128, 128));
    pool.add(img, static_cast<std::uint64_t>(k));
    cv::Mat z;
    img.reshape(1).convertTo(z, CV_64F, 1.0, -128.0);
    sum += z;
    sum2 += z.mul(z);
    offsets.insert(pool.offset(static_cast<std::uint64_t>(k)));
    if (k == 0) {
      cv::Scalar mean, sd;
      cv::meanStdDev(z, mean, sd);
      EXPECT_NEAR(mean[0], 0.0, 4.0 * expected_sd / std::sqrt(w * h * 3.0));
      EXPECT_NEAR(sd[0], expected_sd, 0.03 * expected_sd);
      const cv::Mat flat = z.reshape(1, 1);
      const double rho = flat.colRange(0, flat.cols - 1).dot(flat.colRange(1, flat.cols)) / (flat.cols * expected_sd * expected_sd);
      EXPECT_LT(std::abs(rho), 5.0 / std::sqrt(static_cast<double>(flat.cols)));
    } else {
      lag_cross += z.dot(prev);
    }
    prev = z;
  }
  // offsets uniform on R = P - N + 1 values: F draws give R (1 - (1 - 1/R)^F) distinct ones on average
  // (391.5 here; the count's standard deviation is about 3)
  const double R = static_cast<double>(pool.pool_size() - pool.samples_per_frame() + 1);
  EXPECT_NEAR(static_cast<double>(offsets.size()), R * (1.0 - std::pow(1.0 - 1.0 / R, frames)), 12.0);
  // across frames, per pixel: the pooled variance of each pixel's series
  cv::Mat var = sum2 / frames - (sum / frames).mul(sum / frames);
  const double mean_var = cv::mean(var)[0] * frames / (frames - 1.0);
  EXPECT_NEAR(std::sqrt(mean_var), expected_sd, 0.03 * expected_sd);
  const double rho_frames = lag_cross / ((frames - 1.0) * w * h * 3 * expected_sd * expected_sd);
  EXPECT_LT(std::abs(rho_frames), 0.01);
  // saturation at the ends of the range, determinism
  cv::Mat white(h, w, CV_8UC3, cv::Scalar(255, 255, 255)), again = white.clone();
  pool.add(white, 5);
  pool.add(again, 5);
  EXPECT_EQ(cv::norm(white, again, cv::NORM_INF), 0.0);
  double lo, hi;
  cv::minMaxLoc(white.reshape(1), &lo, &hi);
  EXPECT_EQ(hi, 255.0);
  EXPECT_LT(lo, 255.0 - 2 * sigma);
  cv::Mat wrong(h, w, CV_8UC1);
  EXPECT_THROW(pool.add(wrong, 0), std::invalid_argument);
  EXPECT_THROW(plugin::NoisePool(-1.0, 0, 10), std::invalid_argument);
}

}  // namespace
