#include "aero/eigen_dense.h"

#include "control/riccati.h"

#include "control/matrix_checks.h"
#include "control/riccati_kernels.h"

#include <cmath>
#include <complex>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace control {
namespace {

using checks::dims;
using checks::fail;
using checks::symmetrized;
using detail::gauss_jordan_inverse;
using detail::solve_lyapunov;
using detail::solve_stein;

void check_sizes(const char* who, const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, const Eigen::MatrixXd& Q,
                 const Eigen::MatrixXd& R) {
  if (A.rows() == 0 || A.rows() != A.cols()) fail(who, "A is " + dims(A) + " but must be square with n >= 1");
  const Eigen::Index n = A.rows();
  if (B.rows() != n || B.cols() == 0)
    fail(who, "B is " + dims(B) + " but must be " + std::to_string(n) + "xm with m >= 1 (A is " + dims(A) + ")");
  const Eigen::Index m = B.cols();
  if (Q.rows() != n || Q.cols() != n) fail(who, "Q is " + dims(Q) + " but must be " + dims(A) + " like A");
  if (R.rows() != m || R.cols() != m)
    fail(who, "R is " + dims(R) + " but must be " + std::to_string(m) + "x" + std::to_string(m) +
                  " (B has " + std::to_string(m) + " columns)");
  for (const auto& [M, name] : {std::pair{&A, "A"}, std::pair{&B, "B"}, std::pair{&Q, "Q"}, std::pair{&R, "R"}})
    if (!M->allFinite()) fail(who, std::string(name) + " has a non-finite (NaN or infinite) entry");
}

void check_all(const char* who, const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, const Eigen::MatrixXd& Q,
               const Eigen::MatrixXd& R, bool discrete) {
  check_sizes(who, A, B, Q, R);
  checks::check_psd(who, Q, "Q");
  checks::check_pd(who, R, "R");
  checks::check_stabilizable(who, A, B, discrete);
}


// G = B R^{-1} B^T via the Cholesky factor of R.
Eigen::MatrixXd gain_matrix(const Eigen::MatrixXd& B, const Eigen::MatrixXd& R) {
  const Eigen::LLT<Eigen::MatrixXd> llt(R);
  const Eigen::MatrixXd L_inv_Bt = llt.matrixL().solve(B.transpose());  // L^{-1} B^T, R = L L^T
  return L_inv_Bt.transpose() * L_inv_Bt;
}

[[noreturn]] void no_solution(const char* who, const std::string& what) {
  throw std::runtime_error(std::string(who) + ": " + what);
}

// The Hamiltonian [A -G; -Q -A^T] (and the symplectic pencil of the DARE)
// couple the state weight and the control's G = B R^-1 B^T through their
// product: X ~ sqrt(|Q| / |G|) and the closed loop moves by ~ sqrt(|Q| |G|).
// Beyond 1e+-150 the solvers' products overflow a double, or the closed loop
// is within rounding of the open loop (q = 1e300 gave "relative residual nan";
// r = 1e300 on an integrator blamed the unit circle). Real problems are many
// decades inside (the F-4C's 12 states with a thrust weight 1e-8 N^-2: ~1e3).
void check_weight_range(const char* who, const Eigen::MatrixXd& Q, const Eigen::MatrixXd& G) {
  // largest entries (within n of the norms); a norm's sum of squares underflows at 1e-300
  const double q = Q.cwiseAbs().maxCoeff(), g = G.cwiseAbs().maxCoeff();
  if (q == 0.0 || g == 0.0) return;
  const double product = q * g;
  if (product > 1e150 || product < 1e-150) {
    std::ostringstream m;
    m << "max|Q| max|B R^-1 B^T| = " << product << " (max|Q| = " << q << ", max|B R^-1 B^T| = " << g
      << "): the weights span too many orders of magnitude for double precision; only the ratio of Q to R "
         "sets the gain, so scale them toward each other (or choose other units for the states and inputs)";
    throw std::invalid_argument(std::string(who) + ": " + m.str());
  }
}




double spectral_radius(const Eigen::MatrixXd& M) {
  return Eigen::EigenSolver<Eigen::MatrixXd>(M, false).eigenvalues().cwiseAbs().maxCoeff();
}

// SDA (see the header) from H_0 = H0; X = lim H_k. False if it overflows
// (message in `why`) or does not converge in 100 steps.
bool doubling(const Eigen::MatrixXd& A, const Eigen::MatrixXd& G0, const Eigen::MatrixXd& H0, Eigen::MatrixXd& X,
              int& iterations, double& change, std::string& why) {
  const Eigen::MatrixXd I = Eigen::MatrixXd::Identity(A.rows(), A.cols());
  Eigen::MatrixXd Ak = A, Gk = G0, Hk = H0;
  change = std::numeric_limits<double>::infinity();
  for (int k = 0; k < 100; ++k) {
    iterations = k + 1;
    const Eigen::PartialPivLU<Eigen::MatrixXd> lu(I + Gk * Hk);
    const Eigen::MatrixXd WinvA = lu.solve(Ak);  // W^{-1} A_k
    const Eigen::MatrixXd WinvG = lu.solve(Gk);  // W^{-1} G_k
    const Eigen::MatrixXd Anew = Ak * WinvA;
    const Eigen::MatrixXd Gnew = symmetrized(Gk + Ak * WinvG * Ak.transpose());
    const Eigen::MatrixXd Hnew = symmetrized(Hk + Ak.transpose() * Hk * WinvA);
    if (!Hnew.allFinite() || !Gnew.allFinite() || !Anew.allFinite()) {
      why = "the doubling iteration overflowed at step " + std::to_string(k + 1) +
            ": the symplectic pencil has eigenvalues on or near the unit circle ((Q, A) has an unobservable mode "
            "on the unit circle)";
      return false;
    }
    change = (Hnew - Hk).norm() / std::max(Hnew.norm(), std::numeric_limits<double>::min());
    Ak = Anew;
    Gk = Gnew;
    Hk = Hnew;
    X = Hk;
    // An exactly nilpotent closed loop reaches A_k = 0.
    if (change <= 1e-15 || (change <= 1e-13 && Ak.norm() <= 1e-13) || Ak.norm() == 0.0) return true;
  }
  return false;
}

// Hewer's Newton iteration for the DARE (Hewer, IEEE TAC 16, 1971): from a
// stabilizing K_0, X_k solves X = (A - B K_k)^T X (A - B K_k) + Q + K_k^T R K_k
// and K_{k+1} = (R + B^T X_k B)^{-1} B^T X_k A; every K_k stabilizes and X_k
// falls monotonically, quadratically at the end, to the stabilizing solution.
// It needs only stabilizability, where the SDA from H_0 = Q also needs (Q, A)
// detectable: with an unstable mode that Q does not weight, the doubling
// converges to a solution that leaves the mode alone. Returns false if a
// step fails (X unchanged then).
bool hewer(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, const Eigen::MatrixXd& Q, const Eigen::MatrixXd& R,
           Eigen::MatrixXd K, Eigen::MatrixXd& X, int& iterations) {
  Eigen::MatrixXd Xk;
  for (int k = 0; k < 60; ++k) {
    const Eigen::MatrixXd Ac = A - B * K;
    if (!(spectral_radius(Ac) < 1.0) || !solve_stein(Ac, symmetrized(Q + K.transpose() * R * K), Xk)) return false;
    ++iterations;
    const Eigen::MatrixXd BtX = B.transpose() * Xk;
    const Eigen::MatrixXd K1 = (R + BtX * B).ldlt().solve(BtX * A);
    const bool done = (K1 - K).norm() <= 1e-14 * std::max(K1.norm(), std::numeric_limits<double>::min());
    K = K1;
    if (done) break;
  }
  X = Xk;
  return X.allFinite();
}

void check_result(const char* who, RiccatiSolution& sol, const Eigen::MatrixXd& closed_loop, bool discrete) {
  if (!sol.X.allFinite()) no_solution(who, "the solution has non-finite entries");
  if (!(sol.relative_residual <= 1e-8)) {
    std::ostringstream s;
    s << "no accurate stabilizing solution: relative residual " << sol.relative_residual << " (residual "
      << sol.residual << ") after " << sol.iterations << " iterations";
    no_solution(who, s.str());
  }
  const Eigen::VectorXcd ev = Eigen::EigenSolver<Eigen::MatrixXd>(closed_loop, false).eigenvalues();
  for (Eigen::Index i = 0; i < ev.size(); ++i) {
    const bool stable = discrete ? std::abs(ev(i)) < 1.0 : ev(i).real() < 0.0;
    if (!stable) {
      std::ostringstream s;
      s << "the solution does not stabilize the closed loop: eigenvalue " << ev(i) << " (residual " << sol.residual
        << ")";
      no_solution(who, s.str());
    }
  }
}

}  // namespace

