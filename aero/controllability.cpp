#include "aero/eigen_dense.h"

#include "aero/controllability.h"

#include <Eigen/Eigenvalues>
#include <Eigen/SVD>
#include <stdexcept>
#include <string>

namespace aero {

namespace {

template <typename Matrix>
NumericalRank rank_of(const Matrix& M, double rel_tol) {
  NumericalRank r;
  if (M.size() == 0) return r;
  Eigen::JacobiSVD<Matrix> svd(M);  // singular values only
  r.singular_values = svd.singularValues();
  const double smax = r.singular_values.size() > 0 ? r.singular_values(0) : 0.0;
  r.threshold = rel_tol * smax;
  for (Eigen::Index i = 0; i < r.singular_values.size(); ++i)
    if (r.singular_values(i) > r.threshold) ++r.rank;
  return r;
}

void check_pair(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, const char* who, const char* bname,
                bool b_is_rows) {
  if (A.rows() != A.cols() || A.rows() == 0)
    throw std::invalid_argument(std::string(who) + ": A must be square with n >= 1, got " +
                                std::to_string(A.rows()) + " x " + std::to_string(A.cols()));
  const Eigen::Index dim = b_is_rows ? B.cols() : B.rows();
  if (dim != A.rows())
    throw std::invalid_argument(std::string(who) + ": " + bname + " must have " + std::to_string(A.rows()) +
                                (b_is_rows ? " columns" : " rows") + ", got " + std::to_string(B.rows()) +
                                " x " + std::to_string(B.cols()));
  if (!A.allFinite() || !B.allFinite())
    throw std::invalid_argument(std::string(who) + ": A or " + bname + " has NaN or infinite entries");
}

Eigen::MatrixXd krylov(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, double scale) {
  const Eigen::Index n = A.rows(), m = B.cols();
  Eigen::MatrixXd Q(n, n * m);
  if (m == 0) return Q;
  Q.leftCols(m) = B;
  for (Eigen::Index k = 1; k < n; ++k) Q.middleCols(k * m, m) = (A * Q.middleCols((k - 1) * m, m)) / scale;
  return Q;
}

RankReport report(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, double rel_tol) {
  const Eigen::Index n = A.rows(), m = B.cols();
  RankReport out;
  out.n = static_cast<int>(n);
  Eigen::EigenSolver<Eigen::MatrixXd> es(A, /*computeEigenvectors=*/false);
  if (es.info() != Eigen::Success) throw std::runtime_error("controllability: eigenvalue iteration failed");
  const Eigen::VectorXcd& lambda = es.eigenvalues();
  double rho = lambda.cwiseAbs().maxCoeff();
  if (rho == 0.0) rho = A.norm();
  if (rho == 0.0) rho = 1.0;
  out.kalman = rank_of(krylov(A, B, rho), rel_tol);
  out.full_rank = out.kalman.rank == out.n;

  out.pbh_full_rank = true;
  for (Eigen::Index i = 0; i < n; ++i) {
    Eigen::MatrixXcd P(n, n + m);
    P.leftCols(n) = lambda(i) * Eigen::MatrixXcd::Identity(n, n) - A.cast<std::complex<double>>();
    P.rightCols(m) = B.cast<std::complex<double>>();
    const NumericalRank r = rank_of(P, rel_tol);
    PbhTest t;
    t.eigenvalue = lambda(i);
    t.sigma_min = r.singular_values(n - 1);
    t.threshold = r.threshold;
    t.full_rank = r.rank == out.n;
    if (!t.full_rank) {
      out.pbh_full_rank = false;
      out.deficient_eigenvalues.push_back(lambda(i));
    }
    out.pbh.push_back(t);
  }
  return out;
}

}  // namespace

NumericalRank numerical_rank(const Eigen::MatrixXd& M, double rel_tol) { return rank_of(M, rel_tol); }
NumericalRank numerical_rank(const Eigen::MatrixXcd& M, double rel_tol) { return rank_of(M, rel_tol); }

Eigen::MatrixXd controllability_matrix(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B) {
  check_pair(A, B, "controllability_matrix", "B", false);
  return krylov(A, B, 1.0);
}

Eigen::MatrixXd observability_matrix(const Eigen::MatrixXd& A, const Eigen::MatrixXd& C) {
  check_pair(A, C, "observability_matrix", "C", true);
  const Eigen::MatrixXd At = A.transpose(), Ct = C.transpose();
  return krylov(At, Ct, 1.0).transpose();
}

RankReport controllability(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, double rel_tol) {
  check_pair(A, B, "controllability", "B", false);
  return report(A, B, rel_tol);
}

RankReport observability(const Eigen::MatrixXd& A, const Eigen::MatrixXd& C, double rel_tol) {
  check_pair(A, C, "observability", "C", true);
  const Eigen::MatrixXd At = A.transpose(), Ct = C.transpose();
  return report(At, Ct, rel_tol);
}

}  // namespace aero
