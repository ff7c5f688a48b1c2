#include "control/vision/horizon_estimator.h"

#include <algorithm>
#include <array>
#include <cstdint>
#include <cstring>
#include <cmath>
#include <opencv2/imgproc.hpp>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

namespace vision {

namespace {

void require(bool ok, const std::string& field, const std::string& reason) {
  if (!ok) throw std::invalid_argument("HorizonSettings." + field + ": " + reason);
}

struct Line {
  Eigen::Vector2d n = Eigen::Vector2d::Zero();  // unit normal
  double c = 0.0;                               // n . p + c = signed distance
  double distance(const cv::Point2f& p) const { return n.x() * p.x + n.y() * p.y + c; }
};

// Boundary points: crossings of level t between horizontal and vertical neighbours
// (above = s > t differs), row by row in the order of cv::findNonZero (horizontal
// pairs of all rows first, then vertical pairs), skipping 8 equal bytes at a time.
void crossings(const cv::Mat& s, const cv::Mat& above, double t, std::vector<cv::Point2f>& pts) {
  const int w = s.cols, h = s.rows;
  const auto word = [](const uchar* p) {
    std::uint64_t x;
    std::memcpy(&x, p, 8);
    return x;
  };
  for (int v = 0; v < h; ++v) {
    const uchar* a = above.ptr<uchar>(v);
    const uchar* sr = s.ptr<uchar>(v);
    int u = 0;
    for (; u < w - 1; ++u) {
      if (u + 9 <= w && word(a + u) == word(a + u + 1)) {
        u += 7;  // pairs (u .. u+7, +1) all equal
        continue;
      }
      if (a[u] != a[u + 1]) {
        const double x0 = sr[u], x1 = sr[u + 1];
        pts.emplace_back(static_cast<float>(u + (t - x0) / (x1 - x0)), static_cast<float>(v));
      }
    }
  }
  for (int v = 0; v < h - 1; ++v) {
    const uchar* a = above.ptr<uchar>(v);
    const uchar* b = above.ptr<uchar>(v + 1);
    const uchar* s0 = s.ptr<uchar>(v);
    const uchar* s1 = s.ptr<uchar>(v + 1);
    int u = 0;
    for (; u < w; ++u) {
      if (u + 8 <= w && word(a + u) == word(b + u)) {
        u += 7;
        continue;
      }
      if (a[u] != b[u]) {
        const double x0 = s0[u], x1 = s1[u];
        pts.emplace_back(static_cast<float>(u), static_cast<float>(v + (t - x0) / (x1 - x0)));
      }
    }
  }
}

// Otsu's threshold on the 256-bin histogram (Otsu 1979: the k maximizing the
// between-class variance w0 w1 (mu1 - mu0)^2), with the class weights and means.
struct Otsu {
  double sky_fraction = 0.0, mu_ground = 0.0, mu_sky = 0.0;
};
Otsu otsu(const cv::Mat& s) {
  std::array<double, 256> hist{};
  // on every second row and column: the classes' weights and means, not the pixels, matter
  std::array<int, 256> counts{};
  for (int v = 0; v < s.rows; v += 2) {
    const uchar* row = s.ptr<uchar>(v);
    for (int u = 0; u < s.cols; u += 2) ++counts[row[u]];
  }
  for (int i = 0; i < 256; ++i) hist[static_cast<size_t>(i)] = counts[static_cast<size_t>(i)];
  double n = 0.0;
  for (double c : hist) n += c;
  double total = 0.0;
  for (int i = 0; i < 256; ++i) total += i * hist[i];
  double w0 = 0.0, sum0 = 0.0, best = -1.0;
  Otsu o;
  for (int k = 0; k < 255; ++k) {
    w0 += hist[k];
    sum0 += k * hist[k];
    const double w1 = n - w0;
    if (w0 == 0.0 || w1 == 0.0) continue;
    const double m0 = sum0 / w0, m1 = (total - sum0) / w1;
    const double between = w0 * w1 * (m1 - m0) * (m1 - m0);
    if (between > best) {
      best = between;
      o.sky_fraction = w1 / n;
      o.mu_ground = m0;
      o.mu_sky = m1;
    }
  }
  if (best < 0.0) o.sky_fraction = -1.0;  // one grey level only
  return o;
}

Line fit_least_squares(const std::vector<cv::Point2f>& pts) {
  cv::Vec4f f;
  cv::fitLine(pts, f, cv::DIST_L2, 0.0, 0.01, 0.01);
  Line l;
  l.n = Eigen::Vector2d(-f[1], f[0]).normalized();
  l.c = -(l.n.x() * f[2] + l.n.y() * f[3]);
  return l;
}

// Length of the part of the line inside the image [-0.5, w - 0.5] x [-0.5, h - 0.5].
double chord_length(const Line& l, int w, int h) {
  std::vector<Eigen::Vector2d> hits;
  const double u0 = -0.5, u1 = w - 0.5, v0 = -0.5, v1 = h - 0.5;
  if (std::abs(l.n.y()) > 1e-12)
    for (double u : {u0, u1}) {
      const double v = -(l.n.x() * u + l.c) / l.n.y();
      if (v >= v0 && v <= v1) hits.emplace_back(u, v);
    }
  if (std::abs(l.n.x()) > 1e-12)
    for (double v : {v0, v1}) {
      const double u = -(l.n.y() * v + l.c) / l.n.x();
      if (u >= u0 && u <= u1) hits.emplace_back(u, v);
    }
  double len = 0.0;
  for (const auto& a : hits)
    for (const auto& b : hits) len = std::max(len, (a - b).norm());
  return len;
}

}  // namespace

void HorizonSettings::validate() const {
  require(std::isfinite(w_blue) && std::isfinite(w_green) && std::isfinite(w_red) &&
              (w_blue != 0.0 || w_green != 0.0 || w_red != 0.0),
          "w_blue/w_green/w_red", "the sky channel weights must be finite and not all zero");
  require(blur_px >= 1 && blur_px % 2 == 1, "blur_px", "must be odd and >= 1");
  require(min_class_fraction >= 0.0 && min_class_fraction < 0.5, "min_class_fraction", "must be in [0, 0.5)");
  require(min_points >= 2, "min_points", "must be >= 2");
  require(ransac_iterations >= 1, "ransac_iterations", "must be >= 1");
  require(ransac_tol_px > 0.0 && std::isfinite(ransac_tol_px), "ransac_tol_px", "must be > 0 and finite");
  require(min_coverage > 0.0 && std::isfinite(min_coverage), "min_coverage", "must be > 0 and finite");
  require(max_rms_px > 0.0 && std::isfinite(max_rms_px), "max_rms_px", "must be > 0 and finite");
  require(min_step >= 0.0 && std::isfinite(min_step), "min_step", "must be >= 0 and finite");
  require(max_disagreement > 0.0 && max_disagreement <= 1.0, "max_disagreement", "must be in (0, 1]");
}

HorizonFit fit_horizon(const cv::Mat& bgr, const Intrinsics& k, const HorizonSettings& settings) {
  settings.validate();
  k.validate();
  if (bgr.type() != CV_8UC3)
    throw std::invalid_argument("fit_horizon: image must be CV_8UC3 (BGR), got type " + std::to_string(bgr.type()));
  if (bgr.cols != k.width_px || bgr.rows != k.height_px)
    throw std::invalid_argument("fit_horizon: image is " + std::to_string(bgr.cols) + " x " +
                                std::to_string(bgr.rows) + " px, the intrinsics say " + std::to_string(k.width_px) +
                                " x " + std::to_string(k.height_px));
  HorizonFit fit;
  // 1. sky channel
  cv::Mat s;
  if (settings.w_blue == 1.0 && settings.w_green == 0.0 && settings.w_red == 0.0) {
    s.create(bgr.size(), CV_8U);  // the blue channel (a plain loop: cv::extractChannel is slower here)
    for (int v = 0; v < bgr.rows; ++v) {
      const uchar* in = bgr.ptr<uchar>(v);
      uchar* out = s.ptr<uchar>(v);
      for (int u = 0; u < bgr.cols; ++u) out[u] = in[3 * u];
    }
  } else {
    cv::transform(bgr, s, cv::Matx13f(static_cast<float>(settings.w_blue), static_cast<float>(settings.w_green),
                                      static_cast<float>(settings.w_red)));
  }
  if (settings.blur_px > 1)
    cv::blur(s, s, cv::Size(settings.blur_px, settings.blur_px), cv::Point(-1, -1), cv::BORDER_REPLICATE);
  // 2. Otsu, class means
  const Otsu o = otsu(s);
  if (o.sky_fraction < 0.0) {
    fit.status = "no horizon in view: a uniform image (all sky or all ground)";
    return fit;
  }
  if (o.sky_fraction < settings.min_class_fraction) {
    fit.status = "no horizon in view: all ground";
    return fit;
  }
  if (o.sky_fraction > 1.0 - settings.min_class_fraction) {
    fit.status = "no horizon in view: all sky";
    return fit;
  }
  const double t = 0.5 * (o.mu_sky + o.mu_ground);
  cv::Mat sky;  // 255 where s > t: the sky side of the boundary level
  cv::compare(s, cv::Scalar(t), sky, cv::CMP_GT);
  // 3. boundary points
  std::vector<cv::Point2f> pts;
  pts.reserve(2 * static_cast<size_t>(s.cols + s.rows));
  crossings(s, sky, t, pts);
  fit.points = static_cast<int>(pts.size());
  if (fit.points < settings.min_points) {
    fit.status = "no horizon in view: " + std::to_string(fit.points) + " boundary points < " +
                 std::to_string(settings.min_points);
    return fit;
  }
  // 4. RANSAC, then least squares on the inliers (twice: the refined line's inliers)
  std::mt19937 rng(settings.seed);
  std::uniform_int_distribution<size_t> pick(0, pts.size() - 1);
  const double min_sep2 = 0.01 * (s.cols * s.cols + s.rows * s.rows);  // pairs >= 10% of the diagonal apart
  // Candidate lines are scored on an even subsample of at most kScoreSample
  // points (the counts' ratio between two lines is kept) so that many draws
  // stay cheap, and drawn until the adaptive RANSAC bound is met (Hartley &
  // Zisserman, 2nd ed., algorithm 4.5): N = log(1 - p) / log(1 - w^2) draws
  // give confidence p of one all-inlier pair at the best line's inlier share w.
  // Marker edges can outnumber the horizon's crossings 8 to 1 (w ~ 0.12: ~320
  // draws at p = 0.999; a fixed 64 missed the horizon in about half the frames
  // of the vision scenarios, an external review).
  constexpr size_t kScoreSample = 512;
  constexpr double kConfidence = 0.999;
  const size_t stride = (pts.size() + kScoreSample - 1) / kScoreSample;
  std::vector<float> xs, ys;  // structure of arrays: the count below vectorizes
  xs.reserve(kScoreSample);
  ys.reserve(kScoreSample);
  for (size_t i = 0; i < pts.size(); i += stride) xs.push_back(pts[i].x), ys.push_back(pts[i].y);
  // float arithmetic (the distances' rounding, ~1e-4 px, moves no point across ransac_tol_px in practice)
  const auto count_inliers = [&](const Line& l) {
    const float nx = static_cast<float>(l.n.x()), ny = static_cast<float>(l.n.y()), c = static_cast<float>(l.c);
    const float tol = static_cast<float>(settings.ransac_tol_px);
    const float* __restrict px = xs.data();
    const float* __restrict py = ys.data();
    int count = 0;
    for (size_t i = 0; i < xs.size(); ++i) count += std::fabs(nx * px[i] + ny * py[i] + c) < tol ? 1 : 0;
    return count;
  };
  Line best;
  int best_count = -1;
  double needed = settings.ransac_iterations;
  for (int it = 0; it < settings.ransac_iterations && it < needed; ++it) {
    const cv::Point2f a = pts[pick(rng)], b = pts[pick(rng)];
    const Eigen::Vector2d d(b.x - a.x, b.y - a.y);
    if (d.squaredNorm() < min_sep2) continue;
    Line l;
    l.n = Eigen::Vector2d(-d.y(), d.x()).normalized();
    l.c = -(l.n.x() * a.x + l.n.y() * a.y);
    const int count = count_inliers(l);
    if (count > best_count) {
      best_count = count;
      best = l;
      const double w = static_cast<double>(count) / static_cast<double>(xs.size());
      if (w >= 1.0) {
        needed = 1.0;
      } else if (w > 0.0) {  // w = 0: no bound yet (log(1) = 0)
        needed = std::log(1.0 - kConfidence) / std::log(1.0 - w * w);
      }
    }
  }
  std::vector<cv::Point2f> in;
  Line line = best;
  for (int pass = 0; pass < 2 && best_count > 1; ++pass) {
    in.clear();
    for (const auto& p : pts)
      if (std::abs(line.distance(p)) < settings.ransac_tol_px) in.push_back(p);
    if (in.size() < 2) break;
    line = fit_least_squares(in);
  }
  fit.inliers = static_cast<int>(in.size());
  const double chord = chord_length(line, s.cols, s.rows);
  fit.coverage = chord > 0.0 ? fit.inliers / chord : 0.0;
  if (fit.inliers < settings.min_points || fit.coverage < settings.min_coverage) {
    fit.status = "horizon fit residual too large: " + std::to_string(fit.inliers) + " of " +
                 std::to_string(fit.points) + " boundary points on a line of " + std::to_string(chord) +
                 " px in view";
    return fit;
  }
  double ss = 0.0;
  for (const auto& p : in) ss += line.distance(p) * line.distance(p);
  fit.rms_px = std::sqrt(ss / fit.inliers);
  if (fit.rms_px > settings.max_rms_px) {
    fit.status = "horizon fit residual too large: rms " + std::to_string(fit.rms_px) + " px";
    return fit;
  }
  // 6. orientation (ground side positive) and agreement with the mask on a grid
  const int step_px = 8;
  long grid = 0, sky_on_positive = 0, ground_on_negative = 0;
  for (int v = step_px / 2; v < s.rows; v += step_px) {
    const uchar* m = sky.ptr<uchar>(v);
    for (int u = step_px / 2; u < s.cols; u += step_px) {
      const double dist = line.distance(cv::Point2f(static_cast<float>(u), static_cast<float>(v)));
      if (std::abs(dist) < 2.0) continue;
      ++grid;
      const bool is_sky = m[u] != 0;
      if (dist > 0 && is_sky) ++sky_on_positive;
      if (dist < 0 && !is_sky) ++ground_on_negative;
    }
  }
  // with the present sign, wrong = sky on + and ground on -; with the other sign the rest
  long wrong = sky_on_positive + ground_on_negative;
  if (wrong > grid - wrong) {
    line.n = -line.n;
    line.c = -line.c;
    wrong = grid - wrong;
  }
  fit.disagreement = grid > 0 ? static_cast<double>(wrong) / grid : 1.0;
  // the step of s across the line: sky side (n points to the ground) minus ground side
  double step_sum = 0.0;
  int step_n = 0;
  for (const auto& p : in) {
    const int us = cvRound(p.x - 4.0 * line.n.x()), vs = cvRound(p.y - 4.0 * line.n.y());
    const int ug = cvRound(p.x + 4.0 * line.n.x()), vg = cvRound(p.y + 4.0 * line.n.y());
    if (us < 0 || vs < 0 || ug < 0 || vg < 0 || us >= s.cols || ug >= s.cols || vs >= s.rows || vg >= s.rows)
      continue;
    step_sum += static_cast<double>(s.at<uchar>(vs, us)) - static_cast<double>(s.at<uchar>(vg, ug));
    ++step_n;
  }
  fit.step = step_n > 0 ? step_sum / step_n : 0.0;
  fit.l = Eigen::Vector3d(line.n.x(), line.n.y(), line.c);
  if (fit.step < settings.min_step) {
    fit.status = "no horizon in view: no sky/ground edge along the line (step " + std::to_string(fit.step) + " < " +
                 std::to_string(settings.min_step) + ")";
    return fit;
  }
  if (fit.disagreement > settings.max_disagreement) {
    fit.status = "no horizon in view: segmentation disagrees with the line on " +
                 std::to_string(100.0 * fit.disagreement) + " % of the image";
    return fit;
  }
  fit.found = true;
  fit.quality = std::clamp(std::min(1.0, fit.coverage) * (1.0 - fit.disagreement / settings.max_disagreement), 0.0,
                           1.0);
  fit.status = "ok: horizon, " + std::to_string(fit.inliers) + " of " + std::to_string(fit.points) +
               " points, rms " + std::to_string(fit.rms_px) + " px";
  return fit;
}

Eigen::Vector2d roll_pitch_from_horizon(const Eigen::Vector3d& l, const Intrinsics& k, const CameraMount& mount) {
  if (!l.allFinite() || l.norm() == 0.0)
    throw std::invalid_argument("roll_pitch_from_horizon: the line l must be finite and non-zero");
  const Eigen::Vector3d n_C = (k.K().transpose() * l).normalized();  // down, in C
  const Eigen::Vector3d d_B = mount.R_BC * n_C;                       // down, in B
  const double theta = std::asin(std::clamp(-d_B.x(), -1.0, 1.0));
  const double phi = std::atan2(d_B.y(), d_B.z());
  return {phi, theta};
}

AttitudeEstimate estimate_from_horizon(const cv::Mat& bgr, const Intrinsics& k, const CameraMount& mount,
                                       const HorizonSettings& settings) {
  const HorizonFit fit = fit_horizon(bgr, k, settings);
  AttitudeEstimate e;
  e.status = fit.status;
  if (!fit.found) return e;
  const Eigen::Vector2d pt = roll_pitch_from_horizon(fit.l, k, mount);
  e.attitude_valid = true;
  e.phi_rad = pt.x();
  e.theta_rad = pt.y();
  e.quality = fit.quality;
  return e;
}

}  // namespace vision