Eigen::MatrixXd care_residual(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, const Eigen::MatrixXd& Q,
                              const Eigen::MatrixXd& R, const Eigen::MatrixXd& X) {
  check_sizes("care_residual", A, B, Q, R);
  if (X.rows() != A.rows() || X.cols() != A.cols()) fail("care_residual", "X is " + dims(X) + ", A is " + dims(A));
  const Eigen::MatrixXd BtX = B.transpose() * X;
  return A.transpose() * X + X * A - BtX.transpose() * R.ldlt().solve(BtX) + Q;
}

Eigen::MatrixXd dare_residual(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, const Eigen::MatrixXd& Q,
                              const Eigen::MatrixXd& R, const Eigen::MatrixXd& X) {
  check_sizes("dare_residual", A, B, Q, R);
  if (X.rows() != A.rows() || X.cols() != A.cols()) fail("dare_residual", "X is " + dims(X) + ", A is " + dims(A));
  const Eigen::MatrixXd BtXA = B.transpose() * X * A;
  const Eigen::MatrixXd M = R + B.transpose() * X * B;
  return A.transpose() * X * A - BtXA.transpose() * M.ldlt().solve(BtXA) + Q - X;
}

RiccatiSolution solve_care(const Eigen::MatrixXd& A_in, const Eigen::MatrixXd& B, const Eigen::MatrixXd& Q_in,
                           const Eigen::MatrixXd& R_in) {
  constexpr const char* who = "solve_care";
  check_all(who, A_in, B, Q_in, R_in, false);
  const Eigen::MatrixXd& A = A_in;
  const Eigen::MatrixXd Q = symmetrized(Q_in), R = symmetrized(R_in);
  const Eigen::Index n = A.rows();
  const Eigen::MatrixXd G = symmetrized(gain_matrix(B, R));
  check_weight_range(who, Q, G);

  Eigen::MatrixXd Z(2 * n, 2 * n);
  Z << A, -G, -Q, -A.transpose();
  RiccatiSolution sol;
  Eigen::MatrixXd Zinv(2 * n, 2 * n), Znew(2 * n, 2 * n);
  Eigen::VectorXd column(2 * n), row(2 * n);
  std::vector<Eigen::Index> pivots(static_cast<std::size_t>(2 * n));
  bool converged = false, scaling = true, last_unscaled = false;
  double last_change = std::numeric_limits<double>::infinity();
  for (int k = 0; k < 100; ++k) {
    sol.iterations = k + 1;
    // Only an exactly singular iterate stops here (a zero or non-finite pivot; the
    // condition estimate is computed for the message only): an ill-conditioned one
    // (badly scaled states, slow modes) still converges, and the residual check decides.
    Zinv = Z;
    double log_det = 0.0;
    if (!gauss_jordan_inverse(Zinv, pivots, column, row, log_det)) {
      std::ostringstream s;
      s << "the Hamiltonian [[A, -G], [-Q, -A^T]] has eigenvalues on or near the imaginary axis (sign-function "
           "iterate singular, rcond "
        << Eigen::PartialPivLU<Eigen::MatrixXd>(Z).rcond() << " at step " << k + 1
        << "): (Q, A) has an unobservable mode on the imaginary axis, so no stabilizing solution exists";
      no_solution(who, s.str());
    }
    if (!Zinv.allFinite()) no_solution(who, "the sign-function iterate overflowed at step " + std::to_string(k + 1));
    // c = |det Z|^{-1/(2n)} from the pivots, in logs (no overflow).
    const double c = scaling ? std::exp(-log_det / static_cast<double>(2 * n)) : 1.0;
    const bool scaled = scaling;
    Znew = 0.5 * (c * Z + Zinv / c);
    const double change = (Znew - Z).lpNorm<1>() / std::max(1.0, Znew.lpNorm<1>());
    Z.swap(Znew);
    if (change < 1e-2) scaling = false;  // quadratic phase: scaling no longer helps
    // Converged when the change is at round-off level, or stops decreasing once small,
    // or (two unscaled steps in the quadratic phase, change_k ~ C change_{k-1}^2) the
    // next change predicted from C = change / last_change^2 is far below round-off:
    // then this iterate is already exact to working precision.
    const bool predicted = !scaled && last_unscaled && change < 1e-6 &&
                           change / (last_change * last_change) * change * change < 1e-17;
    if (change <= 1e-14 || (change < 1e-9 && change >= last_change) || predicted) {
      converged = true;
      break;
    }
    last_change = change;
    last_unscaled = !scaled;
  }
  if (!converged) {
    std::ostringstream s;
    s << "the matrix sign iteration did not converge in 100 steps (last relative change " << last_change
      << "); the Hamiltonian has eigenvalues near the imaginary axis";
    no_solution(who, s.str());
  }
  // (W + I) [I; X] = 0:  [W12; W22 + I] X = -[W11 + I; W21].
  Eigen::MatrixXd lhs(2 * n, n), rhs(2 * n, n);
  lhs << Z.topRightCorner(n, n), Z.bottomRightCorner(n, n) + Eigen::MatrixXd::Identity(n, n);
  rhs << -(Z.topLeftCorner(n, n) + Eigen::MatrixXd::Identity(n, n)), -Z.bottomLeftCorner(n, n);
  const Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(lhs);
  if (qr.rank() < n) no_solution(who, "the stable invariant subspace of the Hamiltonian is not a graph [I; X]");
  sol.X = symmetrized(qr.solve(rhs));

  const double q_norm = Q.norm();
  auto evaluate = [&](const Eigen::MatrixXd& X, double& residual) {
    const Eigen::MatrixXd AtX = A.transpose() * X;
    const Eigen::MatrixXd XGX = X * G * X;
    const Eigen::MatrixXd res = AtX + AtX.transpose() - XGX + Q;  // X A = (A^T X)^T, X symmetric
    residual = res.norm();
    const double terms = q_norm + 2.0 * AtX.norm() + XGX.norm();
    return std::pair{res, residual / std::max(terms, std::numeric_limits<double>::min())};
  };
  auto [res, rel] = evaluate(sol.X, sol.residual);
  sol.relative_residual = rel;
  // Newton (Kleinman 1968) refinement, at most 4 steps: X + E with
  // (A - G X)^T E + E (A - G X) = -Res(X).  Needed when the sign function is
  // inaccurate (badly scaled states, nearly defective eigenvalues of A, as in
  // the 12-state aircraft with its position integrators); kept only if it helps.
  for (int step = 0; step < 4 && sol.relative_residual > 1e-13; ++step) {
    Eigen::MatrixXd E;
    if (!solve_lyapunov(A - G * sol.X, -res, E)) break;
    const Eigen::MatrixXd X1 = symmetrized(sol.X + E);
    double r1 = 0.0;
    auto [res1, rel1] = evaluate(X1, r1);
    if (!(rel1 < sol.relative_residual)) break;
    sol.X = X1;
    sol.residual = r1;
    sol.relative_residual = rel1;
    res = res1;
  }
  check_result(who, sol, A - G * sol.X, false);
  return sol;
}

