#pragma once
// Riccati equations of linear-quadratic control (Eigen only, no LAPACK/SLICOT).
//
// Sizes everywhere: A n x n (n >= 1), B n x m (m >= 1), Q n x n, R m x m.
// G = B R^{-1} B^T (n x n, symmetric >= 0).
//
// CARE (continuous algebraic Riccati equation), Kwakernaak & Sivan (1972) 3.4:
//   A^T X + X A - X B R^{-1} B^T X + Q = 0
// DARE (discrete algebraic Riccati equation), Franklin, Powell & Workman,
// "Digital Control of Dynamic Systems", 3rd ed., 9.2:
//   X = A^T X A - A^T X B (R + B^T X B)^{-1} B^T X A + Q
//     = A^T X (I + G X)^{-1} A + Q                      (matrix inversion lemma)
// Both solvers return the unique symmetric STABILIZING solution X >= 0:
// A - G X is Hurwitz (CARE), A - B (R + B^T X B)^{-1} B^T X A is Schur (DARE).
//
// Methods (Eigen has no reordered real Schur form, so the classical
// Laub 1979 ordered-Schur method is not available without writing the
// eigenvalue swapping; the two methods below are equally backward-stable in
// practice and are the standard alternatives):
//
//  - CARE: matrix sign function of the Hamiltonian
//        H = [[A, -G], [-Q, -A^T]]   (2n x 2n),
//    by Newton's iteration Z_{k+1} = (c_k Z_k + (c_k Z_k)^{-1}) / 2, Z_0 = H,
//    with determinant scaling c_k = |det Z_k|^{-1/(2n)} (Byers, "Solving the
//    algebraic Riccati equation with the matrix sign function", Lin. Alg.
//    Appl. 85, 1987; Gardiner & Laub, Int. J. Control 44, 1986). The scaling
//    is switched off once the iteration is in its quadratic phase.  Z^{-1} and
//    det Z come from one in-place Gauss-Jordan elimination with partial
//    pivoting (the pivots of LU with partial pivoting; Higham, Accuracy and
//    Stability of Numerical Algorithms, 14.4).  Stop: relative change <= 1e-14,
//    or < 1e-9 and no longer decreasing, or (two unscaled steps) the next
//    change predicted by quadratic convergence, C d_k^2 with C = d_k / d_{k-1}^2,
//    below 1e-17.
//    W = sign(H) satisfies (W + I) [I; X] = 0 on the stable invariant
//    subspace span [I; X], so X is the least-squares solution of
//        [W12; W22 + I] X = -[W11 + I; W21]   (2n x n, overdetermined, QR),
//    then, only if its relative residual exceeds 1e-13, refined by up to 4
//    Newton (Kleinman 1968) steps X += E, (A - G X)^T E + E (A - G X) = -Res(X),
//    each a Bartels-Stewart Lyapunov solve on Eigen's complex Schur form (kept
//    only while the residual drops).
//  - DARE: structure-preserving doubling algorithm, SDA (Chu, Fan & Lin,
//    "A structure-preserving doubling algorithm for discrete-time algebraic
//    Riccati equations", Lin. Alg. Appl. 396, 2005, algorithm SDA):
//        A_0 = A, G_0 = G, H_0 = Q,  W_k = I + G_k H_k,
//        A_{k+1} = A_k W_k^{-1} A_k,
//        G_{k+1} = G_k + A_k W_k^{-1} G_k A_k^T,
//        H_{k+1} = H_k + A_k^T H_k W_k^{-1} A_k    -> X  (quadratically).
//    W_k is never singular for G_k, H_k >= 0; A need not be invertible.
//    From H_0 = Q the doubling needs (Q, A) detectable: with an unstable mode
//    that Q does not weight it converges to a solution that leaves the mode
//    alone. Then a stabilizing gain comes from the doubling with Q + |Q| I,
//    and Hewer's Newton iteration (IEEE TAC 16, 1971; each step a Stein
//    equation by Smith's doubling) takes it to the stabilizing solution.
//
// Finite-horizon discrete Riccati recursion: see riccati_recursion() below
// (the paper's equations (5)-(6), seed 001 section 2).
//
// Input checks (std::invalid_argument, the message names the failing check):
//  - sizes as above; every entry finite;
//  - Q symmetric (|Q - Q^T|_max <= 1e-10 max(1, |Q|_max)) and Q >= 0
//    (smallest eigenvalue >= -1e-10 max(1, |Q|_2));
//  - R symmetric (same test) and R > 0 (smallest eigenvalue > 1e-12 |R|_2);
//  - (A, B) stabilizable by the PBH test: for every eigenvalue lambda of A with
//    Re lambda >= -1e-9 max(1, |A|_2) (CARE) or |lambda| >= 1 - 1e-9 (DARE),
//    the smallest singular value of [A - lambda I, B] must exceed
//    1e-9 max(1, |[A, B]|_2) (decided by the lower bound 1 / |R^{-1}|_F from
//    the QR factorization [A - lambda I, B]^H = Q R when that suffices, else
//    by the Jacobi SVD).  A defective (Jordan) eigenvalue is computed
//    with an error ~ eps^(1/k), which can hide an uncontrollable multiple
//    eigenvalue from the test; the solve then fails with std::runtime_error.
// The inputs are symmetrized ((Q + Q^T)/2) before use.
//
// Failures of the solve (std::runtime_error, the message gives the numbers):
//  - the iteration does not converge in 100 steps, or a matrix it must invert
//    is singular: the Hamiltonian / symplectic pencil has eigenvalues on
//    (or numerically near) the imaginary axis / unit circle, which for a
//    stabilizable (A, B) and Q >= 0 means (Q, A) has an unobservable mode on
//    the imaginary axis / unit circle (e.g. the double integrator with Q = 0);
//  - the relative residual (see RiccatiSolution::relative_residual) exceeds
//    1e-8, or the closed loop is not stable.
#include <Eigen/Core>
#include <vector>

