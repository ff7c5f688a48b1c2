// Tests of `aerobullet rootlocus` (tools/cmd_rootlocus.cpp) through the
// in-process CLI runner: its JSON against a second computation of the same
// closed loop by the library (eigenvalues of control::close_loop, and the roots
// of the thesis's characteristic polynomial Delta + K N, thesis 5.2.2), the
// designed gain against the damping it promises, and the option errors.
#include "cli_in_process.h"
#include "tests/test_constants.h"

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <complex>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "aero/aero_model_factory.h"
#include "aero/aircraft_loader.h"
#include "aero/linearize.h"
#include "aero/modes.h"
#include "aero/trim.h"
#include "control/feedback.h"
#include "control/state_space.h"

namespace {

using cd = std::complex<double>;


// The F-4C linearized at its reference condition, computed here without the CLI.
struct F4cModels {
  aero::LinearModel full, lon, lat;
  double V_m_s = 0.0;
};

const F4cModels& f4c() {
  static const F4cModels m = [] {
    const aero::Aircraft ac = aero::load_aircraft(kF4c);
    const auto model = aero::make_aero_model(ac, aero::AeroModelKind::Auto, 9.80665);
    aero::SixDofParams params;
    params.mass = ac.mass;
    params.g_m_s2 = 9.80665;
    const aero::TrimRequest req = aero::reference_trim_request(ac);
    const aero::TrimResult tr = aero::trim(ac, *model, params, req);
    EXPECT_TRUE(tr.converged) << tr.message;
    F4cModels out;
    out.full = aero::linearize(*model, aero::RigidBodyConstants(params), tr.point);
    out.lon = aero::longitudinal(out.full);
    out.lat = aero::lateral(out.full);
    out.V_m_s = req.V_m_s;
    return out;
  }();
  return m;
}

control::StateSpace ss(const aero::LinearModel& m) { return control::make_state_space(m.A, m.B, m.states, m.inputs); }

std::vector<cd> poles_of(const nlohmann::json& list) {
  std::vector<cd> v;
  for (const auto& p : list) v.emplace_back(p[0].get<double>(), p[1].get<double>());
  return v;
}

// Largest distance, relative to max(1, |p|), of a greedy one-to-one matching
// (closest pairs first) of two pole sets of the same size.
double match_error(std::vector<cd> a, std::vector<cd> b) {
  EXPECT_EQ(a.size(), b.size());
  double worst = 0.0;
  while (!a.empty() && !b.empty()) {
    double best = 1e300;
    std::size_t bi = 0, bj = 0;
    for (std::size_t i = 0; i < a.size(); ++i) {
      for (std::size_t j = 0; j < b.size(); ++j) {
        const double d = std::abs(a[i] - b[j]) / std::max(1.0, std::abs(a[i]));
        if (d < best) best = d, bi = i, bj = j;
      }
    }
    worst = std::max(worst, best);
    a.erase(a.begin() + static_cast<long>(bi));
    b.erase(b.begin() + static_cast<long>(bj));
  }
  return worst;
}

std::vector<cd> to_vector(const Eigen::VectorXcd& v) { return {v.data(), v.data() + v.size()}; }

void expect_one_line_failure(const CliRun& r, const std::string& what, const std::string& context) {
  EXPECT_NE(r.status, 0) << context;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << context << ": " << r.err;
  EXPECT_NE(r.err.find(what), std::string::npos) << context << ": expected '" << what << "' in: " << r.err;
  EXPECT_TRUE(r.out.empty()) << context;
}

TEST(RootLocusCli, JsonPolesAreTheClosedLoopEigenvaluesAndTheRootsOfDeltaPlusKN) {
  // The thesis's pitch-attitude loop (5.3) on the F-4C; with M_delta_e < 0 the
  // stabilizing gains are negative (control/feedback.h), so the range is too.
  const CliRun r = run_cli_in_process({"rootlocus", kF4c, "--loop", "theta:delta_e", "--gains=-0.5:0:0.05", "--json"});
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["loop"]["measured"], "theta");
  EXPECT_EQ(j["loop"]["input"], "delta_e");
  ASSERT_EQ(j["gains"].size(), 11u);  // -0.5, -0.45, ..., 0
  ASSERT_EQ(j["poles"].size(), 11u);

