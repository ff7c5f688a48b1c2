#pragma once
// Roll and pitch from the horizon in one BGR image (issue 6, "Estimation").
//
// 1. Sky channel: s = wB B + wG G + wR R (default the blue channel: sky is bright
//    in blue, vegetation, soil and asphalt are dark in it; Ettinger et al.,
//    "Vision-guided flight stability and control for micro air vehicles", IROS
//    2002, segment sky and ground by colour the same way), optionally
//    box-blurred blur_px x blur_px against heavy noise.
// 2. Segmentation: Otsu's threshold on the histogram of s (every second row and
//    column; Otsu, IEEE SMC 9(1), 1979) splits sky
//    (s above) from ground; the class means mu_sky > mu_ground. The boundary
//    level is their midpoint t = (mu_sky + mu_ground) / 2, so that the crossing
//    of a blurred or anti-aliased step edge lies on the true edge.
// 3. Boundary points: every crossing of t between neighbouring pixels along each
//    row and each column, placed with sub-pixel linear interpolation of s.
// 4. Robust line fit: RANSAC (Fischler & Bolles, CACM 24(6), 1981) on point pairs
//    with inlier distance ransac_tol_px, drawn until the adaptive bound of
//    confidence 0.999 (Hartley & Zisserman, algorithm 4.5; at most
//    ransac_iterations) with candidates scored on <= 512 of the points (marker
//    edges can outnumber the horizon's points 8 to 1), then least squares on the inliers
//    (cv::fitLine, DIST_L2, the total-least-squares line), oriented so that
//    l . [u v 1] > 0 on the ground side (l0^2 + l1^2 = 1: signed pixel distance,
//    the convention of horizon_line() in pinhole_camera.h).
// 5. Attitude (the inverse of horizon_line()): horizon_line() is l ~ K^-T n_C with
//    n_C = R_NC^T e_z the down direction in C (H&Z eq. 8.17, the vanishing line
//    of planes of normal n). Hence n_C = K^T l / |K^T l| (the scale is positive
//    because l . m > 0 <=> n_C . K^-1 m > 0: rays below the horizon point down),
//    the down direction in B is d_B = R_BC n_C, and since d_B = R_NB^T e_z =
//    (-sin theta, sin phi cos theta, cos phi cos theta) (3-2-1, aero/rotation.h):
//        theta = asin(-d_B.x),   phi = atan2(d_B.y, d_B.z).
//    The heading does not change the horizon: psi is not estimated.
//    Accuracy: a line error of e px moves theta by about atan(e / f) and phi by
//    about e / L (L the visible length of the horizon); at 640 x 480, 60 deg hfov
//    (f = 554 px), 1 px is 0.10 deg.
// 6. No garbage (attitude_valid = false and status says why): sky or ground
//    under min_class_fraction of the pixels ("no horizon in view: all sky" /
//    "all ground"); fewer than min_points boundary points; a line supported along
//    less than its visible length (coverage = inliers / chord px < min_coverage:
//    a true horizon gives >= 1 crossing per px of chord, from the row or the
//    column scans; ground clutter such as white markers adds outliers, not
//    support) or an inlier RMS distance over max_rms_px ("horizon fit residual
//    too large"); the mean step of s across the line (s at 4 px on the
//    sky side minus 4 px on the ground side, over the inliers) under min_step
//    ("no sky/ground edge along the line"; rejects a smooth sky gradient); more
//    than max_disagreement of a pixel grid classified by the mask on the other
//    side of the line than the line says ("segmentation disagrees with the line").
// Quality: min(1, coverage) x (1 - disagreement / max_disagreement), in [0, 1].
#include <opencv2/core.hpp>

#include "control/vision/attitude_estimate.h"
#include "control/vision/pinhole_camera.h"

namespace vision {

struct HorizonSettings {
  double w_blue = 1.0, w_green = 0.0, w_red = 0.0;  ///< sky channel weights (sky brighter than ground in it)
  int blur_px = 1;                    ///< box blur side (odd, >= 1; 1: none: the tests' noise needs none, and it costs 1/3 of the time)
  double min_class_fraction = 0.005;  ///< of the pixels, for sky and for ground
  int min_points = 20;                ///< boundary points needed
  int ransac_iterations = 2000;       ///< the most pair draws (adaptive: fewer once a line explains most points)
  double ransac_tol_px = 2.0;
  double min_coverage = 0.5;          ///< inliers per pixel of the line's chord in the image
  double max_rms_px = 1.5;            ///< inlier RMS distance to the fitted line
  double min_step = 30.0;             ///< sky minus ground level across the line (channel units, 0..255 scale)
  double max_disagreement = 0.08;     ///< fraction of grid pixels on the wrong side
  unsigned seed = 1;                  ///< RANSAC's sampling (deterministic)

  /// Throws std::invalid_argument naming the bad field.
  void validate() const;
};

/// The horizon found in an image (for tests and diagnostics).
struct HorizonFit {
  bool found = false;
  Eigen::Vector3d l = Eigen::Vector3d::Zero();  ///< l . [u v 1] > 0 on the ground side, |(l0, l1)| = 1
  int points = 0, inliers = 0;
  double coverage = 0.0;  ///< inliers per pixel of the line's visible chord
  double rms_px = 0.0, step = 0.0, disagreement = 0.0, quality = 0.0;
  std::string status;
};

/// Steps 1-4 and 6 on a CV_8UC3 BGR image of k's size. Throws
/// std::invalid_argument for an image of another type or size, or bad settings.
HorizonFit fit_horizon(const cv::Mat& bgr, const Intrinsics& k, const HorizonSettings& settings = {});

/// Step 5: roll and pitch from a horizon line (the inverse of horizon_line()):
/// returns {phi, theta} in rad. l = (0, 0, +-1) (horizon at infinity: looking
/// straight down / up) is accepted. Throws std::invalid_argument for l = 0 or
/// non-finite entries.
Eigen::Vector2d roll_pitch_from_horizon(const Eigen::Vector3d& l, const Intrinsics& k, const CameraMount& mount);

/// fit_horizon() then roll_pitch_from_horizon(): attitude_valid with phi, theta
/// and quality, or not valid with the fit's status. heading/position never valid.
AttitudeEstimate estimate_from_horizon(const cv::Mat& bgr, const Intrinsics& k, const CameraMount& mount,
                                       const HorizonSettings& settings = {});

}  // namespace vision
