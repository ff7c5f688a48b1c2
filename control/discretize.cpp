#include "control/discretize.h"

#include <cmath>
#include <sstream>
#include <stdexcept>
#include <unsupported/Eigen/MatrixFunctions>

namespace control {
namespace {

void check_inputs(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, double dt_s, const char* who) {
  auto fail = [who](const std::string& what) { throw std::invalid_argument(std::string(who) + ": " + what); };
  if (!std::isfinite(dt_s) || dt_s <= 0.0) {
    std::ostringstream s;
    s << "sample period dt_s = " << dt_s << " must be finite and > 0";
    fail(s.str());
  }
  if (A.rows() != A.cols())
    fail("A is " + std::to_string(A.rows()) + "x" + std::to_string(A.cols()) + " but must be square");
  if (B.rows() != A.rows())
    fail("B is " + std::to_string(B.rows()) + "x" + std::to_string(B.cols()) + " but A is " +
         std::to_string(A.rows()) + "x" + std::to_string(A.cols()) + ", so B must have " +
         std::to_string(A.rows()) + " rows");
  if (!A.allFinite()) fail("A has a non-finite entry");
  if (!B.allFinite()) fail("B has a non-finite entry");
}

Eigen::MatrixXd exp_checked(const Eigen::MatrixXd& M, double dt_s, const char* who) {
  if (M.size() == 0) return M;
  Eigen::MatrixXd E = M.exp();  // not const: returned (moved)
  if (!E.allFinite()) {
    std::ostringstream s;
    s << who << ": e^{A T} overflowed for dt_s = " << dt_s << " (1-norm of the augmented matrix [[A T, B T], ...] = "
      << M.cwiseAbs().colwise().sum().maxCoeff() << "); use a shorter sample period";
    throw std::range_error(s.str());
  }
  return E;
}

}  // namespace

ZohMatrices zoh_matrices(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, double dt_s) {
  check_inputs(A, B, dt_s, "zoh_matrices");
  const Eigen::Index n = A.rows(), m = B.cols();
  // Van Loan: exp([[A, B], [0, 0]] T) = [[Ad, Bd], [0, I]].
  Eigen::MatrixXd M = Eigen::MatrixXd::Zero(n + m, n + m);
  M.topLeftCorner(n, n) = A * dt_s;
  M.topRightCorner(n, m) = B * dt_s;
  const Eigen::MatrixXd E = exp_checked(M, dt_s, "zoh_matrices");
  return {E.topLeftCorner(n, n), E.topRightCorner(n, m)};
}

FohMatrices foh_matrices(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, double dt_s) {
  check_inputs(A, B, dt_s, "foh_matrices");
  const Eigen::Index n = A.rows(), m = B.cols();
  // exp([[A, B, 0], [0, 0, I/T], [0, 0, 0]] T) = [[Ad, G1, G2], [0, I, I], [0, 0, I]].
  Eigen::MatrixXd M = Eigen::MatrixXd::Zero(n + 2 * m, n + 2 * m);
  M.block(0, 0, n, n) = A * dt_s;
  M.block(0, n, n, m) = B * dt_s;
  M.block(n, n + m, m, m) = Eigen::MatrixXd::Identity(m, m);
  const Eigen::MatrixXd E = exp_checked(M, dt_s, "foh_matrices");
  const Eigen::MatrixXd G1 = E.block(0, n, n, m), G2 = E.block(0, n + m, n, m);
  return {E.block(0, 0, n, n), G1 - G2, G2};
}

DiscreteStateSpace discretize_zoh(const StateSpace& sys, double dt_s) {
  validate(sys);
  ZohMatrices z = zoh_matrices(sys.A, sys.B, dt_s);
  return {std::move(z.Ad), std::move(z.Bd), sys.C, sys.D, dt_s,
          sys.state_names, sys.input_names, sys.output_names};
}

}  // namespace control