  const control::StateSpace sys = ss(f4c().lon);  // theta and delta_e are both longitudinal
  const aero::TransferFunction g = control::loop_transfer_function(sys, "theta", "delta_e");
  for (std::size_t i = 0; i < 11; ++i) {
    const double K = -0.5 + 0.05 * static_cast<double>(i);
    EXPECT_NEAR(j["gains"][i].get<double>(), K, 1e-15);
    const std::vector<cd> cli = poles_of(j["poles"][i]);
    ASSERT_EQ(cli.size(), 4u) << "the longitudinal model has 4 states";
    // Method 1: eigenvalues of A - B K c^T (close_loop), the same matrices.
    const std::vector<cd> eig = to_vector(control::poles(control::close_loop(sys, {"theta", "delta_e", K})));
    EXPECT_LT(match_error(cli, eig), 1e-12) << "K = " << K;
    // Method 2: roots of Delta(s) + K N(s) (thesis 5.2.2), a polynomial path.
    const aero::Polynomial cl = g.denominator + K * g.numerator;
    EXPECT_LT(match_error(cli, to_vector(aero::roots(aero::trim_leading_zeros(cl)))), 1e-6) << "K = " << K;
  }
  // K = 0: the open-loop poles; zeros: the roots of N(s) of theta/delta_e.
  EXPECT_LT(match_error(poles_of(j["open_loop_poles"]), to_vector(control::poles(sys))), 1e-12);
  EXPECT_LT(match_error(poles_of(j["poles"][10]), poles_of(j["open_loop_poles"])), 1e-12);
  EXPECT_LT(match_error(poles_of(j["zeros"]), to_vector(aero::roots(aero::trim_leading_zeros(g.numerator)))), 1e-9);
  EXPECT_FALSE(j.contains("design"));
}

TEST(RootLocusCli, DesignGainReproducesTheTargetDamping) {
  const CliRun r = run_cli_in_process({"rootlocus", kF4c, "--loop", "theta:delta_e", "--gains=-0.5:0:0.005",
                                       "--target-zeta", "phugoid:0.3", "--json"});
  ASSERT_EQ(r.status, 0) << r.err;
  const auto d = nlohmann::json::parse(r.out)["design"];
  EXPECT_EQ(d["mode"], "phugoid");
  const double K = d["gain"].get<double>();
  // The open loop's phugoid has zeta ~0.09 and attitude feedback with K < 0
  // raises it (thesis 5.2.2, feedback_test ThesisF4C*): the crossing is in (-0.5, 0).
  EXPECT_LT(K, 0.0);
  EXPECT_GT(K, -0.5);
  // Second computation: the closed loop at that gain, labelled by modal_analysis.
  const control::StateSpace cl = control::close_loop(ss(f4c().lon), {"theta", "delta_e", K});
  const auto modes = aero::modal_analysis(cl.A, cl.state_names, f4c().V_m_s);
  const aero::Mode* ph = aero::find_mode(modes, "phugoid");
  ASSERT_NE(ph, nullptr);
  EXPECT_NEAR(ph->zeta, 0.3, 1e-6);
  EXPECT_NEAR(-ph->eigenvalue.real() / std::abs(ph->eigenvalue), 0.3, 1e-6);  // zeta = -Re/|lambda|
  EXPECT_NEAR(d["zeta"].get<double>(), ph->zeta, 1e-9);
  bool stable = true;  // the same closed loop's eigenvalues, for the design's verdict
  const Eigen::VectorXcd ev = cl.A.eigenvalues();
  for (Eigen::Index i = 0; i < ev.size(); ++i) stable = stable && ev(i).real() < 0.0;
  EXPECT_EQ(d["closed_loop_stable"].get<bool>(), stable);
  EXPECT_TRUE(stable);
}

// A gain that gives one mode its damping and another a pole in the right
// half-plane is reported unstable (a review: K = 0.536 for the short period
// at zeta 0.9 with positive feedback of theta, poles +0.017 and +0.871,
// printed without a word). Second computation: the closed loop's eigenvalues.
TEST(RootLocusCli, ADesignThatDestabilizesAnotherModeSaysSo) {
  const CliRun r = run_cli_in_process({"rootlocus", kF4c, "--loop", "theta:delta_e", "--gains", "0:1:0.1",
                                       "--target-zeta", "short_period:0.9", "--json"});
  ASSERT_EQ(r.status, 0) << r.err;
  const auto d = nlohmann::json::parse(r.out)["design"];
  const control::StateSpace cl = control::close_loop(ss(f4c().lon), {"theta", "delta_e", d["gain"].get<double>()});
  const Eigen::VectorXcd ev = cl.A.eigenvalues();
  int unstable = 0;
  for (Eigen::Index i = 0; i < ev.size(); ++i) unstable += ev(i).real() > 0.0 ? 1 : 0;
  ASSERT_GT(unstable, 0);
  EXPECT_FALSE(d["closed_loop_stable"].get<bool>());
  EXPECT_EQ(d["unstable_poles"].size(), static_cast<size_t>(unstable));
  const CliRun text = run_cli_in_process({"rootlocus", kF4c, "--loop", "theta:delta_e", "--gains", "0:1:0.1",
                                          "--target-zeta", "short_period:0.9"});
  EXPECT_NE(text.out.find("UNSTABLE"), std::string::npos) << text.out;
}

