#pragma once
// Characteristic polynomial by Faddeev-LeVerrier, an independent check of the
// Schur / eigenvalue routes in aero/polynomial.h and aero/modes.h:
//   M_0 = 0, c_0 = 1;  M_k = A M_{k-1} + c_{k-1} I,  c_k = -tr(A M_k) / k,
// det(sI - A) = s^n + c_1 s^{n-1} + ... + c_n. Exact algebra (numerically fine
// for the small, well-scaled matrices of the tests). Returns [1, c_1 .. c_n].
#include <Eigen/Core>

namespace test_support {

inline Eigen::VectorXd faddeev_leverrier(const Eigen::MatrixXd& A) {
  const Eigen::Index n = A.rows();
  Eigen::VectorXd c(n + 1);
  c(0) = 1.0;
  Eigen::MatrixXd M = Eigen::MatrixXd::Zero(n, n);
  for (Eigen::Index k = 1; k <= n; ++k) {
    M = A * M + c(k - 1) * Eigen::MatrixXd::Identity(n, n);
    c(k) = -(A * M).trace() / static_cast<double>(k);
  }
  return c;
}

}  // namespace test_support
