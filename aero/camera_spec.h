#pragma once
// The synthetic camera of a scenario as plain data: what the ground looks like
// (`scene:` at the top of a scenario file), the camera on an aircraft
// (`camera:` on an aircraft entry) and what its images feed (`vision:` on the
// aircraft entry). SI units and radians; the loader
// (aero/scenario_camera_loader.cpp) converts and checks the fields, the plugin
// (plugin/camera_renderer.h) renders from them, control/vision/ estimates
// from the images. Format: worlds/README.md "Camera and vision".
// Pure data: no OpenCV here (design.md: OpenCV only in camera/vision code).
#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace aero {

/// A colour as 8-bit red, green, blue (0..255), as written in the file.
using Rgb = std::array<int, 3>;

/// A runway painted on the ground plane: a rectangle of `width_m` x `length_m`
/// centred at (north_m, east_m), its length along the heading (from north, about down).
struct RunwaySpec {
  bool present = false;
  double north_m = 0.0, east_m = 0.0;  ///< centre
  double heading_rad = 0.0;            ///< direction of the centreline, from north (clockwise seen from above)
  double length_m = 3000.0;            ///< > 0
  double width_m = 45.0;               ///< > 0, <= length
  bool markings = true;                ///< edge lines, centreline dashes, threshold bars
};

/// One known ArUco marker (DICT_4X4_50) on the ground (control/vision/ground_marker.h).
struct MarkerSpec {
  int id = 0;                          ///< 0..49, unique in the scene
  double north_m = 0.0, east_m = 0.0;  ///< centre on the ground plane
  double size_m = 20.0;                ///< side of the black square, > 0 (a white quiet zone of one module is added)
  double yaw_rad = 0.0;                ///< the marker's "up" edge from north, about down
};

/// `scene:`: what the camera sees of the world besides the bodies.
struct SceneSpec {
  bool present = false;               ///< a `scene:` section was given (else these defaults)
  Rgb sky_top_rgb = {70, 120, 200};   ///< sky colour far above the horizon
  Rgb sky_horizon_rgb = {185, 210, 235};  ///< sky colour at the horizon
  Rgb ground_rgb = {90, 110, 60};     ///< mean ground colour
  std::uint64_t texture_seed = 1;     ///< seed of the procedural ground texture tile
  double texture_scale_m = 400.0;     ///< the tile's side on the ground (it repeats), > 0
  double texture_contrast = 0.35;     ///< relative brightness variation of the texture, 0..1
  /// The ground plane's altitude: simulation.world.ground.altitude_m when the
  /// ground is given there, else 0 (down of the plane = -altitude).
  double ground_altitude_m = 0.0;
  RunwaySpec runway;
  std::vector<MarkerSpec> markers;
};

/// How the camera is turned on the body, from the forward-looking mount
/// (vision::CameraMount::forward_looking: looking along x_B, image right = y_B):
/// R_BC = Rz(yaw) Ry(pitch) Rx(roll) R_forward (3-2-1 angles in body axes;
/// pitch > 0 looks up, so depression_deg d is pitch = -d, exactly
/// vision::CameraMount::forward_looking_depressed(d)).
struct CameraSpec {
  bool present = false;
  int width_px = 640, height_px = 480;  ///< > 0
  /// true: fx/fy/cx/cy given; false: square pixels from hfov_rad, principal point at the centre.
  bool explicit_intrinsics = false;
  double hfov_rad = 60.0 * M_PI / 180.0;  ///< horizontal field of view, (0, pi)
  double fx_px = 0.0, fy_px = 0.0, cx_px = 0.0, cy_px = 0.0;
  Eigen::Vector3d position_B_m = Eigen::Vector3d::Zero();  ///< lens centre in body axes
  double yaw_rad = 0.0, pitch_rad = 0.0, roll_rad = 0.0;   ///< mount orientation (see above)
  double rate_hz = 30.0;      ///< frames per second, > 0
  double latency_s = 0.05;    ///< capture -> estimate available, >= 0
  double noise_sigma = 0.0;   ///< Gaussian pixel noise, standard deviation in 8-bit grey levels, >= 0
  double blur_sigma_px = 0.0; ///< Gaussian blur, standard deviation in pixels, >= 0 (0: none)
  double exposure = 1.0;      ///< brightness gain applied before the noise, > 0
  std::uint64_t seed = 0;     ///< seed of the noise (a run is reproducible)
};

enum class VisionEstimator { Horizon, Landmarks, Combined };
enum class VisionOnLoss { Hold, IntegrateRates, Truth };
/// What the controllers see between frames: the latest estimate held (zero-order
/// hold, delayed by the latency), or the rate-aided blend of control/vision/rate_blended_attitude.h
/// (the gyro's Euler-rate integral, corrected toward each estimate at its capture time).
enum class VisionBetweenFrames { Hold, IntegrateRates };

/// `vision:`: the camera's images estimate the attitude, which the
/// controllers see in place of the true theta, phi, psi.
struct VisionSpec {
  bool present = false;
  VisionEstimator estimator = VisionEstimator::Combined;
  VisionOnLoss on_loss = VisionOnLoss::Hold;
  double max_hold_s = 2.0;     ///< > 0
  VisionBetweenFrames between_frames = VisionBetweenFrames::Hold;
  double correction_time_s = 0.5;  ///< integrate_rates: the blend's time constant (>= 0; 0 = reset at each frame)
  bool feeds_all = true;       ///< every controller of the aircraft sees the estimates
  std::vector<int> feeds;      ///< else: the indices (into the aircraft's controllers) that do
};

const char* to_string(VisionEstimator e);  ///< "horizon", "landmarks", "combined"
const char* to_string(VisionOnLoss l);     ///< "hold", "integrate_rates", "truth"
const char* to_string(VisionBetweenFrames b);  ///< "hold", "integrate_rates"

}  // namespace aero
