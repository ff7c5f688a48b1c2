#pragma once
// Additive Gaussian sensor noise for the synthetic camera (plugin/camera_renderer.h,
// layer 4), from a precomputed pool instead of per-pixel random numbers.
//
// The pool: P = 2 N independent samples of N(0, sigma^2) rounded to whole
// 8-bit levels (cv::RNG::fill, NORMAL, into CV_16S; seeded from the effects'
// seed), N = width x height x 3 the samples of one frame. Frame k adds the
// contiguous run pool[o_k .. o_k + N) to the image's bytes in memory order
// (row by row, B G R per pixel), saturated to 0..255, with the offset o_k
// uniform in [0, P - N] drawn from cv::RNG(mix_seed(seed, k)).
//
// Statistics: within a frame every pixel and channel gets its own pool sample
// (no sample is used twice), so the noise of one frame is independent per
// pixel and channel with standard deviation sigma (sqrt(sigma^2 + 1/12) with
// the rounding, as per-pixel random numbers gave). Across frames a pixel's
// noise is the pool sample at a uniformly random position, so its
// distribution over frames is the pool's: N(0, sigma^2), same sigma; but two
// frames are not independent draws: frame k' is frame k's noise shifted by
// o_k' - o_k samples where the runs overlap, and equal with probability
// 1 / (P - N + 1) = 1 / (N + 1) (1e-6 at 640 x 480). Deterministic: (seed, k) give the
// same noise bit for bit.
#include <opencv2/core.hpp>

#include <cstdint>
#include <vector>

namespace plugin {

class NoisePool {
 public:
  NoisePool() = default;
  /// Throws std::invalid_argument for sigma < 0 or non-finite, or samples_per_frame < 1.
  NoisePool(double sigma, std::uint64_t seed, std::size_t samples_per_frame);

  /// Adds frame `frame_index`'s noise to `img` (CV_8U with any channels,
  /// continuous, total() * channels() == samples_per_frame; else
  /// std::invalid_argument). Nothing when sigma == 0.
  void add(cv::Mat& img, std::uint64_t frame_index) const;

  /// The offset o_k of frame k into the pool (see above).
  std::size_t offset(std::uint64_t frame_index) const;

  double sigma() const { return sigma_; }
  std::size_t samples_per_frame() const { return n_; }
  std::size_t pool_size() const { return pool_.size(); }

 private:
  double sigma_ = 0.0;
  std::uint64_t seed_ = 0;
  std::size_t n_ = 0;
  std::vector<std::int16_t> pool_;
};

}  // namespace plugin
