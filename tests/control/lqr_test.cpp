// Tests for control/lqr.h against independent truth:
//  - the double integrator A = [[0, 1], [0, 0]], B = [0, 1]^T, Q = I, R = 1:
//    K = [1, sqrt 3] (Anderson & Moore, "Optimal Control", the classic
//    example), closed-loop characteristic polynomial s^2 + sqrt(3) s + 1, so
//    poles (-sqrt 3 +- i) / 2;
//  - scalar discrete LQR: k = a b x / (r + b^2 x) with x the DARE root (closed form);
//  - the sampled-data limit: for the ZOH discretization (Ad, Bd) of (A, B)
//    with period T, the DARE with weights Q T, R T approximates the cost
//    integral by a Riemann sum, so its solution and gain tend to the CARE ones
//    with error O(T) (Franklin, Powell & Workman, 3rd ed., 9.4.4);
//  - the finite-horizon gains of the paper's (4)-(6) tend to the DARE gain W of (9);
//  - the F-4C longitudinal model (worlds/aircraft/f4c.yaml, trimmed at the file's
//    reference condition, linearized): LQR with Q = I, R = I gives a Hurwitz
//    closed loop, and its discrete counterpart a Schur-stable one.
#include "aero/eigen_dense.h"

#include "control/lqr.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#ifndef AEROBULLET_SOURCE_DIR
#define AEROBULLET_SOURCE_DIR "."
#endif

#include "aero/aircraft_loader.h"
#include "aero/linearize.h"
#include "aero/perturbation_model.h"
#include "aero/trim.h"
#include "control/discretize.h"

