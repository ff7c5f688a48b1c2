// Benchmarks of the camera attitude estimators (control/vision/) on one 640 x 480
// BGR frame, single thread (cv::setNumThreads(1)). Target (issue 6): render +
// estimate <= 3 ms on one core; these measure the estimate part (and, for
// scale, the tests' synthetic renderer, which is not the plugin's).
// Run: build/tests/bench/aerobullet_bench --benchmark_filter=Vision
#include <benchmark/benchmark.h>

#include <cmath>
#include <opencv2/core.hpp>

#include "../vision/synthetic_view.h"
#include "aero/rotation.h"
#include "control/vision/attitude_sensor.h"
#include "control/vision/horizon_estimator.h"
#include "control/vision/landmark_estimator.h"

namespace {

const vision::Intrinsics kCam = vision::Intrinsics::from_horizontal_fov(640, 480, 60.0 * M_PI / 180.0);

struct Frame {
  vision::CameraMount mount;
  vision::test::SyntheticScene scene;
  aero::RigidBodyState state;
  cv::Mat image;
};

// A banked, pitched aircraft at 100 m, camera depressed 20 deg: the horizon and three
// 30 m markers 130..210 m ahead in view (as in attitude_sensor_test's combined case).
Frame make_frame(bool markers) {
  Frame f;
  f.mount.R_BC = vision::CameraMount::forward_looking_depressed(20.0 * M_PI / 180.0);
  const double psi = 0.4;
  f.state.p_N_m = {0.0, 0.0, -100.0};
  f.state.q_NB = aero::quaternion_from_euler({0.1, 0.02, psi});
  if (markers)
    for (int i = 0; i < 3; ++i) {
      vision::GroundMarker m;
      m.id = 5 + i;
      m.size_m = 30.0;
      m.yaw_rad = psi;
      const double ahead = 150.0 + 30.0 * i, side = (i - 1) * 40.0;
      m.center_N_m = {ahead * std::cos(psi) - side * std::sin(psi), ahead * std::sin(psi) + side * std::cos(psi), 0.0};
      f.scene.markers.push_back(m);
    }
  f.image = vision::test::render_view(kCam, vision::camera_pose(f.state, f.mount), f.scene);
  return f;
}

void BM_VisionHorizonEstimate(benchmark::State& st) {
  cv::setNumThreads(1);
  const Frame f = make_frame(false);
  for (auto _ : st) benchmark::DoNotOptimize(vision::estimate_from_horizon(f.image, kCam, f.mount));
  st.SetLabel(vision::estimate_from_horizon(f.image, kCam, f.mount).status.substr(0, 40));
}
BENCHMARK(BM_VisionHorizonEstimate)->Unit(benchmark::kMicrosecond);

void BM_VisionLandmarkEstimate(benchmark::State& st) {
  cv::setNumThreads(1);
  const Frame f = make_frame(true);
  const vision::LandmarkEstimator est(kCam, f.mount, f.scene.markers, 0.0);
  for (auto _ : st) benchmark::DoNotOptimize(est.estimate(f.image));
  st.SetLabel(est.estimate(f.image).status.substr(0, 40));
}
BENCHMARK(BM_VisionLandmarkEstimate)->Unit(benchmark::kMicrosecond);

void BM_VisionCombinedEstimate(benchmark::State& st) {
  cv::setNumThreads(1);
  const Frame f = make_frame(true);
  vision::VisionSensorSettings s;
  const vision::VisionAttitudeSensor sensor(kCam, f.mount, f.scene.markers, 0.0, s,
                                            [](double, const aero::RigidBodyState&) { return cv::Mat(); });
  for (auto _ : st) benchmark::DoNotOptimize(sensor.estimate(f.image));
  st.SetLabel(sensor.estimate(f.image).status.substr(0, 60));
}
BENCHMARK(BM_VisionCombinedEstimate)->Unit(benchmark::kMicrosecond);

void BM_VisionSyntheticRender(benchmark::State& st) {  // the tests' renderer, for scale only
  cv::setNumThreads(1);
  const Frame f = make_frame(true);
  const auto pose = vision::camera_pose(f.state, f.mount);
  for (auto _ : st) benchmark::DoNotOptimize(vision::test::render_view(kCam, pose, f.scene));
}
BENCHMARK(BM_VisionSyntheticRender)->Unit(benchmark::kMicrosecond);

}  // namespace
