#pragma once
// The linear-algebra steps of the Riccati solvers (control/riccati.cpp): the
// inverse with its log-determinant that the CARE's sign iteration takes each
// step, and the two linear matrix equations of their Newton refinements, the
// continuous Lyapunov equation (Kleinman's step of the CARE) and the discrete
// one, the Stein equation (Hewer's step of the DARE).
#include <Eigen/Core>

#include <vector>

namespace control::detail {

/// In-place inverse of the square M by Gauss-Jordan elimination with partial
/// pivoting; log_abs_det = sum log |pivot|. False at a zero or non-finite
/// pivot. pivots / column / row: workspace of size N.
bool gauss_jordan_inverse(Eigen::MatrixXd& M, std::vector<Eigen::Index>& pivots, Eigen::VectorXd& column,
                          Eigen::VectorXd& row, double& log_abs_det);

/// Ac^T E + E Ac = C for a real Ac with no eigenvalue pair lambda_i +
/// conj(lambda_j) = 0 (Bartels & Stewart, CACM 15, 1972, on Eigen's complex
/// Schur form). False if the Schur form fails or E is not finite.
bool solve_lyapunov(const Eigen::MatrixXd& Ac, const Eigen::MatrixXd& C, Eigen::MatrixXd& E);

/// X - Ac^T X Ac = C for a Schur-stable Ac (spectral radius < 1), by Smith's
/// doubling (SIAM J. Appl. Math. 16, 1968). False unless it converges.
bool solve_stein(const Eigen::MatrixXd& Ac, const Eigen::MatrixXd& C, Eigen::MatrixXd& X);

}  // namespace control::detail