RiccatiSolution solve_dare(const Eigen::MatrixXd& A_in, const Eigen::MatrixXd& B, const Eigen::MatrixXd& Q_in,
                           const Eigen::MatrixXd& R_in) {
  constexpr const char* who = "solve_dare";
  check_all(who, A_in, B, Q_in, R_in, true);
  const Eigen::MatrixXd Q = symmetrized(Q_in), R = symmetrized(R_in);
  const Eigen::MatrixXd G0 = symmetrized(gain_matrix(B, R));
  check_weight_range(who, Q, G0);

  RiccatiSolution sol;
  double change = 0.0;
  std::string why;
  const bool converged = doubling(A_in, G0, Q, sol.X, sol.iterations, change, why);
  if (!why.empty()) no_solution(who, why);
  const auto gain = [&](const Eigen::MatrixXd& X) {
    const Eigen::MatrixXd BtX = B.transpose() * X;
    return Eigen::MatrixXd((R + BtX * B).ldlt().solve(BtX * A_in));
  };
  if (converged && !(spectral_radius(A_in - B * gain(sol.X)) < 1.0)) {
    // (Q, A) not detectable: a stabilizing K_0 from the doubling with Q + s I
    // (positive definite, so detectable), then Hewer's iteration on the true Q.
    const double s = Q.norm() > 0.0 ? Q.norm() : 1.0;
    Eigen::MatrixXd X0;
    int it0 = 0;
    double change0 = 0.0;
    std::string why0;
    if (doubling(A_in, G0, symmetrized(Q + s * Eigen::MatrixXd::Identity(Q.rows(), Q.cols())), X0, it0, change0,
                 why0)) {
      Eigen::MatrixXd X1;
      int it = sol.iterations + it0;
      if (hewer(A_in, B, Q, R, gain(X0), X1, it)) {
        sol.X = symmetrized(X1);
        sol.iterations = it;
      }
    }
  }
  const Eigen::MatrixXd res = dare_residual(A_in, B, Q, R, sol.X);
  sol.residual = res.norm();
  {
    const Eigen::MatrixXd XA = sol.X * A_in;
    const Eigen::MatrixXd BtXA = B.transpose() * XA;
    const double terms = sol.X.norm() + (A_in.transpose() * XA).norm() +
                         (BtXA.transpose() * (R + B.transpose() * sol.X * B).ldlt().solve(BtXA)).norm() + Q.norm();
    sol.relative_residual = sol.residual / std::max(terms, std::numeric_limits<double>::min());
  }
  if (!converged) {
    std::ostringstream msg;
    msg << "the doubling iteration did not converge in 100 steps (last relative change " << change << ", residual "
        << sol.residual << "): the symplectic pencil has eigenvalues near the unit circle";
    no_solution(who, msg.str());
  }
  check_result(who, sol, A_in - B * gain(sol.X), true);
  return sol;
}

