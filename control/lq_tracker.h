#pragma once
// Discrete linear-quadratic TRACKING of a reference trajectory (seed 001,
// section 2, equations (1)-(9)); Lewis & Syrmos, "Optimal Control", 2nd ed.,
// section 2.4 (the discrete tracking problem).  Eigen only.
//
// Problem (paper (1)-(2); paper F, G, P, Q = our A, B, Q, R; paper step k = our k-1):
//   x_{k+1} = A x_k + B u_k,  x_0 given,
//   J = sum_{k=0}^{N-1} [ (x_{k+1} - xbar_{k+1})^T Q_{k+1} (x_{k+1} - xbar_{k+1}) + u_k^T R_k u_k ],
// with Q_N = Q_f the terminal weight (the paper's P_{N+1}).
//
// Solution (derived from J by dynamic programming; write the cost-to-go
// including the stage at x_k as W_k(x) = x^T S_k x - 2 x^T v_k + c_k):
//   S_N = Q_f,  v_N = Q_f xbar_N,  c_N = xbar_N^T Q_f xbar_N,  and for k = N-1..0:
//   M_k = R_k + B^T S_{k+1} B                             (m x m, > 0)
//   K_k = M_k^{-1} B^T S_{k+1} A                          feedback gain
//   S_k = A^T S_{k+1} A - A^T S_{k+1} B K_k + Q_k         paper (5)-(6)
//   v_k = (A - B K_k)^T v_{k+1} + Q_k xbar_k              feedforward (adjoint) vector
//   c_k = c_{k+1} + xbar_k^T Q_k xbar_k - v_{k+1}^T B M_k^{-1} B^T v_{k+1}
//   u_k = -K_k x_k + M_k^{-1} B^T v_{k+1}                 paper (4)
// (Lewis & Syrmos eq. 2.4-8 ff.: same S, K, v; their reference enters as Q xbar).
// The k = 0 stage (Q_0, xbar_0) is not part of J; it only adds the constant
// (x_0 - xbar_0)^T Q_0 (x_0 - xbar_0) to W_0 and does not change any control.
//
// The paper's form.  Where S_k is invertible, W_k(x) = (x - r_k)^T S_k (x - r_k)
// + const with r_k = S_k^{-1} v_k: this is the paper's (3) (paper K_k = our S_k).
// With that, and A invertible, (4) reads u_k = -K_k (x_k - A^{-1} r_{k+1}), as
// printed (the seed's text has "F_{k+1}^{-1} r", read as F^{-1} r_{k+1}; the
// "1" in (7) is the identity I).  Paper (7), as printed, is
//   r_k = (I - K_k^{-1} P_k) F^{-1} r_k + K_k^{-1} P_k xbar_k,
// with r_k on both sides: an implicit equation, not a backward recursion.
// The dynamic programming step gives r_{k+1} on the right side:
//   r_k = (I - K_k^{-1} P_k) F^{-1} r_{k+1} + K_k^{-1} P_k xbar_k,  r_{N+1} = xbar_{N+1}
// [S_k r_k = (S_k - Q_k) A^{-1} r_{k+1} + Q_k xbar_k = (A - B K_k)^T v_{k+1} + Q_k xbar_k,
// because S_k - Q_k = A^T (S_{k+1} - S_{k+1} B M_k^{-1} B^T S_{k+1}) A].
// So: (1), (2), (3), (4), (5), (6) and the terminal condition of (7) are taken
// as printed (up to the index shift); (7) is CORRECTED (r_k -> r_{k+1} on the
// right).  The printed implicit form gives other numbers (test
// LqTrackerPaper.Equation7HoldsWithRkPlusOneOnTheRight).  The printed remark
// (8) below also needs the corrected form.  This file uses the v form, which
// needs neither A^{-1} nor S_k^{-1} (the aircraft's A is singular: positions).
// Paper (8): if the reference is a free motion, xbar_{k+1} = A xbar_k, then
// r_k = xbar_k and u_k = -K_k (x_k - xbar_k) (checked in the tests).
//
// Steady state (paper (9)): for constant Q, R and N -> infinity, K_k -> W =
// dlqr(A, B, Q, R).K (lqr.h) and, for a constant reference xbar, v_k -> the
// fixed point of v = (A - B W)^T v + Q xbar:
//   v = (I - (A - B W)^T)^{-1} Q xbar,
//   u_k = -W x_k + M^{-1} B^T v = -W x_k + H xbar,   H = M^{-1} B^T (I - (A - B W)^T)^{-1} Q.
// If xbar is an equilibrium with zero input (A xbar = xbar) then v = S xbar and
// H xbar = W xbar, which is the paper's u_k = -W (x_k - xbar_k).  Otherwise the
// general form holds, and the closed loop settles at x_ss = (I - A + B W)^{-1} B H xbar,
// generally != xbar (the cost trades tracking error against input).  For a
// slowly varying reference use H xbar_k with the current xbar_k.
//
// Checks (std::invalid_argument, message names the argument and the reason):
// A n x n (n >= 1), B n x m (m >= 1), Q_k, Q_f n x n, R_k m x m, all entries
// finite; Q_k, Q_f symmetric >= 0; R_k symmetric > 0 (tolerances as riccati.h);
// N >= 1; the reference has N + 1 entries xbar_0..xbar_N (xbar_0 enters only
// the constant above), each of size n and finite; weight sequences Q_k have
// N + 1 entries (Q_0..Q_N, Q_N terminal), R_k N entries.
#include <Eigen/Core>
#include <string>
#include <utility>
#include <vector>