namespace {

using Eigen::MatrixXd;

MatrixXd lqr_scalar(double v) { return MatrixXd::Constant(1, 1, v); }

// A fixed non-normal 4x4 with 2 inputs, badly scaled like an aircraft model.
void system4(MatrixXd& A, MatrixXd& B) {
  A.resize(4, 4);
  B.resize(4, 2);
  A << -0.8, 0.3, 0.0, -9.8,
       -0.2, -2.0, 50.0, 0.0,
        0.01, -0.05, 0.4, 0.0,
        0.0, 0.0, 1.0, 0.0;
  B << 0.0, 1.0,
       -5.0, 0.0,
       -12.0, 0.1,
        0.0, 0.0;
}

TEST(Lqr, DoubleIntegratorKnownGain) {
  MatrixXd A(2, 2), B(2, 1);
  A << 0, 1, 0, 0;
  B << 0, 1;
  const auto r = control::lqr(A, B, MatrixXd::Identity(2, 2), lqr_scalar(1.0));
  ASSERT_EQ(r.K.rows(), 1);
  ASSERT_EQ(r.K.cols(), 2);
  EXPECT_NEAR(r.K(0, 0), 1.0, 1e-13);
  EXPECT_NEAR(r.K(0, 1), std::sqrt(3.0), 1e-13);
  ASSERT_EQ(r.closed_loop_poles.size(), 2);
  EXPECT_NEAR(r.closed_loop_poles(0).real(), -std::sqrt(3.0) / 2, 1e-12);
  EXPECT_NEAR(r.closed_loop_poles(0).imag(), -0.5, 1e-12);
  EXPECT_NEAR(r.closed_loop_poles(1).imag(), 0.5, 1e-12);
}

TEST(Dlqr, ScalarMatchesClosedForm) {
  const double a = 1.4, b = 0.5, q = 1.0, r = 2.0;
  const double p = r - q * b * b - a * a * r;
  const double x = (-p + std::sqrt(p * p + 4.0 * b * b * q * r)) / (2.0 * b * b);
  const double k = a * b * x / (r + b * b * x);
  const auto res = control::dlqr(lqr_scalar(a), lqr_scalar(b), lqr_scalar(q), lqr_scalar(r));
  EXPECT_NEAR(res.K(0, 0), k, 1e-13);
  EXPECT_NEAR(res.closed_loop_poles(0).real(), a - b * k, 1e-13);
  EXPECT_LT(std::abs(res.closed_loop_poles(0)), 1.0);
}

TEST(Dlqr, SampledDataLimitIsTheContinuousLqr) {
  MatrixXd A, B;
  system4(A, B);
  const MatrixXd Q = MatrixXd::Identity(4, 4), R = MatrixXd::Identity(2, 2);
  const auto c = control::lqr(A, B, Q, R);
  double last_err_S = 0, last_err_K = 0;
  for (const double T : {1e-2, 1e-3, 1e-4}) {
    const auto z = control::zoh_matrices(A, B, T);
    const auto d = control::dlqr(z.Ad, z.Bd, Q * T, R * T);
    // With weights Q T, R T the DARE cost is the Riemann sum of the continuous cost, so S_d -> S_c.
    const double eS = (d.S - c.S).norm() / c.S.norm();
    const double eK = (d.K - c.K).norm() / c.K.norm();
    EXPECT_LT(eS, 20 * T) << "T = " << T;
    EXPECT_LT(eK, 20 * T) << "T = " << T;
    if (last_err_S > 0) {  // first order: ten times smaller T, about ten times smaller error
      EXPECT_LT(eS, 0.2 * last_err_S) << "T = " << T;
      EXPECT_LT(eK, 0.2 * last_err_K) << "T = " << T;
    }
    last_err_S = eS;
    last_err_K = eK;
    for (Eigen::Index i = 0; i < 4; ++i) EXPECT_LT(std::abs(d.closed_loop_poles(i)), 1.0);
  }
}

TEST(FiniteHorizonDlqr, GainsConvergeToTheSteadyStateGain) {
  MatrixXd A, B;
  system4(A, B);
  const auto z = control::zoh_matrices(A, B, 0.05);
  const MatrixXd Q = MatrixXd::Identity(4, 4), R = MatrixXd::Identity(2, 2);
  const auto d = control::dlqr(z.Ad, z.Bd, Q, R);
  const auto fh = control::finite_horizon_dlqr(z.Ad, z.Bd, Q, R, Q, 2000);
  EXPECT_LT((fh.K.front() - d.K).norm(), 1e-9 * d.K.norm());
  EXPECT_LT((fh.S.front() - d.S).norm(), 1e-9 * d.S.norm());
  EXPECT_GT((fh.K.back() - d.K).norm(), 1e-6 * d.K.norm());  // the end of the horizon differs
}

TEST(Lqr, RejectsIllPosedProblems) {
  MatrixXd A(2, 2), B(2, 1);
  A << 1, 0, 0, -1;
  B << 0, 1;
  EXPECT_THROW(control::lqr(A, B, MatrixXd::Identity(2, 2), lqr_scalar(1.0)), std::invalid_argument);
  EXPECT_THROW(control::lqr(A, MatrixXd::Identity(2, 2), MatrixXd::Identity(2, 2), -MatrixXd::Identity(2, 2)),
               std::invalid_argument);
  EXPECT_THROW(control::dlqr(A * 2, B, MatrixXd::Identity(2, 2), lqr_scalar(1.0)), std::invalid_argument);
}

TEST(Lqr, F4cLongitudinalIsStabilizedWithIdentityWeights) {
  const aero::Aircraft ac = aero::load_aircraft(AEROBULLET_SOURCE_DIR "/worlds/aircraft/f4c.yaml");
  aero::SixDofParams p;
  p.mass = ac.mass;
  const aero::PerturbationModel model(ac, p.g_m_s2);
  const aero::TrimResult t = aero::trim(ac, model, p, aero::reference_trim_request(ac));
  ASSERT_TRUE(t.converged) << t.message;
  const aero::LinearModel lon = aero::longitudinal(aero::linearize(model, aero::RigidBodyConstants(p), t.point));
  ASSERT_EQ(lon.A.rows(), 4);
  ASSERT_EQ(lon.B.cols(), 2);

  const auto r = control::lqr(lon.A, lon.B, MatrixXd::Identity(4, 4), MatrixXd::Identity(2, 2));
  EXPECT_LT(r.relative_residual, 1e-12);
  for (Eigen::Index i = 0; i < 4; ++i) EXPECT_LT(r.closed_loop_poles(i).real(), 0.0) << r.closed_loop_poles(i);
  // Independent check of the poles: eigenvalues of A - B K computed here.
  const Eigen::VectorXcd ev = Eigen::EigenSolver<MatrixXd>(lon.A - lon.B * r.K, false).eigenvalues();
  EXPECT_LT(ev.real().maxCoeff(), 0.0);
  EXPECT_NEAR(ev.real().sum(), r.closed_loop_poles.real().sum(), 1e-9 * (1 + std::abs(ev.real().sum())));

  const auto z = control::zoh_matrices(lon.A, lon.B, 0.02);
  const auto d = control::dlqr(z.Ad, z.Bd, MatrixXd::Identity(4, 4), MatrixXd::Identity(2, 2));
  EXPECT_LT(d.relative_residual, 1e-12);
  for (Eigen::Index i = 0; i < 4; ++i) EXPECT_LT(std::abs(d.closed_loop_poles(i)), 1.0);
}

}  // namespace
