#include "aero/eigen_dense.h"

#include "control/lq_tracker.h"

#include <Eigen/Cholesky>
#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <complex>
#include <functional>
#include <sstream>
#include <stdexcept>
#include <unordered_set>

#include "control/lqr.h"
#include "control/matrix_checks.h"

namespace control {
namespace {

using checks::dims;
using checks::fail;

std::string indexed(const char* name, std::size_t k) { return std::string(name) + "[" + std::to_string(k) + "]"; }

void check_system(const char* who, const Eigen::MatrixXd& A, const Eigen::MatrixXd& B) {
  if (A.rows() == 0 || A.rows() != A.cols()) fail(who, "A is " + dims(A) + " but must be square with n >= 1");
  if (B.rows() != A.rows() || B.cols() == 0)
    fail(who, "B is " + dims(B) + " but must be " + std::to_string(A.rows()) + "xm with m >= 1 (A is " + dims(A) +
                  ")");
  if (!A.allFinite()) fail(who, "A has a non-finite (NaN or infinite) entry");
  if (!B.allFinite()) fail(who, "B has a non-finite (NaN or infinite) entry");
}

void check_square(const char* who, const Eigen::MatrixXd& M, Eigen::Index n, const std::string& name,
                  const char* like) {
  if (M.rows() != n || M.cols() != n)
    fail(who, name + " is " + dims(M) + " but must be " + std::to_string(n) + "x" + std::to_string(n) + " (" + like +
                  ")");
  if (!M.allFinite()) fail(who, name + " has a non-finite (NaN or infinite) entry");
}

// A state weight: n x n, finite, symmetric >= 0 (tolerances as riccati.h).
void check_state_weight(const char* who, const Eigen::MatrixXd& M, Eigen::Index n, const std::string& name) {
  check_square(who, M, n, name, "like A");
  checks::check_psd(who, M, name);
}

// An input weight: m x m, finite, symmetric > 0.
void check_input_weight(const char* who, const Eigen::MatrixXd& M, Eigen::Index m, const std::string& name) {
  check_square(who, M, m, name, "B has that many columns");
  checks::check_pd(who, M, name);
}

void check_vector(const char* who, const Eigen::VectorXd& x, Eigen::Index n, const std::string& name) {
  if (x.size() != n)
    fail(who, name + " has " + std::to_string(x.size()) + " entries but must have n = " + std::to_string(n));
  if (!x.allFinite()) fail(who, name + " has a non-finite (NaN or infinite) entry");
}

void check_reference(const char* who, const std::vector<Eigen::VectorXd>& x_ref, std::size_t N, Eigen::Index n) {
  if (x_ref.size() != N + 1)
    fail(who, "x_ref has " + std::to_string(x_ref.size()) + " vectors but must have N + 1 = " +
                  std::to_string(N + 1) + " (xbar_0..xbar_N, one per state x_0..x_N)");
  for (std::size_t k = 0; k < x_ref.size(); ++k) check_vector(who, x_ref[k], n, indexed("x_ref", k));
}

using checks::symmetrized;

// The backward sweep on validated, symmetrized data. Q(k) for k = 0..N, R(k) for k = 0..N-1.
LqTracker sweep(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B,
                const std::function<const Eigen::MatrixXd&(std::size_t)>& Q,
                const std::function<const Eigen::MatrixXd&(std::size_t)>& R, const std::vector<Eigen::VectorXd>& xbar,
                std::size_t N) {
  LqTracker t;
  t.S.resize(N + 1);
  t.v.resize(N + 1);
  t.c.resize(N + 1);
  t.K.resize(N);
  t.u_ff.resize(N);
  t.S[N] = Q(N);
  t.v[N] = Q(N) * xbar[N];
  t.c[N] = xbar[N].dot(t.v[N]);
  for (std::size_t k = N; k-- > 0;) {
    const Eigen::MatrixXd& S1 = t.S[k + 1];
    const Eigen::VectorXd& v1 = t.v[k + 1];
    const Eigen::MatrixXd BtS = B.transpose() * S1;
    const Eigen::LLT<Eigen::MatrixXd> M(R(k) + BtS * B);  // R_k + B^T S_{k+1} B > 0 since R_k > 0
    const Eigen::VectorXd Btv = B.transpose() * v1;
    Eigen::MatrixXd K = M.solve(BtS * A);
    Eigen::VectorXd uff = M.solve(Btv);
    t.S[k] = symmetrized(A.transpose() * S1 * A - (BtS * A).transpose() * K + Q(k));
    t.v[k] = (A - B * K).transpose() * v1 + Q(k) * xbar[k];
    t.c[k] = t.c[k + 1] + xbar[k].dot(Q(k) * xbar[k]) - Btv.dot(uff);
    t.K[k] = std::move(K);
    t.u_ff[k] = std::move(uff);
  }
  t.Q0 = Q(0);
  t.xbar0 = xbar[0];
  return t;
}

}  // namespace

Eigen::VectorXd LqTracker::control(int k, const Eigen::VectorXd& x_k) const {
  if (k < 0 || k >= horizon())
    fail("LqTracker::control", "step k = " + std::to_string(k) + " is outside [0, N) with N = " +
                                   std::to_string(horizon()));
  const Eigen::MatrixXd& Kk = K[static_cast<std::size_t>(k)];
  check_vector("LqTracker::control", x_k, Kk.cols(), "x_k");
  return -Kk * x_k + u_ff[static_cast<std::size_t>(k)];
}

double LqTracker::optimal_cost(const Eigen::VectorXd& x0) const {
  if (S.empty()) fail("LqTracker::optimal_cost", "the tracker is empty");
  check_vector("LqTracker::optimal_cost", x0, S.front().rows(), "x0");
  const Eigen::VectorXd e0 = x0 - xbar0;
  return x0.dot(S.front() * x0) - 2.0 * x0.dot(v.front()) + c.front() - e0.dot(Q0 * e0);
}

LqTracker lq_tracker(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, const Eigen::MatrixXd& Q,
                     const Eigen::MatrixXd& R, const Eigen::MatrixXd& Q_f, int N,
                     const std::vector<Eigen::VectorXd>& x_ref) {
  constexpr const char* who = "lq_tracker";
  check_system(who, A, B);
  check_state_weight(who, Q, A.rows(), "Q");
  check_state_weight(who, Q_f, A.rows(), "Q_f");
  check_input_weight(who, R, B.cols(), "R");
  if (N < 1) fail(who, "horizon N = " + std::to_string(N) + " must be >= 1");
  const auto n_steps = static_cast<std::size_t>(N);
  check_reference(who, x_ref, n_steps, A.rows());
  const Eigen::MatrixXd Qs = symmetrized(Q), Qfs = symmetrized(Q_f), Rs = symmetrized(R);
  return sweep(
      A, B, [&](std::size_t k) -> const Eigen::MatrixXd& { return k == n_steps ? Qfs : Qs; },
      [&](std::size_t) -> const Eigen::MatrixXd& { return Rs; }, x_ref, n_steps);
}

LqTracker lq_tracker(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, const std::vector<Eigen::MatrixXd>& Q_seq,
                     const std::vector<Eigen::MatrixXd>& R_seq, const std::vector<Eigen::VectorXd>& x_ref) {
  constexpr const char* who = "lq_tracker";
  check_system(who, A, B);
  const std::size_t N = R_seq.size();
  if (N < 1) fail(who, "R_seq is empty: the horizon N = R_seq.size() must be >= 1");
  if (Q_seq.size() != N + 1)
    fail(who, "Q_seq has " + std::to_string(Q_seq.size()) + " matrices but must have N + 1 = " +
                  std::to_string(N + 1) + " (Q_0..Q_N, Q_N terminal; N = R_seq.size())");
  check_reference(who, x_ref, N, A.rows());
  std::vector<Eigen::MatrixXd> Qs(N + 1), Rs(N);
  for (std::size_t k = 0; k <= N; ++k) {
    check_state_weight(who, Q_seq[k], A.rows(), indexed("Q_seq", k));
    Qs[k] = symmetrized(Q_seq[k]);
  }
  for (std::size_t k = 0; k < N; ++k) {
    check_input_weight(who, R_seq[k], B.cols(), indexed("R_seq", k));
    Rs[k] = symmetrized(R_seq[k]);
  }
  return sweep(
      A, B, [&](std::size_t k) -> const Eigen::MatrixXd& { return Qs[k]; },
      [&](std::size_t k) -> const Eigen::MatrixXd& { return Rs[k]; }, x_ref, N);
}

std::vector<Eigen::VectorXd> reference_centers(const LqTracker& tracker) {
  std::vector<Eigen::VectorXd> r;
  r.reserve(tracker.S.size());
  for (std::size_t k = 0; k < tracker.S.size(); ++k) {
    const Eigen::PartialPivLU<Eigen::MatrixXd> lu(tracker.S[k]);
    if (!(lu.rcond() >= 1e-13)) {
      std::ostringstream s;
      s << "reference_centers: S[" << k << "] is singular (rcond " << lu.rcond()
        << "), so the cost-to-go has no center r_k = S_k^{-1} v_k (a state with zero weight that the input cannot "
           "reach in the remaining steps); use the v form";
      throw std::domain_error(s.str());
    }
    r.emplace_back(lu.solve(tracker.v[k]));
  }
  return r;
}

Eigen::MatrixXd steady_state_adjoint_gain(const Eigen::MatrixXd& A_cl, const Eigen::MatrixXd& Q) {
  constexpr const char* who = "steady_state_adjoint_gain";
  if (A_cl.rows() == 0 || A_cl.rows() != A_cl.cols())
    fail(who, "A_cl is " + dims(A_cl) + " but must be square with n >= 1");
  if (!A_cl.allFinite()) fail(who, "A_cl has a non-finite (NaN or infinite) entry");
  check_square(who, Q, A_cl.rows(), "Q", "like A_cl");
  const Eigen::Index n = A_cl.rows();
  const Eigen::PartialPivLU<Eigen::MatrixXd> lu(Eigen::MatrixXd::Identity(n, n) - A_cl.transpose());
  if (!(lu.rcond() >= 1e-12)) {
    const Eigen::VectorXcd ev = Eigen::EigenSolver<Eigen::MatrixXd>(A_cl, false).eigenvalues();
    Eigen::Index i_near = 0;
    (ev.array() - 1.0).abs().minCoeff(&i_near);
    std::ostringstream s;
    s << who << ": I - A_cl^T is singular (rcond " << lu.rcond() << "): the closed loop has the eigenvalue "
      << ev(i_near) << " at z = 1 (e.g. an integrator without feedback), so v_k = A_cl^T v_{k+1} + Q xbar grows "
      << "without bound as the horizon grows and there is no steady-state feedforward";
    throw std::domain_error(s.str());
  }
  return lu.solve(Q);
}

SteadyStateLqTracker steady_state_lq_tracker(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B,
                                             const Eigen::MatrixXd& Q, const Eigen::MatrixXd& R) {
  const LqrResult d = dlqr(A, B, Q, R);  // validates; throws if (A, B) not stabilizable
  SteadyStateLqTracker t;
  t.W = d.K;
  t.S = d.S;
  t.closed_loop_poles = d.closed_loop_poles;
  const Eigen::MatrixXd G = steady_state_adjoint_gain(A - B * d.K, symmetrized(Q));
  const Eigen::LLT<Eigen::MatrixXd> M(symmetrized(R) + B.transpose() * d.S * B);
  t.H = M.solve(B.transpose() * G);
  return t;
}

Eigen::VectorXd SteadyStateLqTracker::feedforward(const Eigen::VectorXd& xbar) const {
  check_vector("SteadyStateLqTracker::feedforward", xbar, H.cols(), "xbar");
  return H * xbar;
}

Eigen::VectorXd SteadyStateLqTracker::control(const Eigen::VectorXd& x, const Eigen::VectorXd& xbar) const {
  check_vector("SteadyStateLqTracker::control", x, W.cols(), "x");
  check_vector("SteadyStateLqTracker::control", xbar, H.cols(), "xbar");
  return -W * x + H * xbar;
}

Eigen::VectorXd vector_by_name(const std::vector<std::string>& names,
                               const std::vector<std::pair<std::string, double>>& entries) {
  Eigen::VectorXd out = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(names.size()));
  std::unordered_set<std::string> seen;
  for (const auto& [name, value] : entries) {
    const auto it = std::find(names.begin(), names.end(), name);
    if (it == names.end()) {
      std::string valid;
      for (const auto& nm : names) valid += (valid.empty() ? "" : ", ") + nm;
      fail("vector_by_name", "unknown name '" + name + "'; valid names: " + (valid.empty() ? "(none)" : valid));
    }
    if (!seen.insert(name).second) fail("vector_by_name", "'" + name + "' is given twice");
    if (!std::isfinite(value)) fail("vector_by_name", "the value for '" + name + "' is not finite");
    out(it - names.begin()) = value;
  }
  return out;
}

StateSpace tracking_model(const aero::LinearModel& lin, const std::vector<std::string>& states,
                          const std::vector<std::string>& inputs) {
  const StateSpace full = make_state_space(lin.A, lin.B, lin.states, lin.inputs);
  return selected(full, states.empty() ? lin.states : states, inputs.empty() ? lin.inputs : inputs);
}

}  // namespace control
