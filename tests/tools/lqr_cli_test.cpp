// Tests of `aerobullet lqr` (tools/cmd_lqr.cpp, tools/lqr_system.h) through
// the in-process CLI runner: closed forms of the CARE / DARE (double
// integrator, scalar systems with and without a cross weight), the Riccati
// equation with a cross term evaluated on the printed S and K, the aircraft
// form against control::lqr on the library's own linearization, and the
// messages for bad files.
#include "aero/eigen_dense.h"
#include "tests/test_constants.h"

#include "cli_in_process.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "aero/aero_model_factory.h"
#include "aero/aircraft_loader.h"
#include "aero/linearize.h"
#include "aero/trim.h"
#include "control/lqr.h"

namespace {

const std::string kSystems = AEROBULLET_SOURCE_DIR "/worlds/systems/";

Eigen::MatrixXd matrix(const nlohmann::json& rows) {
  Eigen::MatrixXd M(static_cast<Eigen::Index>(rows.size()), static_cast<Eigen::Index>(rows[0].size()));
  for (Eigen::Index i = 0; i < M.rows(); ++i) {
    for (Eigen::Index j = 0; j < M.cols(); ++j) M(i, j) = rows[static_cast<std::size_t>(i)][static_cast<std::size_t>(j)];
  }
  return M;
}

// A scratch directory for system files; removed at the end of each test.
class LqrCli : public ::testing::Test {
 protected:
  std::filesystem::path dir_;
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() /
           ("aerobullet-lqr-test-" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    std::filesystem::remove_all(dir_);
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  std::string write(const std::string& name, const std::string& text) const {
    const std::string p = (dir_ / name).string();
    std::ofstream(p) << text;
    return p;
  }
  static nlohmann::json run_json(std::vector<std::string> args) {
    args.insert(args.begin(), "lqr");
    args.push_back("--json");
    const CliRun r = run_cli_in_process(args);
    EXPECT_EQ(r.status, 0) << r.err;
    return r.status == 0 ? nlohmann::json::parse(r.out) : nlohmann::json();
  }
};

TEST_F(LqrCli, DoubleIntegratorMatchesTheClosedForm) {
  const auto j = run_json({kSystems + "double_integrator.yaml"});
  ASSERT_FALSE(j.is_null());
  // Closed form (worked in worlds/systems/double_integrator.yaml): K = [1, sqrt3], S = [[sqrt3, 1], [1, sqrt3]].
  const double r3 = std::sqrt(3.0);
  const Eigen::MatrixXd K = matrix(j["K"]), S = matrix(j["S"]);
  ASSERT_EQ(K.rows(), 1);
  ASSERT_EQ(K.cols(), 2);
  EXPECT_NEAR(K(0, 0), 1.0, 1e-12);
  EXPECT_NEAR(K(0, 1), r3, 1e-12);
  EXPECT_NEAR(S(0, 0), r3, 1e-12);
  EXPECT_NEAR(S(0, 1), 1.0, 1e-12);
  EXPECT_NEAR(S(1, 0), 1.0, 1e-12);
  EXPECT_NEAR(S(1, 1), r3, 1e-12);
  // Poles of A - B K = [[0, 1], [-1, -sqrt3]]: s^2 + sqrt3 s + 1 = 0, s = -sqrt3/2 +- i/2.
  ASSERT_EQ(j["closed_loop_poles"].size(), 2u);
  for (const auto& p : j["closed_loop_poles"]) {
    EXPECT_NEAR(p[0].get<double>(), -r3 / 2, 1e-12);
    EXPECT_NEAR(std::abs(p[1].get<double>()), 0.5, 1e-12);
  }
  EXPECT_EQ(j["states"], (std::vector<std::string>{"x", "v"}));
  EXPECT_EQ(j["inputs"], (std::vector<std::string>{"f"}));
  EXPECT_LT(j["relative_residual"].get<double>(), 1e-12);
  EXPECT_TRUE(j["dt_s"].is_null());
}

TEST_F(LqrCli, DiagonalWeightsByNameEqualTheFullMatrices) {
  // The same problem as double_integrator.yaml with Q_diag / R_diag and R as one number.
  const std::string f = write("di.yaml",
                              "A: [[0, 1], [0, 0]]\nB: [[0], [1]]\nstates: [x, v]\ninputs: [f]\n"
                              "Q_diag: {x: 1, v: 1}\nR: 1\n");
  const auto a = run_json({f}), b = run_json({kSystems + "double_integrator.yaml"});
  ASSERT_FALSE(a.is_null());
  EXPECT_EQ(a["K"], b["K"]);
  EXPECT_EQ(a["S"], b["S"]);
}

// Scalar x' = a x + b u: the CARE 2 a s - (b s + n)^2 / r + q = 0 has the
// stabilizing root s = r (a_n + sqrt(a_n^2 + b^2 q_n / r)) / b^2 with
// a_n = a - b n / r, q_n = q - n^2 / r; k = (b s + n) / r.
TEST_F(LqrCli, ScalarContinuousWithCrossWeightMatchesTheClosedForm) {
  const double a = 1.0, b = 2.0, q = 3.0, r = 0.5, n = 0.4;
  const std::string f = write("s.yaml", "A: [[1]]\nB: [[2]]\nQ: [[3]]\nR: [[0.5]]\nN: [[0.4]]\n");
  const auto j = run_json({f});
  ASSERT_FALSE(j.is_null());
  const double an = a - b * n / r, qn = q - n * n / r;
  const double s = r * (an + std::sqrt(an * an + b * b * qn / r)) / (b * b);
  const double k = (b * s + n) / r;
  EXPECT_NEAR(j["S"][0][0].get<double>(), s, 1e-12 * s);
  EXPECT_NEAR(j["K"][0][0].get<double>(), k, 1e-12 * k);
  EXPECT_NEAR(j["closed_loop_poles"][0][0].get<double>(), a - b * k, 1e-11);
  EXPECT_LT(a - b * k, 0.0);
}

// Scalar DARE with cross weight on (ad, bd) = ZOH of (a, b):
//   s = ad^2 s + q - (ad bd s + n)^2 / (r + bd^2 s)
//   <=> bd^2 s^2 + (r (1 - ad^2) - q bd^2 + 2 ad bd n) s + (n^2 - q r) = 0, the positive root;
//   k = (ad bd s + n) / (r + bd^2 s).  ad = e^{a T}, bd = (e^{a T} - 1) b / a (exact ZOH).
double dare_scalar(double ad, double bd, double q, double r, double n) {
  const double beta = r * (1 - ad * ad) - q * bd * bd + 2 * ad * bd * n;
  return (-beta + std::sqrt(beta * beta - 4 * bd * bd * (n * n - q * r))) / (2 * bd * bd);
}

TEST_F(LqrCli, ScalarDiscreteMatchesTheClosedFormDare) {
  const double a = 0.5, b = 1.5, q = 2.0, r = 0.7, T = 0.1;
  const double ad = std::exp(a * T), bd = (std::exp(a * T) - 1.0) * b / a;
  for (const double n : {0.0, 0.3}) {
    std::string text = "A: [[0.5]]\nB: [[1.5]]\nQ: [[2]]\nR: [[0.7]]\n";
    if (n != 0.0) text += "N: [[0.3]]\n";
    const auto j = run_json({write("d.yaml", text), "--discrete", "--dt", "0.1"});
    ASSERT_FALSE(j.is_null());
    const double s = dare_scalar(ad, bd, q, r, n);
    const double k = (ad * bd * s + n) / (r + bd * bd * s);
    EXPECT_NEAR(j["S"][0][0].get<double>(), s, 1e-11 * s) << "n = " << n;
    EXPECT_NEAR(j["K"][0][0].get<double>(), k, 1e-11 * k) << "n = " << n;
    const double z = ad - bd * k;
    EXPECT_NEAR(j["closed_loop_poles"][0][0].get<double>(), z, 1e-11) << "n = " << n;
    EXPECT_LT(std::abs(z), 1.0);
    EXPECT_DOUBLE_EQ(j["dt_s"].get<double>(), T);
  }
}

TEST_F(LqrCli, CrossWeightSatisfiesTheRiccatiEquationWithCrossTerm) {
  // Double integrator with N = [[0.2], [0.1]] ([[Q, N], [N^T, R]] > 0). The
  // printed S and K must satisfy A^T S + S A - (S B + N) R^-1 (B^T S + N^T) + Q = 0
  // and K = R^-1 (B^T S + N^T) (Kwakernaak & Sivan 3.4 with the cross term).
  const std::string f = write("n.yaml", "A: [[0, 1], [0, 0]]\nB: [[0], [1]]\nQ: [[1, 0], [0, 1]]\nR: [[1]]\n"
                                        "N: [[0.2], [0.1]]\n");
  const auto j = run_json({f});
  ASSERT_FALSE(j.is_null());
  Eigen::Matrix2d A;
  A << 0, 1, 0, 0;
  const Eigen::Vector2d B(0, 1), N(0.2, 0.1);
  const Eigen::MatrixXd S = matrix(j["S"]), K = matrix(j["K"]);
  const Eigen::MatrixXd res =
      A.transpose() * S + S * A - (S * B + N) * (B.transpose() * S + N.transpose()) + Eigen::Matrix2d::Identity();
  EXPECT_LT(res.cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_LT((K - (B.transpose() * S + N.transpose())).cwiseAbs().maxCoeff(), 1e-12);
  const Eigen::VectorXcd ev = Eigen::EigenSolver<Eigen::MatrixXd>(A - B * K).eigenvalues();
  for (Eigen::Index i = 0; i < 2; ++i) EXPECT_LT(ev(i).real(), 0.0);
}

TEST_F(LqrCli, AircraftFormEqualsLqrOnTheLinearizedModel) {
  // A trim override (speed 185 m/s) so that the file's trim section matters.
  const std::string f = write("f4c.yaml", "aircraft: " + kF4c +
                                              "\ntrim: {speed_m_s: 185}\nsubsystem: longitudinal\n"
                                              "Q_diag: {u: 0.04, q: 100, theta: 100}\n"
                                              "R_diag: {delta_e: 100, thrust: 1.0e-8}\n");
  const auto j = run_json({f});
  ASSERT_FALSE(j.is_null());
  EXPECT_EQ(j["states"], (std::vector<std::string>{"u", "w", "q", "theta"}));
  EXPECT_EQ(j["inputs"], (std::vector<std::string>{"delta_e", "thrust"}));

  // The library path: trim at 185 m/s, linearize, longitudinal, control::lqr.
  const aero::Aircraft ac = aero::load_aircraft(kF4c);
  const auto model = aero::make_aero_model(ac, aero::AeroModelKind::Auto, 9.80665);
  aero::SixDofParams params;
  params.mass = ac.mass;
  params.g_m_s2 = 9.80665;
  aero::TrimRequest req = aero::reference_trim_request(ac);
  req.V_m_s = 185.0;
  const aero::TrimResult tr = aero::trim(ac, *model, params, req);
  ASSERT_TRUE(tr.converged) << tr.message;
  const aero::LinearModel lon = aero::longitudinal(aero::linearize(*model, aero::RigidBodyConstants(params), tr.point));
  const Eigen::Vector4d q(0.04, 0.0, 100.0, 100.0);  // w unnamed: weight 0
  const Eigen::Vector2d rr(100.0, 1e-8);
  const control::LqrResult ref = control::lqr(lon.A, lon.B, q.asDiagonal(), rr.asDiagonal());
  const Eigen::MatrixXd K = matrix(j["K"]), S = matrix(j["S"]);
  EXPECT_LT((K - ref.K).cwiseAbs().maxCoeff(), 1e-12 * std::max(1.0, ref.K.cwiseAbs().maxCoeff()));
  EXPECT_LT((S - ref.S).cwiseAbs().maxCoeff(), 1e-12 * std::max(1.0, ref.S.cwiseAbs().maxCoeff()));
  ASSERT_EQ(j["closed_loop_poles"].size(), 4u);
  for (const auto& p : j["closed_loop_poles"]) EXPECT_LT(p[0].get<double>(), 0.0);
}

TEST_F(LqrCli, ShippedF4cExampleIsStableContinuousAndDiscrete) {
  const auto c = run_json({kSystems + "f4c_longitudinal_lqr.yaml"});
  ASSERT_FALSE(c.is_null());
  for (const auto& p : c["closed_loop_poles"]) EXPECT_LT(p[0].get<double>(), 0.0);
  const auto d = run_json({kSystems + "f4c_longitudinal_lqr.yaml", "--discrete", "--dt", "0.02"});
  ASSERT_FALSE(d.is_null());
  for (const auto& p : d["closed_loop_poles"]) EXPECT_LT(std::hypot(p[0].get<double>(), p[1].get<double>()), 1.0);
  // As dt -> 0 the discrete gain tends to the continuous one only for weights
  // scaled by dt (J_d = sum (x'Qx + u'Ru) dt); ours are per sample, so only sizes are compared.
  EXPECT_EQ(matrix(d["K"]).rows(), matrix(c["K"]).rows());
  const CliRun text = run_cli_in_process({"lqr", kSystems + "f4c_longitudinal_lqr.yaml"});
  ASSERT_EQ(text.status, 0) << text.err;
  EXPECT_NE(text.out.find("longitudinal model at V = 178 m/s"), std::string::npos) << text.out;
  EXPECT_NE(text.out.find("closed-loop poles"), std::string::npos);
}

TEST_F(LqrCli, BadFilesGiveOneLineNamingTheFileTheFieldAndTheReason) {
  const std::string di = "A: [[0, 1], [0, 0]]\nB: [[0], [1]]\n";
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"A: [[0, x], [0, 0]]\nB: [[0], [1]]\nQ: [[1, 0], [0, 1]]\nR: [[1]]\n",
       ":1: field 'A[0][1]': must be a number, got 'x'"},
      {"A: [[0, 1], [0]]\nB: [[0], [1]]\nQ: [[1, 0], [0, 1]]\nR: [[1]]\n", "field 'A[1]': has 1 entries but row 0 has 2"},
      {"A: [[0, 1], [0, 0]]\nB: [[0], [1], [2]]\nQ: [[1, 0], [0, 1]]\nR: [[1]]\n",
       ":2: field 'B': is 3x1 but must be 2 rows"},
      {di + "Q: [[1]]\nR: [[1]]\n", ":3: field 'Q': is 1x1 but must be 2x2"},
      {di + "Q: [[1, 0], [0, 1]]\nR: [[0]]\n", ":4: field 'R': R must be positive definite"},
      {di + "Q: [[1, 0], [0, 1]]\nR: [[-1]]\n", "field 'R': R must be positive definite"},
      {di + "Q: [[1, 0.5], [0, 1]]\nR: [[1]]\n", "field 'Q': Q must be symmetric"},
      {di + "Q: [[1, 0], [0, -1]]\nR: [[1]]\n", "field 'Q': Q must be positive semidefinite"},
      {di + "Q: [[1, 0], [0, 1]]\nR: [[1]]\nN: [[2], [0]]\n", "field 'N': the cost is not >= 0"},
      {di + "Q: [[1, 0], [0, 1]]\nR: [[1]]\nN: [[2, 0]]\n", "field 'N': is 1x2 but must be 2x1"},
      // x1' = x1 is unstable and B does not reach it (PBH).
      {"A: [[1, 0], [0, -1]]\nB: [[0], [1]]\nQ: [[1, 0], [0, 1]]\nR: [[1]]\n",
       ":2: field 'B': (A, B) is not stabilizable"},
      // Q = 0: the double integrator's poles at 0 are unobservable, no stabilizing solution.
      {di + "Q: [[0, 0], [0, 0]]\nR: [[1]]\n", "field 'Q': no stabilizing Riccati solution"},
      {di + "Qq: [[1, 0], [0, 1]]\nR: [[1]]\n", "field 'Qq': unknown field; fix: did you mean 'Q'?"},
      {di + "Q: [[1, 0], [0, 1]]\n", "field 'R': missing (required: the input weight)"},
      {di + "Q: [[1, 0], [0, 1]]\nQ_diag: {x0: 1}\nR: [[1]]\n", "field 'Q_diag': cannot be given together with 'Q'"},
      {di + "states: [x, v]\nQ_diag: {x: 1, vel: 1}\nR: [[1]]\n", "field 'Q_diag.vel': unknown field"},
      {di + "states: [x]\nQ: [[1, 0], [0, 1]]\nR: [[1]]\n", "field 'states': has 1 names but there are 2 states"},
      {"B: [[0], [1]]\nQ: [[1, 0], [0, 1]]\nR: [[1]]\n", "field 'A': missing"},
      {"aircraft: " + kF4c + "\nsubsystem: longitudinal\nQ_diag: {u: 1}\nR_diag: {delta_e: 1}\n",
       "field 'R_diag': gives no weight > 0 to input 'thrust'"},
      {"aircraft: " + kF4c + "\nsubsystem: longitude\nQ_diag: {u: 1}\nR_diag: {delta_e: 1, thrust: 1}\n",
       "field 'subsystem': unknown subsystem 'longitude'"},
      {"aircraft: " + kF4c + "\nQ_diag: {u: 1}\nR_diag: {delta_e: 1, thrust: 1}\n", "field 'subsystem': missing"},
      {"aircraft: " + kF4c + "\nsubsystem: lateral\nQ_diag: {theta: 1}\nR_diag: {delta_a: 1, delta_r: 1}\n",
       "field 'Q_diag.theta': unknown field"},
      {"aircraft: " + kF4c + "\nsubsystem: longitudinal\nA: [[1]]\nQ_diag: {u: 1}\nR_diag: {delta_e: 1, thrust: 1}\n",
       "field 'A': does not apply to a system given by 'aircraft:'"},
      {"aircraft: nowhere/none.yaml\nsubsystem: longitudinal\nQ_diag: {u: 1}\nR_diag: {delta_e: 1, thrust: 1}\n",
       ":1: field 'aircraft': the aircraft file does not load"},
      {"aircraft: " + kF4c + "\ntrim: {speed_m_s: -5}\nsubsystem: longitudinal\nQ_diag: {u: 1}\n"
       "R_diag: {delta_e: 1, thrust: 1}\n",
       "field 'trim.speed_m_s': must be > 0"},
      {"A: [[0, 1], [0, 0]\n", "malformed YAML"},
  };
  int i = 0;
  for (const auto& [text, why] : cases) {
    const std::string f = write("bad" + std::to_string(i++) + ".yaml", text);
    const CliRun r = run_cli_in_process({"lqr", f});
    EXPECT_NE(r.status, 0) << text;
    EXPECT_TRUE(r.out.empty()) << text;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << text << "\n" << r.err;
    EXPECT_NE(r.err.find("aerobullet lqr: " + f), std::string::npos) << "names the file: " << r.err;
    EXPECT_NE(r.err.find(why), std::string::npos) << "expected '" << why << "' in: " << r.err;
  }
}

TEST_F(LqrCli, OptionErrors) {
  const std::string f = kSystems + "double_integrator.yaml";
  for (const auto& args : std::vector<std::vector<std::string>>{{"lqr", f, "--discrete"},
                                                                {"lqr", f, "--dt", "0.1"},
                                                                {"lqr", f, "--discrete", "--dt", "-1"},
                                                                {"lqr", "/nonexistent/system.yaml"}}) {
    const CliRun r = run_cli_in_process(args);
    EXPECT_NE(r.status, 0) << args.back();
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  }
  const CliRun missing = run_cli_in_process({"lqr", "/nonexistent/system.yaml"});
  EXPECT_NE(missing.err.find("/nonexistent/system.yaml"), std::string::npos) << missing.err;
}

// A --dt far from the plant's time scales breaks the sampled model only: the
// message names the option, not a field of the file (a review: "field 'B'"
// at --dt 1e6, "dt = 0.000000 s" at 1e-300).
TEST_F(LqrCli, ASampledModelThatFailsNamesTheSamplePeriod) {
  const std::string f = kSystems + "double_integrator.yaml";
  for (const auto& [dt, printed] : std::vector<std::pair<std::string, std::string>>{{"1e6", "1e+06"},
                                                                                     {"1e-300", "1e-300"}}) {
    const CliRun r = run_cli_in_process({"lqr", f, "--discrete", "--dt", dt});
    EXPECT_NE(r.status, 0) << dt;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_NE(r.err.find("--dt " + printed), std::string::npos) << r.err;
    EXPECT_EQ(r.err.find("field"), std::string::npos) << r.err;
  }
}

// An unstable mode left out of Q (here x1 at 1.02 per step, Q weights x2
// only) has a stabilizing DARE solution; the doubling alone refused it (a
// review). The CLI's gain must make the closed loop Schur-stable.
TEST_F(LqrCli, ADiscreteRegulatorForAnUnweightedUnstableMode) {
  const std::string f = write("u.yaml", "A: [[0.02, 0], [0, -0.1]]\nB: [[1], [1]]\nQ: [[0, 0], [0, 1]]\nR: [[1]]\n");
  const auto j = run_json({f, "--discrete", "--dt", "1"});
  ASSERT_TRUE(j.contains("closed_loop_poles")) << j.dump();
  for (const auto& p : j["closed_loop_poles"]) EXPECT_LT(std::hypot(p[0].get<double>(), p[1].get<double>()), 1.0);
}

}  // namespace
