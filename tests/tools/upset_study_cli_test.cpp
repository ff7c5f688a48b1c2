// Tests of `aerobullet upset-study` (tools/cmd_upset_study.cpp, tools/upset_study.h):
// each case's result against a second path (the same upset written as a
// scenario file's initial.perturbation, run with plugin::run_scenario and judged
// by an independent forward scan of the log), the recovery judge on synthetic
// logs with closed-form answers, a case that cannot recover, the JSON shape and
// grid order, one-line errors for bad --grid strings, and determinism across
// --jobs.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "aero/rotation.h"
#include "tests/test_constants.h"
#include "tests/tools/test_files.h"
#include "aero/scenario_loader.h"
#include "cli_in_process.h"
#include "plugin/scenario_runner.h"
#include "tools/upset_study.h"

namespace {

namespace fs = std::filesystem;

const std::string kBase = kWorlds + "/f4c_upset_study.yaml";
const std::string kLqr = kWorlds + "/f4c_lqr_upset.yaml";

using test_files::read;

long count_lines(const std::string& s) { return std::count(s.begin(), s.end(), '\n'); }

// The tiny grid: 2 x 2 cases, 8 s on the native engine.
const std::vector<std::string> kTiny = {"upset-study", kBase, "--controllers", "lqr=" + kLqr,
                                        "--grid", "phi_deg=0:20:20,theta_deg=0:5:5",
                                        "--engine", "native", "--duration", "8", "--t-settle-max", "6", "--json"};

std::vector<std::string> with(std::vector<std::string> a, const std::vector<std::string>& more) {
  a.insert(a.end(), more.begin(), more.end());
  return a;
}

class UpsetStudyCli : public ::testing::Test {
 protected:
  void SetUp() override {
    std::string templ = (fs::temp_directory_path() / "aerobullet-upset-test-XXXXXX").string();
    ASSERT_NE(::mkdtemp(templ.data()), nullptr);
    dir = templ;
  }
  void TearDown() override {
    std::error_code ec;
    fs::remove_all(dir, ec);
  }
  fs::path dir;
};

// GIVEN the tiny grid WHEN studied THEN each case equals the same upset written
// into a scenario file (initial.perturbation in degrees, the LQR file's
// controllers block copied in) run by plugin::run_scenario, with the settling
// time found by a forward scan (the last sample outside the tolerances + 1)
// instead of the command's backward scan: equal to the last bit.
TEST_F(UpsetStudyCli, EachCaseEqualsTheSameUpsetRunDirectly) {
  const CliRun r = run_cli_in_process(kTiny);
  ASSERT_EQ(r.status, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  ASSERT_EQ(j["cases"].size(), 4u);

  const std::string base = read(kBase), lqr = read(kLqr);
  const std::string controllers = lqr.substr(lqr.find("    controllers:\n"), lqr.find("simulation:") -
                                                                                  lqr.find("    controllers:\n"));
  const double phis[] = {0, 0, 20, 20}, thetas[] = {0, 5, 0, 5};
  int recovered = 0;
  for (int k = 0; k < 4; ++k) {
    std::string text = base;
    text.replace(text.find("file: aircraft/"), 15, "file: " + kWorlds + "/aircraft/");
    const std::string trim_line = "      trim: {mode: level}\n";
    text.replace(text.find(trim_line), trim_line.size(),
                 trim_line + "      perturbation: {phi_deg: " + std::to_string(static_cast<int>(phis[k])) +
                     ", theta_deg: " + std::to_string(static_cast<int>(thetas[k])) + "}\n");
    text.replace(text.find("simulation:"), 0, controllers);
    const fs::path f = dir / ("case" + std::to_string(k) + ".yaml");
    std::ofstream(f) << text;
    const aero::Scenario sc = aero::load_scenario(f.string());
    plugin::RunOverrides o;
    o.engine = aero::EngineKind::Native;
    o.duration_s = 8.0;
    plugin::PreparedRun run = plugin::prepare_run(sc, o);
    const aero::EulerAngles e0 = aero::euler_from_quaternion(run.bodies[0].trim.state.q_NB);
    const control::FlightLog log = plugin::run_prepared(run).at(0);
    ASSERT_TRUE(log.status.ok) << log.status.reason;

    std::size_t after_last_outside = 0;
    double max_alpha = -1e300;
    for (std::size_t i = 0; i < log.samples.size(); ++i) {
      const auto& s = log.samples[i];
      const aero::EulerAngles e = aero::euler_from_quaternion(s.state.q_NB);
      const bool in = std::abs(e.phi_rad - e0.phi_rad) <= 2.0 * kDeg && std::abs(e.theta_rad - e0.theta_rad) <= 2.0 * kDeg &&
                      s.state.w_B_rad_s.lpNorm<Eigen::Infinity>() <= 0.5 * kDeg;  // trim rates are 0 in level flight
      if (!in) after_last_outside = i + 1;
      max_alpha = std::max(max_alpha, s.air.alpha_rad);
    }
    const nlohmann::json& c = j["cases"][k];
    EXPECT_DOUBLE_EQ(c["phi0_rad"].get<double>(), phis[k] * kDeg);
    EXPECT_DOUBLE_EQ(c["theta0_rad"].get<double>(), thetas[k] * kDeg);
    const nlohmann::json& res = c["results"]["lqr"];
    EXPECT_EQ(res["status"], "ok");
    EXPECT_EQ(res["max_alpha_rad"].get<double>(), max_alpha) << k;
    if (after_last_outside < log.samples.size()) {
      EXPECT_EQ(res["t_settle_s"].get<double>(), log.samples[after_last_outside].t_s) << k;
    } else {
      EXPECT_TRUE(res["t_settle_s"].is_null()) << k;
    }
    const bool expect_recovered = after_last_outside < log.samples.size() &&
                                  log.samples[after_last_outside].t_s <= 6.0 && max_alpha <= 0.35 &&
                                  res["max_abs_n_z"].get<double>() <= 7.0;
    EXPECT_EQ(res["recovered"].get<bool>(), expect_recovered) << k;
    recovered += expect_recovered;
  }
  // The trim itself (case 0) is settled from t = 0: an equilibrium.
  EXPECT_EQ(j["cases"][0]["results"]["lqr"]["t_settle_s"].get<double>(), 0.0);
  EXPECT_DOUBLE_EQ(j["summary"]["lqr"]["recovered_fraction"].get<double>(), recovered / 4.0);
}

// GIVEN a settling limit of 0.1 s WHEN upsets of 20 deg bank are studied THEN
// none recovers (at roll rates of a few deg/s, 20 deg cannot be removed in 0.1 s),
// while the unperturbed trim still does.
TEST_F(UpsetStudyCli, ACaseThatCannotSettleInTimeIsNotRecovered) {
  std::vector<std::string> a = kTiny;
  a[a.size() - 2] = "0.1";
  const CliRun r = run_cli_in_process(a);
  ASSERT_EQ(r.status, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  for (int k = 1; k < 4; ++k) {
    const nlohmann::json& res = j["cases"][k]["results"]["lqr"];
    EXPECT_FALSE(res["recovered"].get<bool>()) << k;
    EXPECT_TRUE(res["t_settle_s"].is_null() || res["t_settle_s"].get<double>() > 0.1) << k;
  }
  EXPECT_TRUE(j["cases"][0]["results"]["lqr"]["recovered"].get<bool>());
  EXPECT_DOUBLE_EQ(j["summary"]["lqr"]["recovered_fraction"].get<double>(), 0.25);
}

// GIVEN two candidates WHEN studied THEN the JSON has the documented keys, the
// cases in grid order (phi slowest), and summary counts matching the cases.
TEST_F(UpsetStudyCli, JsonHasTheDocumentedShapeInGridOrder) {
  std::vector<std::string> a = kTiny;
  a[3] = "lqr=" + kLqr + ",again=" + kLqr;
  const CliRun r = run_cli_in_process(a);
  ASSERT_EQ(r.status, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  ASSERT_TRUE(j.contains("cases") && j.contains("summary"));
  const double phis[] = {0, 0, 20, 20}, thetas[] = {0, 5, 0, 5};
  int n_rec[2] = {0, 0};
  for (int k = 0; k < 4; ++k) {
    const nlohmann::json& c = j["cases"][k];
    for (const char* key : {"phi0_rad", "theta0_rad", "psi0_rad", "p0_rad_s", "q0_rad_s", "r0_rad_s"}) {
      EXPECT_TRUE(c[key].is_number()) << key;
    }
    EXPECT_DOUBLE_EQ(c["phi0_rad"].get<double>(), phis[k] * kDeg);
    EXPECT_DOUBLE_EQ(c["theta0_rad"].get<double>(), thetas[k] * kDeg);
    EXPECT_EQ(c["p0_rad_s"].get<double>(), 0.0);
    int i = 0;
    for (const char* name : {"lqr", "again"}) {
      const nlohmann::json& res = c["results"][name];
      for (const char* key : {"recovered", "t_settle_s", "max_alpha_rad", "max_abs_n_z", "status"}) {
        EXPECT_TRUE(res.contains(key)) << name << " " << key;
      }
      n_rec[i++] += res["recovered"].get<bool>();
    }
    // The same controllers twice: the same flight.
    EXPECT_EQ(c["results"]["lqr"], c["results"]["again"]);
  }
  EXPECT_EQ(j["summary"]["lqr"]["recovered"].get<int>(), n_rec[0]);
  EXPECT_EQ(j["summary"]["again"]["cases"].get<int>(), 4);
  EXPECT_DOUBLE_EQ(j["summary"]["again"]["recovered_fraction"].get<double>(), n_rec[1] / 4.0);
}

// GIVEN malformed --grid strings WHEN run THEN status 1 and one line on stderr
// naming --grid.
TEST_F(UpsetStudyCli, BadGridStringsAreOneLineErrors) {
  for (const std::string g : {"phi_deg=0:90", "phi=0:10:5", "phi_deg=0:90:0", "phi_deg=10:0:5", "phi_deg=a:1:1",
                              "phi_deg=0:10:5,phi_deg=0:10:5", "theta_deg=0:95:5", "phi_deg", "p_deg_s=0:1e9:1e8"}) {
    const CliRun r = run_cli_in_process({"upset-study", kBase, "--grid", g, "--json"});
    EXPECT_EQ(r.status, 1) << g;
    EXPECT_EQ(count_lines(r.err), 1) << g << ": " << r.err;
    EXPECT_NE(r.err.find("--grid"), std::string::npos) << g << ": " << r.err;
    EXPECT_TRUE(r.out.empty()) << g;
  }
}

// GIVEN a --dt that the LQR's 50 Hz sample period is no whole multiple of WHEN
// studied THEN every flight fails alike: exit 1 naming the candidate and the
// reason, no table (it printed "0 / 2 recovered" and exited 0).
TEST_F(UpsetStudyCli, AConfigurationErrorInEveryFlightIsAFailureNotAStudy) {
  const CliRun r = run_cli_in_process({"upset-study", kBase, "--controllers", "lqr=" + kLqr, "--grid",
                                       "phi_deg=0:20:20,theta_deg=0:0:1", "--engine", "native", "--duration", "1",
                                       "--dt", "0.03", "--json"});
  EXPECT_EQ(r.status, 1);
  EXPECT_EQ(count_lines(r.err), 1) << r.err;
  EXPECT_NE(r.err.find("every flight of candidate 'lqr' failed the same way"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("whole multiple"), std::string::npos) << r.err;
  EXPECT_TRUE(r.out.empty()) << r.out;
}

// GIVEN the tiny grid and two candidates WHEN run with --jobs 1 and --jobs 2 THEN
// identical JSON (results are placed by case index, each flight independent).
TEST_F(UpsetStudyCli, JobsDoNotChangeTheResults) {
  std::vector<std::string> a = kTiny;
  a[3] = "lqr=" + kLqr + ",own";
  const CliRun one = run_cli_in_process(with(a, {"--jobs", "1"}));
  const CliRun two = run_cli_in_process(with(a, {"--jobs", "2"}));
  ASSERT_EQ(one.status, 0) << one.err;
  ASSERT_EQ(two.status, 0) << two.err;
  EXPECT_EQ(one.out, two.out);
}

// Synthetic logs with closed-form answers for the judge.
control::FlightLog synthetic(double q_rad_s, double V_m_s, double phi0_rad) {
  control::FlightLog log;
  for (int i = 0; i <= 500; ++i) {
    control::FlightSample s;
    s.t_s = 0.01 * i;
    // phi = phi0 exp(-t), theta = 0, body rates (0, q, 0), v_B = (V, 0, 0).
    s.state.q_NB = aero::quaternion_from_euler({phi0_rad * std::exp(-s.t_s), 0.0, 0.0});
    s.state.v_B_m_s = {V_m_s, 0.0, 0.0};
    s.state.w_B_rad_s = {0.0, q_rad_s, 0.0};
    s.air.alpha_rad = 0.1 * std::exp(-s.t_s);
    log.samples.push_back(s);
  }
  return log;
}

// GIVEN phi = 10 deg exp(-t) sampled at 0.01 s THEN t_settle is the first sample
// >= ln 5 (10 exp(-t) <= 2); max alpha the first sample's 0.1; with zero bank
// and a steady pitch rate q at speed V the load factor is n_z = 1 + q V / g
// (w x v = (0, 0, -q V), gravity along z_B).
TEST(UpsetJudge, SettlingTimeAndLoadFactorMatchClosedForms) {
  const double g = 9.80665;
  tools::RecoveryCriteria c;
  const tools::CaseResult a = tools::judge_recovery(synthetic(0.0, 100.0, 10.0 * kDeg), {}, g, c);
  EXPECT_TRUE(a.settled);
  EXPECT_NEAR(a.t_settle_s, std::ceil(std::log(5.0) / 0.01) * 0.01, 1e-12);
  EXPECT_DOUBLE_EQ(a.max_alpha_rad, 0.1);
  EXPECT_TRUE(a.recovered);

  const tools::CaseResult b = tools::judge_recovery(synthetic(0.1, 200.0, 0.0), {}, g, c);
  // q = 0.1 rad/s > 0.5 deg/s: never settled; n_z = 1 + 20 / g everywhere (the
  // bank phi0 = 0 keeps gravity on z_B).
  EXPECT_FALSE(b.settled);
  EXPECT_FALSE(b.recovered);
  EXPECT_NEAR(b.max_abs_n_z, 1.0 + 0.1 * 200.0 / g, 1e-9);

  c.n_max = 2.0;  // 1 + 20 / g = 3.04 > 2 with q inside a loose tolerance: the load factor alone rejects
  c.rate_tol_rad_s = 0.2;
  const tools::CaseResult d = tools::judge_recovery(synthetic(0.1, 200.0, 0.0), {}, g, c);
  EXPECT_TRUE(d.settled);
  EXPECT_FALSE(d.recovered);
}

}  // namespace

namespace {

// GIVEN a base whose ground lies 500 m below the trim altitude (10668 m) and a
// nose-down 30 deg upset with no controller WHEN studied THEN the run stops at
// the ground and is not recovered, its stop reason reported (no crash, status 0);
// and a base that cannot be flown (an explicit initial state) gives an
// "error: ..." status from run_upset_case instead of an exception.
TEST_F(UpsetStudyCli, StoppedOrThrowingRunsAreNotRecoveredAndReported) {
  std::string text = read(kBase);
  text.replace(text.find("file: aircraft/"), 15, "file: " + kWorlds + "/aircraft/");
  text.replace(text.find("  engine: bullet\n"), 0, "  world:\n    ground: {altitude_m: 10168}\n");
  const fs::path f = dir / "ground.yaml";
  std::ofstream(f) << text;
  const CliRun r = run_cli_in_process({"upset-study", f.string(), "--controllers", "none", "--grid",
                                       "phi_deg=0:0:1,theta_deg=-30:-30:1", "--engine", "native", "--json"});
  ASSERT_EQ(r.status, 0) << r.err;
  const nlohmann::json res = nlohmann::json::parse(r.out)["cases"][0]["results"]["none"];
  EXPECT_FALSE(res["recovered"].get<bool>());
  EXPECT_NE(res["status"].get<std::string>(), "ok");

  aero::Scenario base = aero::load_scenario(kBase);
  base.aircraft[0].initial.kind = aero::InitialKind::State;
  const tools::CaseResult x = tools::run_upset_case(base, {}, {"c", {}}, {}, {});
  EXPECT_FALSE(x.recovered);
  EXPECT_EQ(x.status.rfind("error: ", 0), 0u) << x.status;
  EXPECT_TRUE(std::isnan(x.t_settle_s));
}

// GIVEN --plot WHEN studied THEN a PNG (signature ISO/IEC 15948, 5.2) and no
// temporary file beside it.
TEST_F(UpsetStudyCli, PlotWritesAPng) {
  std::vector<std::string> a = kTiny;
  a.pop_back();  // the table, not JSON
  const CliRun r = run_cli_in_process(with(a, {"--plot", (dir / "map.png").string()}));
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(read(dir / "map.png").rfind(std::string("\x89PNG\r\n\x1a\n", 8), 0), 0u);
  std::size_t n = 0;
  for (const auto& e : fs::directory_iterator(dir)) n += e.is_regular_file();
  EXPECT_EQ(n, 1u);
  EXPECT_NE(r.out.find("recovered:"), std::string::npos);
}

}  // namespace
