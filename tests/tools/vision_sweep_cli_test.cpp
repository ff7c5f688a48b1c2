// `aerobullet vision-sweep` (tools/cmd_vision_sweep.cpp, tools/vision_sweep.h):
// a 2 x 2 sweep (15 and 5 Hz x 0 and 200 ms) of the LQR attitude hold fed by
// the camera (worlds/f4c_vision_attitude_hold.yaml, the first 8 s). Checked against:
//  - monotonicity computed from the runs: at each rate the error the loop sees
//    and the departure from the truth-fed twin grow with the latency (the held
//    estimate lags the truth by latency + h/2, so its error ~ rate of change x
//    delay); at 200 ms, the 5-Hz camera (delay 300 ms) is worse than 15 Hz
//    (233 ms);
//  - a second path: one case flown directly with plugin::run_scenario on the
//    scenario with the camera's timing changed, judged by an independent scan
//    of the log's phi_est_rad / vision_t_capture_s columns, gives the CSV's
//    est_phi_rms_deg; the twin with vision removed equals the _truth file's run;
//  - the file contract: CSV written whole (header + 4 rows), one-line errors
//    for bad lists and a scenario without vision, nothing written then.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <sstream>

#include "aero/rotation.h"
#include "tests/test_constants.h"
#include "aero/scenario_loader.h"
#include "cli_in_process.h"
#include "plugin/scenario_runner.h"
#include "test_files.h"
#include "tools/text_split.h"
#include "tools/vision_sweep.h"

