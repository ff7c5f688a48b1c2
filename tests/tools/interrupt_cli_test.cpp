// Safe outputs under SIGINT / SIGTERM (tools/interrupt.h, tools/atomic_file.h,
// tools/main.cpp): the binary is started as a child (posix_spawn) on a one-hour
// scenario, signalled once it is computing (its progress line is on stderr),
// and then: exit status 128 + signal (130, 143) and one message naming the
// signal; the CSV is the log up to the stop, whole (it parses: the header, and
// every row from t = 0 at the logging interval up to the stop, none missing);
// no temporary file is left; commands that write nothing on a stop leave the
// previous file byte for byte. In-process: a stop requested before the run
// writes nothing; AtomicFile leaves the target or replaces it whole.
#include <gtest/gtest.h>
#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "cli_in_process.h"
#include "tests/test_constants.h"
#include "test_files.h"
#include "tools/atomic_file.h"
#include "tools/flight_csv.h"
#include "tools/interrupt.h"

extern char** environ;

namespace {

namespace fs = std::filesystem;

const std::string kOneHour = kWorlds + "/f4c_one_hour_sas.yaml";

using test_files::joined;
using test_files::names_in;
using test_files::read;
using test_files::write;

// The last line of a stderr that may hold "\r"-updated progress before it.
std::string last_line(const std::string& err) {
  std::string s = err;
  while (!s.empty() && s.back() == '\n') s.pop_back();
  const size_t at = s.find_last_of("\n\r");
  return at == std::string::npos ? s : s.substr(at + 1);
}

class InterruptCli : public test_files::TempDirTest {
 protected:
  InterruptCli() : TempDirTest("aerobullet-interrupt-test") {}
  void SetUp() override {
    TempDirTest::SetUp();
    fs::create_directory(dir / "out");
  }
  void TearDown() override {
    tools::clear_interrupt();
    TempDirTest::TearDown();
  }
  std::string out(const std::string& name) const { return (dir / "out" / name).string(); }

  // Starts the binary with stdout, stderr to files in dir; returns its pid.
  pid_t spawn(const std::vector<std::string>& args) {
    std::vector<std::string> a = {AEROBULLET_BINARY};
    a.insert(a.end(), args.begin(), args.end());
    std::vector<char*> argv;
    for (auto& s : a) argv.push_back(s.data());
    argv.push_back(nullptr);
    posix_spawn_file_actions_t fa;
    posix_spawn_file_actions_init(&fa);
    posix_spawn_file_actions_addopen(&fa, STDOUT_FILENO, (dir / "stdout.txt").c_str(), O_WRONLY | O_CREAT | O_TRUNC,
                                     0644);
    posix_spawn_file_actions_addopen(&fa, STDERR_FILENO, (dir / "stderr.txt").c_str(), O_WRONLY | O_CREAT | O_TRUNC,
                                     0644);
    pid_t pid = -1;
    const int rc = posix_spawn(&pid, a[0].c_str(), &fa, nullptr, argv.data(), environ);
    posix_spawn_file_actions_destroy(&fa);
    EXPECT_EQ(rc, 0) << a[0];
    return rc == 0 ? pid : -1;
  }

