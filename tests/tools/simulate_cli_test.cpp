// Tests of `aerobullet simulate` and `aerobullet crosscheck` (tools/cmd_simulate.cpp,
// tools/cmd_crosscheck.cpp): the CSV's documented columns and its numbers
// against the library it wraps (second path: plugin::run_scenario with the same
// overrides; 17 significant digits round-trip, so equal to the last bit),
// determinism (the same run twice, byte for byte, on every engine), the PNG
// signature, the crosscheck JSON's documented keys and numbers (again against
// the library), and failures: non-zero status, one line on stderr, no
// half-written or temporary files left behind.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "aero/atmosphere.h"
#include "aero/scenario_loader.h"
#include "tests/test_constants.h"
#include "plugin/scenario_runner.h"
#include "cli_in_process.h"
#include "test_files.h"
#include "tools/cli.h"
#include "tools/flight_csv.h"

namespace {

namespace fs = std::filesystem;

const std::string kRecovery = kWorlds + "/f4c_step_and_recovery.yaml";

CliRun cli(std::vector<std::string> args) { return run_cli_in_process(std::move(args)); }

using test_files::joined;
using test_files::names_in;
using test_files::read;
using test_files::write;

// PNG signature (ISO/IEC 15948, 5.2): 89 50 4E 47 0D 0A 1A 0A.
bool is_png(const std::string& bytes) { return bytes.rfind(std::string("\x89PNG\r\n\x1a\n", 8), 0) == 0; }

long lines_in(const std::string& s) { return std::count(s.begin(), s.end(), '\n'); }

// A fresh directory per test, removed afterwards.
class SimulateCli : public test_files::TempDirTest {
 protected:
  SimulateCli() : TempDirTest("aerobullet-simulate-test") {}
  // A copy of a scenario in this test's directory, its aircraft file made absolute.
  std::string copy_scenario(const std::string& from, const std::string& name) const {
    std::string text = read(from);
    const std::string rel = "file: aircraft/";
    for (size_t at = text.find(rel); at != std::string::npos; at = text.find(rel, at)) {
      text.replace(at, rel.size(), "file: " + kWorlds + "/aircraft/");
      at += rel.size();
    }
    write(dir / name, text);
    return path(name);
  }
};

// The binary, for exit codes: status and stderr.
struct BinaryRun {
  int status;
  std::string err;
};

BinaryRun binary(const std::string& args, const fs::path& scratch, const std::string& env = "") {
  const fs::path err = scratch / "stderr.txt";
  const std::string cmd = env + " " + AEROBULLET_BINARY + " " + args + " >/dev/null 2>" + err.string();
  const int raw = std::system(cmd.c_str());
  BinaryRun r{WIFEXITED(raw) ? WEXITSTATUS(raw) : -1, read(err)};
  fs::remove(err);
  return r;
}

const std::vector<std::string> kDocumentedColumns = {
    "t_s",     "north_m", "east_m",    "down_m",  "u_m_s",   "v_m_s",       "w_m_s",
    "p_rad_s", "q_rad_s", "r_rad_s",   "phi_rad", "theta_rad", "psi_rad",   "V_m_s",
    "alpha_rad", "beta_rad", "alt_m", "delta_e_rad", "delta_a_rad", "delta_r_rad", "thrust_N"};

// GIVEN the shipped demo WHEN simulated 2 s on the native engine THEN the CSV
// has the documented columns and exactly the library's numbers.
TEST_F(SimulateCli, CsvHasTheDocumentedColumnsAndTheLibrarysNumbers) {
  const CliRun r = cli({"simulate", kRecovery, "--engine", "native", "--duration", "2", "--out", path("x.csv")});
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_TRUE(r.err.empty()) << r.err;
  const tools::CsvTable t = tools::parse_csv(read(dir / "x.csv"));
  for (const std::string& c : kDocumentedColumns) {
    EXPECT_NE(std::find(t.columns.begin(), t.columns.end(), c), t.columns.end()) << c;
  }
  // 2 s at dt = 0.01 s, log_every 2 (the file's): samples at 0, 0.02, ..., 2.00
  ASSERT_EQ(t.rows.size(), 101u);
  EXPECT_EQ(t.rows.back()[t.column("t_s")], 2.0);

  // Second path: the library with the same overrides.
  plugin::RunOverrides o;
  o.engine = aero::EngineKind::Native;
  o.duration_s = 2.0;
  const control::FlightLog log = plugin::run_scenario(aero::load_scenario(kRecovery), o).front();
  ASSERT_EQ(log.samples.size(), t.rows.size());
  for (size_t i = 0; i < t.rows.size(); ++i) {
    const control::FlightSample& s = log.samples[i];
    EXPECT_EQ(t.rows[i][t.column("t_s")], s.t_s);
    EXPECT_EQ(t.rows[i][t.column("u_m_s")], s.state.v_B_m_s.x());
    EXPECT_EQ(t.rows[i][t.column("q_rad_s")], s.state.w_B_rad_s.y());
    EXPECT_EQ(t.rows[i][t.column("alt_m")], s.state.altitude_m());
    EXPECT_EQ(t.rows[i][t.column("down_m")], s.state.p_N_m.z());
    EXPECT_EQ(t.rows[i][t.column("delta_e_rad")], s.deflections.delta_e_rad);
    EXPECT_EQ(t.rows[i][t.column("alpha_rad")], s.air.alpha_rad);
  }
  // The elevator pulse starts at 2 s: -1 deg commanded, the lagged and rate-limited
  // surface has just started to move in the last logged step.
  EXPECT_LT(t.rows.back()[t.column("delta_e_rad")], t.rows.front()[t.column("delta_e_rad")]);
}

// GIVEN the demo scenario with output.columns WHEN simulated THEN the CSV
// ends with those columns, in that order, holding the standard columns'
// values converted (alpha_deg = alpha_rad 180 / pi, alt_ft = alt_m / 0.3048)
// and mach = V / a(h) of the atmosphere (second path: aero::isa1976).
TEST_F(SimulateCli, OutputColumnsAppendTheDerivedQuantitiesToTheCsv) {
  std::string text = read(copy_scenario(kRecovery, "cols.yaml"));
  const std::string out = "output:\n";
  ASSERT_NE(text.find(out), std::string::npos);
  text.replace(text.find(out), out.size(), out + "  columns: [alt_ft, alpha_deg, mach]\n");
  write(dir / "cols.yaml", text);
  for (const char* engine : {"bullet", "native", "linear"}) {
    const CliRun r = cli({"simulate", path("cols.yaml"), "--engine", engine, "--duration", "1", "--out", path("c.csv")});
    ASSERT_EQ(r.status, 0) << engine << ": " << r.err;
    const tools::CsvTable t = tools::parse_csv(read(dir / "c.csv"));
    ASSERT_GE(t.columns.size(), 3u);
    EXPECT_EQ(std::vector<std::string>(t.columns.end() - 3, t.columns.end()),
              (std::vector<std::string>{"alt_ft", "alpha_deg", "mach"}))
        << engine;
    ASSERT_FALSE(t.rows.empty());
    for (const auto& row : t.rows) {
      EXPECT_NEAR(row[t.column("alpha_deg")], row[t.column("alpha_rad")] * 180 / M_PI, 1e-12) << engine;
      EXPECT_NEAR(row[t.column("alt_ft")], row[t.column("alt_m")] / 0.3048, 1e-9) << engine;
      EXPECT_NEAR(row[t.column("mach")], row[t.column("V_m_s")] / aero::isa1976(row[t.column("alt_m")]).a_m_s, 1e-12)
          << engine;
    }
  }
}

// An output into a folder that does not exist is refused before the run (it
// used to be found after the whole run, the CSV already written).
TEST_F(SimulateCli, APlotIntoAMissingFolderIsRefusedBeforeTheRunAndNothingIsWritten) {
  const CliRun r = cli({"simulate", kRecovery, "--duration", "1", "--out", path("x.csv"), "--plot",
                        path("no_such_folder/p.png")});
  EXPECT_NE(r.status, 0);
  EXPECT_NE(r.err.find("does not exist; nothing was run"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir / "x.csv"));
}

// Overrides get the checks the file's values get (the loader's): NaN, a
// step count beyond 1e8 (a cast of 3e300 steps to an integer was undefined:
// "vector::reserve"), substeps beyond 10^6 (a hang), dt longer than the run.
TEST_F(SimulateCli, OverridesOfTheStepAreCheckedAsTheFilesValuesAre) {
  const struct {
    std::vector<std::string> args;
    std::string reason;
  } cases[] = {
      {{"--dt", "nan"}, "--dt: must be a finite number"},
      {{"--dt", "0"}, "--dt: must be > 0"},
      {{"--dt", "0x10"}, "not a decimal number"},
      {{"--duration", "inf"}, "--duration: must be a finite number"},
      {{"--dt", "1e-300"}, "more than 1e8 steps"},
      {{"--duration", "1e300"}, "more than 1e8 steps"},
      {{"--substeps", "1000000000"}, "--substeps"},
      {{"--dt", "10", "--duration", "3"}, "longer than the duration"},
  };
  for (const auto& c : cases) {
    std::vector<std::string> args = {"simulate", kRecovery, "--out", path("x.csv")};
    args.insert(args.end(), c.args.begin(), c.args.end());
    const CliRun r = cli(args);
    EXPECT_NE(r.status, 0) << joined(c.args);
    EXPECT_NE(r.err.find(c.reason), std::string::npos) << joined(c.args) << ": " << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;  // one line
    EXPECT_FALSE(fs::exists(dir / "x.csv")) << joined(c.args);
  }
}

// Several bodies write RUN.<body>.csv beside --out; when --out is no regular
// file (a FIFO here, /dev/null in the audit) that would create files next to
// it (/dev/null.a): refused, nothing written.
TEST_F(SimulateCli, SeveralBodiesNeedAFilePathForOut) {
  std::string text = read(kWorlds + "/rigid_body_tumble.yaml");
  const std::string second = "  - name: tumbler\n";
  ASSERT_NE(text.find(second), std::string::npos);
  const std::string body = text.substr(text.find(second), text.find("simulation:") - text.find(second));
  std::string twin = body;
  twin.replace(0, second.size(), "  - name: twin\n");
  const std::string alt = "altitude_m: 1000\n";
  ASSERT_NE(twin.find(alt), std::string::npos);
  twin.replace(twin.find(alt), alt.size(), alt + "        north_m: 200\n");  // apart: no contact
  text.insert(text.find("simulation:"), twin);
  write(dir / "two.yaml", text);
  ASSERT_EQ(::mkfifo(path("fifo").c_str(), 0600), 0);
  const CliRun r = cli({"simulate", path("two.yaml"), "--duration", "0.1", "--out", path("fifo")});
  EXPECT_NE(r.status, 0);
  EXPECT_NE(r.err.find("is not a regular file, and 2 bodies"), std::string::npos) << r.err;
  EXPECT_EQ(names_in(dir), (std::vector<std::string>{"fifo", "two.yaml"}));
  // and with a file path both logs are written
  const CliRun ok = cli({"simulate", path("two.yaml"), "--duration", "0.1", "--out", path("run.csv")});
  ASSERT_EQ(ok.status, 0) << ok.err;
  EXPECT_TRUE(fs::exists(dir / "run.tumbler.csv"));
  EXPECT_TRUE(fs::exists(dir / "run.twin.csv"));
}

// Determinism: the same scenario twice gives byte-identical CSVs, on each engine.
TEST_F(SimulateCli, SameRunTwiceGivesByteIdenticalCsvOnEveryEngine) {
  std::vector<std::string> csv;
  for (const std::string engine : {"bullet", "native", "linear"}) {
    for (const std::string copy : {"a", "b"}) {
      const std::string out = path(engine + "_" + copy + ".csv");
      const CliRun r = cli({"simulate", kRecovery, "--engine", engine, "--duration", "2", "--out", out});
      ASSERT_EQ(r.status, 0) << engine << ": " << r.err;
    }
    const std::string a = read(dir / (engine + "_a.csv")), b = read(dir / (engine + "_b.csv"));
    EXPECT_GT(a.size(), 1000u) << engine;
    EXPECT_EQ(a, b) << engine;
    csv.push_back(a);
  }
  // ... and the engines do differ (the comparison is not of empty or identical files)
  EXPECT_NE(csv[0], csv[1]);
  EXPECT_NE(csv[1], csv[2]);
}

TEST_F(SimulateCli, PlotWritesAPng) {
  if (std::system("command -v gnuplot >/dev/null 2>&1") != 0) GTEST_SKIP() << "gnuplot is not installed";
  const CliRun r = cli({"simulate", kRecovery, "--engine", "native", "--duration", "2", "--out", path("x.csv"),
                        "--plot", path("x.png")});
  ASSERT_EQ(r.status, 0) << r.err;
  const std::string png = read(dir / "x.png");
  // the PNG signature, then the IHDR chunk
  ASSERT_GT(png.size(), 1000u);
  EXPECT_TRUE(is_png(png));
  EXPECT_EQ(png.substr(12, 4), "IHDR");
  EXPECT_EQ(names_in(dir), (std::vector<std::string>{"x.csv", "x.png"}));
}

// The documented JSON: {"reference": {...}, "runs": [{"engine", "dt_s", "max_abs_error"}]},
// and its numbers are the library's: Bullet and the native Dormand-Prince
// reference run through plugin::run_scenario at the same dt.
TEST_F(SimulateCli, CrosscheckJsonHasTheDocumentedKeysAndTheLibrarysNumbers) {
  const CliRun r = cli({"crosscheck", kRecovery, "--dt-list", "1/60,1/120", "--json"});
  ASSERT_EQ(r.status, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  ASSERT_TRUE(j.contains("reference"));
  EXPECT_EQ(j["reference"]["engine"], "native");
  EXPECT_EQ(j["reference"]["integrator"], "dormand_prince");
  ASSERT_TRUE(j["runs"].is_array());
  ASSERT_EQ(j["runs"].size(), 4u);  // bullet and linear at each dt
  for (const auto& run : j["runs"]) {
    for (const char* k : {"engine", "dt_s", "max_abs_error"}) EXPECT_TRUE(run.contains(k)) << k;
    for (const char* q : {"u_m_s", "w_m_s", "q_rad_s", "theta_rad", "alpha_rad", "down_m"}) {
      EXPECT_TRUE(run["max_abs_error"].contains(q)) << q;
      EXPECT_GE(run["max_abs_error"][q].get<double>(), 0.0) << q;
    }
  }
  EXPECT_EQ(j["runs"][0]["engine"], "bullet");
  EXPECT_EQ(j["runs"][0]["dt_s"].get<double>(), 1.0 / 60);
  EXPECT_EQ(j["runs"][2]["dt_s"].get<double>(), 1.0 / 120);

  // Second path: max |u_bullet - u_native DP| at dt = 1/60 (one substep, every step logged).
  aero::Scenario sc = aero::load_scenario(kRecovery);
  sc.output.log_every = 1;
  plugin::RunOverrides ob, on;
  ob.engine = aero::EngineKind::Bullet;
  on.engine = aero::EngineKind::Native;
  on.integrator = aero::IntegratorKind::DormandPrince;
  ob.dt_s = on.dt_s = 1.0 / 60;
  ob.substeps = on.substeps = 1;
  const control::FlightLog b = plugin::run_scenario(sc, ob).front(), n = plugin::run_scenario(sc, on).front();
  ASSERT_EQ(b.samples.size(), n.samples.size());
  double e_u = 0;
  for (size_t i = 0; i < b.samples.size(); ++i) {
    e_u = std::max(e_u, std::abs(b.samples[i].state.v_B_m_s.x() - n.samples[i].state.v_B_m_s.x()));
  }
  EXPECT_DOUBLE_EQ(j["runs"][0]["max_abs_error"]["u_m_s"].get<double>(), e_u);
  // Bullet is first order (measured max |du| 2.680e-2 m/s at 1/60, 1.339e-2 at 1/120: order 1.0005)
  const double e_u_120 = j["runs"][2]["max_abs_error"]["u_m_s"].get<double>();
  EXPECT_NEAR(std::log2(e_u / e_u_120), 1.0, 0.05);
}

// --out writes the report whole to a file: the same bytes stdout gets, for the
// JSON and for the table; nothing on stdout then. The rigid body's cross-check
// is deterministic, so the two runs agree to the byte.
TEST_F(SimulateCli, CrosscheckOutWritesTheReportStdoutWouldGet) {
  const std::string tumble = kWorlds + "/rigid_body_tumble.yaml";
  for (const bool json : {true, false}) {
    std::vector<std::string> args = {"crosscheck", tumble, "--dt-list", "1/60,1/120"};
    if (json) args.emplace_back("--json");
    const CliRun to_stdout = cli(args);
    ASSERT_EQ(to_stdout.status, 0) << to_stdout.err;
    const std::string file = path(json ? "report.json" : "report.txt");
    args.insert(args.end(), {"--out", file});
    const CliRun to_file = cli(args);
    ASSERT_EQ(to_file.status, 0) << to_file.err;
    EXPECT_EQ(to_file.out, "");
    EXPECT_EQ(read(file), to_stdout.out);
    if (json) {
      EXPECT_TRUE(nlohmann::json::parse(read(file)).contains("runs"));
    }
  }
  // The output is checked before the run: not the scenario, not the plot's file.
  const std::string scenario = copy_scenario(tumble, "s.yaml");
  const std::string before = read(scenario);
  EXPECT_NE(cli({"crosscheck", scenario, "--out", scenario}).status, 0);
  EXPECT_EQ(read(scenario), before);
  const CliRun same = cli({"crosscheck", scenario, "--out", path("a.png"), "--plot", path("a.png")});
  EXPECT_NE(same.status, 0);
  EXPECT_NE(same.err.find("two outputs name the same file"), std::string::npos) << same.err;
  EXPECT_FALSE(std::filesystem::exists(path("a.png")));
}

// Every bad input: non-zero status, one line on stderr, the scenario untouched.
TEST_F(SimulateCli, BadInputsExitNonZeroWithOneLine) {
  const std::string scenario = copy_scenario(kRecovery, "s.yaml");
  const std::string before = read(scenario);
  const std::vector<std::vector<std::string>> bad = {
      {"simulate", path("missing.yaml"), "--out", path("x.csv")},
      {"simulate", scenario, "--out", scenario},
      {"simulate", scenario, "--engine", "warp", "--out", path("x.csv")},
      {"simulate", scenario, "--duration", "-2", "--out", path("x.csv")},
      {"simulate", scenario, "--dt", "0", "--out", path("x.csv")},
      {"simulate", scenario, "--duration", "1", "--out", path("no_such_dir/x.csv")},
      {"simulate", scenario},  // --out is required
      {"crosscheck", path("missing.yaml"), "--json"},
      {"crosscheck", scenario, "--dt-list", "1/60,abc", "--json"},
      {"crosscheck", scenario, "--dt-list", "0,1/60", "--json"},
      {"crosscheck", scenario, "--dt-list", "1/0", "--json"},
      {"crosscheck", scenario, "--dt-list", "1/60,,1/120", "--json"},
      {"crosscheck", scenario, "--dt-list", "", "--json"},
      {"crosscheck", scenario, "--dt-list", "0.01,0.01", "--json"},  // an order between equal steps is 0 / 0
  };
  for (const auto& args : bad) {
    const CliRun r = cli(args);
    EXPECT_NE(r.status, 0) << joined(args);
    EXPECT_EQ(lines_in(r.err), 1) << joined(args) << ": " << r.err;
    EXPECT_TRUE(r.out.empty()) << joined(args) << ": " << r.out;
  }
  EXPECT_EQ(read(scenario), before);
  // nothing written: no CSV, no temporary file, no directory
  EXPECT_EQ(names_in(dir), (std::vector<std::string>{"s.yaml"}));
}

// The same through the installed binary: exit codes.
TEST_F(SimulateCli, TheBinaryReturnsTheStatus) {
  const std::string scenario = copy_scenario(kRecovery, "s.yaml");
  const BinaryRun ok = binary("simulate " + scenario + " --engine native --duration 0.5 --out " + path("x.csv"), dir);
  EXPECT_EQ(ok.status, 0) << ok.err;
  EXPECT_TRUE(ok.err.empty()) << ok.err;
  for (const std::string& args : {"simulate " + path("missing.yaml") + " --out " + path("y.csv"),
                                  "simulate " + scenario + " --out " + scenario,
                                  "crosscheck " + scenario + " --dt-list 1/60,x --json",
                                  "simulate " + scenario + " --engine warp --out " + path("y.csv")}) {
    const BinaryRun r = binary(args, dir);
    EXPECT_NE(r.status, 0) << args;
    EXPECT_EQ(lines_in(r.err), 1) << args << ": " << r.err;
  }
  EXPECT_EQ(names_in(dir), (std::vector<std::string>{"s.yaml", "x.csv"}));
}

// A run that stops (ground contact) exits non-zero, names the time, and still
// writes the log up to that moment, whole.
TEST_F(SimulateCli, StoppedRunWritesTheLogUpToTheStop) {
  write(dir / "dive.yaml",
        "aircraft:\n"
        "  - name: diver\n"
        "    file: " + kWorlds + "/aircraft/f4c.yaml\n"
        "    model: perturbation\n"
        "    initial: {state: {altitude_m: 150, u_m_s: 178, theta_deg: -30}}\n"
        "simulation:\n"
        "  duration_s: 10\n"
        "  dt_s: 0.01\n"
        "  engine: native\n"
        "  world: {ground: {enabled: true, altitude_m: 0}}\n");
  const CliRun r = cli({"simulate", path("dive.yaml"), "--out", path("dive.csv")});
  EXPECT_NE(r.status, 0);
  EXPECT_EQ(lines_in(r.err), 1) << r.err;
  EXPECT_NE(r.err.find("run stopped at t = 1.6"), std::string::npos) << r.err;  // 150 m at ~89 m/s down
  EXPECT_NE(r.err.find("ground contact"), std::string::npos) << r.err;
  const tools::CsvTable t = tools::parse_csv(read(dir / "dive.csv"));
  ASSERT_EQ(t.rows.size(), 160u);  // t = 0 ... 1.59 s: the state at 1.60 s is below the ground
  EXPECT_NEAR(t.rows.back()[t.column("t_s")], 1.59, 1e-12);
  EXPECT_GT(t.rows.back()[t.column("alt_m")], 0.0);
  EXPECT_EQ(names_in(dir), (std::vector<std::string>{"dive.csv", "dive.yaml"}));
}

// A run that fails before it writes (here: an infeasible trim, 30 m/s for the
// F-4C) leaves an existing output file exactly as it was.
TEST_F(SimulateCli, FailedRunKeepsThePreviousOutput) {
  write(dir / "slow.yaml",
        "aircraft:\n"
        "  - name: slow\n"
        "    file: " + kWorlds + "/aircraft/f4c.yaml\n"
        "    initial: {trim: {speed_m_s: 30}}\n"
        "simulation: {duration_s: 1, dt_s: 0.01, engine: native}\n");
  write(dir / "x.csv", "previous run\n");
  const CliRun r = cli({"simulate", path("slow.yaml"), "--out", path("x.csv")});
  EXPECT_NE(r.status, 0);
  EXPECT_EQ(lines_in(r.err), 1) << r.err;
  EXPECT_EQ(read(dir / "x.csv"), "previous run\n");
  EXPECT_EQ(names_in(dir), (std::vector<std::string>{"slow.yaml", "x.csv"}));
}

// A failing plot (its directory does not exist): non-zero, one line; the CSV is
// written whole, the PNG not, and no temporary file is left in the target
// directory or in TMPDIR (where the plotter stages its files).
// A gnuplot that fails after the run (here a stand-in first on PATH: it
// writes the start of a PNG to the output its script names, then exits 1):
// one line, the CSV whole, no PNG and no temporary left anywhere. (A missing
// plot folder is refused before the run: OverridesOfTheStep... and
// APlotIntoAMissingFolderIsRefusedBeforeTheRunAndNothingIsWritten.)
TEST_F(SimulateCli, FailedPlotLeavesNoPartialFiles) {
  fs::create_directory(dir / "tmp");
  fs::create_directory(dir / "fakebin");
  write(dir / "fakebin" / "gnuplot",
        "#!/bin/sh\nout=$(sed -n 's/^set output \"\\(.*\\)\"$/\\1/p' \"$1\")\n"
        "printf '\\211PNG' > \"$out\"\necho 'gnuplot: stand-in failure' >&2\nexit 1\n");
  fs::permissions(dir / "fakebin" / "gnuplot", fs::perms::owner_all);
  const BinaryRun r = binary("simulate " + kRecovery + " --engine native --duration 2 --out " + path("x.csv") +
                                 " --plot " + path("x.png"),
                             dir, "TMPDIR=" + path("tmp") + " PATH=" + path("fakebin") + ":$PATH");
  EXPECT_NE(r.status, 0);
  EXPECT_EQ(lines_in(r.err), 1) << r.err;
  EXPECT_EQ(tools::parse_csv(read(dir / "x.csv")).rows.size(), 101u);
  EXPECT_EQ(names_in(dir), (std::vector<std::string>{"fakebin", "tmp", "x.csv"}));
  EXPECT_TRUE(names_in(dir / "tmp").empty()) << joined(names_in(dir / "tmp"));
}

// BUG (tools/plot.cpp, run_gnuplot): when the PNG cannot be renamed into place,
// the fallback (meant for a rename across file systems, but taken for ANY
// rename error) copies it to "<dir>/.<name>.tmp" and renames that; if that
// rename fails too (here: the target is an existing directory) the staged copy
// stays behind. Measured: "<dir>/.sub.tmp", a complete 105 kB PNG, left next to
// the directory "sub"; status 1 with "filesystem error: cannot rename: Is a
// directory". Fixed: the fallback is limited to EXDEV and the staged file is
// removed on failure. Since session 14 an output that is a folder is refused
// before the run (a review: a one-hour run, then "Is a directory"), so
// nothing at all is written.
TEST_F(SimulateCli, PlotOntoADirectoryLeavesNoTemporaryFile) {
  if (std::system("command -v gnuplot >/dev/null 2>&1") != 0) GTEST_SKIP() << "gnuplot is not installed";
  fs::create_directory(dir / "sub");
  const CliRun r = cli({"simulate", kRecovery, "--engine", "native", "--duration", "1", "--out", path("x.csv"),
                        "--plot", path("sub")});
  EXPECT_NE(r.status, 0);
  EXPECT_EQ(lines_in(r.err), 1) << r.err;
  EXPECT_NE(r.err.find("it is a folder"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("nothing was run"), std::string::npos) << r.err;
  EXPECT_EQ(names_in(dir), (std::vector<std::string>{"sub"}));
  EXPECT_TRUE(names_in(dir / "sub").empty());
}

// BUG (tools/cmd_simulate.cpp): only --out is checked against the scenario
// file; --plot is not, nor --plot against --out. Measured: `--plot s.yaml`
// replaces the scenario file with a PNG, `--plot x.csv --out x.csv` replaces
// the CSV just written with a PNG, both with exit status 0 (fixed: every
// output path is checked against the inputs and against each other).
TEST_F(SimulateCli, PlotMayNotOverwriteTheScenarioOrTheCsv) {
  if (std::system("command -v gnuplot >/dev/null 2>&1") != 0) GTEST_SKIP() << "gnuplot is not installed";
  const std::string scenario = copy_scenario(kRecovery, "s.yaml");
  const std::string before = read(scenario);
  const CliRun a = cli({"simulate", scenario, "--engine", "native", "--duration", "1", "--out", path("x.csv"),
                        "--plot", scenario});
  EXPECT_NE(a.status, 0);
  EXPECT_TRUE(read(scenario) == before) << "the scenario file was replaced; it now starts with "
                                        << (is_png(read(scenario)) ? "the PNG signature" : "something else");
  const CliRun b = cli({"simulate", kRecovery, "--engine", "native", "--duration", "1", "--out", path("y.csv"),
                        "--plot", path("y.csv")});
  EXPECT_NE(b.status, 0);
  // Refused before running: no file, or (never) a PNG in place of the CSV.
  EXPECT_TRUE(!std::filesystem::exists(dir / "y.csv") || read(dir / "y.csv").rfind("t_s,", 0) == 0)
      << "the CSV was replaced; it now starts with "
      << (is_png(read(dir / "y.csv")) ? "the PNG signature" : "something else");
}

}  // namespace
