#include "aero/eigen_dense.h"

#include "control/riccati_kernels.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace control::detail {

// In-place inverse of the square M by Gauss-Jordan elimination with partial (row)
// pivoting (Higham, "Accuracy and Stability of Numerical Algorithms", 2nd ed.,
// 14.4: same pivots as LU with partial pivoting, forward error of the same
// order as inversion by LU; N^3 multiply-adds, half those of LU + inverse).
// log_abs_det = sum log |pivot|.  Returns false at a zero or non-finite pivot.
// pivots / column / row: workspace of size N.
bool gauss_jordan_inverse(Eigen::MatrixXd& M, std::vector<Eigen::Index>& pivots, Eigen::VectorXd& column,
                          Eigen::VectorXd& row, double& log_abs_det) {
  const Eigen::Index N = M.rows();
  log_abs_det = 0.0;
  for (Eigen::Index k = 0; k < N; ++k) {
    Eigen::Index p = 0;
    const double amax = M.col(k).tail(N - k).cwiseAbs().maxCoeff(&p);
    if (!(amax > 0.0) || !std::isfinite(amax)) return false;
    p += k;
    pivots[static_cast<std::size_t>(k)] = p;
    if (p != k) M.row(p).swap(M.row(k));
    const double inv_pivot = 1.0 / M(k, k);
    log_abs_det += std::log(std::abs(M(k, k)));
    // Row k <- row k / pivot (with M(k, k) <- 1 / pivot); every other row i <- row i - M(i, k) row k,
    // column k <- -M(i, k) / pivot: one rank-1 update, column by column (contiguous).
    column = M.col(k);
    column(k) = 0.0;
    M(k, k) = 1.0;
    row = M.row(k).transpose() * inv_pivot;
    M.row(k) = row.transpose();
    M.col(k).setZero();
    M(k, k) = inv_pivot;
    const double* __restrict c = column.data();
    for (Eigen::Index j = 0; j < N; ++j) {
      double* __restrict m = M.data() + j * N;  // column j (contiguous, column-major)
      const double r = row(j);
      for (Eigen::Index i = 0; i < N; ++i) m[i] -= r * c[i];
    }
  }
  // (P M)^{-1} P = M^{-1}: undo the row interchanges as column interchanges, last first.
  for (Eigen::Index k = N - 1; k >= 0; --k) {
    const Eigen::Index p = pivots[static_cast<std::size_t>(k)];
    if (p != k) M.col(p).swap(M.col(k));
  }
  return true;
}

// Solves Ac^T E + E Ac = C for real Ac with no eigenvalue pair lambda_i + conj(lambda_j) = 0
// (Bartels & Stewart, CACM 15, 1972, on Eigen's complex Schur form Ac = U T U^H:
// T^H Et + Et T = U^H C U, column by column, each a lower-triangular solve).
// Returns false if the Schur form fails or the result is not finite.
bool solve_lyapunov(const Eigen::MatrixXd& Ac, const Eigen::MatrixXd& C, Eigen::MatrixXd& E) {
  const Eigen::Index n = Ac.rows();
  const Eigen::ComplexSchur<Eigen::MatrixXd> schur(Ac);
  if (schur.info() != Eigen::Success) return false;
  const Eigen::MatrixXcd& U = schur.matrixU();
  const Eigen::MatrixXcd& T = schur.matrixT();
  const Eigen::MatrixXcd Ct = U.adjoint() * C * U;
  Eigen::MatrixXcd Et(n, n);
  const Eigen::MatrixXcd TH = T.adjoint();
  for (Eigen::Index j = 0; j < n; ++j) {
    Eigen::VectorXcd rhs = Ct.col(j);
    if (j > 0) rhs -= Et.leftCols(j) * T.col(j).head(j);
    Eigen::MatrixXcd L = TH;
    L.diagonal().array() += T(j, j);
    Et.col(j) = L.triangularView<Eigen::Lower>().solve(rhs);
  }
  E = (U * Et * U.adjoint()).real();
  E = 0.5 * (E + E.transpose());
  return E.allFinite();
}

// X - Ac^T X Ac = C for a Schur-stable Ac (spectral radius < 1), by Smith's
// doubling (Smith, SIAM J. Appl. Math. 16, 1968): X = sum_k (Ac^T)^k C Ac^k,
// X_{j+1} = X_j + (A_j)^T X_j A_j, A_{j+1} = A_j^2, X_0 = C, A_0 = Ac, which
// doubles the terms summed per step. Returns false unless it converges.
bool solve_stein(const Eigen::MatrixXd& Ac, const Eigen::MatrixXd& C, Eigen::MatrixXd& X) {
  X = C;
  Eigen::MatrixXd Aj = Ac;
  for (int j = 0; j < 64; ++j) {
    const Eigen::MatrixXd term = Aj.transpose() * X * Aj;
    X += term;
    Aj = (Aj * Aj).eval();
    if (!X.allFinite()) return false;
    if (term.norm() <= 1e-17 * std::max(X.norm(), std::numeric_limits<double>::min()) || Aj.norm() == 0.0) {
      X = 0.5 * (X + X.transpose());
      return true;
    }
  }
  return false;
}

}  // namespace control::detail
