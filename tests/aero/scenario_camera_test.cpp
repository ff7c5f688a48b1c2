// Tests of the camera fields of a scenario (aero/camera_spec.h, read by
// aero/scenario_camera_loader.cpp): `scene:`, `camera:` and `vision:` load
// with their units converted (deg -> rad by pi / 180, ft -> m by 0.3048),
// the defaults are the documented ones (worlds/README.md), and bad entries
// name the file, the line, the field and the reason.
#include <gtest/gtest.h>

#include <cmath>

#include "scenario_test_support.h"

namespace aero {
namespace {

using namespace scenario_test;

const std::string kCameraHead = "aircraft:\n  - name: f4c\n    file: @AC\n";  // lines 1-3
const std::string kCameraTail = "simulation: {duration_s: 10, dt_s: 0.01}\n";

TEST(ScenarioCamera, FieldsLoadWithUnitsAndDefaults) {
  const Scenario s = load_text(kCameraHead +
                               "    controllers:\n"
                               "      - {type: pitch_attitude, gain: -0.1}\n"
                               "      - {type: roll_damper, gain: -0.2}\n"
                               "    camera:\n"
                               "      resolution: [320, 240]\n"
                               "      hfov_deg: 90\n"
                               "      position_m: [5, 0, -1]\n"
                               "      depression_deg: 10\n"
                               "      yaw_deg: 2\n"
                               "      rate_hz: 20\n"
                               "      latency_s: 0.08\n"
                               "      noise_sigma: 2\n"
                               "      blur_sigma_px: 0.7\n"
                               "      exposure: 1.2\n"
                               "      seed: 9\n"
                               "    vision: {estimator: horizon, on_loss: integrate_rates, max_hold_s: 1.5, between_frames: integrate_rates,\n"
                               "             correction_time_s: 0.8, feeds: [roll_damper]}\n"
                               "scene:\n"
                               "  sky_top_rgb: [10, 20, 30]\n"
                               "  texture_seed: 5\n"
                               "  texture_scale_ft: 1000\n"
                               "  runway: {north_m: 2000, east_m: 10, heading_deg: 90, length_ft: 10000, width_m: 60}\n"
                               "  markers:\n"
                               "    - {id: 4, north_m: 500, east_m: -20, size_m: 25, yaw_deg: 45}\n"
                               "    - {id: 5, north_ft: 3000, east_m: 0}\n"
                               "simulation:\n  duration_s: 10\n  dt_s: 0.01\n  world: {ground: {altitude_m: 120}}\n");
  const ScenarioAircraft& a = s.aircraft.at(0);
  const CameraSpec& c = a.camera;
  EXPECT_TRUE(c.present);
  EXPECT_EQ(c.width_px, 320);
  EXPECT_EQ(c.height_px, 240);
  EXPECT_FALSE(c.explicit_intrinsics);
  EXPECT_NEAR(c.hfov_rad, M_PI / 2, 1e-15);
  EXPECT_EQ(c.position_B_m, Eigen::Vector3d(5, 0, -1));
  EXPECT_NEAR(c.pitch_rad, -10 * kDeg, 1e-15);  // depression 10 deg = pitch -10 deg
  EXPECT_NEAR(c.yaw_rad, 2 * kDeg, 1e-15);
  EXPECT_DOUBLE_EQ(c.roll_rad, 0.0);
  EXPECT_DOUBLE_EQ(c.rate_hz, 20.0);
  EXPECT_DOUBLE_EQ(c.latency_s, 0.08);
  EXPECT_DOUBLE_EQ(c.noise_sigma, 2.0);
  EXPECT_DOUBLE_EQ(c.blur_sigma_px, 0.7);
  EXPECT_DOUBLE_EQ(c.exposure, 1.2);
  EXPECT_EQ(c.seed, 9u);
  const VisionSpec& v = a.vision;
  EXPECT_TRUE(v.present);
  EXPECT_EQ(v.estimator, VisionEstimator::Horizon);
  EXPECT_EQ(v.on_loss, VisionOnLoss::IntegrateRates);
  EXPECT_DOUBLE_EQ(v.max_hold_s, 1.5);
  EXPECT_EQ(v.between_frames, VisionBetweenFrames::IntegrateRates);
  EXPECT_DOUBLE_EQ(v.correction_time_s, 0.8);
  EXPECT_FALSE(v.feeds_all);
  EXPECT_EQ(v.feeds, std::vector<int>{1});
  const SceneSpec& sc = s.scene;
  EXPECT_TRUE(sc.present);
  EXPECT_EQ(sc.sky_top_rgb, (Rgb{10, 20, 30}));
  EXPECT_EQ(sc.ground_rgb, (Rgb{90, 110, 60}));  // default
  EXPECT_EQ(sc.texture_seed, 5u);
  EXPECT_NEAR(sc.texture_scale_m, 1000 * kFt, 1e-12);
  EXPECT_DOUBLE_EQ(sc.ground_altitude_m, 120.0);  // from simulation.world.ground
  EXPECT_TRUE(sc.runway.present);
  EXPECT_NEAR(sc.runway.heading_rad, M_PI / 2, 1e-15);
  EXPECT_NEAR(sc.runway.length_m, 3048.0, 1e-9);
  EXPECT_DOUBLE_EQ(sc.runway.width_m, 60.0);
  ASSERT_EQ(sc.markers.size(), 2u);
  EXPECT_EQ(sc.markers[0].id, 4);
  EXPECT_NEAR(sc.markers[0].yaw_rad, M_PI / 4, 1e-15);
  EXPECT_DOUBLE_EQ(sc.markers[0].size_m, 25.0);
  EXPECT_NEAR(sc.markers[1].north_m, 914.4, 1e-9);
  EXPECT_DOUBLE_EQ(sc.markers[1].size_m, 20.0);  // default
}

TEST(ScenarioCamera, AbsentSectionsMeanNoCameraAndDefaults) {
  const Scenario s = load_text(kCameraHead + kCameraTail);
  EXPECT_FALSE(s.aircraft[0].camera.present);
  EXPECT_FALSE(s.aircraft[0].vision.present);
  EXPECT_FALSE(s.scene.present);
  EXPECT_TRUE(s.scene.markers.empty());
  const Scenario e = load_text(kCameraHead + "    camera: {fx_px: 500, fy_px: 510, cx_px: 319, cy_px: 241}\n" + kCameraTail);
  EXPECT_TRUE(e.aircraft[0].camera.explicit_intrinsics);
  EXPECT_DOUBLE_EQ(e.aircraft[0].camera.fy_px, 510.0);
  EXPECT_EQ(e.aircraft[0].camera.width_px, 640);  // default resolution
  EXPECT_DOUBLE_EQ(e.aircraft[0].camera.rate_hz, 30.0);
  EXPECT_DOUBLE_EQ(e.aircraft[0].camera.latency_s, 0.05);
  const Scenario h = load_text(kCameraHead + "    camera: {}\n    vision: {}\n" + kCameraTail);
  EXPECT_EQ(h.aircraft[0].vision.between_frames, VisionBetweenFrames::Hold);  // documented default
  EXPECT_DOUBLE_EQ(h.aircraft[0].vision.correction_time_s, 0.5);
}

TEST(ScenarioCamera, BadFieldsNameFileLineFieldAndReason) {
  const std::string cam = "    camera:\n";
  expect_load_errors({
      {"hfov out of range", kCameraHead + cam + "      hfov_deg: 190   #<-\n" + kCameraTail, "aircraft[0].camera.hfov_deg",
       "strictly between 0 and 180"},
      {"unknown camera key", kCameraHead + cam + "      hfov_degs: 60   #<-\n" + kCameraTail, "aircraft[0].camera.hfov_degs",
       "unknown", "hfov_deg"},
      {"resolution not 2", kCameraHead + cam + "      resolution: [640]   #<-\n" + kCameraTail, "aircraft[0].camera.resolution",
       "must have 2 entries"},
      {"resolution fractional", kCameraHead + cam + "      resolution: [640, 480.5]   #<-\n" + kCameraTail,
       "aircraft[0].camera.resolution[1]", "whole number"},
      {"hfov and fx", kCameraHead + cam + "      hfov_deg: 60\n      fx_px: 500   #<-\n" + kCameraTail, "aircraft[0].camera.fx_px",
       "cannot be given together"},
      {"fx without the rest", kCameraHead + "    camera: {fx_px: 500, fy_px: 500, cx_px: 320}   #<-\n" + kCameraTail,
       "aircraft[0].camera.cy_px", "missing"},
      {"negative rate", kCameraHead + cam + "      rate_hz: -3   #<-\n" + kCameraTail, "aircraft[0].camera.rate_hz", "must be > 0"},
      {"negative latency", kCameraHead + cam + "      latency_s: -0.1   #<-\n" + kCameraTail, "aircraft[0].camera.latency_s",
       "must be >= 0"},
      {"pitch and depression", kCameraHead + cam + "      pitch_deg: 5\n      depression_deg: 5   #<-\n" + kCameraTail,
       "aircraft[0].camera.depression_deg", "cannot be given together"},
      {"vision without camera", kCameraHead + "    vision: {estimator: horizon}   #<-\n" + kCameraTail, "aircraft[0].vision",
       "needs a 'camera:'"},
      {"unknown estimator", kCameraHead + "    camera: {}\n    vision: {estimator: horizn}   #<-\n" + kCameraTail,
       "aircraft[0].vision.estimator", "unknown", "horizon"},
      {"unknown between_frames", kCameraHead + "    camera: {}\n    vision: {between_frames: integrate}   #<-\n" + kCameraTail,
       "aircraft[0].vision.between_frames", "unknown", "integrate_rates"},
      {"negative correction time", kCameraHead + "    camera: {}\n    vision: {correction_time_s: -1}   #<-\n" + kCameraTail,
       "aircraft[0].vision.correction_time_s", "must be >= 0"},
      {"landmarks without markers", kCameraHead + "    camera: {}\n    vision: {estimator: landmarks}   #<-\n" + kCameraTail,
       "aircraft[0].vision.estimator", "needs markers"},
      {"feeds a missing controller", kCameraHead + "    camera: {}\n    vision:\n      feeds: [3]   #<-\n" + kCameraTail,
       "aircraft[0].vision.feeds[0]", "does not exist"},
      {"marker id too big", kCameraHead + kCameraTail + "scene:\n  markers:\n    - {id: 50, north_m: 0, east_m: 0}   #<-\n",
       "scene.markers[0].id", "between 0 and 49"},
      {"marker id twice",
       kCameraHead + kCameraTail + "scene:\n  markers:\n    - {id: 2, north_m: 0, east_m: 0}\n    - {id: 2, north_m: 9, east_m: 0}   #<-\n",
       "scene.markers[1].id", "used twice"},
      {"colour out of range", kCameraHead + kCameraTail + "scene:\n  ground_rgb: [10, 300, 10]   #<-\n", "scene.ground_rgb[1]",
       "0..255"},
      {"runway wider than long", kCameraHead + kCameraTail + "scene:\n  runway: {length_m: 40, width_m: 45}   #<-\n",
       "scene.runway.width_m", "must not exceed"},
      // 1e15 m passed the loader and the texture's dash loop ran for hours
      {"runway longer than any", kCameraHead + kCameraTail + "scene:\n  runway: {length_m: 1e15}   #<-\n",
       "scene.runway.length_m", "longer than any runway"},
  });
}

}  // namespace
}  // namespace aero
