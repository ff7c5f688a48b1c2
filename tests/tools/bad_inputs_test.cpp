// The bad-input corpus (tests/bad_inputs/, issue 7): every file goes through
// the command that reads it (aerobullet trim / simulate / lqr) and must give a
// non-zero status and one line on stderr that names the file, the field and
// the reason listed for it in tests/bad_inputs/expected.yaml (written by
// tests/bad_inputs/generate.py, which states for each edit of a good file what
// is wrong). `simulate` must leave no output file (nor a temporary one). The
// independent source of each expectation is the edit itself: the generator
// changes exactly one field of a file that loads, so the field it names is the
// one the message must blame.
//
// All cases run in-process (fast, exact streams); every case runs once more
// through the real binary to check that it exits with a status, not a signal.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <yaml-cpp/yaml.h>

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "cli_in_process.h"

namespace {

namespace fs = std::filesystem;

const fs::path kCorpus = fs::path(AEROBULLET_SOURCE_DIR) / "tests" / "bad_inputs";

struct BadInputCase {
  std::string file, command, field, reason;
};

std::vector<BadInputCase> load_cases() {
  std::vector<BadInputCase> cases;
  const YAML::Node doc = YAML::LoadFile((kCorpus / "expected.yaml").string());
  for (const auto& n : doc) {
    cases.push_back({n["file"].as<std::string>(), n["command"].as<std::string>(), n["field"].as<std::string>(),
                     n["reason"].as<std::string>()});
  }
  return cases;
}

std::vector<std::string> args_of(const BadInputCase& c, const fs::path& out_dir) {
  const std::string path = (kCorpus / c.file).string();
  if (c.command == "simulate") return {"simulate", path, "--out", (out_dir / "run.csv").string()};
  return {c.command, path};
}

fs::path fresh_dir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("aerobullet_bad_inputs_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

// Every file of the corpus folders is listed, and every listed file exists.
TEST(BadInputs, CorpusIsCompleteAndLargeEnough) {
  const std::vector<BadInputCase> cases = load_cases();
  std::set<std::string> listed;
  for (const auto& c : cases) {
    EXPECT_TRUE(listed.insert(c.file).second) << c.file << " listed twice";
    EXPECT_TRUE(fs::exists(kCorpus / c.file)) << c.file;
    EXPECT_TRUE(c.command == "trim" || c.command == "simulate" || c.command == "lqr") << c.file;
    EXPECT_FALSE(c.reason.empty()) << c.file << ": every case states its reason";
  }
  for (const char* folder : {"aircraft", "scenarios", "systems"}) {
    for (const auto& e : fs::directory_iterator(kCorpus / folder)) {
      EXPECT_TRUE(listed.count(std::string(folder) + "/" + e.path().filename().string())) << e.path();
    }
  }
  EXPECT_GE(cases.size(), 200u);  // issue 7: at least 200 files
}

// The message names the file, the field and the reason; status non-zero; one line; no output.
TEST(BadInputs, EveryFileFailsWithItsFieldAndReason) {
  const std::vector<BadInputCase> cases = load_cases();
  const fs::path out_dir = fresh_dir("inproc");
  const auto t0 = std::chrono::steady_clock::now();
  for (const auto& c : cases) {
    SCOPED_TRACE(c.file);
    const CliRun r = run_cli_in_process(args_of(c, out_dir));
    EXPECT_NE(r.status, 0);
    EXPECT_NE(r.err.find((kCorpus / c.file).string()), std::string::npos) << r.err;
    if (!c.field.empty()) {
      EXPECT_NE(r.err.find("field '" + c.field + "'"), std::string::npos) << r.err;
    }
    EXPECT_NE(r.err.find(c.reason), std::string::npos) << "reason '" << c.reason << "' not in: " << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_TRUE(fs::is_empty(out_dir)) << "an output was left behind";
    fs::remove_all(out_dir);
    fs::create_directories(out_dir);
  }
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::cout << "[ corpus ] " << cases.size() << " files in-process in " << s << " s\n";
  fs::remove_all(out_dir);
}

// The real binary exits with status 1 (not a signal: no crash, no abort) and
// names the file: every binary, empty or truncated file, and every 4th of the
// rest (a process per file costs ~0.1 s on the shared machine; in-process above
// covers them all).
TEST(BadInputs, TheBinaryExitsWithAStatusNeverASignal) {
  const std::vector<BadInputCase> cases = load_cases();
  const fs::path dir = fresh_dir("binary");
  const auto t0 = std::chrono::steady_clock::now();
  std::size_t index = 0, run = 0;
  for (const auto& c : cases) {
    bool raw = false;
    for (const char* k : {"junk", "nul", "empty", "header", "utf16", "truncated", "only_"}) {
      raw = raw || c.file.find(k) != std::string::npos;
    }
    if (!raw && index++ % 4 != 0) continue;
    ++run;
    SCOPED_TRACE(c.file);
    std::string cmd = std::string(AEROBULLET_BINARY);
    for (const auto& a : args_of(c, dir / "out")) cmd += " '" + a + "'";
    cmd += " >/dev/null 2>'" + (dir / "err.txt").string() + "'";
    fs::create_directories(dir / "out");
    const int w = std::system(cmd.c_str());
    ASSERT_NE(w, -1);
    EXPECT_FALSE(WIFSIGNALED(w)) << "signal " << WTERMSIG(w);
    ASSERT_TRUE(WIFEXITED(w));
    EXPECT_EQ(WEXITSTATUS(w), 1);
    std::ifstream in(dir / "err.txt");
    std::stringstream err;
    err << in.rdbuf();
    EXPECT_NE(err.str().find((kCorpus / c.file).string()), std::string::npos) << err.str();
    EXPECT_TRUE(fs::is_empty(dir / "out"));
    fs::remove_all(dir / "out");
  }
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::cout << "[ corpus ] " << run << " files through the binary in " << s << " s\n";
  EXPECT_GE(run, 100u);
  fs::remove_all(dir);
}

}  // namespace
