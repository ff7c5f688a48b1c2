// Tests of `aerobullet render` (tools/cmd_render.cpp) and `simulate --video`
// (tools/cmd_simulate.cpp): the PNG decodes to the camera's resolution and
// equals, pixel for pixel (PNG is lossless), the library's own render of the
// same flight (second path: plugin::prepare_run + run_prepared with an
// on_step observer + plugin::CameraRecorder::render); the AVI holds one frame
// per capture instant k / rate_hz <= T at the camera's size, read back by
// OpenCV; failures exit non-zero with one line and leave no file behind.
#include <gtest/gtest.h>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/videoio.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "aero/scenario_loader.h"
#include "tests/tools/test_files.h"
#include "cli_in_process.h"
#include "plugin/camera_recorder.h"
#include "plugin/scenario_runner.h"

namespace {

namespace fs = std::filesystem;

fs::path temp_dir() {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  const fs::path d = fs::temp_directory_path() / "aerobullet_render_cli_test" / info->name();
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

std::string scenario_text() {
  return "aircraft:\n"
         "  - name: f4c\n"
         "    file: " AEROBULLET_SOURCE_DIR "/worlds/aircraft/f4c.yaml\n"
         "    initial: {trim: {mode: level}, perturbation: {phi_deg: 10}}\n"
         "    camera: {resolution: [320, 240], hfov_deg: 60, depression_deg: 15, rate_hz: 10, noise_sigma: 3, seed: 4}\n"
         "scene:\n"
         "  markers: [{id: 1, north_m: 1500, east_m: 0, size_m: 60}]\n"
         "simulation: {duration_s: 2, dt_s: 0.01, engine: bullet}\n";
}

using test_files::read;

TEST(RenderCli, WritesThePngTheLibraryRenders) {
  const fs::path d = temp_dir();
  const fs::path yaml = d / "cam.yaml";
  std::ofstream(yaml) << scenario_text();
  const fs::path png = d / "frame.png";
  const CliRun r = run_cli_in_process({"render", yaml.string(), "--time", "0.5", "--out", png.string()});
  ASSERT_EQ(r.status, 0) << r.err;
  const std::string bytes = read(png);
  ASSERT_GE(bytes.size(), 8u);
  EXPECT_EQ(bytes.substr(0, 8), std::string("\x89PNG\r\n\x1a\n", 8));  // ISO/IEC 15948 5.2 signature
  const cv::Mat img = cv::imread(png.string(), cv::IMREAD_COLOR);
  ASSERT_EQ(img.cols, 320);
  ASSERT_EQ(img.rows, 240);

  // Second path: the same flight in the library, rendered at its last step (t = 0.5 s, frame 5).
  const aero::Scenario sc = aero::load_scenario(yaml.string());
  plugin::RunOverrides ov;
  ov.duration_s = 0.5;
  plugin::PreparedRun run = plugin::prepare_run(sc, ov);
  std::vector<aero::RigidBodyState> last;
  double t_last = -1;
  run.on_step = [&](double t, const std::vector<aero::RigidBodyState>& s) {
    last = s;
    t_last = t;
  };
  plugin::run_prepared(run);
  EXPECT_NEAR(t_last, 0.5, 1e-12);
  const cv::Mat expected = plugin::CameraRecorder(sc, 0).render(last, 5);
  EXPECT_EQ(cv::norm(img, expected, cv::NORM_INF), 0.0);
  // No temporary left behind.
  int files = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(d)) ++files;
  EXPECT_EQ(files, 2);
}

// --time shorter than the file's step: the flight ends at the first step >= T,
// t = dt = 0.01 s (README "Command line"), not an error about a duration.
TEST(RenderCli, ATimeShorterThanOneStepRendersTheFirstStep) {
  const fs::path d = temp_dir();
  const fs::path yaml = d / "cam.yaml";
  std::ofstream(yaml) << scenario_text();
  const CliRun r = run_cli_in_process({"render", yaml.string(), "--time", "0.001", "--out", (d / "f.png").string()});
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("at t = 0.01 s"), std::string::npos) << r.out;
}