#include "aero/linearize.h"
#include "control/state_space.h"

namespace control {

/// Time-varying finite-horizon tracking solution (all indices as above).
struct LqTracker {
  std::vector<Eigen::MatrixXd> S;     ///< S[k], k = 0..N, n x n cost-to-go matrices (paper K_k)
  std::vector<Eigen::MatrixXd> K;     ///< K[k], k = 0..N-1, m x n feedback gains
  std::vector<Eigen::VectorXd> v;     ///< v[k], k = 0..N, n feedforward (adjoint) vectors
  std::vector<Eigen::VectorXd> u_ff;  ///< u_ff[k] = M_k^{-1} B^T v_{k+1}, k = 0..N-1, m
  std::vector<double> c;              ///< c[k], k = 0..N, constants of the cost-to-go
  Eigen::MatrixXd Q0;                 ///< the k = 0 stage weight (for optimal_cost)
  Eigen::VectorXd xbar0;              ///< the k = 0 reference (for optimal_cost)

  int horizon() const { return static_cast<int>(K.size()); }
  /// u_k = -K[k] x_k + u_ff[k].  Throws std::invalid_argument for k outside
  /// [0, N) or x_k not of size n / not finite.
  Eigen::VectorXd control(int k, const Eigen::VectorXd& x_k) const;
  /// The minimum of J (paper (2)) from x_0:
  /// x_0^T S_0 x_0 - 2 x_0^T v_0 + c_0 - (x_0 - xbar_0)^T Q_0 (x_0 - xbar_0).
  /// Throws std::invalid_argument for x_0 not of size n / not finite.
  double optimal_cost(const Eigen::VectorXd& x0) const;
};

/// Finite-horizon tracker with constant weights: Q_k = Q (k = 0..N-1),
/// Q_N = Q_f, R_k = R (argument order as riccati_recursion(); with x_ref = 0
/// the gains and S are exactly its K, S).  x_ref: N + 1 vectors xbar_0..xbar_N.
/// Throws as the header says.
LqTracker lq_tracker(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, const Eigen::MatrixXd& Q,
                     const Eigen::MatrixXd& R, const Eigen::MatrixXd& Q_f, int N,
                     const std::vector<Eigen::VectorXd>& x_ref);

/// Time-varying weights (the paper's P_k, Q_k): Q_seq has N + 1 entries
/// (Q_seq[N] terminal), R_seq N entries, x_ref N + 1.  Throws as the header says.
LqTracker lq_tracker(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, const std::vector<Eigen::MatrixXd>& Q_seq,
                     const std::vector<Eigen::MatrixXd>& R_seq, const std::vector<Eigen::VectorXd>& x_ref);

/// The paper's reference centers r_k = S_k^{-1} v_k of (3), k = 0..N.
/// Throws std::domain_error if some S_k is singular (rcond < 1e-13; e.g. a
/// state with zero weight that the input cannot reach in the remaining steps),
/// naming k.
std::vector<Eigen::VectorXd> reference_centers(const LqTracker& tracker);

/// Steady-state tracker, paper (9) in its general form u = -W x + H xbar.
struct SteadyStateLqTracker {
  Eigen::MatrixXd W;                   ///< m x n, dlqr gain (paper W)
  Eigen::MatrixXd S;                   ///< n x n, DARE solution
  Eigen::MatrixXd H;                   ///< m x n, feedforward gain on the reference
  Eigen::VectorXcd closed_loop_poles;  ///< eigenvalues of A - B W (|z| < 1)

