// Tests for control/riccati.h against independent truth:
//  - scalar CARE 2 a x - b^2 x^2 / r + q = 0: the positive root
//    x = (a + sqrt(a^2 + b^2 q / r)) r / b^2  (quadratic formula);
//  - scalar DARE x = a^2 x - a^2 b^2 x^2 / (r + b^2 x) + q, i.e.
//    b^2 x^2 + (r - q b^2 - a^2 r) x - q r = 0, the positive root;
//  - the double integrator A = [[0, 1], [0, 0]], B = [0, 1]^T, Q = I, R = 1:
//    X = [[sqrt 3, 1], [1, sqrt 3]] (solve the three scalar equations by hand:
//    x12^2 = 1, 2 x12 - x22^2 + 1 = 0, x11 = x12 x22);
//  - random stabilizable systems, n = 4..12: residual ~ machine precision, the
//    closed loop stable (together these characterize the unique stabilizing
//    solution), and the CARE solution equal to U2 U1^{-1} from the stable
//    eigenvectors [U1; U2] of the Hamiltonian (Potter 1966, a different method);
//  - the finite-horizon recursion against the batch least-squares solution of
//    the same finite-horizon problem (stacked x = Phi x0 + Gamma u, an exact
//    quadratic program, no Riccati equation involved), and its limit for a long
//    horizon equal to the DARE solution;
//  - the 12-state F-4C (worlds/aircraft/f4c.yaml at its trim, the benchmark
//    problem): residual, stability and Potter's eigenvector method again;
//  - ill-posed problems give std::invalid_argument / std::runtime_error naming
//    the failing condition; a nearly uncontrollable unstable mode against its
//    PBH singular value computed by hand.
#include "aero/eigen_dense.h"

#include "control/discretize.h"
#include "control/riccati.h"

#include <gtest/gtest.h>

#include "tests/control/f4c_fixture.h"

#include <cmath>
#include <limits>
#include <random>
#include <stdexcept>
#include <string>