TEST(RenderCli, FailsOnAScenarioWithoutACameraOrAnUnknownAircraft) {
  const fs::path d = temp_dir();
  const fs::path yaml = d / "nocam.yaml";
  std::string text = scenario_text();
  text.replace(text.find("    camera:"), text.find("scene:") - text.find("    camera:"), "");
  std::ofstream(yaml) << text;
  CliRun r = run_cli_in_process({"render", yaml.string(), "--time", "0", "--out", (d / "x.png").string()});
  EXPECT_NE(r.status, 0);
  EXPECT_NE(r.err.find("no aircraft has a camera"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(d / "x.png"));
  const fs::path yaml2 = d / "cam.yaml";
  std::ofstream(yaml2) << scenario_text();
  r = run_cli_in_process({"render", yaml2.string(), "--time", "0", "--out", (d / "x.png").string(), "--aircraft", "f5"});
  EXPECT_NE(r.status, 0);
  EXPECT_NE(r.err.find("no such aircraft"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(d / "x.png"));
}

// 2 s at 10 Hz: frames at t = 0, 0.1, ..., 2.0 -> 21 frames of 320 x 240.
TEST(RenderCli, SimulateVideoWritesEveryCameraFrame) {
  const fs::path d = temp_dir();
  const fs::path yaml = d / "cam.yaml";
  std::ofstream(yaml) << scenario_text();
  const fs::path avi = d / "run.avi";
  const CliRun r =
      run_cli_in_process({"simulate", yaml.string(), "--out", (d / "run.csv").string(), "--video", avi.string()});
  ASSERT_EQ(r.status, 0) << r.err;
  cv::VideoCapture cap(avi.string());
  ASSERT_TRUE(cap.isOpened());
  int n = 0;
  for (cv::Mat f; cap.read(f); ++n) {
    EXPECT_EQ(f.cols, 320);
    EXPECT_EQ(f.rows, 240);
  }
  EXPECT_EQ(n, 21);
  EXPECT_NEAR(cap.get(cv::CAP_PROP_FPS), 10.0, 1e-6);
  int files = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(d)) ++files;
  EXPECT_EQ(files, 3);  // cam.yaml, run.csv, run.avi: no temporary
}

// --video through a symbolic link replaces the link's target and keeps the
// link (it replaced the link by a file); into /dev/null it writes in place and
// /dev/null stays a character device (as root, the rename made it a file).
TEST(RenderCli, SimulateVideoWritesThroughALinkAndIntoADeviceInPlace) {
  const fs::path d = temp_dir();
  const fs::path yaml = d / "cam.yaml";
  std::ofstream(yaml) << scenario_text();
  fs::create_directory(d / "videos");
  const fs::path link = d / "latest.avi", target = d / "videos" / "run.avi";
  fs::create_symlink("videos/run.avi", link);  // dangling until the run: relative to the link's folder
  CliRun r = run_cli_in_process({"simulate", yaml.string(), "--out", (d / "run.csv").string(), "--video", link.string()});
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_TRUE(fs::is_symlink(fs::symlink_status(link)));
  cv::VideoCapture cap(target.string());
  ASSERT_TRUE(cap.isOpened());
  int n = 0;
  for (cv::Mat f; cap.read(f);) ++n;
  EXPECT_EQ(n, 21);  // as SimulateVideoWritesEveryCameraFrame
  int files = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(d / "videos")) ++files;
  EXPECT_EQ(files, 1);  // run.avi: no temporary beside it

  if (!fs::is_character_file("/dev/null")) GTEST_SKIP() << "no /dev/null";
  r = run_cli_in_process({"simulate", yaml.string(), "--out", (d / "run2.csv").string(), "--video", "/dev/null"});
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_TRUE(fs::is_character_file("/dev/null"));
  for (const auto& e : fs::directory_iterator(fs::temp_directory_path())) {
    EXPECT_EQ(e.path().filename().string().find(".null.tmp."), std::string::npos) << e.path();
  }
}

}  // namespace