namespace control {

struct RiccatiSolution {
  Eigen::MatrixXd X;         ///< n x n symmetric stabilizing solution, X >= 0
  double residual = 0.0;     ///< Frobenius norm of the equation's left minus right side at X
  /// residual divided by the sum of the norms of the terms of the equation:
  /// CARE: |Q| + 2 |A^T X| + |X G X|;
  /// DARE: |X| + |A^T X A| + |A^T X B (R + B^T X B)^{-1} B^T X A| + |Q|
  /// (Frobenius norms; a backward-error-like measure, ~1e-15 for a good solve).
  double relative_residual = 0.0;
  int iterations = 0;        ///< Newton (CARE) or doubling (DARE) steps taken
};

/// Stabilizing solution of the CARE A^T X + X A - X B R^{-1} B^T X + Q = 0 by
/// the matrix sign function of the Hamiltonian (see the header comment).
/// Throws std::invalid_argument (bad input) or std::runtime_error (no
/// stabilizing solution found / no convergence), as described above.
RiccatiSolution solve_care(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, const Eigen::MatrixXd& Q,
                           const Eigen::MatrixXd& R);

/// Stabilizing solution of the DARE
/// X = A^T X A - A^T X B (R + B^T X B)^{-1} B^T X A + Q by the SDA.
/// Throws as solve_care().
RiccatiSolution solve_dare(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, const Eigen::MatrixXd& Q,
                           const Eigen::MatrixXd& R);

/// The backward Riccati difference equation over a horizon of N steps.
struct RiccatiRecursion {
  /// S[k], k = 0..N: n x n cost-to-go matrices, S[N] = Q_f.
  std::vector<Eigen::MatrixXd> S;
  /// K[k], k = 0..N-1: m x n time-varying gains, u_k = -K[k] x_k.
  std::vector<Eigen::MatrixXd> K;
};

/// Finite-horizon discrete LQ regulator for x_{k+1} = A x_k + B u_k minimizing
///   J = x_N^T Q_f x_N + sum_{k=0}^{N-1} (x_k^T Q x_k + u_k^T R u_k):
///   S_N = Q_f,
///   K_k = (R + B^T S_{k+1} B)^{-1} B^T S_{k+1} A,
///   S_k = A^T (S_{k+1} - S_{k+1} B (R + B^T S_{k+1} B)^{-1} B^T S_{k+1}) A + Q.
/// This is the paper's (seed 001, section 2) recursion in its own notation
/// F = A, G = B, state weight P_k = Q, input weight Q_k = R, Riccati matrix
/// K_k = S_k (the paper's K is our S; our K is the gain):
///   (5) K_k = F^T (K_{k+1} - K_{k+1} G (Q_k + G^T K_{k+1} G)^{-1} G^T K_{k+1}) F + P_k,
///   (6) K_{N+1} = P_{N+1}   (paper indices k = 1..N, ours 0..N-1),
///   (4) u_k = -(Q_k + G^T K_{k+1} G)^{-1} G^T K_{k+1} F (x_k - ...), the gain K[k] above.
/// The paper's cost (2) weights x_2..x_{N+1} but not x_1; the recursion is the
/// same (the x_1 term is a constant), so (5)-(6) agree with the standard form.
/// As N -> infinity, S_0 -> the DARE solution (for stabilizable (A, B),
/// detectable (Q, A)) and K_0 -> the steady-state gain W of the paper's (9).
/// Sizes as the header; Q_f n x n symmetric >= 0; N >= 1.  A need not be
/// stable or stabilizable here (a finite horizon always has a solution).
/// Throws std::invalid_argument for sizes, non-finite entries, Q, Q_f not
/// symmetric >= 0, R not symmetric > 0, or N < 1.
RiccatiRecursion riccati_recursion(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, const Eigen::MatrixXd& Q,
                                   const Eigen::MatrixXd& R, const Eigen::MatrixXd& Q_f, int N);

/// Residual matrices (left minus right side) of the two equations at X, for
/// tests and diagnostics.  Sizes as the header; no checks beyond sizes
/// (std::invalid_argument).
Eigen::MatrixXd care_residual(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, const Eigen::MatrixXd& Q,
                              const Eigen::MatrixXd& R, const Eigen::MatrixXd& X);
Eigen::MatrixXd dare_residual(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, const Eigen::MatrixXd& Q,
                              const Eigen::MatrixXd& R, const Eigen::MatrixXd& X);

}  // namespace control
