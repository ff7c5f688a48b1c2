#pragma once
// Argument checks shared by the linear-quadratic solvers (control/riccati.h,
// control/lq_tracker.h): every failure is a std::invalid_argument
// "WHO: WHAT" naming the matrix and the reason, with the tolerances of
// riccati.h (symmetry 1e-10 max(1, max|M|), semidefiniteness -1e-10
// max(1, max|lambda|), definiteness lambda_min > 1e-12 max|lambda|).
#include <Eigen/Core>
#include <string>

namespace control::checks {

/// "RxC" of M.
std::string dims(const Eigen::MatrixXd& M);
/// Throws std::invalid_argument(who + ": " + what).
[[noreturn]] void fail(const char* who, const std::string& what);
/// (M + M^T) / 2.
Eigen::MatrixXd symmetrized(const Eigen::MatrixXd& M);

/// max |M - M^T| <= 1e-10 max(1, max |M|), else throws "NAME must be symmetric, ...".
void check_symmetric(const char* who, const Eigen::MatrixXd& M, const std::string& name);
/// Eigenvalues of the symmetric M (its lower triangle), ascending; a diagonal
/// M (the usual weights) gives its diagonal, in its order.
Eigen::VectorXd symmetric_eigenvalues(const Eigen::MatrixXd& M);
/// M symmetric >= 0 (precondition: M square and finite).
void check_psd(const char* who, const Eigen::MatrixXd& M, const std::string& name);
/// M symmetric > 0 (precondition: M square and finite).
void check_pd(const char* who, const Eigen::MatrixXd& M, const std::string& name);

/// PBH test (Hautus): every eigenvalue lambda of A with Re lambda >= 0
/// (continuous) or |lambda| >= 1 (discrete) has rank [A - lambda I, B] = n,
/// judged by its smallest singular value > 1e-9 max(1, |[A B]|_2); else
/// throws naming the uncontrollable eigenvalue and that singular value.
/// std::runtime_error when A's eigenvalues do not converge.
/// Preconditions: A n x n, B n x m, finite.
void check_stabilizable(const char* who, const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, bool discrete);

}  // namespace control::checks