TEST(RootLocusCli, ADesignNeverMissesItsTarget) {
  // On the F-4C's roll-attitude loop the label dutch_roll passes from one root
  // pair to the other as K grows (modal_analysis), which makes zeta(K) - 0.2
  // change sign without passing through 0. The command either reports a gain
  // whose dutch-roll damping is the target (checked on close_loop) or fails.
  const CliRun r = run_cli_in_process({"rootlocus", kF4c, "--loop", "phi:delta_a", "--gains", "0:2:0.01",
                                       "--target-zeta", "dutch_roll:0.2", "--json"});
  if (r.status == 0) {
    const double K = nlohmann::json::parse(r.out)["design"]["gain"].get<double>();
    const control::StateSpace cl = control::close_loop(ss(f4c().lat), {"phi", "delta_a", K});
    const aero::Mode* dr = aero::find_mode(aero::modal_analysis(cl.A, cl.state_names, f4c().V_m_s), "dutch_roll");
    ASSERT_NE(dr, nullptr);
    EXPECT_NEAR(dr->zeta, 0.2, 1e-6);
  } else {
    expect_one_line_failure(r, "--target-zeta dutch_roll:0.2: ", "dutch_roll:0.2");
  }
}

TEST(RootLocusCli, NegativeRangesParseWithAndWithoutEquals) {
  // CLI11 takes "-0.5:..." as a value (a dash and a digit with no "-0" option);
  // "--gains=-.5:..." is needed when the number starts with "-.".
  const CliRun a = run_cli_in_process({"rootlocus", kF4c, "--loop", "theta:delta_e", "--gains", "-0.5:0:0.1", "--json"});
  const CliRun b = run_cli_in_process({"rootlocus", kF4c, "--loop", "theta:delta_e", "--gains=-.5:0:0.1", "--json"});
  ASSERT_EQ(a.status, 0) << a.err;
  ASSERT_EQ(b.status, 0) << b.err;
  EXPECT_EQ(a.out, b.out);
  const auto gains = nlohmann::json::parse(a.out)["gains"].get<std::vector<double>>();
  ASSERT_EQ(gains.size(), 6u);
  EXPECT_DOUBLE_EQ(gains.front(), -0.5);
  EXPECT_DOUBLE_EQ(gains.back(), 0.0);
}

TEST(RootLocusCli, TheModelIsTheSubsystemBothNamesBelongTo) {
  const auto branches = [](const std::string& loop) {
    const CliRun r = run_cli_in_process({"rootlocus", kF4c, "--loop", loop, "--gains", "0:1:0.5", "--json"});
    EXPECT_EQ(r.status, 0) << r.err;
    return r.status == 0 ? nlohmann::json::parse(r.out)["poles"][0].size() : 0u;
  };
  EXPECT_EQ(branches("theta:delta_e"), f4c().lon.states.size());  // 4
  EXPECT_EQ(branches("phi:delta_a"), f4c().lat.states.size());    // 5
  EXPECT_EQ(branches("theta:delta_a"), f4c().full.states.size()); // 12: mixed
  // The lateral loop's poles at K = 0.5 against close_loop on the lateral model.
  const CliRun r = run_cli_in_process({"rootlocus", kF4c, "--loop", "phi:delta_a", "--gains", "0:1:0.5", "--json"});
  ASSERT_EQ(r.status, 0);
  const auto eig = control::poles(control::close_loop(ss(f4c().lat), {"phi", "delta_a", 0.5}));
  EXPECT_LT(match_error(poles_of(nlohmann::json::parse(r.out)["poles"][1]), to_vector(eig)), 1e-12);
}

TEST(RootLocusCli, TextOutputShowsTheTableAndTheDesign) {
  const CliRun r = run_cli_in_process({"rootlocus", kF4c, "--loop", "theta:delta_e", "--gains=-0.5:0:0.005",
                                       "--target-zeta", "phugoid:0.3", "--mark-gain=-0.1"});
  ASSERT_EQ(r.status, 0) << r.err;
  for (const char* s : {"longitudinal model", "open-loop poles", "21 of 101 gains", "design: K = ", "at K = -0.1",
                        "phugoid", "short_period"}) {
    EXPECT_NE(r.out.find(s), std::string::npos) << s << "\n" << r.out;
  }
}

