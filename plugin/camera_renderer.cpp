#include "plugin/camera_renderer.h"

#include "plugin/ground_texture.h"
#include "plugin/runway_image.h"

#include <opencv2/aruco.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>

namespace plugin {
namespace {

using Poly = std::vector<Eigen::Vector3d>;

/// Sutherland-Hodgman against one half-space f(p) = n . p + c >= 0 (convex in, convex out).
Poly clip(const Poly& in, const Eigen::Vector3d& n, double c) {
  Poly out;
  const std::size_t m = in.size();
  for (std::size_t i = 0; i < m; ++i) {
    const Eigen::Vector3d& a = in[i];
    const Eigen::Vector3d& b = in[(i + 1) % m];
    const double fa = n.dot(a) + c, fb = n.dot(b) + c;
    if (fa >= 0.0) out.push_back(a);
    if ((fa >= 0.0) != (fb >= 0.0)) out.push_back(a + (b - a) * (fa / (fa - fb)));
  }
  return out;
}

/// A convex polygon in C, clipped to z >= near, projected, and clipped to the
/// image grown by `margin` px. Empty when nothing of it is in view.
std::vector<Eigen::Vector2d> project_clipped(const vision::Intrinsics& k, const Poly& poly_C, double near_m,
                                             double margin) {
  Poly p = clip(poly_C, Eigen::Vector3d::UnitZ(), -near_m);
  if (p.size() < 3) return {};
  Poly uv;  // (u, v, 0)
  for (const auto& x : p) uv.emplace_back(k.fx_px * x.x() / x.z() + k.cx_px, k.fy_px * x.y() / x.z() + k.cy_px, 0.0);
  const double lo = -0.5 - margin;
  uv = clip(uv, Eigen::Vector3d::UnitX(), -lo);
  uv = clip(uv, -Eigen::Vector3d::UnitX(), k.width_px - 0.5 + margin);
  uv = clip(uv, Eigen::Vector3d::UnitY(), -lo);
  uv = clip(uv, -Eigen::Vector3d::UnitY(), k.height_px - 0.5 + margin);
  std::vector<Eigen::Vector2d> out;
  if (uv.size() < 3) return out;
  for (const auto& q : uv) out.emplace_back(q.x(), q.y());
  return out;
}

constexpr int kShift = 4;  // fillConvexPoly's fractional bits

std::vector<cv::Point> fixed_points(const std::vector<Eigen::Vector2d>& uv, double dx, double dy) {
  std::vector<cv::Point> pts;
  pts.reserve(uv.size());
  for (const auto& q : uv) {
    pts.emplace_back(static_cast<int>(std::lround((q.x() - dx) * (1 << kShift))),
                     static_cast<int>(std::lround((q.y() - dy) * (1 << kShift))));
  }
  return pts;
}

void check(bool ok, const std::string& what) {
  if (!ok) throw std::invalid_argument("CameraRenderer: " + what);
}

}  // namespace

std::uint64_t mix_seed(std::uint64_t seed, std::uint64_t index) {
  std::uint64_t z = seed + 0x9e3779b97f4a7c15ULL * (index + 1);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

CameraRenderer::CameraRenderer(vision::Intrinsics k, CameraScene scene, ImageEffects effects)
    : k_(k), scene_(std::move(scene)), effects_(effects) {
  k_.validate();
  check(std::isfinite(scene_.texture_scale_m) && scene_.texture_scale_m > 0, "texture_scale_m must be > 0");
  check(scene_.texture_contrast >= 0 && scene_.texture_contrast <= 1, "texture_contrast must lie in [0, 1]");
  check(std::isfinite(scene_.ground_down_m), "ground_down_m must be finite");
  check(effects_.noise_sigma >= 0 && std::isfinite(effects_.noise_sigma), "noise_sigma must be finite and >= 0");
  check(effects_.blur_sigma_px >= 0 && std::isfinite(effects_.blur_sigma_px), "blur_sigma_px must be finite and >= 0");
  check(effects_.exposure > 0 && std::isfinite(effects_.exposure), "exposure must be finite and > 0");
  if (scene_.texture_contrast > 0.0) tile_low_ = reduce_tile(make_texture_tile(scene_.texture_seed, tile_px), kGroundTextureDown);
  // The colour tables of render(): the sky at distance d = -k / kSkyLutPerPx px above the horizon (k = 0 ..
  // kSkyLutPerPx f, then the top colour), the ground at modulation m = 0..255.
  const double f = k_.fx_px;
  sky_steps_per_px_ = std::min(kSkyLutPerPx, 65536.0 / f);  // at most 65537 entries
  sky_lut_.resize(static_cast<std::size_t>(std::ceil(f * sky_steps_per_px_)) + 1);
  for (std::size_t i = 0; i < sky_lut_.size(); ++i) {
    const float t = std::min(1.0f, static_cast<float>(i / (sky_steps_per_px_ * f)));
    for (int c = 0; c < 3; ++c)
      sky_lut_[i][c] = cv::saturate_cast<std::uint8_t>(scene_.sky_horizon_bgr[c] +
                                                       t * (scene_.sky_top_bgr[c] - scene_.sky_horizon_bgr[c]));
  }
  const float contrast = static_cast<float>(scene_.texture_contrast) / 128.0f;
  for (int m = 0; m < 256; ++m)
    for (int c = 0; c < 3; ++c)
      ground_lut_[static_cast<std::size_t>(m)][c] =
          cv::saturate_cast<std::uint8_t>(scene_.ground_bgr[c] * (1.0f + contrast * (m - 128.0f)));
  noise_ = NoisePool(effects_.noise_sigma, effects_.seed, static_cast<std::size_t>(k_.width_px) * k_.height_px * 3);
  const Eigen::Vector3d down(0.0, 0.0, scene_.ground_down_m);
  for (const RunwayPaint& r : scene_.runways) {
    check(r.length_m > 0 && r.width_m > 0 && r.width_m <= r.length_m && std::isfinite(r.length_m),
          "runway length and width must be > 0, width <= length");
    const Eigen::Vector3d c(r.center_NE_m.x(), r.center_NE_m.y(), scene_.ground_down_m);
    patches_.push_back({make_runway_image(r), ground_rect_corners(c, r.heading_rad, r.length_m, r.width_m)});
  }
  const cv::Ptr<cv::aruco::Dictionary> dict = cv::aruco::getPredefinedDictionary(cv::aruco::DICT_4X4_50);
  constexpr int kModulePx = 8;  // 4 x 4 bits + 1 black border bit each side = 6 modules; + 1 white each side
  for (const vision::GroundMarker& m : scene_.markers) {
    check(m.id >= 0 && m.id < 50, "marker id " + std::to_string(m.id) + " is outside DICT_4X4_50 (0..49)");
    check(m.size_m > 0 && std::isfinite(m.size_m), "marker size_m must be > 0");
    cv::Mat grey, bordered, bgr;
    cv::aruco::drawMarker(dict, m.id, 6 * kModulePx, grey, 1);
    cv::copyMakeBorder(grey, bordered, kModulePx, kModulePx, kModulePx, kModulePx, cv::BORDER_CONSTANT, cv::Scalar(255));
    cv::cvtColor(bordered, bgr, cv::COLOR_GRAY2BGR);
    vision::GroundMarker outer = m;
    outer.center_N_m.z() = scene_.ground_down_m;
    outer.size_m = m.size_m * 8.0 / 6.0;  // the quiet zone: one module (size / 6) each side
    patches_.push_back({bgr, outer.corners_N_m()});
  }
}

void CameraRenderer::draw_patch(cv::Mat& img, const vision::CameraPose& pose, const Patch& patch) const {
  Poly poly_C;
  for (const auto& p : patch.corners_N) poly_C.push_back(pose.R_NC.transpose() * (p - pose.c_N_m));
  const std::vector<Eigen::Vector2d> uv = project_clipped(k_, poly_C, near_m, 2.0);
  if (uv.empty()) return;
  double u0 = 1e300, v0 = 1e300, u1 = -1e300, v1 = -1e300;
  for (const auto& q : uv) {
    u0 = std::min(u0, q.x()), u1 = std::max(u1, q.x());
    v0 = std::min(v0, q.y()), v1 = std::max(v1, q.y());
  }
  const int x0 = std::max(0, static_cast<int>(std::floor(u0))), y0 = std::max(0, static_cast<int>(std::floor(v0)));
  const int x1 = std::min(k_.width_px - 1, static_cast<int>(std::ceil(u1)));
  const int y1 = std::min(k_.height_px - 1, static_cast<int>(std::ceil(v1)));
  if (x1 < x0 || y1 < y0) return;
  const cv::Rect roi(x0, y0, x1 - x0 + 1, y1 - y0 + 1);

  // A: patch pixel (x, y) -> ground (north, east, 1); pixel centres at integers, outer edges at -0.5 and n - 0.5.
  const int W = patch.image.cols, H = patch.image.rows;
  const Eigen::Vector3d& tl = patch.corners_N[0];
  const Eigen::Vector3d ex = (patch.corners_N[1] - tl) / W, ey = (patch.corners_N[3] - tl) / H;
  const Eigen::Vector3d o = tl + 0.5 * ex + 0.5 * ey;
  Eigen::Matrix3d A;
  A << ex.x(), ey.x(), o.x(), ex.y(), ey.y(), o.y(), 0.0, 0.0, 1.0;
  Eigen::Matrix3d shift = Eigen::Matrix3d::Identity();
  shift(0, 2) = -x0;
  shift(1, 2) = -y0;
  const Eigen::Matrix3d G = shift * vision::ground_homography(k_, pose, scene_.ground_down_m) * A;
  cv::Mat Gcv(3, 3, CV_64F);
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) Gcv.at<double>(r, c) = G(r, c);
  cv::Mat warped;
  cv::warpPerspective(patch.image, warped, Gcv, roi.size(), cv::INTER_LINEAR, cv::BORDER_REPLICATE);
  cv::Mat mask(roi.size(), CV_8U, cv::Scalar(0));
  cv::fillConvexPoly(mask, fixed_points(uv, x0, y0), cv::Scalar(255), cv::LINE_8, kShift);
  warped.copyTo(img(roi), mask);
}

void CameraRenderer::draw_body(cv::Mat& img, const vision::CameraPose& pose, const RenderBody& b) const {
  const Eigen::Matrix3d R_CN = pose.R_NC.transpose();
  if (b.sphere) {
    const Eigen::Vector3d x = R_CN * (b.p_N_m - pose.c_N_m);
    if (!(x.z() > b.radius_m + near_m)) return;
    // OpenCV's fill covers every pixel the outline touches (about half a pixel
    // beyond it): draw with r - 0.5 so the disc's area is pi r^2.
    const double r_px =
        std::max(0.0, k_.fx_px * b.radius_m / std::sqrt(x.z() * x.z() - b.radius_m * b.radius_m) - 0.5);
    const double u = k_.fx_px * x.x() / x.z() + k_.cx_px, v = k_.fy_px * x.y() / x.z() + k_.cy_px;
    const double big = 4.0 * (k_.width_px + k_.height_px);
    if (std::abs(u) > big || std::abs(v) > big || r_px > big) return;
    cv::circle(img, cv::Point(static_cast<int>(std::lround(u * (1 << kShift))), static_cast<int>(std::lround(v * (1 << kShift)))),
               static_cast<int>(std::lround(r_px * (1 << kShift))), cv::Scalar(b.colour_bgr[0], b.colour_bgr[1], b.colour_bgr[2]),
               cv::FILLED, cv::LINE_AA, kShift);
    return;
  }
  const Eigen::Matrix3d R_NB = b.q_NB.normalized().toRotationMatrix();
  const Eigen::Vector3d& e = b.half_extents_B_m;
  for (int axis = 0; axis < 3; ++axis) {
    for (int sign : {-1, 1}) {
      Eigen::Vector3d n_B = Eigen::Vector3d::Zero();
      n_B(axis) = sign;
      const int a1 = (axis + 1) % 3, a2 = (axis + 2) % 3;
      const Eigen::Vector3d n_N = R_NB * n_B;
      const Eigen::Vector3d centre_N = b.p_N_m + R_NB * (n_B * e(axis));
      if (!(n_N.dot(pose.c_N_m - centre_N) > 0.0)) continue;  // back face
      Poly face_C;
      for (const auto& [s1, s2] : {std::pair{-1, -1}, std::pair{1, -1}, std::pair{1, 1}, std::pair{-1, 1}}) {
        Eigen::Vector3d q_B = n_B * e(axis);
        q_B(a1) = s1 * e(a1);
        q_B(a2) = s2 * e(a2);
        face_C.push_back(R_CN * (b.p_N_m + R_NB * q_B - pose.c_N_m));
      }
      const auto uv = project_clipped(k_, face_C, near_m, 2.0);
      if (uv.empty()) continue;
      const double shade = 0.55 + 0.45 * std::max(0.0, -n_N.z());
      cv::fillConvexPoly(img, fixed_points(uv, 0.0, 0.0),
                         cv::Scalar(shade * b.colour_bgr[0], shade * b.colour_bgr[1], shade * b.colour_bgr[2]),
                         cv::LINE_AA, kShift);
    }
  }
}

cv::Mat CameraRenderer::render(const vision::CameraPose& pose, const std::vector<RenderBody>& bodies,
                               std::uint64_t frame_index) const {
  const int W = k_.width_px, H = k_.height_px;
  cv::Mat img(H, W, CV_8UC3);
  const double h = scene_.ground_down_m - pose.c_N_m.z();  // height above the ground
  const Eigen::Vector3d l = vision::horizon_line(k_, pose);
  const bool ground_seen = h > 0.0;

  // The ground's texture modulation m (plugin/ground_texture.h), from the first row that may hold ground
  // (the maximum of l . [u v 1] over a row is at one of its ends).
  int band0 = H;
  if (ground_seen) {
    bool any = false;
    for (double v : {-0.5, H - 0.5}) {
      for (double u : {-0.5, W - 0.5}) any = any || l.dot(Eigen::Vector3d(u, v, 1.0)) > -1.0;
    }
    if (any && l.y() > 1e-12) {
      double vmin = 1e300;
      for (double u : {-0.5, W - 0.5}) vmin = std::min(vmin, (-1.0 - l.x() * u - l.z()) / l.y());
      band0 = static_cast<int>(std::clamp(std::floor(vmin) - 1.0, 0.0, static_cast<double>(H)));
    } else if (any) {
      band0 = 0;
    }
  }
  cv::Mat mod;  // rows band0.., 128: the mean colour
  band0 -= band0 % kGroundTextureDown;
  if (ground_seen && band0 < H && !tile_low_.empty()) {
    mod = ground_modulation({k_, pose, scene_.ground_down_m, scene_.texture_scale_m, tile_px}, tile_low_, band0);
  }

  // Sky gradient, ground colour x (1 + contrast (m - 128) / 128), anti-aliased horizon. Along a row
  // d = l . [u v 1] is linear in u: pixels with d <= -0.5 are sky only, d >= 0.5 ground only; the few
  // between (and two more each side) are blended by their ground coverage alpha = clamp(d + 0.5, 0, 1).
  const float f = static_cast<float>(k_.fx_px);
  const float contrast = static_cast<float>(scene_.texture_contrast) / 128.0f;
  float sky_top[3], sky_hor[3], gnd[3];
  for (int c = 0; c < 3; ++c) {
    sky_top[c] = scene_.sky_top_bgr[c];
    sky_hor[c] = scene_.sky_horizon_bgr[c];
    gnd[c] = scene_.ground_bgr[c];
  }
  const auto sky_at = [&](float d, float* sky) {  // from sky_horizon_bgr at d = 0 to sky_top_bgr at d = -f
    const float t = std::clamp(-d / f, 0.0f, 1.0f);
    for (int c = 0; c < 3; ++c) sky[c] = sky_hor[c] + t * (sky_top[c] - sky_hor[c]);
  };
  for (int v = 0; v < H; ++v) {
    std::uint8_t* row = img.ptr<std::uint8_t>(v);
    const std::uint8_t* mrow = (!mod.empty() && v >= band0) ? mod.ptr<std::uint8_t>(v - band0) : nullptr;
    const double cv_row = l.y() * v + l.z();
    const auto d_at = [&](int u) { return static_cast<float>(l.x() * u + cv_row); };
    // [m0, m1): the blended pixels; the pixels before and after are all sky or all ground (d monotone in u).
    int m0 = 0, m1 = W;
    if (!ground_seen) {
      m0 = m1 = W;  // all sky
    } else if (std::abs(l.x()) > 1e-9) {
      const double ua = (-0.5 - cv_row) / l.x(), ub = (0.5 - cv_row) / l.x();
      m0 = static_cast<int>(std::clamp(std::floor(std::min(ua, ub)) - 2.0, 0.0, static_cast<double>(W)));
      m1 = static_cast<int>(std::clamp(std::ceil(std::max(ua, ub)) + 3.0, 0.0, static_cast<double>(W)));
    } else if (std::abs(cv_row) >= 1.0) {
      m0 = m1 = W;  // the whole row on one side
      if (cv_row > 0.0) m0 = m1 = 0;
    }
    const auto pure = [&](int u0, int u1) {  // no pixel of [u0, u1) near the horizon
      if (u1 <= u0) return;
      const bool ground = ground_seen && d_at(u0) > 0.0f;
      if (ground) {
        for (int u = u0; u < u1; ++u) {
          const cv::Vec3b& g = ground_lut_[mrow ? mrow[u] : 128];
          row[3 * u] = g[0], row[3 * u + 1] = g[1], row[3 * u + 2] = g[2];
        }
      } else {
        const int last = static_cast<int>(sky_lut_.size()) - 1;
        for (int u = u0; u < u1; ++u) {
          const double k = -(l.x() * u + cv_row) * sky_steps_per_px_ + 0.5;
          const cv::Vec3b& c = sky_lut_[static_cast<std::size_t>(k <= 0.0 ? 0 : (k >= last ? last : static_cast<int>(k)))];
          row[3 * u] = c[0], row[3 * u + 1] = c[1], row[3 * u + 2] = c[2];
        }
      }
    };
    if (m0 == m1) {
      pure(0, W);
      continue;
    }
    pure(0, m0);
    for (int u = m0; u < m1; ++u) {
      const float d = d_at(u);  // signed px distance, > 0 below
      float sky[3];
      sky_at(d, sky);
      const float alpha = std::clamp(d + 0.5f, 0.0f, 1.0f);  // ground coverage of the pixel
      const float factor = 1.0f + contrast * ((mrow ? mrow[u] : 128) - 128.0f);
      for (int c = 0; c < 3; ++c)
        row[3 * u + c] = cv::saturate_cast<std::uint8_t>(alpha * gnd[c] * factor + (1.0f - alpha) * sky[c]);
    }
    pure(m1, W);
  }

  if (ground_seen) {
    for (const Patch& p : patches_) draw_patch(img, pose, p);
  }

  std::vector<std::pair<double, const RenderBody*>> order;
  order.reserve(bodies.size());
  for (const RenderBody& b : bodies) order.emplace_back((b.p_N_m - pose.c_N_m).squaredNorm(), &b);
  std::sort(order.begin(), order.end(), [](const auto& a, const auto& b) { return a.first > b.first; });
  for (const auto& [dist, b] : order) draw_body(img, pose, *b);

  if (effects_.blur_sigma_px > 0.0) cv::GaussianBlur(img, img, cv::Size(0, 0), effects_.blur_sigma_px);
  if (effects_.exposure != 1.0) img.convertTo(img, -1, effects_.exposure, 0.0);
  noise_.add(img, frame_index);  // plugin/image_noise.h
  return img;
}

}  // namespace plugin