  // Waits (up to 60 s) until stderr holds `marker`: the child is computing.
  bool wait_for_stderr(const std::string& marker) const {
    const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(60);
    while (std::chrono::steady_clock::now() < until) {
      if (read(dir / "stderr.txt").find(marker) != std::string::npos) return true;
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    return false;
  }

  // waitpid: the exit status, or -signal if the child was killed.
  static int wait_status(pid_t pid) {
    int ws = 0;
    if (::waitpid(pid, &ws, 0) != pid) return -1000;
    return WIFEXITED(ws) ? WEXITSTATUS(ws) : -WTERMSIG(ws);
  }

  // The stopped run's CSV: the documented header and rows t = 0, 1, 2, ... s
  // (log_every 100 at dt 0.01) up to the stop, none missing, every cell finite.
  void expect_whole_partial_log(const std::string& path, double t_end_s) const {
    const std::string text = read(path);
    ASSERT_FALSE(text.empty()) << path;
    ASSERT_EQ(text.back(), '\n') << "the last row is cut";
    const tools::CsvTable t = tools::parse_csv(text);  // throws on a row of the wrong width
    EXPECT_EQ(t.columns, tools::flight_csv_columns());
    // A stop before the first step is logged leaves the header alone: still a
    // whole file (seen under load on the native engine, which is fast to start).
    EXPECT_LT(t.rows.size(), 3601u) << "the run was not stopped";
    if (t.rows.empty()) return;
    for (size_t i = 0; i < t.rows.size(); ++i) {
      EXPECT_NEAR(t.rows[i][0], static_cast<double>(i), 1e-9) << "row " << i;
      for (double v : t.rows[i]) EXPECT_TRUE(std::isfinite(v)) << "row " << i;
    }
    EXPECT_LE(t.rows.back()[0], t_end_s);
  }

};

// GIVEN a one-hour Bullet run WHEN SIGINT arrives while it computes THEN exit
// 130, one message naming SIGINT and the stop time, the log up to the stop
// written whole over the previous file, and no temporary file.
TEST_F(InterruptCli, SigintStopsARunAndWritesTheLogUpToTheStopWhole) {
  write(out("x.csv"), "previous run\n");
  const pid_t pid = spawn({"simulate", kOneHour, "--engine", "bullet", "--out", out("x.csv")});
  ASSERT_GT(pid, 0);
  ASSERT_TRUE(wait_for_stderr("simulated")) << read(dir / "stderr.txt");  // progress: the loop has begun
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  ASSERT_EQ(::kill(pid, SIGINT), 0);
  EXPECT_EQ(wait_status(pid), 130);  // 128 + SIGINT
  const std::string err = last_line(read(dir / "stderr.txt"));
  EXPECT_NE(err.find("interrupted by SIGINT"), std::string::npos) << err;
  EXPECT_NE(err.find("run stopped at t = "), std::string::npos) << err;
  EXPECT_NE(err.find("x.csv"), std::string::npos) << err;
  expect_whole_partial_log(out("x.csv"), 3600.0);
  EXPECT_EQ(names_in(dir / "out"), (std::vector<std::string>{"x.csv"})) << joined(names_in(dir / "out"));
}

// SIGTERM: the same, with 143 (128 + 15), on the native engine.
TEST_F(InterruptCli, SigtermStopsARunWith143) {
  const pid_t pid = spawn({"simulate", kOneHour, "--engine", "native", "--out", out("x.csv"), "--dt", "0.001"});
  ASSERT_GT(pid, 0);
  ASSERT_TRUE(wait_for_stderr("simulated")) << read(dir / "stderr.txt");
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  ASSERT_EQ(::kill(pid, SIGTERM), 0);
  EXPECT_EQ(wait_status(pid), 143);
  EXPECT_NE(last_line(read(dir / "stderr.txt")).find("interrupted by SIGTERM"), std::string::npos);
  // --dt 0.001 and the file's log_every 100: one row every 0.1 s
  const tools::CsvTable t = tools::parse_csv(read(out("x.csv")));
  ASSERT_GE(t.rows.size(), 1u);
  for (size_t i = 0; i < t.rows.size(); ++i) EXPECT_NEAR(t.rows[i][0], 0.1 * static_cast<double>(i), 1e-9);
  EXPECT_EQ(names_in(dir / "out"), (std::vector<std::string>{"x.csv"}));
}

// Two SIGINTs in a row: the second exits at once. Whatever moment it hits,
// the target is the previous file or a whole CSV, never a cut one, and no
// temporary file remains (the handler unlinks the one being written).
TEST_F(InterruptCli, ASecondSigintExitsAtOnceAndLeavesNoBrokenFile) {
  for (const std::string engine : {"bullet", "native", "linear"}) {
    SCOPED_TRACE(engine);
    write(out("x.csv"), "previous run\n");
    const pid_t pid = spawn({"simulate", kOneHour, "--engine", engine, "--out", out("x.csv")});
    ASSERT_GT(pid, 0);
    ASSERT_TRUE(wait_for_stderr("simulated")) << read(dir / "stderr.txt");
    ASSERT_EQ(::kill(pid, SIGINT), 0);
    ::kill(pid, SIGINT);  // may find the process gone already
    EXPECT_EQ(wait_status(pid), 130);
    const std::string text = read(out("x.csv"));
    if (text != "previous run\n") expect_whole_partial_log(out("x.csv"), 3600.0);
    EXPECT_EQ(names_in(dir / "out"), (std::vector<std::string>{"x.csv"})) << joined(names_in(dir / "out"));
  }
}

// The upset study writes nothing on a stop: the previous plot stays byte for
// byte (the study's flights run on 2 threads; each polls the flag).
TEST_F(InterruptCli, SigintDuringAnUpsetStudyKeepsThePreviousPlot) {
  write(out("map.png"), "previous plot\n");
  const pid_t pid = spawn({"upset-study", kWorlds + "/f4c_upset_study.yaml", "--engine", "native", "--jobs", "2",
                           "--grid", "phi_deg=0:90:2,theta_deg=-30:30:2", "--duration", "60", "--plot",
                           out("map.png")});
  ASSERT_GT(pid, 0);
  ASSERT_TRUE(wait_for_stderr("upset-study: 1 /")) << read(dir / "stderr.txt");
  ASSERT_EQ(::kill(pid, SIGINT), 0);
  EXPECT_EQ(wait_status(pid), 130);
  const std::string err = last_line(read(dir / "stderr.txt"));
  EXPECT_NE(err.find("interrupted by SIGINT: upset study stopped"), std::string::npos) << err;
  EXPECT_EQ(read(out("map.png")), "previous plot\n");
  EXPECT_EQ(read(dir / "stdout.txt"), "");  // no half table
  EXPECT_EQ(names_in(dir / "out"), (std::vector<std::string>{"map.png"}));
}

// render flies the scenario to --time before drawing: SIGINT during that
// flight ends it (it used to run to the end: 72 s for --time 2000), exit 130,
// and the previous image stays.
TEST_F(InterruptCli, SigintDuringARendersFlightStopsItAndKeepsThePreviousImage) {
  write(out("f.png"), "previous image\n");
  const auto start = std::chrono::steady_clock::now();
  const pid_t pid = spawn({"render", kWorlds + "/f4c_vision_attitude_hold.yaml", "--time", "2000", "--out",
                           out("f.png")});
  ASSERT_GT(pid, 0);
  std::this_thread::sleep_for(std::chrono::milliseconds(1500));
  ASSERT_EQ(::kill(pid, SIGINT), 0);
  EXPECT_EQ(wait_status(pid), 130);
  EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(30));
  EXPECT_NE(last_line(read(dir / "stderr.txt")).find("interrupted by SIGINT"), std::string::npos)
      << read(dir / "stderr.txt");
  EXPECT_EQ(read(out("f.png")), "previous image\n");
  EXPECT_EQ(names_in(dir / "out"), (std::vector<std::string>{"f.png"}));
}

// In-process: a stop requested before the run starts writes nothing and keeps
// the previous file; the status is 128 + the signal.
TEST_F(InterruptCli, AStopBeforeTheRunKeepsThePreviousFile) {
  write(out("x.csv"), "previous run\n");
  tools::request_interrupt(SIGINT);
  const CliRun r = run_cli_in_process({"simulate", kOneHour, "--engine", "linear", "--out", out("x.csv")});
  tools::clear_interrupt();
  EXPECT_EQ(r.status, 130);
  EXPECT_NE(r.err.find("interrupted by SIGINT: before the run started; nothing was written"), std::string::npos)
      << r.err;
  EXPECT_EQ(read(out("x.csv")), "previous run\n");
  EXPECT_EQ(names_in(dir / "out"), (std::vector<std::string>{"x.csv"}));
}

// AtomicFile: until commit the target is the previous content (the bytes go
// to ".NAME.tmp.PID" beside it); an uncommitted AtomicFile removes its
// temporary; a committed one replaces the target whole.
TEST_F(InterruptCli, AtomicFileReplacesWholeOrNotAtAll) {
  write(out("a.txt"), "old\n");
  {
    tools::AtomicFile f(out("a.txt"));
    f.write("new, first half ");
    EXPECT_EQ(read(out("a.txt")), "old\n");
    EXPECT_EQ(fs::path(f.temporary_path()).filename().string(), ".a.txt.tmp." + std::to_string(::getpid()));
    EXPECT_TRUE(fs::exists(f.temporary_path()));
  }  // destroyed without commit (an exception, a stop)
  EXPECT_EQ(read(out("a.txt")), "old\n");
  EXPECT_EQ(names_in(dir / "out"), (std::vector<std::string>{"a.txt"}));
  {
    tools::AtomicFile f(out("a.txt"));
    f.write("new, first half ");
    f.write("and second half\n");
    f.commit();
  }
  EXPECT_EQ(read(out("a.txt")), "new, first half and second half\n");
  EXPECT_EQ(names_in(dir / "out"), (std::vector<std::string>{"a.txt"}));
}

// The streamed CSV is the same bytes as the whole-string one (same run logged twice).
TEST_F(InterruptCli, StreamedCsvEqualsTheWholeString) {
  const CliRun r = run_cli_in_process(
      {"simulate", kWorlds + "/f4c_step_and_recovery.yaml", "--engine", "native", "--duration", "3", "--out", out("s.csv")});
  ASSERT_EQ(r.status, 0) << r.err;
  const tools::CsvTable t = tools::parse_csv(read(out("s.csv")));
  EXPECT_EQ(t.rows.size(), 151u);  // 3 s, dt 0.01, log_every 2
  control::FlightLog log;
  for (int i = 0; i < 3; ++i) {
    control::FlightSample s;
    s.t_s = 0.5 * i;
    s.state.v_B_m_s = {100.0 + i, -0.0, 1.0 / 3.0};
    log.samples.push_back(s);
  }
  tools::write_flight_csv_file(log, out("t.csv"));
  EXPECT_EQ(read(out("t.csv")), tools::flight_csv(log));
  EXPECT_EQ(tools::parse_csv(read(out("t.csv"))).rows.size(), 3u);
}

// Every command that writes a file refuses to write it over one of its inputs.
TEST_F(InterruptCli, EveryOutputRefusesToOverwriteAnInput) {
  // A scenario and aircraft in the scratch directory (the shipped ones are not put at risk).
  std::string scenario = read(kWorlds + "/f4c_step_and_recovery.yaml");
  const std::string rel = "file: aircraft/f4c.yaml";
  scenario.replace(scenario.find(rel), rel.size(), "file: " + (dir / "f4c.yaml").string());
  write(dir / "s.yaml", scenario);
  write(dir / "f4c.yaml", read(kWorlds + "/aircraft/f4c.yaml"));
  const std::string s = (dir / "s.yaml").string(), a = (dir / "f4c.yaml").string();
  const std::string s_before = read(s), a_before = read(a);
  const std::vector<std::vector<std::string>> attempts = {
      {"simulate", s, "--duration", "1", "--out", s},
      {"simulate", s, "--duration", "1", "--out", a},
      {"simulate", s, "--duration", "1", "--out", out("x.csv"), "--plot", s},
      {"simulate", s, "--duration", "1", "--out", out("x.csv"), "--plot", a},
      {"simulate", s, "--duration", "1", "--out", out("x.csv"), "--plot", out("x.csv")},
      {"simulate", s, "--duration", "1", "--out", (dir / "out" / ".." / "s.yaml").string()},
      {"crosscheck", s, "--dt-list", "1/60", "--plot", s},
      {"crosscheck", s, "--dt-list", "1/60", "--plot", a},
      {"rootlocus", a, "--loop", "theta:delta_e", "--gains=-0.2:0:0.1", "--plot", a},
      {"upset-study", s, "--grid", "phi_deg=0:0:1,theta_deg=0:0:1", "--duration", "1", "--plot", s},
      {"upset-study", s, "--grid", "phi_deg=0:0:1,theta_deg=0:0:1", "--duration", "1", "--plot", a},
  };
  for (const auto& args : attempts) {
    const CliRun r = run_cli_in_process(args);
    EXPECT_NE(r.status, 0) << joined(args);
    EXPECT_TRUE(r.err.find("refusing to overwrite the input") != std::string::npos ||
                r.err.find("two outputs name the same file") != std::string::npos)
        << joined(args) << ": " << r.err;
  }
  EXPECT_EQ(read(s), s_before);
  EXPECT_EQ(read(a), a_before);
  EXPECT_TRUE(names_in(dir / "out").empty()) << joined(names_in(dir / "out"));
}

// demo: its fixed output names in --out may not be its inputs either.
TEST_F(InterruptCli, DemoRefusesAnOutputFolderHoldingAnInputOfTheSameName) {
  // An aircraft file named like the demo's first CSV, f4c_bullet.csv, in the output folder.
  write(out("f4c_bullet.csv"), read(kWorlds + "/aircraft/f4c.yaml"));
  std::string scenario = read(kWorlds + "/f4c_step_and_recovery.yaml");
  const std::string rel = "file: aircraft/f4c.yaml";
  scenario.replace(scenario.find(rel), rel.size(), "file: " + out("f4c_bullet.csv"));
  write(dir / "s.yaml", scenario);
  const std::string before = read(out("f4c_bullet.csv"));
  const CliRun r = run_cli_in_process({"demo", "--scenario", (dir / "s.yaml").string(), "--out", (dir / "out").string()});
  EXPECT_NE(r.status, 0);
  EXPECT_NE(r.err.find("refusing to overwrite the input"), std::string::npos) << r.err;
  EXPECT_EQ(read(out("f4c_bullet.csv")), before);
  EXPECT_EQ(names_in(dir / "out"), (std::vector<std::string>{"f4c_bullet.csv"}));
}

}  // namespace
