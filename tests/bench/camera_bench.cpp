// The synthetic camera's cost (issue 6 target: render + estimate of one
// 640 x 480 frame <= 3 ms on one core): one frame of the F-4C's camera over
// a textured ground with a runway and four markers, OpenCV on one thread.
#include <benchmark/benchmark.h>

#include <opencv2/core.hpp>

#include "aero/rotation.h"
#include "control/vision/attitude_sensor.h"
#include "plugin/camera_renderer.h"

namespace {

constexpr double kDeg = M_PI / 180.0;

struct CameraSetup {
  vision::Intrinsics k = vision::Intrinsics::from_horizontal_fov(640, 480, 60 * kDeg);
  vision::CameraMount mount;
  plugin::CameraScene scene;
  aero::RigidBodyState s;
  CameraSetup(double noise) : effects_noise(noise) {
    cv::setNumThreads(1);
    mount.R_BC = vision::CameraMount::forward_looking_depressed(10 * kDeg);
    plugin::RunwayPaint rw;
    rw.center_NE_m = Eigen::Vector2d(3000, 0);
    scene.runways.push_back(rw);
    for (int i = 0; i < 4; ++i) {
      vision::GroundMarker m;
      m.id = i;
      m.center_N_m = Eigen::Vector3d(1000.0 + 500.0 * i, 100.0, 0.0);
      m.size_m = 30.0;
      scene.markers.push_back(m);
    }
    s.p_N_m = Eigen::Vector3d(0, 0, -500);
    s.q_NB = aero::quaternion_from_euler({15 * kDeg, 2 * kDeg, 3 * kDeg});
  }
  double effects_noise;
};

void BM_CameraRender640x480(benchmark::State& state) {
  CameraSetup st(static_cast<double>(state.range(0)));
  plugin::ImageEffects fx;
  fx.noise_sigma = st.effects_noise;
  const plugin::CameraRenderer r(st.k, st.scene, fx);
  const vision::CameraPose pose = vision::camera_pose(st.s, st.mount);
  std::uint64_t frame = 0;
  for (auto _ : state) {
    cv::Mat img = r.render(pose, {}, frame++);
    benchmark::DoNotOptimize(img.data);
  }
}
BENCHMARK(BM_CameraRender640x480)->Arg(0)->Arg(3)->Unit(benchmark::kMicrosecond);

}  // namespace

namespace {

// Render + estimate: the renderer's frame through VisionAttitudeSensor::estimate
// (control/vision/attitude_sensor.h), horizon and combined (landmarks + horizon).
void BM_CameraRenderAndEstimate640x480(benchmark::State& state) {
  CameraSetup st(0.0);
  const plugin::CameraRenderer r(st.k, st.scene);
  const vision::CameraPose pose = vision::camera_pose(st.s, st.mount);
  vision::VisionSensorSettings vs;
  vs.estimator = state.range(0) == 0 ? vision::EstimatorKind::Horizon : vision::EstimatorKind::Combined;
  const vision::VisionAttitudeSensor sensor(st.k, st.mount, st.scene.markers, 0.0, vs,
                                            [](double, const aero::RigidBodyState&) { return cv::Mat(); });
  std::uint64_t frame = 0;
  for (auto _ : state) {
    const cv::Mat img = r.render(pose, {}, frame++);
    const vision::AttitudeEstimate e = sensor.estimate(img);
    benchmark::DoNotOptimize(e.phi_rad);
  }
}
BENCHMARK(BM_CameraRenderAndEstimate640x480)->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond);

}  // namespace

#include "aero/scenario_loader.h"
#include "plugin/camera_recorder.h"
#include "plugin/camera_setup.h"
#include "plugin/camera_vision.h"
#include "plugin/scenario_runner.h"

namespace {

// The vision scenarios' camera (worlds/f4c_vision_attitude_hold.yaml; the
// bank-and-return scenario has the same camera and scene): 640 x 480, 60 deg,
// 25 deg depression, noise sigma 2, the textured ground 600 m below, the
// runway and 50 markers; the aircraft at its initial state (trimmed, 10 deg
// bank, 2 deg nose-up). Arg 0: render; arg 1: the scenario's estimator
// (combined: landmarks + horizon) on the first frame; arg 2: render + estimate
// (issue 6 target <= 3 ms). One thread. (On this frame the horizon fit is
// rejected, RANSAC takes a row of markers for the line, and roll and pitch come
// from the landmarks.)
void BM_CameraVisionScenario640x480(benchmark::State& state) {
  cv::setNumThreads(1);
  const aero::Scenario sc =
      aero::load_scenario(std::string(AEROBULLET_SOURCE_DIR) + "/worlds/f4c_vision_attitude_hold.yaml");
  const plugin::CameraRecorder camera(sc, 0);
  const plugin::PreparedRun run = plugin::prepare_run(sc);
  const aero::RigidBodyState own = run.bodies.at(0).initial;
  const aero::ScenarioAircraft& a = sc.aircraft[0];
  const vision::VisionAttitudeSensor sensor(
      plugin::camera_intrinsics(a.camera), plugin::camera_mount(a.camera), plugin::scene_markers(sc.scene),
      -sc.scene.ground_altitude_m, plugin::vision_settings(a.camera, a.vision),
      [](double, const aero::RigidBodyState&) { return cv::Mat(); });
  const int mode = static_cast<int>(state.range(0));  // 0 render, 1 estimate, 2 both
  const cv::Mat first = camera.render_alone(own, 0);
  std::uint64_t frame = 0;
  std::string status;
  for (auto _ : state) {
    const cv::Mat img = mode == 1 ? first : camera.render_alone(own, frame++);
    if (mode != 0) {
      const vision::AttitudeEstimate e = sensor.estimate(img);
      benchmark::DoNotOptimize(e.phi_rad);
      if (status.empty()) status = e.status;
    } else {
      benchmark::DoNotOptimize(img.data);
    }
  }
  state.SetLabel(status.substr(0, 60));
}
BENCHMARK(BM_CameraVisionScenario640x480)->Arg(0)->Arg(1)->Arg(2)->Unit(benchmark::kMicrosecond);

}  // namespace
