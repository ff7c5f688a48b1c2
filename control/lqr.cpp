#include "aero/eigen_dense.h"

#include "control/lqr.h"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <algorithm>
#include <complex>
#include <stdexcept>

namespace control {
namespace {

Eigen::VectorXcd sorted_eigenvalues(const Eigen::MatrixXd& M) {
  Eigen::EigenSolver<Eigen::MatrixXd> es(M, false);
  if (es.info() != Eigen::Success) throw std::runtime_error("lqr: eigenvalues of A - B K did not converge");
  Eigen::VectorXcd ev = es.eigenvalues();
  std::sort(ev.data(), ev.data() + ev.size(), [](const std::complex<double>& a, const std::complex<double>& b) {
    return a.real() != b.real() ? a.real() < b.real() : a.imag() < b.imag();
  });
  return ev;
}

}  // namespace

LqrResult lqr(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, const Eigen::MatrixXd& Q,
              const Eigen::MatrixXd& R) {
  const RiccatiSolution s = solve_care(A, B, Q, R);  // validates the inputs
  LqrResult r;
  r.S = s.X;
  r.K = (0.5 * (R + R.transpose())).llt().solve(B.transpose() * s.X);
  r.closed_loop_poles = sorted_eigenvalues(A - B * r.K);
  r.residual = s.residual;
  r.relative_residual = s.relative_residual;
  return r;
}

LqrResult dlqr(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, const Eigen::MatrixXd& Q,
               const Eigen::MatrixXd& R) {
  const RiccatiSolution s = solve_dare(A, B, Q, R);  // validates the inputs
  LqrResult r;
  r.S = s.X;
  const Eigen::MatrixXd BtS = B.transpose() * s.X;
  const Eigen::MatrixXd M = 0.5 * (R + R.transpose()) + BtS * B;
  r.K = M.llt().solve(BtS * A);
  r.closed_loop_poles = sorted_eigenvalues(A - B * r.K);
  r.residual = s.residual;
  r.relative_residual = s.relative_residual;
  return r;
}

RiccatiRecursion finite_horizon_dlqr(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, const Eigen::MatrixXd& Q,
                                     const Eigen::MatrixXd& R, const Eigen::MatrixXd& Q_f, int N) {
  return riccati_recursion(A, B, Q, R, Q_f, N);
}

}  // namespace control
