// Tests of the aerobullet command line (tools/cli.h): each subcommand's JSON
// against the library it wraps (second path to the same number), and that
// every failure gives a non-zero status and a one-line reason.
#include "cli_in_process.h"
#include "tests/test_constants.h"
#include "tools/cli.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "aero/atmosphere.h"

namespace {

CliRun run(std::vector<std::string> args) { return run_cli_in_process(std::move(args)); }

const std::string kNavion = AEROBULLET_SOURCE_DIR "/worlds/aircraft/navion.yaml";

TEST(Cli, AtmosphereJsonMatchesTheLibrary) {
  const CliRun r = run({"atmosphere", "--altitude", "11000", "--json"});
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  const aero::AtmosphereState s = aero::isa1976(11000);
  EXPECT_DOUBLE_EQ(j["T_K"].get<double>(), s.T_K);
  EXPECT_DOUBLE_EQ(j["rho_kg_m3"].get<double>(), s.rho_kg_m3);
  for (const char* k : {"p_Pa", "a_m_s", "mu_Pa_s"}) EXPECT_TRUE(j.contains(k)) << k;
}

TEST(Cli, TrimDefaultsToTheReferenceCondition) {
  const CliRun r = run({"trim", kF4c, "--json"});
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_TRUE(j["converged"].get<bool>());
  EXPECT_NEAR(j["alpha_rad"].get<double>(), 0.164, 1e-8);  // thesis example 5.4: alpha_s = 0.164 rad
  EXPECT_NEAR(j["controls"]["delta_e_rad"].get<double>(), 0.0, 1e-8);
  for (const char* k : {"residual", "iterations", "beta_rad", "theta_rad", "phi_rad", "thrust_N"}) {
    EXPECT_TRUE(j.contains(k)) << k;
  }
}

TEST(Cli, TurnTrimHonoursTheBankAngle) {
  const CliRun r = run({"trim", kNavion, "--mode", "turn", "--bank-deg", "30", "--json"});
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NEAR(nlohmann::json::parse(r.out)["phi_rad"].get<double>(), M_PI / 6, 1e-9);
}

TEST(Cli, LinearizeGivesNamedSubsystems) {
  const CliRun r = run({"linearize", kF4c, "--json"});
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["longitudinal"]["states"], (std::vector<std::string>{"u", "w", "q", "theta"}));
  EXPECT_EQ(j["lateral"]["states"], (std::vector<std::string>{"v", "p", "r", "phi", "psi"}));
  EXPECT_EQ(j["full"]["A"].size(), 12u);
  EXPECT_EQ(j["classical"]["longitudinal"]["B"][0].size(), 2u);
}

TEST(Cli, ModesLabelsTheF4cModes) {
  const CliRun r = run({"modes", kF4c, "--json"});
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  std::vector<std::string> names;
  for (const auto& m : j["modes"]) names.push_back(m["name"]);
  for (const char* expected : {"short_period", "phugoid", "dutch_roll", "roll_subsidence", "spiral"}) {
    EXPECT_NE(std::find(names.begin(), names.end(), expected), names.end()) << expected;
  }
  EXPECT_TRUE(j["controllable"]["longitudinal"]["controllable"].get<bool>());
  EXPECT_TRUE(j["routh_hurwitz"].contains("lateral"));
}

// In a turn the split does not hold (aero::lon_lat_coupling): modes analyses
// the coupled model, and says so. Expected phugoid: a review's own Navion
// right-hand side (textbook equations, independent code) at 45 deg of bank,
// -0.0132 +- 0.297i (the split gave -0.0240 +- 0.197i).
TEST(Cli, ModesInATurnAnalyseTheCoupledModel) {
  const CliRun r = run({"modes", kNavion, "--mode", "turn", "--bank-deg", "45", "--json"});
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_FALSE(j["separated"].get<bool>());
  EXPECT_GT(j["lon_lat_coupling"].get<double>(), 0.05);
  EXPECT_FALSE(j.contains("longitudinal"));
  EXPECT_EQ(j["coupled"]["characteristic_polynomial"].size(), 10u);  // degree 9: the nine states
  bool phugoid = false;
  for (const auto& m : j["modes"]) {
    if (m["name"] != "phugoid") continue;
    phugoid = true;
    EXPECT_NEAR(m["eigenvalue"][0].get<double>(), -0.0132, 0.0005) << m;
    EXPECT_NEAR(std::abs(m["eigenvalue"][1].get<double>()), 0.297, 0.001) << m;
  }
  EXPECT_TRUE(phugoid) << r.out;
  const CliRun level = run({"modes", kNavion, "--json"});
  EXPECT_TRUE(nlohmann::json::parse(level.out)["separated"].get<bool>());
}

// Every failure: non-zero status, a one-line reason on stderr, nothing on stdout.
TEST(Cli, FailuresGiveAStatusAndOneLine) {
  const std::vector<std::vector<std::string>> bad = {
      {"atmosphere", "--altitude", "90000"},
      {"atmosphere"},
      {"trim", "/nonexistent/aircraft.yaml"},
      {"trim", kNavion, "--speed", "5"},
      {"trim", kNavion, "--speed", "-3"},
      {"trim", kNavion, "--mode", "turn"},
      {"trim", kNavion, "--bank-deg", "20"},
      {"trim", kNavion, "--mode", "hover"},
      {"modes", kNavion, "--form", "magic"},
      {"modes", kNavion, "--form", "classical", "--speed", "60"},  // the classical form ignores trim options
      {"atmosphere", "--altitude", ""},                              // an empty value is no number
      {"trim", kNavion, "--gravity", "nan"},
      {"trim", kF4c, "--speed", "20"},  // the only equilibrium has theta 177.6 deg
      {"linearize", kF4c, "--model", "coefficient"},
      {"frobnicate"},
  };
  for (const auto& args : bad) {
    const CliRun r = run(args);
    std::string joined;
    for (const auto& a : args) joined += a + " ";
    EXPECT_NE(r.status, 0) << joined;
    EXPECT_FALSE(r.err.empty()) << joined;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << joined << ": " << r.err;
  }
}

TEST(Cli, TheInstalledBinaryReturnsTheStatus) {
  const std::string cmd = std::string(AEROBULLET_BINARY) + " atmosphere --altitude -6000 2>/dev/null";
  EXPECT_NE(std::system(cmd.c_str()), 0);
  EXPECT_EQ(std::system((std::string(AEROBULLET_BINARY) + " atmosphere --altitude 0 >/dev/null").c_str()), 0);
}

}  // namespace
