#include "aero/transfer_function.h"

#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace aero {

namespace {

std::string matrix_size(const Eigen::MatrixXd& M) { return std::to_string(M.rows()) + " x " + std::to_string(M.cols()); }

// Validates (A, B, C, D) and returns D with the right size (zeros when empty).
Eigen::MatrixXd checked_D(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, const Eigen::MatrixXd& C,
                          const Eigen::MatrixXd& D, const char* who) {
  const Eigen::Index n = A.rows();
  if (A.cols() != n) throw std::invalid_argument(std::string(who) + ": A must be square, got " + matrix_size(A));
  if (B.rows() != n) throw std::invalid_argument(std::string(who) + ": B must have n = " + std::to_string(n) + " rows, got " + matrix_size(B));
  if (C.cols() != n) throw std::invalid_argument(std::string(who) + ": C must have n = " + std::to_string(n) + " columns, got " + matrix_size(C));
  Eigen::MatrixXd Dm = D.size() == 0 ? Eigen::MatrixXd::Zero(C.rows(), B.cols()) : D;
  if (Dm.rows() != C.rows() || Dm.cols() != B.cols())
    throw std::invalid_argument(std::string(who) + ": D must be p x m = " + std::to_string(C.rows()) + " x " +
                                std::to_string(B.cols()) + " (or empty), got " + matrix_size(D));
  if (!A.allFinite() || !B.allFinite() || !C.allFinite() || !Dm.allFinite())
    throw std::invalid_argument(std::string(who) + ": A, B, C or D has NaN or infinite entries");
  return Dm;
}

Polynomial numerator_with(const Eigen::MatrixXd& A, const CharacteristicPolynomialWithScale& delta,
                          const Eigen::VectorXd& b, const Eigen::VectorXd& c, double d,
                          const TransferFunctionOptions& opt) {
  const Eigen::Index n = A.rows();
  const Eigen::MatrixXd Abc = A - b * c.transpose();
  const CharacteristicPolynomialWithScale shifted = characteristic_polynomial_with_scale(Abc, opt.characteristic);
  const Eigen::VectorXd& P = delta.polynomial.coefficients;  // length n + 1, P(0) = 1
  const Eigen::VectorXd& E = delta.magnitude.coefficients;
  const Eigen::VectorXd& Q = shifted.polynomial.coefficients;
  const Eigen::VectorXd& F = shifted.magnitude.coefficients;
  Eigen::VectorXd diff = Q - P;
  diff(0) = 0.0;  // both monic: exact
  for (Eigen::Index k = 1; k <= n; ++k)
    if (std::abs(diff(k)) <= opt.cancellation_rel_tol * std::max(E(k), F(k))) diff(k) = 0.0;
  // Exact leading coefficients from the Markov parameters c^T b, c^T A b.
  const double cb = c.dot(b);
  if (n >= 1) diff(1) = cb;
  if (n >= 2) diff(2) = c.dot(A * b) + P(1) * cb;
  return trim_leading_zeros(Polynomial(Eigen::VectorXd(diff + d * P)));
}

}  // namespace

Polynomial transfer_numerator(const Eigen::MatrixXd& A, const Eigen::VectorXd& b, const Eigen::VectorXd& c,
                              double d, const TransferFunctionOptions& options) {
  const Eigen::MatrixXd Dm = checked_D(A, b, c.transpose(), Eigen::MatrixXd::Constant(1, 1, d), "transfer_numerator");
  return numerator_with(A, characteristic_polynomial_with_scale(A, options.characteristic), b, c, Dm(0, 0), options);
}

TransferFunction transfer_function(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, const Eigen::MatrixXd& C,
                                   const Eigen::MatrixXd& D, int output, int input,
                                   const TransferFunctionOptions& options) {
  const Eigen::MatrixXd Dm = checked_D(A, B, C, D, "transfer_function");
  if (output < 0 || output >= C.rows())
    throw std::invalid_argument("transfer_function: output index " + std::to_string(output) + " out of range [0, " +
                                std::to_string(C.rows()) + ")");
  if (input < 0 || input >= B.cols())
    throw std::invalid_argument("transfer_function: input index " + std::to_string(input) + " out of range [0, " +
                                std::to_string(B.cols()) + ")");
  const CharacteristicPolynomialWithScale delta = characteristic_polynomial_with_scale(A, options.characteristic);
  TransferFunction g;
  g.denominator = delta.polynomial;
  g.numerator = numerator_with(A, delta, B.col(input), C.row(output).transpose(), Dm(output, input), options);
  return g;
}

TransferMatrix transfer_matrix(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, const Eigen::MatrixXd& C,
                               const Eigen::MatrixXd& D, const TransferFunctionOptions& options) {
  const Eigen::MatrixXd Dm = checked_D(A, B, C, D, "transfer_matrix");
  const CharacteristicPolynomialWithScale delta = characteristic_polynomial_with_scale(A, options.characteristic);
  TransferMatrix T;
  T.denominator = delta.polynomial;
  T.numerators.resize(static_cast<std::size_t>(C.rows()));
  for (Eigen::Index i = 0; i < C.rows(); ++i)
    for (Eigen::Index j = 0; j < B.cols(); ++j)
      T.numerators[static_cast<std::size_t>(i)].push_back(
          numerator_with(A, delta, B.col(j), C.row(i).transpose(), Dm(i, j), options));
  return T;
}

Eigen::VectorXcd transmission_zeros(const TransferFunction& g) {
  if (g.numerator.degree() < 0)
    throw std::invalid_argument("transmission_zeros: the numerator is identically zero (no transfer in this channel)");
  return roots(g.numerator);
}

Eigen::MatrixXcd evaluate_state_space(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, const Eigen::MatrixXd& C,
                                      const Eigen::MatrixXd& D, std::complex<double> s) {
  const Eigen::MatrixXd Dm = checked_D(A, B, C, D, "evaluate_state_space");
  const Eigen::Index n = A.rows();
  const Eigen::MatrixXcd X = s * Eigen::MatrixXcd::Identity(n, n) - A.cast<std::complex<double>>();
  const Eigen::MatrixXcd Y = X.partialPivLu().solve(B.cast<std::complex<double>>());
  return C.cast<std::complex<double>>() * Y + Dm.cast<std::complex<double>>();
}

}  // namespace aero