RiccatiRecursion riccati_recursion(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, const Eigen::MatrixXd& Q_in,
                                   const Eigen::MatrixXd& R_in, const Eigen::MatrixXd& Q_f, int N) {
  constexpr const char* who = "riccati_recursion";
  check_sizes(who, A, B, Q_in, R_in);
  if (Q_f.rows() != A.rows() || Q_f.cols() != A.cols())
    fail(who, "Q_f is " + dims(Q_f) + " but must be " + dims(A) + " like A");
  if (!Q_f.allFinite()) fail(who, "Q_f has a non-finite (NaN or infinite) entry");
  checks::check_psd(who, Q_in, "Q");
  checks::check_psd(who, Q_f, "Q_f");
  checks::check_pd(who, R_in, "R");
  if (N < 1) fail(who, "horizon N = " + std::to_string(N) + " must be >= 1");
  const Eigen::MatrixXd Q = symmetrized(Q_in), R = symmetrized(R_in);

  RiccatiRecursion out;
  out.S.resize(static_cast<std::size_t>(N) + 1);
  out.K.resize(static_cast<std::size_t>(N));
  out.S[static_cast<std::size_t>(N)] = symmetrized(Q_f);  // paper (6): K_{N+1} = P_{N+1}
  for (int k = N - 1; k >= 0; --k) {
    const Eigen::MatrixXd& S1 = out.S[static_cast<std::size_t>(k) + 1];
    const Eigen::MatrixXd BtS = B.transpose() * S1;
    const Eigen::LDLT<Eigen::MatrixXd> M(R + BtS * B);  // Q_k + G^T K_{k+1} G, > 0 since R > 0
    Eigen::MatrixXd K = M.solve(BtS * A);               // paper (4): the gain
    // Paper (5), written as A^T S A - (B^T S A)^T K + Q (same matrix, one product fewer).
    out.S[static_cast<std::size_t>(k)] = symmetrized(A.transpose() * S1 * A - (BtS * A).transpose() * K + Q);
    out.K[static_cast<std::size_t>(k)] = std::move(K);
  }
  return out;
}

}  // namespace control
