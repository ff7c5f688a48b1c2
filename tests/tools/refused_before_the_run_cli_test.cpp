// Options and outputs the command line refuses before any work (found by a
// CLI review, session 14): an option of another engine, which was ignored
// without a word (the CSV byte for byte the run without it); an output that
// is a folder, empty, or in a folder where no file can be made, refused only
// after the whole run; the demo's bad --dt-list and controller-less SAS
// scenario, refused after its first CSVs and plot were written. Each: a
// non-zero status, one line on stderr naming the option or path, nothing
// written.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

#include "cli_in_process.h"
#include "test_files.h"
#include "tests/test_constants.h"

namespace refused_before_the_run_cli_test {
namespace {

namespace fs = std::filesystem;

const std::string kRecovery = kWorlds + "/f4c_step_and_recovery.yaml";  // engine bullet, substeps 4

CliRun cli(std::vector<std::string> args) { return run_cli_in_process(std::move(args)); }
long lines_in(const std::string& s) { return std::count(s.begin(), s.end(), '\n'); }

class RefusedBeforeTheRun : public test_files::TempDirTest {
 protected:
  RefusedBeforeTheRun() : TempDirTest("aerobullet-refused-test") {}
  void expect_refused(const CliRun& r, const std::string& named) const {
    EXPECT_NE(r.status, 0);
    EXPECT_EQ(lines_in(r.err), 1) << r.err;
    EXPECT_NE(r.err.find(named), std::string::npos) << r.err;
    EXPECT_TRUE(test_files::names_in(dir).empty()) << test_files::joined(test_files::names_in(dir));
  }
};

TEST_F(RefusedBeforeTheRun, AnOptionOfAnotherEngineIsRefusedNotIgnored) {
  expect_refused(cli({"simulate", kRecovery, "--integrator", "abm", "--duration", "1", "--out", path("x.csv")}),
                 "--integrator");
  expect_refused(cli({"simulate", kRecovery, "--engine", "linear", "--integrator", "dormand_prince", "--duration",
                      "1", "--out", path("x.csv")}),
                 "linear engine");
  expect_refused(cli({"simulate", kRecovery, "--engine", "native", "--substeps", "7", "--duration", "1", "--out",
                      path("x.csv")}),
                 "--substeps");
  // Each on its own engine is taken (a 1-s flight).
  EXPECT_EQ(cli({"simulate", kRecovery, "--engine", "native", "--integrator", "abm", "--duration", "1", "--out",
                 path("x.csv")})
                .status,
            0);
}

TEST_F(RefusedBeforeTheRun, AnOutputThatCannotBeWrittenIsRefusedBeforeTheRun) {
  fs::create_directory(dir / "sub");
  const CliRun folder = cli({"simulate", kRecovery, "--duration", "1", "--out", path("sub")});
  EXPECT_NE(folder.status, 0);
  EXPECT_NE(folder.err.find("it is a folder"), std::string::npos) << folder.err;
  EXPECT_NE(folder.err.find("nothing was run"), std::string::npos) << folder.err;
  fs::remove(dir / "sub");
  expect_refused(cli({"simulate", kRecovery, "--duration", "1", "--out", ""}), "empty");
  // procfs makes no regular file, whoever asks (root passes permission checks).
  expect_refused(cli({"simulate", kRecovery, "--duration", "1", "--out", "/proc/aerobullet-test.csv"}),
                 "cannot create a file in its folder '/proc'");
  expect_refused(cli({"crosscheck", kRecovery, "--dt-list", "1/60", "--out", "/proc/aerobullet-test.txt"}),
                 "nothing was run");
}

TEST_F(RefusedBeforeTheRun, TheDemoChecksEverythingBeforeItWritesAFile) {
  const std::string out = path("demo");
  const CliRun bad_dt = cli({"demo", "--out", out, "--dt-list", "1/60,0"});
  EXPECT_NE(bad_dt.status, 0);
  EXPECT_NE(bad_dt.err.find("--dt-list"), std::string::npos) << bad_dt.err;
  const CliRun no_sas = cli({"demo", "--out", out, "--sas-scenario", kWorlds + "/rigid_body_tumble.yaml"});
  EXPECT_NE(no_sas.status, 0);
  EXPECT_NE(no_sas.err.find("has no controllers"), std::string::npos) << no_sas.err;
  EXPECT_FALSE(fs::exists(out)) << test_files::joined(test_files::names_in(out));
  test_files::write(dir / "file", "x");
  const CliRun onto_file = cli({"demo", "--out", path("file")});
  EXPECT_NE(onto_file.status, 0);
  EXPECT_NE(onto_file.err.find("is a file, not a folder"), std::string::npos) << onto_file.err;
}

}  // namespace
}  // namespace refused_before_the_run_cli_test
