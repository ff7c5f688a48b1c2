// Determinism (issue 7) through the installed binary (AEROBULLET_BINARY): the
// same scenario run twice gives byte-identical CSVs on every engine, with
// Dryden turbulence from a seed too; the seed is what changes the gusts (a
// second seed gives a different file, so the comparison is not of constants);
// a run inside a process that already ran others equals a fresh process (no
// hidden global state: turbulence generator, Bullet statics, caches); the
// logging interval only thins the rows (log_every 1 and 2 agree on the common
// rows, byte for byte: logging does not perturb the run); and the upset study
// gives the same bytes with --jobs 1 and 2 on Bullet (one btDiscreteDynamicsWorld
// per flight, flights on two threads). What does break it is documented in the
// README ("Long runs, determinism and safe outputs"): a different --dt or
// --substeps, or another compiler / libm / -march (floating point).
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "cli_in_process.h"
#include "tests/test_constants.h"
#include "test_files.h"
#include "tools/flight_csv.h"

namespace {

namespace fs = std::filesystem;


using test_files::read;
using test_files::write;

std::vector<std::string> lines_of(const std::string& s) {
  std::vector<std::string> v;
  std::istringstream in(s);
  for (std::string l; std::getline(in, l);) v.push_back(l);
  return v;
}

class Determinism : public test_files::TempDirTest {
 protected:
  Determinism() : TempDirTest("aerobullet-determinism-test") {}

  // The demo's pulse with a steady wind and Dryden turbulence of the given seed, 20 s.
  std::string turbulent_scenario(const std::string& name, int seed, int log_every = 2, bool turbulence = true) const {
    write(dir / name,
          "name: turbulent\n"
          "aircraft:\n"
          "  - name: f4c\n"
          "    file: " + kWorlds + "/aircraft/f4c.yaml\n"
          "    initial: {trim: {mode: level, speed_m_s: 178, altitude_m: 10668, heading_deg: 0}}\n"
          "    inputs:\n"
          "      - {channel: delta_e, type: step, amplitude_deg: -1, t_start_s: 2}\n"
          "      - {channel: delta_e, type: step, amplitude_deg: 1, t_start_s: 4}\n"
          "    actuators: {lag_s: 0.05}\n"
          "    controllers:\n"
          "      - {type: pitch_attitude, gain: -0.1}\n"
          + (turbulence ? "wind:\n"
                          "  steady_N_m_s: [0, 5, 0]\n"
                          "  turbulence: {model: dryden, intensity: moderate, seed: " + std::to_string(seed) + "}\n"
                        : std::string()) +
          "simulation: {duration_s: 20, dt_s: 0.01, substeps: 2, engine: bullet}\n"
          "output: {log_every: " + std::to_string(log_every) + "}\n");
    return path(name);
  }

