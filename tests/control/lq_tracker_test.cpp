// Tests for control/lq_tracker.h (seed 001 section 2, eqs. (1)-(9)) against
// independent truth:
//  - scalar system, constant reference, horizons N = 1 and 2: the optimal
//    u_0 minimized by hand (derivative of the quadratic cost set to zero);
//  - the batch least-squares solution of the same finite-horizon problem
//    (stacked X = Phi x0 + Gamma U, one linear solve of the normal equations,
//    no Riccati equation): the u sequence, every gain K_k and feedforward
//    (from the tail problems starting at k), and the optimal cost;
//  - the Riccati part against riccati_recursion() (riccati.h);
//  - long horizon: K_0 -> dlqr gain, v_0 -> (I - (A-BK)^T)^{-1} Q xbar, and the
//    scalar steady state q xbar / (1 - a_cl) with the DARE root from the
//    quadratic formula;
//  - the paper's printed equations: (3)-(4) with r_k = S_k^{-1} v_k, the
//    corrected (7) (r_{k+1} on the right) reproduces r_k, the printed (7)
//    (r_k on both sides) does not; (8) for a free-motion reference; (9) in the
//    paper's form u = -W (x - xbar) when A xbar = xbar;
//  - the F-4C (worlds/aircraft/f4c.yaml trimmed at its reference condition,
//    linearized, ZOH dt = 0.02 s): the 12-state model with the three moment
//    controls fails the PBH rank test (rank computed here by SVD) and
//    solve_dare throws; the finite-horizon tracker on it and the steady-state
//    tracker on the 8-state attitude model track theta +5 deg, phi +10 deg;
//  - bad input gives std::invalid_argument / std::domain_error naming the argument.
#include "aero/eigen_dense.h"
#include "tests/test_constants.h"

#include "control/lq_tracker.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#ifndef AEROBULLET_SOURCE_DIR
#define AEROBULLET_SOURCE_DIR "."
#endif

#include "aero/aircraft_loader.h"
#include "aero/linearize.h"
#include "aero/perturbation_model.h"
#include "aero/trim.h"
#include "control/discretize.h"
#include "control/lqr.h"
#include "control/riccati.h"

