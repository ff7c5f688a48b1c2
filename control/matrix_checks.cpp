#include "aero/eigen_dense.h"

#include "control/matrix_checks.h"

#include <algorithm>
#include <cmath>
#include <complex>
#include <sstream>
#include <stdexcept>

namespace control::checks {

std::string dims(const Eigen::MatrixXd& M) { return std::to_string(M.rows()) + "x" + std::to_string(M.cols()); }

void fail(const char* who, const std::string& what) { throw std::invalid_argument(std::string(who) + ": " + what); }

Eigen::MatrixXd symmetrized(const Eigen::MatrixXd& M) { return 0.5 * (M + M.transpose()); }

namespace {
// Smallest singular value of the wide M (n x (n + m)) when it may be <= thr;
// otherwise any lower bound of it above thr.  sigma(M) = sigma(R) for the QR
// factorization M^H = Q R (R n x n), and sigma_min(R) = 1 / |R^{-1}|_2 >=
// 1 / |R^{-1}|_F: one Householder QR and a triangular inverse decide the
// usual, clearly controllable case; the Jacobi SVD runs only when the bound
// is <= thr (sigma_min < sqrt(n) thr).  Both are backward stable, errors
// ~ eps |M| << thr.
template <class Matrix>
double smallest_singular_value_unless_above(const Matrix& M, double thr) {
  using Dense = Eigen::Matrix<typename Matrix::Scalar, Eigen::Dynamic, Eigen::Dynamic>;
  const Eigen::Index n = M.rows();
  const Eigen::HouseholderQR<Dense> qr(M.adjoint());
  const Dense R = qr.matrixQR().topRows(n).template triangularView<Eigen::Upper>();
  const Dense R_inv = R.template triangularView<Eigen::Upper>().solve(Dense::Identity(n, n));
  const double bound = 1.0 / R_inv.norm();
  if (std::isfinite(bound) && bound > thr) return bound;
  return Eigen::JacobiSVD<Dense>(M).singularValues()(n - 1);
}

}  // namespace

void check_symmetric(const char* who, const Eigen::MatrixXd& M, const std::string& name) {
  const double scale = std::max(1.0, M.cwiseAbs().maxCoeff());
  const double asym = (M - M.transpose()).cwiseAbs().maxCoeff();
  if (asym > 1e-10 * scale) {
    std::ostringstream s;
    s << name << " must be symmetric, but max |" << name << " - " << name << "^T| = " << asym;
    fail(who, s.str());
  }
}

// Eigenvalues of a symmetric matrix; a diagonal matrix (the usual weights) is its own answer.
Eigen::VectorXd symmetric_eigenvalues(const Eigen::MatrixXd& M) {
  bool diagonal = true;
  for (Eigen::Index j = 0; j < M.cols() && diagonal; ++j)
    for (Eigen::Index i = 0; i < M.rows(); ++i)
      if (i != j && M(i, j) != 0.0) {
        diagonal = false;
        break;
      }
  if (diagonal) return M.diagonal();
  return Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(M, Eigen::EigenvaluesOnly).eigenvalues();
}

// M symmetric >= 0.
void check_psd(const char* who, const Eigen::MatrixXd& M, const std::string& name) {
  check_symmetric(who, M, name);
  const Eigen::VectorXd ev = symmetric_eigenvalues(M);
  const double scale = std::max(1.0, ev.cwiseAbs().maxCoeff());
  if (ev.minCoeff() < -1e-10 * scale) {
    std::ostringstream s;
    s << name << " must be positive semidefinite, but its smallest eigenvalue is " << ev.minCoeff();
    fail(who, s.str());
  }
}

// M symmetric > 0.
void check_pd(const char* who, const Eigen::MatrixXd& M, const std::string& name) {
  check_symmetric(who, M, name);
  const Eigen::VectorXd ev = symmetric_eigenvalues(M);
  const double lmax = ev.cwiseAbs().maxCoeff();
  if (!(ev.minCoeff() > 1e-12 * lmax) || lmax == 0.0) {
    std::ostringstream s;
    s << name << " must be positive definite, but its smallest eigenvalue is " << ev.minCoeff() << " (largest " << lmax
      << ")";
    fail(who, s.str());
  }
}

// PBH test on the eigenvalues that need stabilizing.
void check_stabilizable(const char* who, const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, bool discrete) {
  const Eigen::Index n = A.rows(), m = B.cols();
  Eigen::EigenSolver<Eigen::MatrixXd> es(A, false);
  if (es.info() != Eigen::Success) throw std::runtime_error(std::string(who) + ": eigenvalues of A did not converge");
  // The 2-norms (each a symmetric eigenproblem) only when needed: |A|_2 <= |A|_F, so an
  // eigenvalue with Re lambda < -1e-9 max(1, |A|_F) needs no test.
  const double a_frobenius = std::max(1.0, A.norm());
  double a_norm = -1.0;
  for (Eigen::Index i = 0; i < n; ++i) {
    const std::complex<double> lambda = es.eigenvalues()(i);
    bool needs = discrete ? std::abs(lambda) >= 1.0 - 1e-9 : lambda.real() >= -1e-9 * a_frobenius;
    if (needs && !discrete) {
      if (a_norm < 0.0) a_norm = std::max(1.0, A.operatorNorm());
      needs = lambda.real() >= -1e-9 * a_norm;
    }
    // A conjugate pair has the same rank test: do the one with imag >= 0; a real
    // eigenvalue in real arithmetic (cheaper).
    if (!needs || lambda.imag() < 0.0) continue;
    // Relative to the tested matrix itself (its Frobenius norm, within sqrt(n) of
    // its 2-norm): scale-free. A floor such as max(1, |[A, B]|) made a ZOH model
    // at a high sample rate "not stabilizable" (there A_d - I and B_d shrink with
    // dt while |[A_d, B_d]| ~ 1: the F-4C at 1 kHz), and so a plant with its
    // time in kiloseconds.
    double smin = 0.0, thr = 0.0;
    if (lambda.imag() == 0.0) {
      Eigen::MatrixXd M(n, n + m);
      M << A - lambda.real() * Eigen::MatrixXd::Identity(n, n), B;
      thr = 1e-9 * M.norm();
      smin = smallest_singular_value_unless_above(M, thr);
    } else {
      Eigen::MatrixXcd M(n, n + m);
      M << A.cast<std::complex<double>>() - lambda * Eigen::MatrixXcd::Identity(n, n), B.cast<std::complex<double>>();
      thr = 1e-9 * M.norm();
      smin = smallest_singular_value_unless_above(M, thr);
    }
    if (smin <= thr) {
      std::ostringstream s;
      s << "(A, B) is not stabilizable: the eigenvalue " << lambda.real() << (lambda.imag() < 0 ? " - " : " + ")
        << std::abs(lambda.imag()) << "i of A, " << (discrete ? "|lambda| >= 1" : "Re lambda >= 0")
        << ", is uncontrollable (PBH: smallest singular value of [A - lambda I, B] = " << smin
        << ", not above 1e-9 of its norm, " << thr << ")";
      fail(who, s.str());
    }
  }
}

}  // namespace control::checks