  // `aerobullet ARGS` in a fresh process; its exit status.
  int binary(const std::string& args) const {
    const std::string cmd = std::string(AEROBULLET_BINARY) + " " + args + " >" + path("stdout.txt") + " 2>" +
                            path("stderr.txt");
    const int raw = std::system(cmd.c_str());
    return WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
  }

};

// GIVEN turbulence from seed 42 WHEN each engine flies it twice (two processes)
// THEN byte-identical CSVs; seed 43 changes the file; the gust columns are not zero.
TEST_F(Determinism, SameSeedTwiceIsByteIdenticalOnEveryEngine) {
  const std::string s42 = turbulent_scenario("s42.yaml", 42), s43 = turbulent_scenario("s43.yaml", 43);
  for (const std::string engine : {"bullet", "native", "linear"}) {
    SCOPED_TRACE(engine);
    for (const std::string run : {"a", "b"}) {
      ASSERT_EQ(binary("simulate " + s42 + " --engine " + engine + " --out " + path(engine + run + ".csv")), 0)
          << read(dir / "stderr.txt");
    }
    ASSERT_EQ(binary("simulate " + s43 + " --engine " + engine + " --out " + path(engine + "43.csv")), 0);
    const std::string a = read(dir / (engine + "a.csv")), b = read(dir / (engine + "b.csv"));
    const std::string c = read(dir / (engine + "43.csv"));
    ASSERT_GT(a.size(), 10000u);
    EXPECT_TRUE(a == b) << "two runs of seed 42 differ";
    EXPECT_FALSE(a == c) << "seeds 42 and 43 gave the same file: the turbulence is not used";
    // The gusts are there (moderate Dryden: sigma of metres per second at 10 km).
    const tools::CsvTable t = tools::parse_csv(a);
    double max_gust = 0.0;
    for (const auto& row : t.rows) max_gust = std::max(max_gust, std::abs(row[t.column("gust_w_m_s")]));
    EXPECT_GT(max_gust, 0.1);
  }
}

// GIVEN a process that has already flown other scenarios (turbulence, Bullet,
// another seed) WHEN it flies seed 42 in-process THEN the same bytes as a fresh
// process: no state survives between runs.
TEST_F(Determinism, InProcessAfterOtherRunsEqualsAFreshProcess) {
  const std::string s42 = turbulent_scenario("s42.yaml", 42), s7 = turbulent_scenario("s7.yaml", 7);
  for (const std::string engine : {"bullet", "native", "linear"}) {
    SCOPED_TRACE(engine);
    ASSERT_EQ(run_cli_in_process({"simulate", s7, "--engine", engine, "--out", path("warmup.csv")}).status, 0);
    const CliRun r = run_cli_in_process({"simulate", s42, "--engine", engine, "--out", path("in.csv")});
    ASSERT_EQ(r.status, 0) << r.err;
    ASSERT_EQ(binary("simulate " + s42 + " --engine " + engine + " --out " + path("fresh.csv")), 0);
    EXPECT_TRUE(read(dir / "in.csv") == read(dir / "fresh.csv"));
  }
}

// GIVEN log_every 1 and log_every 2 WHEN flown on each engine THEN every
// second row of the first is, byte for byte, the rows of the second.
TEST_F(Determinism, TheLoggingIntervalOnlyThinsTheRows) {
  const std::string every1 = turbulent_scenario("e1.yaml", 42, 1), every2 = turbulent_scenario("e2.yaml", 42, 2);
  for (const std::string engine : {"bullet", "native", "linear"}) {
    SCOPED_TRACE(engine);
    ASSERT_EQ(binary("simulate " + every1 + " --engine " + engine + " --out " + path("e1.csv")), 0);
    ASSERT_EQ(binary("simulate " + every2 + " --engine " + engine + " --out " + path("e2.csv")), 0);
    const std::vector<std::string> l1 = lines_of(read(dir / "e1.csv")), l2 = lines_of(read(dir / "e2.csv"));
    ASSERT_EQ(l1.size(), 2002u);  // header + 2001 rows (20 s at 0.01 s)
    ASSERT_EQ(l2.size(), 1002u);
    EXPECT_EQ(l1[0], l2[0]);
    int differing = 0;
    for (size_t i = 1; i < l2.size(); ++i) differing += l1[2 * i - 1] == l2[i] ? 0 : 1;
    EXPECT_EQ(differing, 0);
  }
}

// GIVEN an upset study on Bullet WHEN run with --jobs 1 and --jobs 2 THEN the
// same JSON bytes (each flight has its own world; results are placed by index).
TEST_F(Determinism, UpsetStudyOnBulletIsTheSameWithOneAndTwoJobs) {
  const std::string args = "upset-study " + kWorlds + "/f4c_upset_study.yaml --controllers lqr=" + kWorlds +
                           "/f4c_lqr_upset.yaml,scenario --grid phi_deg=0:30:15,theta_deg=0:10:10 --engine bullet "
                           "--duration 8 --t-settle-max 6 --json";
  ASSERT_EQ(binary(args + " --jobs 1"), 0) << read(dir / "stderr.txt");
  const std::string one = read(dir / "stdout.txt");
  ASSERT_EQ(binary(args + " --jobs 2"), 0) << read(dir / "stderr.txt");
  const std::string two = read(dir / "stdout.txt");
  ASSERT_GT(one.size(), 500u);
  EXPECT_TRUE(one == two);
}

// What breaks it (documented, checked so the README stays true). Without
// turbulence: the same step spelled through --dt/--substeps gives the file's
// run again; 4 substeps instead of 2 change the bits, but only by Bullet's
// first-order error (measured 6.6e-3 m/s in u). With turbulence too: the
// gust is drawn on the scenario's step grid whatever the substeps
// (plugin/scenario_runner.cpp), so 2 and 4 substeps fly the same gust samples,
// which differ only through the V and h the Dryden filters see at the sample
// instants (first order again); before the gusts were drawn per step this was
// another realization (0.57 m/s in u, 5.4 m/s in gust_w). And Bullet and the
// native engine at the same dt see the same gusts.
TEST_F(Determinism, ADifferentStepChangesTheBitsTheSameStepDoesNot) {
  const std::string calm = turbulent_scenario("calm.yaml", 0, 2, false);
  ASSERT_EQ(binary("simulate " + calm + " --engine bullet --out " + path("file.csv")), 0) << read(dir / "stderr.txt");
  ASSERT_EQ(binary("simulate " + calm + " --engine bullet --dt 0.01 --substeps 2 --out " + path("same.csv")), 0);
  ASSERT_EQ(binary("simulate " + calm + " --engine bullet --substeps 4 --out " + path("sub4.csv")), 0);
  EXPECT_TRUE(read(dir / "file.csv") == read(dir / "same.csv"));
  EXPECT_FALSE(read(dir / "file.csv") == read(dir / "sub4.csv"));
  const auto max_diff = [](const tools::CsvTable& a, const tools::CsvTable& b, const std::string& column) {
    EXPECT_EQ(a.rows.size(), b.rows.size());
    double d = 0.0;
    for (size_t i = 0; i < std::min(a.rows.size(), b.rows.size()); ++i) {
      d = std::max(d, std::abs(a.rows[i][a.column(column)] - b.rows[i][b.column(column)]));
    }
    return d;
  };
  const double du = max_diff(tools::parse_csv(read(dir / "file.csv")), tools::parse_csv(read(dir / "sub4.csv")), "u_m_s");
  EXPECT_GT(du, 0.0);
  EXPECT_LT(du, 0.05);  // m/s: first order, 2.5 ms against 5 ms

  const std::string gusty = turbulent_scenario("gusty.yaml", 42);
  ASSERT_EQ(binary("simulate " + gusty + " --engine bullet --out " + path("g2.csv")), 0);
  ASSERT_EQ(binary("simulate " + gusty + " --engine bullet --substeps 4 --out " + path("g4.csv")), 0);
  ASSERT_EQ(binary("simulate " + gusty + " --engine native --out " + path("gn.csv")), 0);
  const tools::CsvTable g2 = tools::parse_csv(read(dir / "g2.csv")), g4 = tools::parse_csv(read(dir / "g4.csv"));
  const tools::CsvTable gn = tools::parse_csv(read(dir / "gn.csv"));
  EXPECT_LT(max_diff(g2, g4, "gust_w_m_s"), 0.05);  // the same realization: first-order change only
  EXPECT_LT(max_diff(g2, g4, "u_m_s"), 0.05);
  EXPECT_LT(max_diff(g2, gn, "gust_w_m_s"), 0.05);  // Bullet and native: the same gust samples
}

}  // namespace