namespace {

using Eigen::MatrixXd;
using Eigen::VectorXd;

MatrixXd scalar(double v) { return MatrixXd::Constant(1, 1, v); }
VectorXd vec1(double v) { return VectorXd::Constant(1, v); }

template <class F>
std::string message_of(F&& f) {
  try {
    f();
  } catch (const std::exception& e) {
    return e.what();
  }
  return "(no exception)";
}

struct Random {
  std::mt19937 gen;
  std::normal_distribution<double> N01{0.0, 1.0};
  explicit Random(unsigned seed) : gen(seed) {}
  MatrixXd randn(Eigen::Index r, Eigen::Index c) {
    MatrixXd M(r, c);
    for (Eigen::Index j = 0; j < c; ++j)
      for (Eigen::Index i = 0; i < r; ++i) M(i, j) = N01(gen);
    return M;
  }
  MatrixXd psd(Eigen::Index n, Eigen::Index rank) {
    const MatrixXd C = randn(rank, n);
    return C.transpose() * C;
  }
  MatrixXd pd(Eigen::Index n) { return psd(n, n) + 0.2 * MatrixXd::Identity(n, n); }
};

// The batch solution of  min sum_{k=0}^{N-1} (x_{k+1} - xbar_{k+1})^T Q_{k+1} (.) + u_k^T R_k u_k
// with x_{k} = A^k x0 + sum_{j<k} A^{k-1-j} B u_j stacked as X = Phi x0 + Gamma U
// (X = [x_1..x_N], U = [u_0..u_{N-1}]).  U* solves (Gamma^T Qb Gamma + Rb) U = Gamma^T Qb (Xbar - Phi x0).
struct Batch {
  MatrixXd Phi, Gamma, Qb, Rb, H;  // H = Gamma^T Qb Gamma + Rb
  VectorXd Xbar;
};

Batch batch(const MatrixXd& A, const MatrixXd& B, const std::vector<MatrixXd>& Q_seq,
            const std::vector<MatrixXd>& R_seq, const std::vector<VectorXd>& x_ref) {
  const Eigen::Index n = A.rows(), m = B.cols();
  const auto N = static_cast<Eigen::Index>(R_seq.size());
  Batch b;
  b.Phi = MatrixXd::Zero(n * N, n);
  b.Gamma = MatrixXd::Zero(n * N, m * N);
  b.Qb = MatrixXd::Zero(n * N, n * N);
  b.Rb = MatrixXd::Zero(m * N, m * N);
  b.Xbar = VectorXd::Zero(n * N);
  MatrixXd Ak = MatrixXd::Identity(n, n);
  for (Eigen::Index k = 1; k <= N; ++k) {
    Ak = A * Ak;  // A^k
    b.Phi.block(n * (k - 1), 0, n, n) = Ak;
    MatrixXd Ap = MatrixXd::Identity(n, n);  // A^{k-1-j}, j from k-1 down to 0
    for (Eigen::Index j = k - 1; j >= 0; --j) {
      b.Gamma.block(n * (k - 1), m * j, n, m) = Ap * B;
      Ap = A * Ap;
    }
    b.Qb.block(n * (k - 1), n * (k - 1), n, n) = Q_seq[static_cast<std::size_t>(k)];
    b.Rb.block(m * (k - 1), m * (k - 1), m, m) = R_seq[static_cast<std::size_t>(k - 1)];
    b.Xbar.segment(n * (k - 1), n) = x_ref[static_cast<std::size_t>(k)];
  }
  b.H = b.Gamma.transpose() * b.Qb * b.Gamma + b.Rb;
  return b;
}

VectorXd batch_u(const Batch& b, const VectorXd& x0) {
  return b.H.ldlt().solve(b.Gamma.transpose() * b.Qb * (b.Xbar - b.Phi * x0));
}

double batch_cost(const Batch& b, const VectorXd& x0, const VectorXd& U) {
  const VectorXd e = b.Phi * x0 + b.Gamma * U - b.Xbar;
  return e.dot(b.Qb * e) + U.dot(b.Rb * U);
}

// ---------------------------------------------------------------- scalar, by hand

TEST(LqTrackerScalar, OneStepMatchesHandMinimization) {
  // N = 1: min qf (a x0 + b u - xb)^2 + r u^2  =>  u = qf b (xb - a x0) / (r + qf b^2).
  const double a = 1.3, b = 0.7, q = 2.0, r = 0.5, qf = 3.0, xb = 1.5, x0 = -0.4;
  const auto t = control::lq_tracker(scalar(a), scalar(b), scalar(q), scalar(r), scalar(qf), 1,
                                     {vec1(0.0), vec1(xb)});
  const double u_hand = qf * b * (xb - a * x0) / (r + qf * b * b);
  EXPECT_NEAR(t.control(0, vec1(x0))(0), u_hand, 1e-14);
  EXPECT_NEAR(t.K[0](0, 0), qf * b * a / (r + qf * b * b), 1e-14);
  EXPECT_NEAR(t.u_ff[0](0), qf * b * xb / (r + qf * b * b), 1e-14);
  const double x1 = a * x0 + b * u_hand;
  EXPECT_NEAR(t.optimal_cost(vec1(x0)), qf * (x1 - xb) * (x1 - xb) + r * u_hand * u_hand, 1e-13);
}

TEST(LqTrackerScalar, TwoStepsMatchHandMinimization) {
  // N = 2, constant reference xb: J = q (x1 - xb)^2 + qf (x2 - xb)^2 + r u0^2 + r u1^2.
  // Inner minimum over u1: sigma (a x1 - xb)^2, sigma = r qf / (r + qf b^2).
  // d/du0 [q (x1 - xb)^2 + sigma (a x1 - xb)^2 + r u0^2] = 0 with x1 = a x0 + b u0:
  //   u0 = b [(q + sigma a) xb - (q + sigma a^2) a x0] / (r + b^2 (q + sigma a^2)).
  const double a = 0.9, b = -1.2, q = 1.7, r = 0.3, qf = 4.0, xb = -2.0, x0 = 0.8;
  const double sigma = r * qf / (r + qf * b * b);
  const double den = r + b * b * (q + sigma * a * a);
  const auto t = control::lq_tracker(scalar(a), scalar(b), scalar(q), scalar(r), scalar(qf), 2,
                                     {vec1(xb), vec1(xb), vec1(xb)});
  EXPECT_NEAR(t.K[0](0, 0), b * (q + sigma * a * a) * a / den, 1e-14);
  EXPECT_NEAR(t.u_ff[0](0), b * (q + sigma * a) * xb / den, 1e-14);
  EXPECT_NEAR(t.control(0, vec1(x0))(0), b * ((q + sigma * a) * xb - (q + sigma * a * a) * a * x0) / den, 1e-14);
  // Second step is the one-step problem: u1 = qf b (xb - a x1) / (r + qf b^2).
  const double x1 = 0.37;
  EXPECT_NEAR(t.control(1, vec1(x1))(0), qf * b * (xb - a * x1) / (r + qf * b * b), 1e-14);
}

TEST(LqTrackerScalar, LongHorizonFeedforwardTendsToTheSteadyStateClosedForm) {
  // DARE root (quadratic formula, see riccati_test): b^2 s^2 + (r - q b^2 - a^2 r) s - q r = 0;
  // k = a b s / (r + b^2 s), a_cl = a - b k; the adjoint's fixed point v = q xb / (1 - a_cl)
  // and the feedforward b v / (r + b^2 s).
  const double a = 1.1, b = 0.4, q = 1.0, r = 0.2, xb = 0.75;
  const double p = r - q * b * b - a * a * r;
  const double s = (-p + std::sqrt(p * p + 4.0 * b * b * q * r)) / (2.0 * b * b);
  const double k = a * b * s / (r + b * b * s), a_cl = a - b * k;
  const double v = q * xb / (1.0 - a_cl), uff = b * v / (r + b * b * s);
  const int N = 400;
  const auto t = control::lq_tracker(scalar(a), scalar(b), scalar(q), scalar(r), scalar(q), N,
                                     std::vector<VectorXd>(N + 1, vec1(xb)));
  EXPECT_NEAR(t.K[0](0, 0), k, 1e-12);
  EXPECT_NEAR(t.v[0](0), v, 1e-11 * std::abs(v));
  EXPECT_NEAR(t.u_ff[0](0), uff, 1e-11 * std::abs(uff));
  const auto ss = control::steady_state_lq_tracker(scalar(a), scalar(b), scalar(q), scalar(r));
  EXPECT_NEAR(ss.W(0, 0), k, 1e-12);
  EXPECT_NEAR(ss.feedforward(vec1(xb))(0), uff, 1e-12 * std::abs(uff));
  // The closed loop settles where x = a_cl x + b uff (not at xb: the input costs).
  EXPECT_GT(std::abs(b * uff / (1.0 - a_cl) - xb), 1e-3);
}

// ---------------------------------------------------------------- batch least squares

TEST(LqTrackerBatch, ConstantWeightsMatchTheStackedLeastSquaresSolution) {
  Random rnd(7);
  const Eigen::Index n = 3, m = 2;
  const int N = 8;
  const MatrixXd A = rnd.randn(n, n) * 0.7, B = rnd.randn(n, m);  // A may be unstable
  const MatrixXd Q = rnd.psd(n, 2), R = rnd.pd(m), Qf = rnd.pd(n);
  std::vector<VectorXd> x_ref;
  for (int k = 0; k <= N; ++k) x_ref.push_back(rnd.randn(n, 1));
  const VectorXd x0 = rnd.randn(n, 1);
  const auto t = control::lq_tracker(A, B, Q, R, Qf, N, x_ref);

  std::vector<MatrixXd> Qs(N + 1, Q), Rs(N, R);
  Qs[N] = Qf;
  const Batch bt = batch(A, B, Qs, Rs, x_ref);
  const VectorXd U = batch_u(bt, x0);
  // Closed loop with the tracker's law reproduces the batch optimum.
  VectorXd x = x0, U_tr(m * N);
  for (int k = 0; k < N; ++k) {
    const VectorXd u = t.control(k, x);
    U_tr.segment(m * k, m) = u;
    x = A * x + B * u;
  }
  EXPECT_LT((U_tr - U).norm(), 1e-9 * U.norm());
  const double J = batch_cost(bt, x0, U);
  EXPECT_NEAR(t.optimal_cost(x0), J, 1e-9 * J);
  EXPECT_NEAR(batch_cost(bt, x0, U_tr), J, 1e-9 * J);

  // Every K_k and u_ff[k]: the tail problem from step k (horizon N - k) is affine in x_k,
  // U_tail = -Kb x_k + U_ff; its first m rows are u_k.
  for (int k = 0; k < N; ++k) {
    std::vector<VectorXd> ref_tail(x_ref.begin() + k, x_ref.end());
    std::vector<MatrixXd> Q_tail(Qs.begin() + k, Qs.end()), R_tail(Rs.begin() + k, Rs.end());
    const Batch tail = batch(A, B, Q_tail, R_tail, ref_tail);
    const MatrixXd Kb = tail.H.ldlt().solve(tail.Gamma.transpose() * tail.Qb * tail.Phi);
    const VectorXd Uff = tail.H.ldlt().solve(tail.Gamma.transpose() * tail.Qb * tail.Xbar);
    EXPECT_LT((t.K[k] - Kb.topRows(m)).norm(), 1e-9 * (1 + Kb.norm())) << "k = " << k;
    EXPECT_LT((t.u_ff[k] - Uff.head(m)).norm(), 1e-9 * (1 + Uff.norm())) << "k = " << k;
  }

  // The Riccati part is the regulator's (riccati.h): same S and K.
  const auto rr = control::riccati_recursion(A, B, Q, R, Qf, N);
  for (int k = 0; k < N; ++k) EXPECT_LT((rr.K[k] - t.K[k]).norm(), 1e-12 * (1 + rr.K[k].norm()));
  for (int k = 0; k <= N; ++k) EXPECT_LT((rr.S[k] - t.S[k]).norm(), 1e-12 * (1 + rr.S[k].norm()));
}

TEST(LqTrackerBatch, TimeVaryingWeightsMatchTheStackedLeastSquaresSolution) {
  Random rnd(11);
  const Eigen::Index n = 4, m = 2;
  const int N = 6;
  const MatrixXd A = rnd.randn(n, n) * 0.5, B = rnd.randn(n, m);
  std::vector<MatrixXd> Qs, Rs;
  std::vector<VectorXd> x_ref;
  for (int k = 0; k <= N; ++k) {
    Qs.push_back(rnd.psd(n, 1 + k % 3));
    x_ref.push_back(rnd.randn(n, 1));
  }
  for (int k = 0; k < N; ++k) Rs.push_back(rnd.pd(m));
  const VectorXd x0 = rnd.randn(n, 1);
  const auto t = control::lq_tracker(A, B, Qs, Rs, x_ref);
  const Batch bt = batch(A, B, Qs, Rs, x_ref);
  const VectorXd U = batch_u(bt, x0);
  VectorXd x = x0, U_tr(m * N);
  for (int k = 0; k < N; ++k) {
    U_tr.segment(m * k, m) = t.control(k, x);
    x = A * x + B * U_tr.segment(m * k, m);
  }
  EXPECT_LT((U_tr - U).norm(), 1e-9 * U.norm());
  const double J = batch_cost(bt, x0, U);
  EXPECT_NEAR(t.optimal_cost(x0), J, 1e-9 * J);
}

// ---------------------------------------------------------------- long horizon, steady state

// A 3-state model with an integrator (third state integrates the first; its column of A is zero).
void integrator_model(MatrixXd& Ad, MatrixXd& Bd) {
  MatrixXd A(3, 3), B(3, 2);
  A << -1.0, 0.5, 0.0,
        0.2, -2.0, 0.0,
        1.0, 0.0, 0.0;
  B << 1.0, 0.0,
       0.3, 1.0,
       0.0, 0.0;
  const auto z = control::zoh_matrices(A, B, 0.1);
  Ad = z.Ad;
  Bd = z.Bd;
}

TEST(LqTrackerSteadyState, LongHorizonTendsToDlqrAndTheAdjointFixedPoint) {
  MatrixXd A, B;
  integrator_model(A, B);
  const MatrixXd Q = MatrixXd::Identity(3, 3), R = 0.5 * MatrixXd::Identity(2, 2);
  const VectorXd xbar = (VectorXd(3) << 0.3, -0.2, 1.0).finished();
  const int N = 2000;
  const auto t = control::lq_tracker(A, B, Q, R, Q, N, std::vector<VectorXd>(N + 1, xbar));
  const auto d = control::dlqr(A, B, Q, R);
  const auto ss = control::steady_state_lq_tracker(A, B, Q, R);
  EXPECT_LT((t.K[0] - d.K).norm(), 1e-10 * d.K.norm());
  EXPECT_LT((ss.W - d.K).norm(), 1e-14 * d.K.norm());
  // v = (I - (A - B K)^T)^{-1} Q xbar, solved here directly.
  const VectorXd v = (MatrixXd::Identity(3, 3) - (A - B * d.K).transpose()).lu().solve(Q * xbar);
  EXPECT_LT((t.v[0] - v).norm(), 1e-9 * v.norm());
  EXPECT_LT((t.u_ff[0] - ss.feedforward(xbar)).norm(), 1e-9 * ss.feedforward(xbar).norm());
  // The end of the horizon differs (terminal effect): the comparison can fail.
  EXPECT_GT((t.u_ff[N - 1] - ss.feedforward(xbar)).norm(), 1e-4);
}

TEST(LqTrackerSteadyState, PaperFormWhenTheReferenceIsAZeroInputEquilibrium) {
  // xbar = e_3 (the integrator state) satisfies A xbar = xbar: then v = S xbar and
  // H xbar = W xbar, the paper's (9) u = -W (x - xbar).
  MatrixXd A, B;
  integrator_model(A, B);
  const VectorXd xbar = (VectorXd(3) << 0.0, 0.0, 2.5).finished();
  ASSERT_LT((A * xbar - xbar).norm(), 1e-14);
  const MatrixXd Q = MatrixXd::Identity(3, 3), R = 0.5 * MatrixXd::Identity(2, 2);
  const auto ss = control::steady_state_lq_tracker(A, B, Q, R);
  const VectorXd x = (VectorXd(3) << 0.1, -0.4, 0.7).finished();
  EXPECT_LT((ss.control(x, xbar) - (-ss.W * (x - xbar))).norm(), 1e-12);
  // A reference that is not an equilibrium: the general form differs from the paper's.
  const VectorXd xbar2 = (VectorXd(3) << 0.5, 0.0, 2.5).finished();
  EXPECT_GT((ss.control(x, xbar2) - (-ss.W * (x - xbar2))).norm(), 1e-3);
}

TEST(LqTrackerSteadyState, NoSteadyStateAtZEqualsOne) {
  // A pure integrator that the input cannot reach: PBH fails in solve_dare.
  const std::string m1 =
      message_of([] { control::steady_state_lq_tracker(scalar(1.0), scalar(0.0), scalar(1.0), scalar(1.0)); });
  EXPECT_NE(m1.find("not stabilizable"), std::string::npos) << m1;
  // The adjoint map itself at z = 1 (integrator left without feedback): v_k grows by q xbar per step.
  const std::string m2 = message_of([] { control::steady_state_adjoint_gain(scalar(1.0), scalar(1.0)); });
  EXPECT_NE(m2.find("z = 1"), std::string::npos) << m2;
  EXPECT_THROW(control::steady_state_adjoint_gain(scalar(1.0), scalar(1.0)), std::domain_error);
  // ... and the finite-horizon v_0 indeed grows linearly: v_0 = (N + 1) q xbar for a = 1, b = 0.
  const int N = 50;
  const auto t = control::lq_tracker(scalar(1.0), scalar(0.0), scalar(1.0), scalar(1.0), scalar(1.0), N,
                                     std::vector<VectorXd>(N + 1, vec1(2.0)));
  EXPECT_NEAR(t.v[0](0), (N + 1) * 2.0, 1e-12);
  // Just inside the unit circle the map exists: 1 / (1 - 0.5) = 2.
  EXPECT_NEAR(control::steady_state_adjoint_gain(scalar(0.5), scalar(1.0))(0, 0), 2.0, 1e-15);
}

// ---------------------------------------------------------------- the paper's printed equations

TEST(LqTrackerPaper, Equation7HoldsWithRkPlusOneOnTheRight) {
  Random rnd(3);
  const Eigen::Index n = 3, m = 1;
  const int N = 10;
  const MatrixXd A = rnd.randn(n, n) * 0.6 + MatrixXd::Identity(n, n), B = rnd.randn(n, m);
  const MatrixXd P = rnd.pd(n), Qu = rnd.pd(m);  // paper P (state), Q (input); P > 0 so K_k > 0
  std::vector<VectorXd> x_ref;
  for (int k = 0; k <= N; ++k) x_ref.push_back(rnd.randn(n, 1));
  const auto t = control::lq_tracker(A, B, P, Qu, P, N, x_ref);
  const auto r = control::reference_centers(t);
  const MatrixXd Ainv = A.inverse(), I = MatrixXd::Identity(n, n);
  // Corrected (7): r_N = xbar_N, r_k = (I - K_k^{-1} P) F^{-1} r_{k+1} + K_k^{-1} P xbar_k,
  // paper K_k = our S_k, computed here from the paper's formula.
  VectorXd r_paper = x_ref[N];
  EXPECT_LT((r[N] - r_paper).norm(), 1e-12);
  double printed_diff = 0.0;
  for (int k = N - 1; k >= 0; --k) {
    const MatrixXd KinvP = t.S[k].lu().solve(P);
    r_paper = (I - KinvP) * Ainv * r_paper + KinvP * x_ref[k];
    EXPECT_LT((r[k] - r_paper).norm(), 1e-9 * (1 + r_paper.norm())) << "k = " << k;
    // Printed (7), r_k on both sides: r_k = (I - (I - K^{-1} P) F^{-1})^{-1} K^{-1} P xbar_k.
    const VectorXd r_printed = (I - (I - KinvP) * Ainv).lu().solve(KinvP * x_ref[k]);
    printed_diff = std::max(printed_diff, (r_printed - r[k]).norm() / r[k].norm());
  }
  EXPECT_GT(printed_diff, 0.1);  // the printed form is a different (wrong) answer
  // (4) as printed: u_k = -(Q + G^T K_{k+1} G)^{-1} G^T K_{k+1} F (x_k - F^{-1} r_{k+1}).
  const VectorXd x = rnd.randn(n, 1);
  for (int k = 0; k < N; ++k) {
    const MatrixXd& S1 = t.S[k + 1];
    const MatrixXd M = Qu + B.transpose() * S1 * B;
    const VectorXd u4 = -M.lu().solve(B.transpose() * S1 * A * (x - Ainv * r[k + 1]));
    EXPECT_LT((t.control(k, x) - u4).norm(), 1e-9 * (1 + u4.norm())) << "k = " << k;
  }
}

TEST(LqTrackerPaper, Equation8ForAFreeMotionReference) {
  // xbar_{k+1} = A xbar_k (the reference obeys (1) with u = 0)  =>  r_k = xbar_k and
  // u_k = -K_k (x_k - xbar_k).
  Random rnd(5);
  const Eigen::Index n = 3, m = 2;
  const int N = 12;
  const MatrixXd A = rnd.randn(n, n) * 0.5, B = rnd.randn(n, m), Q = rnd.pd(n), R = rnd.pd(m);
  std::vector<VectorXd> x_ref{rnd.randn(n, 1)};
  for (int k = 1; k <= N; ++k) x_ref.push_back(A * x_ref.back());
  const auto t = control::lq_tracker(A, B, Q, R, Q, N, x_ref);
  const auto r = control::reference_centers(t);
  const VectorXd x = rnd.randn(n, 1);
  for (int k = 0; k < N; ++k) {
    EXPECT_LT((r[k] - x_ref[k]).norm(), 1e-10 * (1 + x_ref[k].norm())) << "k = " << k;
    EXPECT_LT((t.control(k, x) + t.K[k] * (x - x_ref[k])).norm(), 1e-10) << "k = " << k;
  }
}

// ---------------------------------------------------------------- F-4C

struct F4cModels {
  aero::LinearModel full;
  control::DiscreteStateSpace full_d;  // 12 states x 4 inputs, dt 0.02 s
};

const F4cModels& f4c_models() {
  static const F4cModels m = [] {
    const aero::Aircraft ac = aero::load_aircraft(AEROBULLET_SOURCE_DIR "/worlds/aircraft/f4c.yaml");
    aero::SixDofParams p;
    p.mass = ac.mass;
    const aero::PerturbationModel model(ac, p.g_m_s2);
    const aero::TrimResult t = aero::trim(ac, model, p, aero::reference_trim_request(ac));
    if (!t.converged) throw std::runtime_error("F-4C trim failed: " + t.message);
    F4cModels out;
    out.full = aero::linearize(model, aero::RigidBodyConstants(p), t.point);
    out.full_d = control::discretize_zoh(control::tracking_model(out.full), 0.02);
    return out;
  }();
  return m;
}

const std::vector<std::string> kMoments{"delta_e", "delta_a", "delta_r"};

// Bryson-style weights (1 / acceptable value^2): theta 2 deg, phi 5 deg, rates 0.2 rad/s,
// speeds 5 m/s; surfaces 10 deg, thrust 20 kN.  Zero on psi and the positions (not tracked).
MatrixXd f4c_state_weight(const std::vector<std::string>& states) {
  const double th = 2 * kDeg, ph = 5 * kDeg, rate = 0.2, speed = 5.0;
  std::vector<std::pair<std::string, double>> w{{"theta", 1 / (th * th)},     {"phi", 1 / (ph * ph)},
                                                {"p", 1 / (rate * rate)},     {"q", 1 / (rate * rate)},
                                                {"r", 1 / (rate * rate)},     {"u", 1 / (speed * speed)},
                                                {"v", 1 / (speed * speed)},   {"w", 1 / (speed * speed)}};
  return control::vector_by_name(states, w).asDiagonal();
}
MatrixXd f4c_input_weight(const std::vector<std::string>& inputs) {
  std::vector<std::pair<std::string, double>> w;
  for (const auto& in : inputs) w.emplace_back(in, in == "thrust" ? 1 / (2e4 * 2e4) : 1 / (100 * kDeg * kDeg));
  return control::vector_by_name(inputs, w).asDiagonal();
}

struct ClosedLoopRun {
  MatrixXd x, u;  // row k: x_k (k = 0..steps), u_k (k = 0..steps-1)
};

// x_{k+1} = Ad x_k + Bd u_k from x_0 = 0 (the trim), u_k = law(k, x_k).
template <class Law>
ClosedLoopRun simulate(const MatrixXd& Ad, const MatrixXd& Bd, int steps, Law law) {
  ClosedLoopRun r{MatrixXd::Zero(steps + 1, Ad.rows()), MatrixXd::Zero(steps, Bd.cols())};
  VectorXd x = VectorXd::Zero(Ad.rows());
  for (int k = 0; k < steps; ++k) {
    r.x.row(k) = x.transpose();
    const VectorXd u = law(k, x);
    r.u.row(k) = u.transpose();
    x = Ad * x + Bd * u;
  }
  r.x.row(steps) = x.transpose();
  return r;
}

// Surface deflections (deviation from trim) within the file's limits: elevator 25, aileron 20, rudder 30 deg.
void expect_within_surface_limits(const ClosedLoopRun& run) {
  EXPECT_LT(run.u.col(0).cwiseAbs().maxCoeff(), 25 * kDeg);
  EXPECT_LT(run.u.col(1).cwiseAbs().maxCoeff(), 20 * kDeg);
  EXPECT_LT(run.u.col(2).cwiseAbs().maxCoeff(), 30 * kDeg);
}

TEST(LqTrackerF4c, TwelveStatesWithMomentControlsAreNotStabilizable) {
  const auto sys = control::tracking_model(f4c_models().full, {}, kMoments);
  ASSERT_EQ(sys.num_states(), 12);
  ASSERT_EQ(sys.num_inputs(), 3);
  const auto z = control::zoh_matrices(sys.A, sys.B, 0.02);
  // PBH at z = 1 computed here: rank [Ad - I, Bd] < 12.  The cause: north and down are two
  // integrators of the longitudinal states (zero columns of A), so in the longitudinal part
  // z = 1 has geometric multiplicity 2, and one longitudinal input (delta_e) can reach only one.
  MatrixXd M(12, 15);
  M << z.Ad - MatrixXd::Identity(12, 12), z.Bd;
  const Eigen::VectorXd sv = Eigen::JacobiSVD<MatrixXd>(M).singularValues();
  EXPECT_LT(sv(11), 1e-12 * sv(0)) << "smallest singular value " << sv(11);
  EXPECT_GT(sv(10), 1e-6 * sv(0));  // exactly one uncontrollable direction
  for (const char* s : {"north", "down"})
    EXPECT_EQ(f4c_models().full.A.col(f4c_models().full.state_index(s)).cwiseAbs().maxCoeff(), 0.0) << s;
  const MatrixXd Q = MatrixXd::Identity(12, 12), R = MatrixXd::Identity(3, 3);
  const std::string msg = message_of([&] { control::steady_state_lq_tracker(z.Ad, z.Bd, Q, R); });
  EXPECT_NE(msg.find("not stabilizable"), std::string::npos) << msg;
  EXPECT_NE(msg.find("eigenvalue 1 + 0i"), std::string::npos) << msg;
  EXPECT_THROW(control::solve_dare(z.Ad, z.Bd, Q, R), std::invalid_argument);
  // Removing the cause either way makes it stabilizable: thrust as a second longitudinal
  // input, or dropping north (the 11-state model).
  const auto z4 = control::zoh_matrices(f4c_models().full.A, f4c_models().full.B, 0.02);
  EXPECT_NO_THROW(control::solve_dare(z4.Ad, z4.Bd, Q, MatrixXd::Identity(4, 4)));
  std::vector<std::string> no_north = f4c_models().full.states;
  no_north.erase(no_north.begin() + f4c_models().full.state_index("north"));
  const auto s11 = control::tracking_model(f4c_models().full, no_north, kMoments);
  const auto z11 = control::zoh_matrices(s11.A, s11.B, 0.02);
  EXPECT_NO_THROW(control::solve_dare(z11.Ad, z11.Bd, MatrixXd::Identity(11, 11), R));
}

TEST(LqTrackerF4c, FiniteHorizonTracksBankAndPitchOnTheTwelveStateModel) {
  // The paper's setting: 12 states, the three moment controls, step reference theta +5 deg,
  // phi +10 deg (deviations from trim), horizon 10 s at dt 0.02 s.
  const auto sys = control::tracking_model(f4c_models().full, {}, kMoments);
  const auto z = control::zoh_matrices(sys.A, sys.B, 0.02);
  const VectorXd xbar = control::vector_by_name(sys.state_names, {{"theta", 5 * kDeg}, {"phi", 10 * kDeg}});
  const int N = 500;
  const MatrixXd Q = f4c_state_weight(sys.state_names), R = f4c_input_weight(kMoments);
  const auto t = control::lq_tracker(z.Ad, z.Bd, Q, R, Q, N, std::vector<VectorXd>(N + 1, xbar));
  const ClosedLoopRun run = simulate(z.Ad, z.Bd, N, [&](int k, const VectorXd& x) { return t.control(k, x); });
  const Eigen::Index ith = control::state_index(sys, "theta"), iph = control::state_index(sys, "phi");
  const Eigen::Index iu = control::state_index(sys, "u");
  // Measured: phi 9.865 deg at 2 s, within 0.01 deg of 10 deg from 3 s on; theta 2.96 deg at
  // 3 s, 3.42 deg at 10 s, while u falls to -6.9 m/s: without thrust the pitch is held only by
  // bleeding speed (the steady-state test below shows the infinite-horizon optimum gives it up).
  for (int k = 150; k <= N; ++k) {
    EXPECT_LT(std::abs(run.x(k, iph) - 10 * kDeg), 0.05 * kDeg) << "k = " << k;
    EXPECT_GT(run.x(k, ith), 2.9 * kDeg) << "k = " << k;  // final pitch error < 2.1 deg
    EXPECT_LT(run.x(k, ith), 5.0 * kDeg) << "k = " << k;
  }
  EXPECT_LT(run.x(N, iu), -5.0);
  // The simulated cost (2) equals the recursion's optimal_cost (a quadratic form in x_0 = 0).
  double J = 0;
  for (int k = 0; k < N; ++k) {
    const VectorXd e = run.x.row(k + 1).transpose() - xbar;
    J += e.dot(Q * e) + run.u.row(k).dot(R * run.u.row(k).transpose());
  }
  EXPECT_NEAR(t.optimal_cost(VectorXd::Zero(12)), J, 1e-9 * J);
  expect_within_surface_limits(run);
}

TEST(LqTrackerF4c, SteadyStateWithThrustTracksPitchAndBank) {
  // Designed on the attitude model [u v w p q r theta phi] (psi and the positions dropped:
  // nothing depends on them, so the truncation is exact, and with zero weight they would be
  // unobservable modes at z = 1), with thrust so that a steady climb at +5 deg pitch exists.
  // Simulated on the full 12-state model with the gains padded by zeros.
  const std::vector<std::string> st8{"u", "v", "w", "p", "q", "r", "theta", "phi"};
  const std::vector<std::string> in4{"delta_e", "delta_a", "delta_r", "thrust"};
  const auto sys = control::tracking_model(f4c_models().full, st8, in4);
  const auto z = control::zoh_matrices(sys.A, sys.B, 0.02);
  const VectorXd xbar = control::vector_by_name(st8, {{"theta", 5 * kDeg}, {"phi", 10 * kDeg}});
  const auto ss = control::steady_state_lq_tracker(z.Ad, z.Bd, f4c_state_weight(st8), f4c_input_weight(in4));
  EXPECT_LT(ss.closed_loop_poles.cwiseAbs().maxCoeff(), 1.0);
  // Embed into the 12-state model.
  const auto& full = f4c_models().full;
  const auto z12 = control::zoh_matrices(full.A, full.B, 0.02);
  MatrixXd W12 = MatrixXd::Zero(4, 12), H12 = MatrixXd::Zero(4, 12);
  for (std::size_t j = 0; j < st8.size(); ++j) {
    W12.col(full.state_index(st8[j])) = ss.W.col(static_cast<Eigen::Index>(j));
    H12.col(full.state_index(st8[j])) = ss.H.col(static_cast<Eigen::Index>(j));
  }
  VectorXd xbar12 = VectorXd::Zero(12);
  for (std::size_t j = 0; j < st8.size(); ++j) xbar12(full.state_index(st8[j])) = xbar(static_cast<Eigen::Index>(j));
  const int steps = 3000;  // 60 s
  const ClosedLoopRun run =
      simulate(z12.Ad, z12.Bd, steps, [&](int, const VectorXd& x) { return VectorXd(-W12 * x + H12 * xbar12); });
  // Closed-form steady state x_ss = (I - Ad + Bd W)^{-1} Bd H xbar on the 8-state model.
  const VectorXd xss = (MatrixXd::Identity(8, 8) - z.Ad + z.Bd * ss.W).lu().solve(z.Bd * ss.feedforward(xbar));
  const Eigen::Index ith = full.state_index("theta"), iph = full.state_index("phi");
  // The simulation settles at the closed-form x_ss (measured: theta 4.585 deg, phi 9.994 deg):
  // the LQ cost leaves an offset, because holding the reference costs input (thrust for the
  // climb, elevator); the tolerance below is that offset plus margin.
  for (std::size_t j = 0; j < st8.size(); ++j)
    EXPECT_NEAR(run.x(steps, full.state_index(st8[j])), xss(static_cast<Eigen::Index>(j)), 1e-4) << st8[j];
  EXPECT_LT(std::abs(run.x(steps, ith) - 5 * kDeg), 0.5 * kDeg);
  EXPECT_LT(std::abs(run.x(steps, iph) - 10 * kDeg), 0.01 * kDeg);
  EXPECT_GT(run.x(250, ith), 3.5 * kDeg);  // 3.81 deg after 5 s
  EXPECT_LT(run.u.col(3).cwiseAbs().maxCoeff(), 2e4);  // the file's +-20 kN thrust range
  expect_within_surface_limits(run);
}

TEST(LqTrackerF4c, SteadyStateWithMomentControlsOnlyCannotHoldPitch) {
  const std::vector<std::string> st8{"u", "v", "w", "p", "q", "r", "theta", "phi"};
  const auto sys = control::tracking_model(f4c_models().full, st8, kMoments);
  const auto z = control::zoh_matrices(sys.A, sys.B, 0.02);
  const VectorXd xbar = control::vector_by_name(st8, {{"theta", 5 * kDeg}, {"phi", 10 * kDeg}});
  const auto ss = control::steady_state_lq_tracker(z.Ad, z.Bd, f4c_state_weight(st8), f4c_input_weight(kMoments));
  const VectorXd xss = (MatrixXd::Identity(8, 8) - z.Ad + z.Bd * ss.W).lu().solve(z.Bd * ss.feedforward(xbar));
  const ClosedLoopRun run = simulate(z.Ad, z.Bd, 3000, [&](int, const VectorXd& x) { return ss.control(x, xbar); });
  // Bank is tracked (phi_ss = 9.994 deg) but the pitch reference is abandoned: theta_ss ~ 0.
  // A steady +5 deg pitch at fixed thrust has no equilibrium of the 8-state model the input
  // could afford (u' = ... - g cos(theta_s) theta needs ~ +0.8 rad of elevator or an
  // unbounded speed change), so the infinite-horizon optimum does not try.
  EXPECT_LT(std::abs(xss(6)), 0.01 * kDeg);
  EXPECT_LT(std::abs(xss(7) - 10 * kDeg), 0.01 * kDeg);
  EXPECT_LT(std::abs(run.x(3000, 6) - xss(6)), 0.01 * kDeg);
  EXPECT_LT(std::abs(run.x(3000, 7) - xss(7)), 1e-6);
}

// ---------------------------------------------------------------- bad input

TEST(LqTrackerInput, RejectsBadArgumentsWithNamedMessages) {
  const MatrixXd A = MatrixXd::Identity(2, 2), B = MatrixXd::Ones(2, 1), Q = MatrixXd::Identity(2, 2);
  const MatrixXd R = scalar(1.0);
  const std::vector<VectorXd> ref3(3, VectorXd::Zero(2));
  auto msg = [&](auto f) { return message_of(f); };
  auto has = [](const std::string& m, const char* what) { return m.find(what) != std::string::npos; };
  EXPECT_TRUE(has(msg([&] { control::lq_tracker(MatrixXd::Zero(2, 3), B, Q, R, Q, 2, ref3); }), "A is 2x3"));
  EXPECT_TRUE(has(msg([&] { control::lq_tracker(A, MatrixXd::Ones(3, 1), Q, R, Q, 2, ref3); }), "B is 3x1"));
  EXPECT_TRUE(has(msg([&] { control::lq_tracker(A, MatrixXd::Zero(2, 0), Q, R, Q, 2, ref3); }), "m >= 1"));
  EXPECT_TRUE(has(msg([&] { control::lq_tracker(A, B, MatrixXd::Identity(3, 3), R, Q, 2, ref3); }), "Q is 3x3"));
  MatrixXd Qasym = Q;
  Qasym(0, 1) = 0.5;
  EXPECT_TRUE(has(msg([&] { control::lq_tracker(A, B, Qasym, R, Q, 2, ref3); }), "Q must be symmetric"));
  EXPECT_TRUE(has(msg([&] { control::lq_tracker(A, B, -Q, R, Q, 2, ref3); }), "Q must be positive semidefinite"));
  EXPECT_TRUE(has(msg([&] { control::lq_tracker(A, B, Q, R, -Q, 2, ref3); }), "Q_f must be positive semidefinite"));
  EXPECT_TRUE(has(msg([&] { control::lq_tracker(A, B, Q, scalar(0.0), Q, 2, ref3); }), "R must be positive definite"));
  EXPECT_TRUE(has(msg([&] { control::lq_tracker(A, B, Q, R, Q, 0, ref3); }), "horizon N = 0"));
  EXPECT_TRUE(has(msg([&] { control::lq_tracker(A, B, Q, R, Q, 3, ref3); }), "x_ref has 3 vectors but must have N + 1 = 4"));
  std::vector<VectorXd> ref_bad = ref3;
  ref_bad[1] = VectorXd::Zero(3);
  EXPECT_TRUE(has(msg([&] { control::lq_tracker(A, B, Q, R, Q, 2, ref_bad); }), "x_ref[1] has 3 entries"));
  ref_bad[1] = VectorXd::Constant(2, std::nan(""));
  EXPECT_TRUE(has(msg([&] { control::lq_tracker(A, B, Q, R, Q, 2, ref_bad); }), "x_ref[1] has a non-finite"));
  MatrixXd A_inf = A;
  A_inf(1, 1) = std::numeric_limits<double>::infinity();
  EXPECT_TRUE(has(msg([&] { control::lq_tracker(A_inf, B, Q, R, Q, 2, ref3); }), "A has a non-finite"));
  EXPECT_THROW(control::lq_tracker(A, B, Q, R, Q, 0, ref3), std::invalid_argument);
  // Time-varying weights: counts and the failing element are named.
  const std::vector<MatrixXd> Qs(3, Q), Rs(2, R);
  EXPECT_TRUE(has(msg([&] { control::lq_tracker(A, B, Qs, std::vector<MatrixXd>{}, ref3); }), "R_seq is empty"));
  EXPECT_TRUE(has(msg([&] { control::lq_tracker(A, B, std::vector<MatrixXd>(2, Q), Rs, ref3); }), "Q_seq has 2 matrices"));
  std::vector<MatrixXd> Rs_bad = Rs;
  Rs_bad[1] = -R;
  EXPECT_TRUE(has(msg([&] { control::lq_tracker(A, B, Qs, Rs_bad, ref3); }), "R_seq[1] must be positive definite"));
  // Using the result.
  const auto t = control::lq_tracker(A, B, Q, R, Q, 2, ref3);
  EXPECT_TRUE(has(msg([&] { t.control(2, VectorXd::Zero(2)); }), "step k = 2 is outside [0, N)"));
  EXPECT_TRUE(has(msg([&] { t.control(0, VectorXd::Zero(3)); }), "x_k has 3 entries"));
  EXPECT_TRUE(has(msg([&] { t.optimal_cost(VectorXd::Zero(1)); }), "x0 has 1 entries"));
  // Names.
  EXPECT_TRUE(has(msg([] { control::vector_by_name({"a", "b"}, {{"c", 1.0}}); }), "unknown name 'c'; valid names: a, b"));
  EXPECT_TRUE(has(msg([] { control::vector_by_name({"a", "b"}, {{"a", 1.0}, {"a", 2.0}}); }), "'a' is given twice"));
  EXPECT_THROW(control::tracking_model(f4c_models().full, {"theta", "bogus"}, kMoments), std::invalid_argument);
  // Steady state: sizes of the adjoint map; a singular S has no paper center.
  EXPECT_THROW(control::steady_state_adjoint_gain(MatrixXd::Zero(2, 3), Q), std::invalid_argument);
  const auto t0 = control::lq_tracker(A, B, MatrixXd::Zero(2, 2), R, MatrixXd::Zero(2, 2), 2, ref3);
  EXPECT_THROW(control::reference_centers(t0), std::domain_error);
}

}  // namespace
