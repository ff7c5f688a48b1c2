#include "plugin/ground_texture.h"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

#include "plugin/camera_renderer.h"  // mix_seed

namespace plugin {

cv::Mat make_texture_tile(std::uint64_t seed, int n) {
  if (n < 32) throw std::invalid_argument("make_texture_tile: n must be >= 32, got " + std::to_string(n));
  cv::RNG rng(mix_seed(seed, 0x7e47u));
  cv::Mat acc(n, n, CV_32F, cv::Scalar(0));
  double amp = 1.0;
  for (int cells = 4; cells <= 32; cells *= 2, amp *= 0.5) {
    std::vector<float> lat(static_cast<std::size_t>(cells * cells));
    for (float& x : lat) x = static_cast<float>(rng.uniform(-1.0, 1.0));
    const double step = static_cast<double>(cells) / n;
    for (int y = 0; y < n; ++y) {
      const double gy = y * step;
      const int y0 = static_cast<int>(gy) % cells, y1 = (y0 + 1) % cells;
      double ty = gy - std::floor(gy);
      ty = ty * ty * (3 - 2 * ty);
      float* row = acc.ptr<float>(y);
      for (int x = 0; x < n; ++x) {
        const double gx = x * step;
        const int x0 = static_cast<int>(gx) % cells, x1 = (x0 + 1) % cells;
        double tx = gx - std::floor(gx);
        tx = tx * tx * (3 - 2 * tx);
        const auto at = [&](int yy, int xx) { return lat[static_cast<std::size_t>(yy) * static_cast<std::size_t>(cells) + static_cast<std::size_t>(xx)]; };
        const double a = at(y0, x0) * (1 - tx) + at(y0, x1) * tx;
        const double b = at(y1, x0) * (1 - tx) + at(y1, x1) * tx;
        row[x] += static_cast<float>(amp * (a * (1 - ty) + b * ty));
      }
    }
  }
  cv::Scalar mean, sd;
  cv::meanStdDev(acc, mean, sd);
  double lo, hi;
  cv::minMaxLoc(acc, &lo, &hi);
  const double spread = std::max(std::max(hi - mean[0], mean[0] - lo), 1e-9);
  cv::Mat tile;
  acc.convertTo(tile, CV_8U, 127.0 / spread, 128.0 - 127.0 * mean[0] / spread);
  return tile;
}

cv::Mat reduce_tile(const cv::Mat& tile, int down) {
  if (down < 1 || (down & (down - 1)) != 0)
    throw std::invalid_argument("reduce_tile: down must be a power of two, got " + std::to_string(down));
  cv::Mat t = tile;
  for (int d = down; d > 1; d /= 2) {
    if (t.cols % 2 || t.rows % 2) throw std::invalid_argument("reduce_tile: the tile's side must be divisible by down");
    constexpr int pad = 8;  // > the 5-tap kernel's reach: the wrapped border makes the reduced tile periodic
    cv::Mat padded, half;
    cv::copyMakeBorder(t, padded, pad, pad, pad, pad, cv::BORDER_WRAP);
    cv::pyrDown(padded, half);
    t = half(cv::Rect(pad / 2, pad / 2, t.cols / 2, t.rows / 2)).clone();
  }
  return t;
}

cv::Mat ground_modulation(const GroundView& g, const cv::Mat& tile_low, int row0) {
  constexpr int s = kGroundTextureDown;
  const int W = g.k.width_px, H = g.k.height_px;
  cv::Mat m(H - row0, W, CV_8U, cv::Scalar(128));
  if (row0 >= H) return m;
  if (tile_low.type() != CV_8U || tile_low.cols != tile_low.rows || (tile_low.cols & (tile_low.cols - 1)) != 0)
    throw std::invalid_argument("ground_modulation: tile_low must be a square CV_8UC1 tile, side a power of two");
  if (row0 < 0 || row0 % kGroundTextureDown != 0)
    throw std::invalid_argument("ground_modulation: row0 must be >= 0 and a multiple of kGroundTextureDown");
  const int w_lo = (W + s - 1) / s, h_lo = (H - row0 + s - 1) / s;
  const double h = g.ground_down_m - g.pose.c_N_m.z();
  const double c0 = 0.5 * (s - 1);  // a low-resolution pixel's centre in full-resolution pixels: s i + c0

  // T H^-1 B: low-resolution pixel -> ground -> reduced tile pixel; bilinear sampling of the periodic tile
  // (its side a power of two: wrapping is a mask). cv::warpPerspective with BORDER_WRAP does the same, but
  // nearly every sample lies outside the tile and takes its slow border path.
  const int n = tile_low.cols, mask = n - 1;
  const double st = g.tile_px / g.texture_scale_m / s;  // reduced tile px per metre
  const double n0 = std::floor(g.pose.c_N_m.x() / g.texture_scale_m) * g.texture_scale_m;
  const double e0 = std::floor(g.pose.c_N_m.y() / g.texture_scale_m) * g.texture_scale_m;
  Eigen::Matrix3d T;
  T << 0.0, st, -e0 * st, -st, 0.0, n0 * st, 0.0, 0.0, 1.0;
  Eigen::Matrix3d B;
  B << s, 0.0, c0, 0.0, s, row0 + c0, 0.0, 0.0, 1.0;
  const Eigen::Matrix3d M = T * vision::ground_homography(g.k, g.pose, g.ground_down_m).inverse() * B;

  // The weight at each low-resolution pixel's centre; w > 0 only where r < r_max = min(sqrt(8 / mu_scale), 2 R),
  // tested first without a root or a division: h^2 |m|^2 < r_max^2 (n . m)^2.
  const Eigen::Vector3d n_C = g.pose.R_NC.transpose() * Eigen::Vector3d::UnitZ();
  const Eigen::Vector3d lr = g.k.K().transpose().inverse() * n_C;  // n . m = lr . [u v 1]
  const float mu_scale = static_cast<float>((g.tile_px / g.texture_scale_m) / (g.k.fx_px * h));
  const float range_lim = static_cast<float>(8000.0 * g.texture_scale_m / g.tile_px);
  const float inv_fx = static_cast<float>(1.0 / g.k.fx_px), inv_fy = static_cast<float>(1.0 / g.k.fy_px);
  const float cx = static_cast<float>(g.k.cx_px), cy = static_cast<float>(g.k.cy_px), hf = static_cast<float>(h);
  const float r_max = std::min(std::sqrt(8.0f / mu_scale), 2.0f * range_lim);
  const float q = r_max * r_max / (hf * hf) * 1.0001f;  // a hair wide: the exact weight below decides
  cv::Mat m_lo(h_lo, w_lo, CV_8U, cv::Scalar(128));
  int j0 = h_lo, j1 = -1;
  for (int j = 0; j < h_lo; ++j) {
    const float v = static_cast<float>(row0 + s * j + c0);
    const float my = (v - cy) * inv_fy;
    std::uint8_t* mr = m_lo.ptr<std::uint8_t>(j);
    const float nm0 = static_cast<float>(lr.y() * v + lr.z()), dnm = static_cast<float>(lr.x());
    bool any = false;
    for (int i = 0; i < w_lo; ++i) {
      const float u = static_cast<float>(s * i + c0);
      const float nm = nm0 + dnm * u;
      const float mx = (u - cx) * inv_fx;
      const float m2 = mx * mx + my * my + 1.0f;
      if (!(nm > 0.0f) || !(m2 < q * nm * nm)) continue;
      const float r = hf * std::sqrt(m2) / nm;  // slant range
      const float mu = mu_scale * r * r;         // tile px per image px
      const float w = std::clamp((8.0f - mu) / 6.0f, 0.0f, 1.0f) * std::clamp((2.0f * range_lim - r) / range_lim, 0.0f, 1.0f);
      if (!(w > 0.0f)) continue;
      const double z = M(2, 0) * i + M(2, 1) * j + M(2, 2);
      const double x = (M(0, 0) * i + M(0, 1) * j + M(0, 2)) / z, y = (M(1, 0) * i + M(1, 1) * j + M(1, 2)) / z;
      const double xf = std::floor(x), yf = std::floor(y);
      const float ax = static_cast<float>(x - xf), ay = static_cast<float>(y - yf);
      const int x0 = static_cast<int>(static_cast<long long>(xf) & mask), y0 = static_cast<int>(static_cast<long long>(yf) & mask);
      const int x1 = (x0 + 1) & mask, y1 = (y0 + 1) & mask;
      const std::uint8_t* r0 = tile_low.ptr<std::uint8_t>(y0);
      const std::uint8_t* r1 = tile_low.ptr<std::uint8_t>(y1);
      const float t = (r0[x0] * (1 - ax) + r0[x1] * ax) * (1 - ay) + (r1[x0] * (1 - ax) + r1[x1] * ax) * ay;
      mr[i] = cv::saturate_cast<std::uint8_t>(128.0f + w * (t - 128.0f));
      any = true;
    }
    if (any) j0 = std::min(j0, j), j1 = j;
  }
  if (j1 < j0) return m;

  // Up to full resolution, only the rows that differ from 128 (and one low-resolution row each side,
  // which bilinear interpolation reaches).
  const int a0 = std::max(0, j0 - 1), a1 = std::min(h_lo - 1, j1 + 1);
  cv::Mat up;
  cv::resize(m_lo.rowRange(a0, a1 + 1), up, cv::Size(w_lo * s, (a1 - a0 + 1) * s), 0, 0, cv::INTER_LINEAR);
  const int r0 = a0 * s, r1 = std::min((a1 + 1) * s, H - row0);
  up(cv::Rect(0, 0, W, r1 - r0)).copyTo(m.rowRange(r0, r1));
  return m;
}

}  // namespace plugin