  /// u = -W x + H xbar.  Throws std::invalid_argument on sizes / non-finite entries.
  Eigen::VectorXd control(const Eigen::VectorXd& x, const Eigen::VectorXd& xbar) const;
  /// v = (I - (A - B W)^T)^{-1} Q xbar is not stored; u_ff(xbar) = H xbar.
  Eigen::VectorXd feedforward(const Eigen::VectorXd& xbar) const;
};

/// W, S from dlqr(A, B, Q, R) and H as the header says.  Throws what
/// solve_dare() throws (std::invalid_argument if (A, B) is not stabilizable,
/// std::runtime_error if no stabilizing solution is found), and as
/// steady_state_adjoint_gain().
SteadyStateLqTracker steady_state_lq_tracker(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B,
                                             const Eigen::MatrixXd& Q, const Eigen::MatrixXd& R);

/// (I - A_cl^T)^{-1} Q: the map xbar -> v of the steady-state adjoint for a
/// closed loop A_cl (n x n) and state weight Q (n x n).  The v recursion
/// v_k = A_cl^T v_{k+1} + Q xbar converges only if A_cl has no eigenvalue at
/// z = 1 (it does for a Schur-stable A_cl); at z = 1 (e.g. a pure integrator
/// left without feedback, A_cl = 1) v_k grows by Q xbar every step and there is
/// no steady state: std::domain_error, with the reciprocal condition number.
/// Threshold: rcond(I - A_cl^T) < 1e-12.  Sizes / finiteness: std::invalid_argument.
Eigen::MatrixXd steady_state_adjoint_gain(const Eigen::MatrixXd& A_cl, const Eigen::MatrixXd& Q);

/// A vector over `names` with the given named entries, zero elsewhere (a
/// reference or a weight diagonal by name).  Throws std::invalid_argument for a
/// name not in `names` (the message lists them), a name given twice, or a
/// non-finite value.
Eigen::VectorXd vector_by_name(const std::vector<std::string>& names,
                               const std::vector<std::pair<std::string, double>>& entries);

/// The aircraft linearization as a StateSpace (C = I, D = 0), restricted to the
/// named states and inputs in the order given (aero::LinearModel::select; an
/// empty list keeps all).  Throws std::invalid_argument for an unknown or
/// repeated name and as validate().
///
/// Which model for which tracker (F-4C, tests/control/lq_tracker_test.cpp):
///  - 12 states with the 3 moment controls [delta_e delta_a delta_r] (the
///    paper's choice) are NOT stabilizable: north and down are two integrators
///    of the longitudinal states (zero columns of A), so in the longitudinal
///    part z = 1 has geometric multiplicity 2 while delta_e is its only input
///    (PBH: rank [Ad - I, Bd] = 11).  solve_dare / the steady-state tracker
///    throw std::invalid_argument ("not stabilizable ... eigenvalue 1 + 0i").
///    Adding thrust, or dropping north, makes it stabilizable.  The
///    finite-horizon tracker works on the 12 states as they are.
///  - Steady state: the attitude model [u v w p q r theta phi].  psi and the
///    positions are dropped: no other state depends on them (the truncation is
///    exact), and with zero weight they would be unobservable modes at z = 1,
///    for which the DARE has no stabilizing solution.  With the moment controls
///    only, the infinite-horizon optimum tracks phi but gives up a +5 deg theta
///    (no affordable equilibrium at fixed thrust); with thrust added it holds it.
StateSpace tracking_model(const aero::LinearModel& lin, const std::vector<std::string>& states = {},
                          const std::vector<std::string>& inputs = {});

}  // namespace control
