#include "plugin/image_noise.h"

#include <algorithm>
#include <cmath>
#include <opencv2/core/hal/intrin.hpp>
#include <stdexcept>
#include <string>

#include "plugin/camera_renderer.h"  // mix_seed

namespace plugin {

NoisePool::NoisePool(double sigma, std::uint64_t seed, std::size_t samples_per_frame)
    : sigma_(sigma), seed_(seed), n_(samples_per_frame) {
  if (!(sigma >= 0.0 && std::isfinite(sigma)))
    throw std::invalid_argument("NoisePool: sigma must be finite and >= 0, got " + std::to_string(sigma));
  if (samples_per_frame < 1) throw std::invalid_argument("NoisePool: samples_per_frame must be >= 1");
  if (sigma_ == 0.0) return;
  cv::Mat pool(1, static_cast<int>(2 * n_), CV_16S);
  cv::RNG rng(mix_seed(seed_, 0x6e6f697365ULL));  // "noise": apart from the frames' seeds mix_seed(seed, k)
  rng.fill(pool, cv::RNG::NORMAL, 0.0, sigma_);
  // clamped to +-255: a byte plus a sample beyond that saturates to 0 or 255 either way (the output is
  // unchanged), and the 16-bit sum below cannot overflow
  cv::min(pool, 255, pool);
  cv::max(pool, -255, pool);
  pool_.assign(pool.ptr<std::int16_t>(), pool.ptr<std::int16_t>() + 2 * n_);
}

std::size_t NoisePool::offset(std::uint64_t frame_index) const {
  if (pool_.empty()) return 0;
  cv::RNG rng(mix_seed(seed_, frame_index));
  const std::uint64_t range = pool_.size() - n_ + 1;  // o in [0, P - N]
  // rng.next() is 32 bits; two of them for a 64-bit draw, reduced modulo the range (P <= 2^33: bias < 2^-30)
  const std::uint64_t r = (static_cast<std::uint64_t>(rng.next()) << 32) | rng.next();
  return static_cast<std::size_t>(r % range);
}

void NoisePool::add(cv::Mat& img, std::uint64_t frame_index) const {
  if (pool_.empty()) return;
  if (img.depth() != CV_8U || !img.isContinuous() || img.total() * img.channels() != n_)
    throw std::invalid_argument("NoisePool::add: the image must be continuous CV_8U with " + std::to_string(n_) +
                                " samples");
  const std::int16_t* z = pool_.data() + offset(frame_index);
  std::uint8_t* p = img.ptr<std::uint8_t>();
  std::size_t i = 0;
#if CV_SIMD128
  // 16 bytes at a time: widen to 16 bits, add (|sample| <= 255: no overflow), pack with saturation to 0..255
  for (; i + 16 <= n_; i += 16) {
    cv::v_uint16x8 lo, hi;
    cv::v_expand(cv::v_load(p + i), lo, hi);
    const cv::v_int16x8 a = cv::v_reinterpret_as_s16(lo) + cv::v_load(z + i);
    const cv::v_int16x8 b = cv::v_reinterpret_as_s16(hi) + cv::v_load(z + i + 8);
    cv::v_store(p + i, cv::v_pack_u(a, b));
  }
#endif
  for (; i < n_; ++i) {
    const int x = p[i] + z[i];
    p[i] = static_cast<std::uint8_t>(x < 0 ? 0 : (x > 255 ? 255 : x));
  }
}

}  // namespace plugin