namespace {

using Eigen::MatrixXd;

MatrixXd riccati_scalar(double v) { return MatrixXd::Constant(1, 1, v); }

// A random problem: A with eigenvalues spread around the imaginary axis (or
// the unit circle: scale ~1.2), B generic (controllable with probability 1),
// Q = C^T C with rank n/2 + 1 (singular, detectable generically), R > 0.
struct Problem {
  MatrixXd A, B, Q, R;
};

Problem random_problem(int n, int m, double a_scale, unsigned seed) {
  std::mt19937 gen(seed);
  std::normal_distribution<double> N01(0.0, 1.0);
  auto randn = [&](int r, int c) {
    MatrixXd M(r, c);
    for (int i = 0; i < r; ++i)
      for (int j = 0; j < c; ++j) M(i, j) = N01(gen);
    return M;
  };
  Problem p;
  p.A = randn(n, n) * (a_scale / std::sqrt(static_cast<double>(n)));
  p.B = randn(n, m);
  const MatrixXd C = randn(n / 2 + 1, n);
  p.Q = C.transpose() * C;
  const MatrixXd L = randn(m, m);
  p.R = L * L.transpose() + 0.1 * MatrixXd::Identity(m, m);
  return p;
}

bool hurwitz(const MatrixXd& M) {
  return (Eigen::EigenSolver<MatrixXd>(M, false).eigenvalues().real().array() < 0.0).all();
}
bool schur_stable(const MatrixXd& M) {
  return (Eigen::EigenSolver<MatrixXd>(M, false).eigenvalues().array().abs() < 1.0).all();
}

template <class F>
std::string riccati_message_of(F&& f) {
  try {
    f();
  } catch (const std::exception& e) {
    return e.what();
  }
  return "<no exception>";
}

TEST(Care, ScalarMatchesClosedForm) {
  for (const double a : {-2.0, 0.0, 1.5}) {
    const double b = 0.7, q = 3.0, r = 0.4;
    const auto s = control::solve_care(riccati_scalar(a), riccati_scalar(b), riccati_scalar(q), riccati_scalar(r));
    const double x = (a + std::sqrt(a * a + b * b * q / r)) * r / (b * b);
    EXPECT_NEAR(s.X(0, 0), x, 1e-13 * x) << "a = " << a;
    EXPECT_LT(s.relative_residual, 1e-14);
  }
}

TEST(Care, ScalarUnstableWithZeroStateWeightStabilizes) {
  // q = 0, a > 0: x = 2 a r / b^2 (the closed form above), closed loop a - b^2 x / r = -a.
  const auto s = control::solve_care(riccati_scalar(2.0), riccati_scalar(1.0), riccati_scalar(0.0), riccati_scalar(1.0));
  EXPECT_NEAR(s.X(0, 0), 4.0, 1e-13);
}

TEST(Care, DoubleIntegratorMatchesHandSolution) {
  MatrixXd A(2, 2), B(2, 1), X(2, 2);
  A << 0, 1, 0, 0;
  B << 0, 1;
  const double r3 = std::sqrt(3.0);
  X << r3, 1, 1, r3;
  const auto s = control::solve_care(A, B, MatrixXd::Identity(2, 2), riccati_scalar(1.0));
  EXPECT_LT((s.X - X).norm(), 1e-13);
  EXPECT_LT(s.residual, 1e-13);
}

TEST(Care, RandomSystemsResidualStabilityAndEigenvectorMethod) {
  for (int n = 4; n <= 12; ++n) {
    const int m = 1 + n % 3;
    const Problem p = random_problem(n, m, 1.0, 100u + static_cast<unsigned>(n));
    const auto s = control::solve_care(p.A, p.B, p.Q, p.R);
    // Not 1e-15: some of these problems are ill-conditioned (n = 9 has one input
    // for nine states and |X| ~ 4e4); backward error ~ eps * condition.
    EXPECT_LT(s.relative_residual, 1e-10) << "n = " << n;
    const MatrixXd G = p.B * p.R.inverse() * p.B.transpose();
    EXPECT_TRUE(hurwitz(p.A - G * s.X)) << "n = " << n;
    EXPECT_LT((s.X - s.X.transpose()).norm(), 1e-14 * s.X.norm());
    EXPECT_GE(Eigen::SelfAdjointEigenSolver<MatrixXd>(s.X).eigenvalues().minCoeff(), -1e-10 * s.X.norm());

    // Potter's eigenvector method: the n stable eigenvectors of H.
    MatrixXd H(2 * n, 2 * n);
    H << p.A, -G, -p.Q, -p.A.transpose();
    Eigen::ComplexEigenSolver<MatrixXd> es(H);
    Eigen::MatrixXcd U(2 * n, n);
    int k = 0;
    for (int i = 0; i < 2 * n; ++i)
      if (es.eigenvalues()(i).real() < 0) U.col(k++) = es.eigenvectors().col(i);
    ASSERT_EQ(k, n);
    const MatrixXd X_potter = (U.bottomRows(n) * U.topRows(n).inverse()).real();
    EXPECT_LT((s.X - X_potter).norm(), 1e-9 * s.X.norm()) << "n = " << n;
  }
}

TEST(Care, StabilizableButUncontrollableStableModeIsAccepted) {
  // The mode -1 is uncontrollable but stable; the unstable mode 2 is controllable.
  // Decoupled: x22 from the scalar closed form with a = 2, b = 1, q = 1, r = 1;
  // x11 from the Lyapunov equation -2 x11 + 1 = 0; x12 from (-1 + 2 - x22) x12 = 0.
  MatrixXd A(2, 2), B(2, 1);
  A << -1, 0, 0, 2;
  B << 0, 1;
  const auto s = control::solve_care(A, B, MatrixXd::Identity(2, 2), riccati_scalar(1.0));
  EXPECT_NEAR(s.X(0, 0), 0.5, 1e-13);
  EXPECT_NEAR(s.X(1, 1), 2.0 + std::sqrt(5.0), 1e-12);
  EXPECT_NEAR(s.X(0, 1), 0.0, 1e-12);
}

TEST(Care, F4cTwelveStatesMatchesPotter) {
  // The benchmark problem (tests/bench/control_bench.cpp): Q = I, R = I except the thrust weight
  // 1e-8 N^-2.  Position integrators make the Hamiltonian nearly singular: the accuracy case.
  const aero::LinearModel& m = test_f4c::f4c().full;
  const Eigen::Index n = m.A.rows(), nu = m.B.cols();
  ASSERT_EQ(n, 12);
  MatrixXd R = MatrixXd::Identity(nu, nu);
  for (std::size_t j = 0; j < m.inputs.size(); ++j)
    if (m.inputs[j] == "thrust") R(static_cast<Eigen::Index>(j), static_cast<Eigen::Index>(j)) = 1e-8;
  const MatrixXd Q = MatrixXd::Identity(n, n);
  const auto s = control::solve_care(m.A, m.B, Q, R);
  EXPECT_LT(s.relative_residual, 1e-13);
  const MatrixXd G = m.B * R.inverse() * m.B.transpose();
  EXPECT_TRUE(hurwitz(m.A - G * s.X));
  MatrixXd H(2 * n, 2 * n);
  H << m.A, -G, -Q, -m.A.transpose();
  Eigen::ComplexEigenSolver<MatrixXd> es(H);
  Eigen::MatrixXcd U(2 * n, n);
  int k = 0;
  for (int i = 0; i < 2 * n; ++i)
    if (es.eigenvalues()(i).real() < 0) U.col(k++) = es.eigenvectors().col(i);
  ASSERT_EQ(k, n);
  const MatrixXd X_potter = (U.bottomRows(n) * U.topRows(n).partialPivLu().inverse()).real();
  EXPECT_LT((s.X - X_potter).norm(), 1e-8 * s.X.norm());
}

TEST(RiccatiErrors, NearlyUncontrollableUnstableModeIsRejected) {
  // A = diag(1, -1), B = [e; 1]: at lambda = 1, [A - I, B] = [[0, 0, e], [0, -2, 1]], whose singular
  // values are the square roots of the eigenvalues of [[e^2, e], [e, 5]]: sigma_min = 2 e / sqrt 5 to
  // first order.  e = 1e-12: below the PBH threshold 1e-9 |[A, B]|_2 (~2.3e-9), rejected;
  // e = 1e-6 is clearly controllable (the bound of the QR shortcut decides), solved.
  MatrixXd A(2, 2), B(2, 1);
  A << 1, 0, 0, -1;
  B << 1e-12, 1;
  const std::string msg = riccati_message_of([&] { control::solve_care(A, B, MatrixXd::Identity(2, 2), riccati_scalar(1.0)); });
  EXPECT_NE(msg.find("not stabilizable"), std::string::npos) << msg;
  EXPECT_NE(msg.find("8.94"), std::string::npos) << msg;  // 2e-12 / sqrt 5 = 8.944e-13
  B(0, 0) = 1e-6;
  const auto s = control::solve_care(A, B, MatrixXd::Identity(2, 2), riccati_scalar(1.0));
  EXPECT_TRUE(hurwitz(A - B * B.transpose() * s.X));
  EXPECT_LT(s.relative_residual, 1e-10);
}

TEST(Dare, ScalarMatchesClosedForm) {
  for (const double a : {0.5, 1.0, -1.8, 3.0}) {
    const double b = 0.6, q = 2.0, r = 0.3;
    const auto s = control::solve_dare(riccati_scalar(a), riccati_scalar(b), riccati_scalar(q), riccati_scalar(r));
    const double p = r - q * b * b - a * a * r;
    const double x = (-p + std::sqrt(p * p + 4.0 * b * b * q * r)) / (2.0 * b * b);
    EXPECT_NEAR(s.X(0, 0), x, 1e-13 * x) << "a = " << a;
    EXPECT_LT(s.relative_residual, 1e-14);
  }
}

// An unstable mode that Q does not weight ((Q, A) not detectable, but no
// unobservable mode on the unit circle, so a stabilizing solution exists):
// the doubling from H_0 = Q stayed on the solution that leaves the mode alone
// and the solver refused (a review). Closed form, scalar a = 1.5, b = 1,
// q = 0, r = 1: x = a^2 x r / (r + b^2 x) gives x = (a^2 - 1) r / b^2 = 1.25,
// the closed-loop pole a r / (r + b^2 x) = 2/3 (the mirror image 1/a).
TEST(Dare, AnUnweightedUnstableModeGetsTheStabilizingSolution) {
  const auto s = control::solve_dare(riccati_scalar(1.5), riccati_scalar(1.0), riccati_scalar(0.0),
                                     riccati_scalar(1.0));
  EXPECT_NEAR(s.X(0, 0), 1.25, 1e-13);
  EXPECT_LT(s.relative_residual, 1e-14);
  // Two states, the unstable one (1.02) unweighted: the stabilizing solution is
  // the limit of the Riccati recursion from above (value iteration from a
  // terminal weight larger than it converges to it: a second method).
  MatrixXd A(2, 2), B(2, 1), Q(2, 2), R(1, 1);
  A << 1.02, 0.0, 0.0, 0.9;
  B << 1.0, 1.0;
  Q << 0.0, 0.0, 0.0, 1.0;
  R << 1.0;
  const auto x = control::solve_dare(A, B, Q, R);
  EXPECT_LT(x.relative_residual, 1e-13);
  const MatrixXd K = (R + B.transpose() * x.X * B).inverse() * B.transpose() * x.X * A;
  EXPECT_TRUE(schur_stable(A - B * K));
  const auto rec = control::riccati_recursion(A, B, Q, R, 1e3 * MatrixXd::Identity(2, 2), 4000);
  EXPECT_LT((rec.S[0] - x.X).norm(), 1e-9 * x.X.norm()) << rec.S[0] << "\n" << x.X;
  // The mode on the unit circle and unweighted: no stabilizing solution, and
  // the fallback must not invent one.
  A(0, 0) = 1.0;
  EXPECT_THROW(control::solve_dare(A, B, Q, R), std::runtime_error);
}

TEST(Dare, RandomSystemsResidualAndStability) {
  for (int n = 4; n <= 12; ++n) {
    const int m = 1 + n % 3;
    const Problem p = random_problem(n, m, 1.2, 200u + static_cast<unsigned>(n));
    const auto s = control::solve_dare(p.A, p.B, p.Q, p.R);
    EXPECT_LT(s.relative_residual, 1e-13) << "n = " << n;
    const MatrixXd K = (p.R + p.B.transpose() * s.X * p.B).inverse() * p.B.transpose() * s.X * p.A;
    EXPECT_TRUE(schur_stable(p.A - p.B * K)) << "n = " << n;
    EXPECT_LT(s.iterations, 40);
  }
}

TEST(RiccatiRecursion, MatchesBatchLeastSquares) {
  // J = x_N^T Qf x_N + sum (x_k^T Q x_k + u_k^T R u_k) with x = Phi x0 + Gamma u
  // stacked over k = 0..N is a quadratic in u; its minimum over u is x0^T S_0 x0,
  // attained at u* = -(Gamma^T Qbar Gamma + Rbar)^{-1} Gamma^T Qbar Phi x0.
  const int n = 3, m = 2, N = 6;
  const Problem p = random_problem(n, m, 1.3, 7u);
  MatrixXd Qf = MatrixXd::Identity(n, n) * 2.0;
  const auto rec = control::riccati_recursion(p.A, p.B, p.Q, p.R, Qf, N);
  ASSERT_EQ(rec.S.size(), static_cast<std::size_t>(N + 1));
  ASSERT_EQ(rec.K.size(), static_cast<std::size_t>(N));

  MatrixXd Phi = MatrixXd::Zero((N + 1) * n, n), Gamma = MatrixXd::Zero((N + 1) * n, N * m);
  MatrixXd Qbar = MatrixXd::Zero((N + 1) * n, (N + 1) * n), Rbar = MatrixXd::Zero(N * m, N * m);
  MatrixXd Ak = MatrixXd::Identity(n, n);
  for (int k = 0; k <= N; ++k) {
    Phi.middleRows(k * n, n) = Ak;
    Ak = p.A * Ak;
    for (int j = 0; j < k; ++j) {
      MatrixXd Apow = MatrixXd::Identity(n, n);
      for (int i = 0; i < k - 1 - j; ++i) Apow = p.A * Apow;
      Gamma.block(k * n, j * m, n, m) = Apow * p.B;
    }
    Qbar.block(k * n, k * n, n, n) = k == N ? Qf : p.Q;
  }
  for (int k = 0; k < N; ++k) Rbar.block(k * m, k * m, m, m) = p.R;
  const MatrixXd Hq = Gamma.transpose() * Qbar * Gamma + Rbar;
  const MatrixXd Fq = Gamma.transpose() * Qbar * Phi;
  const MatrixXd S0_batch = Phi.transpose() * Qbar * Phi - Fq.transpose() * Hq.ldlt().solve(Fq);
  EXPECT_LT((rec.S[0] - S0_batch).norm(), 1e-10 * S0_batch.norm());
  // The first control of the batch solution is -K_0 x0 for every x0.
  const MatrixXd U_batch = -Hq.ldlt().solve(Fq);  // (N m) x n
  EXPECT_LT((U_batch.topRows(m) + rec.K[0]).norm(), 1e-10 * (1 + rec.K[0].norm()));
  EXPECT_EQ(rec.S[N], Qf);
}

TEST(RiccatiRecursion, LongHorizonConvergesToDare) {
  const Problem p = random_problem(5, 2, 1.2, 11u);
  const auto s = control::solve_dare(p.A, p.B, p.Q, p.R);
  const auto rec = control::riccati_recursion(p.A, p.B, p.Q, p.R, MatrixXd::Zero(5, 5), 400);
  EXPECT_LT((rec.S[0] - s.X).norm(), 1e-10 * s.X.norm());
  const MatrixXd K = (p.R + p.B.transpose() * s.X * p.B).inverse() * p.B.transpose() * s.X * p.A;
  EXPECT_LT((rec.K[0] - K).norm(), 1e-10 * K.norm());
  // Near the end of the horizon the gains are far from steady state.
  EXPECT_GT((rec.K[399] - K).norm(), 1e-3 * K.norm());
}

// The stabilizability test is scale-free. Two of its old false alarms
// (an external review): the F-4C's ZOH model at 1 kHz, where A_d - I and B_d
// shrink with dt (it was "not stabilizable": eigenvalue 1, PBH 9e-10 against
// a floor of 1e-9), and the same continuous plant with time in kiloseconds,
// A' = A / c, B' = B / c, whose CARE solution is X' = c X with the same gain
// (multiply the CARE by c: Y = X' / c solves the original one) — closed forms.
TEST(Riccati, StabilizabilityDoesNotDependOnTheSampleRateOrTheTimeUnit) {
  const aero::LinearModel& m = test_f4c::f4c().full;
  const Eigen::Index n = m.A.rows(), nu = m.B.cols();
  MatrixXd R = MatrixXd::Identity(nu, nu);
  for (std::size_t j = 0; j < m.inputs.size(); ++j)
    if (m.inputs[j] == "thrust") R(static_cast<Eigen::Index>(j), static_cast<Eigen::Index>(j)) = 1e-8;
  const MatrixXd Q = MatrixXd::Identity(n, n);
  for (const double dt : {1e-2, 1e-3, 2e-4}) {
    const control::ZohMatrices d = control::zoh_matrices(m.A, m.B, dt);
    const auto s = control::solve_dare(d.Ad, d.Bd, Q * dt, R * dt);
    const MatrixXd K = (R * dt + d.Bd.transpose() * s.X * d.Bd).ldlt().solve(d.Bd.transpose() * s.X * d.Ad);
    const Eigen::VectorXcd z = (d.Ad - d.Bd * K).eigenvalues();
    EXPECT_LT(z.cwiseAbs().maxCoeff(), 1.0) << "dt " << dt;
  }
  const double c = 1000.0;
  const auto s1 = control::solve_care(m.A, m.B, Q, R);
  const auto sc = control::solve_care(m.A / c, m.B / c, Q, R);
  EXPECT_LT((sc.X - c * s1.X).norm(), 1e-8 * c * s1.X.norm());
  const MatrixXd K1 = R.ldlt().solve(m.B.transpose() * s1.X), Kc = R.ldlt().solve((m.B / c).transpose() * sc.X);
  EXPECT_LT((Kc - K1).norm(), 1e-8 * K1.norm());
}

// Weights 1e300 apart: a clear error naming the range (it was "relative
// residual nan" for the CARE, and "an unobservable mode on the unit circle" for
// a DARE whose closed loop is within rounding of the open loop). Weights 1e60
// apart still solve: the scalar CARE's closed form x = (a + sqrt(a^2 + b^2 q / r)) r / b^2.
TEST(RiccatiErrors, WeightsBeyondDoublePrecisionsRangeAreNamed) {
  const MatrixXd one = riccati_scalar(1.0);
  for (const auto& qr : {std::pair{1e300, 1.0}, std::pair{1.0, 1e-300}, std::pair{1.0, 1e300}}) {
    const double q = qr.first, r = qr.second;  // not a structured binding: clang 14 cannot capture one
    for (const bool discrete : {false, true}) {
      const std::string msg = riccati_message_of([&] {
        if (discrete) {
          control::solve_dare(one, one, riccati_scalar(q), riccati_scalar(r));
        } else {
          control::solve_care(one, one, riccati_scalar(q), riccati_scalar(r));
        }
      });
      EXPECT_NE(msg.find("orders of magnitude"), std::string::npos) << "q " << q << " r " << r << ": " << msg;
    }
  }
  const auto s = control::solve_care(one, one, riccati_scalar(1e60), one);
  EXPECT_NEAR(s.X(0, 0), 1.0 + std::sqrt(1.0 + 1e60), 1e-12 * 1e30);
}

TEST(RiccatiErrors, NotStabilizableIsRejected) {
  MatrixXd A(2, 2), B(2, 1);
  A << 1, 0, 0, -1;  // the unstable mode 1 is not reached by B
  B << 0, 1;
  const std::string msg = riccati_message_of([&] { control::solve_care(A, B, MatrixXd::Identity(2, 2), riccati_scalar(1.0)); });
  EXPECT_NE(msg.find("not stabilizable"), std::string::npos) << msg;
  EXPECT_THROW(control::solve_care(A, B, MatrixXd::Identity(2, 2), riccati_scalar(1.0)), std::invalid_argument);
  MatrixXd Ad(2, 2);
  Ad << 1.5, 0, 0, 0.5;
  EXPECT_THROW(control::solve_dare(Ad, B, MatrixXd::Identity(2, 2), riccati_scalar(1.0)), std::invalid_argument);
  // The same modes are fine when the unstable one is controlled.
  MatrixXd B2(2, 1);
  B2 << 1, 0;
  EXPECT_NO_THROW(control::solve_care(A, B2, MatrixXd::Identity(2, 2), riccati_scalar(1.0)));
  EXPECT_NO_THROW(control::solve_dare(Ad, B2, MatrixXd::Identity(2, 2), riccati_scalar(1.0)));
  // Marginal modes count: an uncontrolled integrator is not stabilizable.
  MatrixXd Ai = MatrixXd::Zero(2, 2);
  Ai(1, 1) = -1.0;
  EXPECT_THROW(control::solve_care(Ai, B, MatrixXd::Identity(2, 2), riccati_scalar(1.0)), std::invalid_argument);
}

TEST(RiccatiErrors, RNotPositiveDefiniteIsRejected) {
  MatrixXd A(2, 2), B(2, 2);
  A << 0, 1, -1, 0;
  B = MatrixXd::Identity(2, 2);
  MatrixXd R_indef(2, 2), R_asym(2, 2);
  R_indef << 1, 2, 2, 1;  // eigenvalues 3, -1
  R_asym << 1, 0.5, 0, 1;
  for (const MatrixXd& R : {MatrixXd(MatrixXd::Zero(2, 2)), MatrixXd(-MatrixXd::Identity(2, 2)), R_indef}) {
    const std::string msg = riccati_message_of([&] { control::solve_care(A, B, MatrixXd::Identity(2, 2), R); });
    EXPECT_NE(msg.find("R must be positive definite"), std::string::npos) << msg;
    EXPECT_THROW(control::solve_dare(A, B, MatrixXd::Identity(2, 2), R), std::invalid_argument);
    EXPECT_THROW(control::riccati_recursion(A, B, MatrixXd::Identity(2, 2), R, MatrixXd::Identity(2, 2), 3),
                 std::invalid_argument);
  }
  const std::string msg = riccati_message_of([&] { control::solve_care(A, B, MatrixXd::Identity(2, 2), R_asym); });
  EXPECT_NE(msg.find("R must be symmetric"), std::string::npos) << msg;
}

TEST(RiccatiErrors, BadQSizesAndValuesAreRejected) {
  MatrixXd A(2, 2), B(2, 1), Q_neg(2, 2);
  A << 0, 1, 0, 0;
  B << 0, 1;
  Q_neg << 1, 0, 0, -0.1;
  const MatrixXd I2 = MatrixXd::Identity(2, 2);
  EXPECT_NE(riccati_message_of([&] { control::solve_care(A, B, Q_neg, riccati_scalar(1)); }).find("Q must be positive semidefinite"),
            std::string::npos);
  EXPECT_NE(riccati_message_of([&] { control::solve_care(A, B, MatrixXd::Identity(3, 3), riccati_scalar(1)); }).find("Q is 3x3"),
            std::string::npos);
  EXPECT_NE(riccati_message_of([&] { control::solve_care(A, B, I2, I2); }).find("R is 2x2"), std::string::npos);
  EXPECT_NE(riccati_message_of([&] { control::solve_dare(MatrixXd::Zero(2, 3), B, I2, riccati_scalar(1)); }).find("A is 2x3"),
            std::string::npos);
  MatrixXd A_nan = A;
  A_nan(0, 1) = std::numeric_limits<double>::quiet_NaN();
  EXPECT_NE(riccati_message_of([&] { control::solve_dare(A_nan, B, I2, riccati_scalar(1)); }).find("A has a non-finite"),
            std::string::npos);
  EXPECT_THROW(control::riccati_recursion(A, B, I2, riccati_scalar(1), I2, 0), std::invalid_argument);
  EXPECT_THROW(control::riccati_recursion(A, B, I2, riccati_scalar(1), Q_neg, 5), std::invalid_argument);
}

TEST(RiccatiErrors, UnobservableImaginaryAxisModeHasNoStabilizingSolution) {
  // Double integrator with Q = 0: the Hamiltonian's eigenvalues are all at 0,
  // the minimal-cost solution X = 0 does not stabilize.
  MatrixXd A(2, 2), B(2, 1);
  A << 0, 1, 0, 0;
  B << 0, 1;
  const std::string msg = riccati_message_of([&] { control::solve_care(A, B, MatrixXd::Zero(2, 2), riccati_scalar(1.0)); });
  EXPECT_NE(msg.find("imaginary axis"), std::string::npos) << msg;
  EXPECT_THROW(control::solve_care(A, B, MatrixXd::Zero(2, 2), riccati_scalar(1.0)), std::runtime_error);
  // Discrete: x_{k+1} = x_k + u_k with q = 0: X = 0, closed loop 1 (on the unit circle).
  EXPECT_THROW(control::solve_dare(riccati_scalar(1.0), riccati_scalar(1.0), riccati_scalar(0.0), riccati_scalar(1.0)), std::runtime_error);
}

}  // namespace
