// Tests of tools::parse_cli (tools/cli.h), the parse-only entry the CLI fuzz
// target drives: it parses without running (no file read or written), and
// its status and action agree with run_cli on the same argv (second path).
#include "tools/cli.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

#include "cli_in_process.h"

namespace {

struct Parsed {
  tools::CliParse p;
  std::string out, err;
};

Parsed parse(std::vector<std::string> args) {
  args.insert(args.begin(), "aerobullet");
  std::vector<const char*> argv;
  for (const auto& a : args) argv.push_back(a.c_str());
  std::ostringstream out, err;
  tools::CliParse p = tools::parse_cli(static_cast<int>(argv.size()), argv.data(), out, err);
  return {std::move(p), out.str(), err.str()};
}

TEST(CliParse, ParsesASubcommandWithoutRunningIt) {
  // The scenario does not exist and --out names a file: parsing must touch neither
  // (run_cli on the same argv fails at load time, second check below).
  const std::string out_csv = (std::filesystem::temp_directory_path() / "aerobullet_cli_parse_never.csv").string();
  std::filesystem::remove(out_csv);
  const Parsed r = parse({"simulate", "/nonexistent/scenario.yaml", "--out", out_csv, "--dt", "0.01"});
  ASSERT_TRUE(static_cast<bool>(r.p.run)) << r.err;
  EXPECT_EQ(r.p.subcommand, "simulate");
  EXPECT_TRUE(r.err.empty()) << r.err;
  EXPECT_FALSE(std::filesystem::exists(out_csv));
  const CliRun run = run_cli_in_process({"simulate", "/nonexistent/scenario.yaml", "--out", out_csv});
  EXPECT_EQ(run.status, 1);  // the load error comes from running, not from parsing
  EXPECT_FALSE(std::filesystem::exists(out_csv));
}

TEST(CliParse, UsageErrorsEndWithTheSameStatusAsRunCli) {
  // Each argv is rejected by CLI11 itself (a validator, a missing required
  // option, an unknown subcommand, no subcommand): no action, a non-zero
  // status and a one-line reason, identical to what run_cli returns.
  const std::vector<std::vector<std::string>> bad = {
      {"simulate", "s.yaml", "--out", "x.csv", "--dt", "-1"},     // PositiveNumber
      {"simulate", "s.yaml", "--out", "x.csv", "--engine", "ode"},  // IsMember
      {"atmosphere"},                                               // --altitude required
      {"fly"},                                                      // no such subcommand
      {},                                                           // require_subcommand(1)
  };
  for (const auto& args : bad) {
    const Parsed r = parse(args);
    std::string joined;
    for (const auto& a : args) joined += a + " ";
    EXPECT_FALSE(static_cast<bool>(r.p.run)) << joined;
    EXPECT_NE(r.p.status, 0) << joined;
    EXPECT_NE(r.err.find("aerobullet: "), std::string::npos) << joined << r.err;
    EXPECT_EQ(run_cli_in_process(args).status, r.p.status) << joined;
  }
}

TEST(CliParse, HelpEndsWithStatusZeroAndTheUsage) {
  const Parsed r = parse({"--help"});
  EXPECT_FALSE(static_cast<bool>(r.p.run));
  EXPECT_EQ(r.p.status, 0);
  for (const char* sub : {"atmosphere", "simulate", "upset-study"}) {
    EXPECT_NE(r.out.find(sub), std::string::npos) << sub;  // every subcommand is listed
  }
}

TEST(CliParse, TheParsedActionGivesWhatRunCliPrints) {
  // Running the returned action writes exactly what run_cli writes for the same argv.
  const Parsed r = parse({"atmosphere", "--altitude", "11000", "--json"});
  ASSERT_TRUE(static_cast<bool>(r.p.run)) << r.err;
  std::ostringstream out;
  r.p.run(out);
  EXPECT_EQ(out.str(), run_cli_in_process({"atmosphere", "--altitude", "11000", "--json"}).out);
}

}  // namespace