TEST(RootLocusCli, BadGainsNameTheOptionAndTheReason) {
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"0:0.5", "expected START:STOP:STEP"},
      {"0:0.5:0.1:2", "expected START:STOP:STEP"},
      {"0:0.5:0", "STEP must be > 0"},
      {"0:0.5:-0.1", "STEP must be > 0"},
      {"0.5:0:0.1", "STOP (0) must be >= START (0.5)"},
      {"0:inf:0.1", "STOP must be finite"},
      {"nan:1:0.1", "START must be finite"},
      {"0:abc:0.1", "STOP 'abc' is not a number"},
      {"0:1:0.1x", "STEP '0.1x' is not a number"},
      {"0:1000000:1", "more than 1e6 gains"},  // 1e6 + 1 gains: one too many
      {"0:1:1e-7", "more than 1e6 gains"},
      {"1e20:1.000000000001e20:1000", "below the resolution"},  // ulp(1e20) = 16384 > STEP
  };
  for (const auto& [gains, why] : cases) {
    const CliRun r = run_cli_in_process({"rootlocus", kF4c, "--loop", "theta:delta_e", "--gains=" + gains});
    expect_one_line_failure(r, "aerobullet rootlocus: --gains: ", gains);
    EXPECT_NE(r.err.find(why), std::string::npos) << gains << ": expected '" << why << "' in: " << r.err;
  }
  const CliRun missing = run_cli_in_process({"rootlocus", kF4c, "--loop", "theta:delta_e"});
  expect_one_line_failure(missing, "--gains", "no --gains");
}

TEST(RootLocusCli, BadLoopsAndTargetsNameTheOptionAndTheReason) {
  const std::vector<std::pair<std::vector<std::string>, std::string>> cases = {
      {{"--loop", "thetaa:delta_e"}, "--loop: 'thetaa' is not a state of the linearized model (states: u, v, w,"},
      {{"--loop", "theta:delta_x"}, "--loop: 'delta_x' is not an input of the linearized model (inputs: delta_e,"},
      {{"--loop", "theta"}, "--loop: expected MEASURED:INPUT"},
      {{"--loop", ":delta_e"}, "--loop: expected MEASURED:INPUT"},
      {{"--loop", "theta:delta_e", "--target-zeta", "phugoid"}, "--target-zeta: expected MODE:ZETA"},
      {{"--loop", "theta:delta_e", "--target-zeta", "spiral:0.5"}, "--target-zeta: mode 'spiral'"},
      {{"--loop", "theta:delta_e", "--target-zeta", "phugoid:1.5"}, "ZETA must lie in [-1, 1]"},
      // Positive K destabilizes the phugoid (M_delta_e < 0): 0.3 is out of reach.
      {{"--loop", "theta:delta_e", "--target-zeta", "phugoid:0.3"}, "no gain in [0, 0.5] gives phugoid zeta = 0.3"},
  };
  for (const auto& [args, why] : cases) {
    std::vector<std::string> all = {"rootlocus", kF4c, "--gains", "0:0.5:0.01"};
    all.insert(all.end(), args.begin(), args.end());
    expect_one_line_failure(run_cli_in_process(all), why, args[1]);
  }
}

bool have_gnuplot() { return std::system("command -v gnuplot >/dev/null 2>&1") == 0; }

TEST(RootLocusCli, PlotIsAPngFile) {
  if (!have_gnuplot()) GTEST_SKIP() << "gnuplot is not installed";
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "aerobullet-rootlocus-test";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  const std::string png = (dir / "rl.png").string();
  const CliRun r = run_cli_in_process({"rootlocus", kF4c, "--loop", "theta:delta_e", "--gains=-0.5:0.2:0.01",
                                       "--target-zeta", "phugoid:0.3", "--mark-gain=-0.1", "--plot", png});
  ASSERT_EQ(r.status, 0) << r.err;
  std::ifstream f(png, std::ios::binary);
  ASSERT_TRUE(f.good()) << png;
  char magic[8] = {};
  f.read(magic, 8);
  EXPECT_EQ(std::string(magic, 8), std::string("\x89PNG\r\n\x1a\n", 8));  // PNG signature, RFC 2083 3.1
  EXPECT_GT(std::filesystem::file_size(png), 1000u);
  std::filesystem::remove_all(dir);
}

TEST(RootLocusCli, PlotNeverOverwritesTheAircraftFile) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "aerobullet-rootlocus-input-test";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  const std::string copy = (dir / "f4c.yaml").string();
  std::filesystem::copy_file(kF4c, copy);
  const auto size = std::filesystem::file_size(copy);
  const CliRun r =
      run_cli_in_process({"rootlocus", copy, "--loop", "theta:delta_e", "--gains", "0:0.1:0.05", "--plot", copy});
  expect_one_line_failure(r, "refusing to overwrite the input", "plot onto the aircraft file");
  EXPECT_EQ(std::filesystem::file_size(copy), size);
  std::filesystem::remove_all(dir);
}

}  // namespace