namespace {


class VisionSweepCli : public test_files::TempDirTest {
 protected:
  VisionSweepCli() : TempDirTest("vision-sweep") {}
};

using Row = std::map<std::string, std::string>;

std::vector<Row> read_csv(const std::string& text) {
  std::istringstream in(text);
  std::string line;
  std::getline(in, line);
  const std::vector<std::string> header = tools::split(line, ',');
  std::vector<Row> rows;
  while (std::getline(in, line)) {
    const std::vector<std::string> cells = tools::split(line, ',');
    EXPECT_EQ(cells.size(), header.size()) << line;
    Row r;
    for (std::size_t i = 0; i < header.size() && i < cells.size(); ++i) r[header[i]] = cells[i];
    rows.push_back(r);
  }
  return rows;
}

double num(const Row& r, const std::string& c) { return std::stod(r.at(c)); }

TEST_F(VisionSweepCli, ErrorGrowsWithLatencyAndTheCsvMatchesADirectRun) {
  const std::string out = path("sweep.csv");
  const CliRun r = run_cli_in_process({"vision-sweep", kWorlds + "/f4c_vision_attitude_hold.yaml", "--rates", "15,5",
                                       "--latencies", "0,0.2", "--duration", "8", "--out", out});
  ASSERT_EQ(r.status, 0) << r.err;
  std::cout << r.out;
  const std::vector<Row> rows = read_csv(test_files::read(out));
  ASSERT_EQ(rows.size(), 4u);
  // Order: rates slowest, then latencies.
  EXPECT_EQ(num(rows[0], "rate_hz"), 15);
  EXPECT_EQ(num(rows[1], "latency_s"), 0.2);
  EXPECT_EQ(num(rows[2], "rate_hz"), 5);
  for (const Row& x : rows) {
    EXPECT_EQ(x.at("status"), "\"ok\"");
    EXPECT_EQ(x.at("stable"), "1");
    EXPECT_GT(num(x, "valid_fraction"), 0.95);
  }
  for (int rate = 0; rate < 2; ++rate) {
    const Row& l0 = rows[2 * rate];
    const Row& l200 = rows[2 * rate + 1];
    EXPECT_GT(num(l200, "seen_phi_rms_deg"), num(l0, "seen_phi_rms_deg")) << "rate " << l0.at("rate_hz");
    EXPECT_GT(num(l200, "twin_phi_rms_deg"), num(l0, "twin_phi_rms_deg")) << "rate " << l0.at("rate_hz");
  }
  EXPECT_GT(num(rows[3], "seen_phi_rms_deg"), num(rows[1], "seen_phi_rms_deg"));

  // Second path for the 5 Hz, 200 ms case: the estimate error from the logged columns.
  aero::Scenario sc = aero::load_scenario(kWorlds + "/f4c_vision_attitude_hold.yaml");
  sc.aircraft[0].camera.rate_hz = 5;
  sc.aircraft[0].camera.latency_s = 0.2;
  plugin::RunOverrides o;
  o.duration_s = 8;
  const control::FlightLog log = plugin::run_scenario(sc, o).front();
  int phi = -1, valid = -1, tc = -1;
  for (std::size_t i = 0; i < log.extra_columns.size(); ++i) {
    if (log.extra_columns[i] == "phi_est_rad") phi = static_cast<int>(i);
    if (log.extra_columns[i] == "vision_valid") valid = static_cast<int>(i);
    if (log.extra_columns[i] == "vision_t_capture_s") tc = static_cast<int>(i);
  }
  ASSERT_GE(phi, 0);
  double sum2 = 0;
  long n = 0;
  for (const auto& s : log.samples) {
    if (s.extra[static_cast<std::size_t>(valid)] != 1.0) continue;
    const double t = s.extra[static_cast<std::size_t>(tc)];
    std::size_t k = 0;  // forward scan for the samples around the capture time
    while (k + 2 < log.samples.size() && log.samples[k + 1].t_s <= t) ++k;
    const auto& a = log.samples[k];
    const auto& b = log.samples[k + 1];
    const double w = std::clamp((t - a.t_s) / (b.t_s - a.t_s), 0.0, 1.0);
    const double pa = aero::euler_from_quaternion(a.state.q_NB).phi_rad;
    const double pb = aero::euler_from_quaternion(b.state.q_NB).phi_rad;
    sum2 += std::pow(s.extra[static_cast<std::size_t>(phi)] - (pa + w * (pb - pa)), 2);
    ++n;
  }
  const double est_deg = std::sqrt(sum2 / n) * 180.0 / M_PI;
  EXPECT_NEAR(num(rows[3], "est_phi_rms_deg"), est_deg, 1e-6 + 1e-6 * est_deg);
}

// A latency longer than the flight: no frame arrives, so no error was
// measured: NaN in the CSV and "-" in the table (a review found 0.000 deg,
// indistinguishable from a perfect camera).
TEST_F(VisionSweepCli, NoFrameMeasuredIsNoErrorNotAZeroOne) {
  const std::string out = path("sweep.csv");
  const CliRun r = run_cli_in_process({"vision-sweep", kWorlds + "/f4c_vision_attitude_hold.yaml", "--rates", "30",
                                       "--latencies", "100", "--duration", "1", "--out", out});
  ASSERT_EQ(r.status, 0) << r.err;
  const std::vector<Row> rows = read_csv(test_files::read(out));
  ASSERT_EQ(rows.size(), 1u);
  EXPECT_EQ(num(rows[0], "valid_fraction"), 0.0);
  for (const char* c : {"est_phi_rms_deg", "est_theta_rms_deg", "est_psi_rms_deg", "seen_phi_rms_deg"}) {
    EXPECT_TRUE(std::isnan(num(rows[0], c))) << c << " = " << rows[0].at(c);
  }
  EXPECT_NE(r.out.find("| - / - / - |"), std::string::npos) << r.out;
}

TEST_F(VisionSweepCli, TheTwinIsTheTruthFile) {
  // truth_twin(vision scenario) flies bit for bit as the hand-written _truth twin.
  plugin::RunOverrides o;
  o.duration_s = 2;
  const aero::Scenario v = aero::load_scenario(kWorlds + "/f4c_vision_attitude_hold.yaml");
  const control::FlightLog a = plugin::run_scenario(tools::truth_twin(v), o).front();
  const control::FlightLog b = plugin::run_scenario(aero::load_scenario(kWorlds + "/f4c_vision_attitude_hold_truth.yaml"), o).front();
  ASSERT_EQ(a.samples.size(), b.samples.size());
  for (std::size_t k = 0; k < a.samples.size(); ++k) {
    ASSERT_EQ(a.samples[k].state.q_NB.coeffs(), b.samples[k].state.q_NB.coeffs()) << "sample " << k;
  }
}

TEST_F(VisionSweepCli, BadListsAndAScenarioWithoutVisionFailInOneLine) {
  const std::string out = path("sweep.csv");
  const std::string yaml = kWorlds + "/f4c_vision_attitude_hold.yaml";
  struct Case {
    std::vector<std::string> args;
    std::string expect;
  };
  const std::vector<Case> cases = {
      {{"--rates", "30,0"}, "--rates: each value must be > 0"},
      {{"--rates", "30,,10"}, "--rates: expected comma-separated numbers"},
      {{"--latencies", "0,-0.1"}, "--latencies: each value must be >= 0"},
      {{"--latencies", "0.1,0.1"}, "--latencies: 0.1 is given twice"},
      {{"--rates", "abc"}, "--rates: expected comma-separated numbers > 0, got 'abc'"},
  };
  for (const Case& c : cases) {
    std::vector<std::string> args = {"vision-sweep", yaml, "--out", out};
    args.insert(args.end(), c.args.begin(), c.args.end());
    const CliRun r = run_cli_in_process(args);
    EXPECT_NE(r.status, 0);
    EXPECT_NE(r.err.find(c.expect), std::string::npos) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  }
  const CliRun r = run_cli_in_process({"vision-sweep", kWorlds + "/f4c_vision_attitude_hold_truth.yaml", "--out", out});
  EXPECT_NE(r.status, 0);
  EXPECT_NE(r.err.find("no aircraft has 'vision:'"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(out));
}

}  // namespace
