// `aerobullet modes --feedback ... --class --phase` (tools/cmd_modes.cpp): the
// closed-loop modes equal the eigenvalues of control::close_loops on the
// linearized aircraft (second method), every labelled mode carries its
// MIL-F-8785C level, and bad loops are one-line errors.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <complex>
#include <nlohmann/json.hpp>

#include "aero/aircraft_loader.h"
#include "tests/test_constants.h"
#include "aero/linearize.h"
#include "aero/perturbation_model.h"
#include "aero/trim.h"
#include "control/feedback.h"
#include "control/state_space.h"
#include "tests/tools/cli_in_process.h"

namespace {


std::complex<double> mode_eigenvalue(const nlohmann::json& j, const std::string& name) {
  for (const auto& m : j["modes"]) {
    if (m["name"] == name) return {m["eigenvalue"][0].get<double>(), m["eigenvalue"][1].get<double>()};
  }
  ADD_FAILURE() << "no mode " << name;
  return {};
}

// The thesis's loop (5.3) with our elevator sign, K = -0.1: the phugoid damping goes
// from 0.092 to 0.490 (the thesis reports 0.493 for its K_theta = 0.1) and the short
// period from 0.258 to 0.215; the CLI's eigenvalues equal those of close_loop.
TEST(ModesFeedbackCli, ClosedLoopModesEqualTheClosedLoopModel) {
  const CliRun r = run_cli_in_process({"modes", kF4c, "--feedback", "theta:delta_e:-0.1", "--json"});
  ASSERT_EQ(r.status, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["feedback"][0]["gain"], -0.1);

  const aero::Aircraft ac = aero::load_aircraft(kF4c);
  const aero::PerturbationModel model(ac, 9.80665);
  aero::SixDofParams p;
  p.mass = ac.mass;
  const aero::TrimResult t = aero::trim(ac, model, p, aero::reference_trim_request(ac));
  const aero::LinearModel lon = aero::longitudinal(aero::linearize(model, aero::RigidBodyConstants(p), t.point));
  const control::StateSpace cl = control::close_loop(control::make_state_space(lon.A, lon.B, lon.states, lon.inputs),
                                                     {"theta", "delta_e", -0.1});
  const Eigen::VectorXcd ev = cl.A.eigenvalues();
  for (const char* name : {"short_period", "phugoid"}) {
    const std::complex<double> l = mode_eigenvalue(j, name);
    double nearest = 1e9;
    for (Eigen::Index i = 0; i < ev.size(); ++i) nearest = std::min(nearest, std::abs(ev(i) - l));
    EXPECT_LT(nearest, 1e-9) << name;
  }
  for (const auto& m : j["modes"]) {
    if (m["name"] == "phugoid") {
      EXPECT_NEAR(m["zeta"].get<double>(), 0.490, 0.001);
    }
    if (m["name"] == "short_period") {
      EXPECT_NEAR(m["zeta"].get<double>(), 0.215, 0.001);
    }
  }
}

// Levels: open loop short period Level 2 (zeta 0.258 in [0.25, 0.35), Category A),
// roll Level 3 (tau_R 1.54 s > 1.4 s); the flying-qualities block names the class.
TEST(ModesFeedbackCli, EveryLabelledModeHasItsLevel) {
  const CliRun r = run_cli_in_process({"modes", kF4c, "--class", "IV", "--phase", "A", "--json"});
  ASSERT_EQ(r.status, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["flying_qualities"]["class"], "IV");
  for (const auto& m : j["modes"]) {
    if (m["name"] == "short_period") {
      EXPECT_EQ(m["level"], 2);
    }
    if (m["name"] == "roll_subsidence") {
      EXPECT_EQ(m["level"], 3);
    }
    if (m["name"] == "phugoid") {
      EXPECT_EQ(m["level"], 1);
    }
    if (m["name"] == "heading") {
      EXPECT_TRUE(m["level"].is_null());
    }
  }
  const CliRun text = run_cli_in_process({"modes", kF4c});
  EXPECT_NE(text.out.find("MIL-F-8785C 3.2.2.1.2"), std::string::npos) << text.out;
}

TEST(ModesFeedbackCli, BadLoopsAreOneLineErrors) {
  const auto expect_error = [](std::vector<std::string> args, const std::string& part) {
    const CliRun r = run_cli_in_process(std::move(args));
    EXPECT_NE(r.status, 0);
    EXPECT_NE(r.err.find(part), std::string::npos) << r.err;
  };
  expect_error({"modes", kF4c, "--feedback", "theta:delta_e"}, "MEASURED:INPUT:K");
  expect_error({"modes", kF4c, "--feedback", "theta:delta_e:abc"}, "not a finite number");
  expect_error({"modes", kF4c, "--feedback", "phi:delta_e:1"}, "both be longitudinal");
  expect_error({"modes", kF4c, "--class", "V"}, "--class");
  // a loop given twice would add its gains silently
  expect_error({"modes", kF4c, "--feedback", "theta:delta_e:-0.1", "--feedback", "theta:delta_e:-0.1"}, "given twice");
  // gains beyond what double precision resolves: it printed four zero eigenvalues
  expect_error({"modes", kF4c, "--feedback", "theta:delta_e:1e300"}, "cannot be resolved in double precision");
  // At 1e8 the closed loop's polynomial lost a root at +0.0005 to the zero
  // snap (a review: "1 root Re>0" for 2): refused now too.
  expect_error({"modes", kF4c, "--feedback", "theta:delta_e:1e8"}, "cannot be resolved in double precision");
  expect_error({"modes", kF4c, "--feedback", "theta:delta_e:1e12"}, "cannot be resolved in double precision");
  // a large but resolvable gain still works (|A_cl| / |A| ~ 30 here: M_de ~ -4.9 per rad)
  EXPECT_EQ(run_cli_in_process({"modes", kF4c, "--feedback", "theta:delta_e:-1000"}).status, 0);
}

}  // namespace
