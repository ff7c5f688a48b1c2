// Tests of aero/rk4.h, aero/dormand_prince.h, aero/adams_bashforth_moulton.h
// against independent truth:
//  * closed-form solutions: x' = A x with A = -a I + w J (decaying rotation),
//    x(t) = e^{-a t} [cos wt, sin wt; -sin wt, cos wt] x0; and the
//    non-autonomous y' = -2 t y^2, y(0) = 1, y(t) = 1 / (1 + t^2)
//    (it catches wrong stage times c_i, which a linear autonomous problem cannot);
//  * the observed order log2(e_h / e_{h/2}) against the theoretical order.
//    End and sample times are chosen away from zeros of the principal error
//    function (for y = 1/(1+t^2), e.g. DP5 at t = 3 or ABM4 at t = 3, the
//    leading term nearly cancels and the pre-asymptotic order reads 5.5-7);
//  * conservation laws of the torque-free rigid body (Euler's equations):
//    kinetic energy 1/2 w^T I w, |I w|, and the inertial angular momentum
//    R_NB(q) I w (Landau & Lifshitz, Mechanics, section 36);
//  * the finite-time blow-up of x' = x^2, x(0) = 1, x = 1/(1 - t) at t = 1.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <cstdlib>
#include <new>
#include <string>
#include <vector>

#include "aero/adams_bashforth_moulton.h"
#include "aero/dormand_prince.h"
#include "aero/rk4.h"

// ---- heap-allocation counter (replaces the global operator new of this test program)
namespace {
long g_heap_allocations = 0;
}
// GCC 12 flags free() in a replacement operator delete as mismatched (a false positive).
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"
void* operator new(std::size_t n) {
  ++g_heap_allocations;
  if (void* p = std::malloc(n == 0 ? 1 : n)) return p;
  throw std::bad_alloc();
}
// The nothrow form too (std::stable_sort's buffer): it is released by the plain
// delete above, so it must come from malloc as well (ASan: alloc-dealloc-mismatch).
void* operator new(std::size_t n, const std::nothrow_t&) noexcept {
  ++g_heap_allocations;
  return std::malloc(n == 0 ? 1 : n);
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete(void* p, const std::nothrow_t&) noexcept { std::free(p); }
#pragma GCC diagnostic pop

namespace {

using aero::IntegrationStatus;
using Vec1 = Eigen::Matrix<double, 1, 1>;
using Vec2 = Eigen::Vector2d;
using Vec7 = Eigen::Matrix<double, 7, 1>;
using Vec13 = Eigen::Matrix<double, 13, 1>;

// ---- decaying rotation x' = A x
constexpr double kDecay = 0.3, kOmega = 2.0;
const Vec2 kX0(1.0, 0.5);
Vec2 rotation_rhs(double, const Vec2& x) {
  return {-kDecay * x(0) + kOmega * x(1), -kOmega * x(0) - kDecay * x(1)};
}
Vec2 rotation_exact(double t) {
  const double c = std::cos(kOmega * t), s = std::sin(kOmega * t), e = std::exp(-kDecay * t);
  return e * Vec2(c * kX0(0) + s * kX0(1), -s * kX0(0) + c * kX0(1));
}

// ---- non-autonomous y' = -2 t y^2, y = 1 / (1 + t^2)
Vec1 riccati_rhs(double t, const Vec1& y) { return Vec1(-2.0 * t * y(0) * y(0)); }
double riccati_exact(double t) { return 1.0 / (1.0 + t * t); }

std::vector<double> observed_orders(const std::vector<double>& errors) {
  std::vector<double> p;
  for (std::size_t i = 0; i + 1 < errors.size(); ++i) p.push_back(std::log2(errors[i] / errors[i + 1]));
  return p;
}

void expect_orders_near(const std::vector<double>& errors, double order, double tol, const char* what) {
  const std::vector<double> p = observed_orders(errors);
  std::printf("[ info ] %s: observed orders", what);
  for (double pi : p) std::printf(" %.2f", pi);
  std::printf("\n");
  for (std::size_t i = 0; i < p.size(); ++i)
    EXPECT_NEAR(p[i], order, tol) << what << ": halving " << i << ", errors " << errors[i] << " -> "
                                  << errors[i + 1];
}

// Fixed-step integration with a one-step map step(t, x, h), n steps of (t_end - t0) / n.
template <class State, class Step>
State fixed_steps(Step&& step, double t0, State x, double t_end, int n) {
  const double h = (t_end - t0) / n;
  for (int i = 0; i < n; ++i) x = step(t0 + i * h, x, h);
  return x;
}

// ---- torque-free rigid body: x = [w_B (rad/s); q_NB (w, x, y, z)]
const Eigen::Vector3d kInertia_kg_m2(1.0, 2.0, 3.0);  // diagonal I, principal axes
const Eigen::Vector3d kW0_rad_s(1.0, 0.1, 0.5);       // near the unstable intermediate axis
Vec7 rigid_body_rhs(double, const Vec7& x) {
  const Eigen::Vector3d w = x.head<3>();
  const Eigen::Vector3d Iw = kInertia_kg_m2.cwiseProduct(w);
  const Eigen::Vector3d w_dot = Iw.cross(w).cwiseQuotient(kInertia_kg_m2);  // I w' = -w x I w
  const double qw = x(3);
  const Eigen::Vector3d qv = x.tail<3>();
  Vec7 d;
  d.head<3>() = w_dot;
  d(3) = -0.5 * qv.dot(w);  // q' = 1/2 q (x) (0, w)
  d.tail<3>() = 0.5 * (qw * w + qv.cross(w));
  return d;
}
Vec7 rigid_body_x0() {
  Vec7 x;
  const Eigen::Quaterniond q0 =
      Eigen::Quaterniond(Eigen::AngleAxisd(0.3, Eigen::Vector3d(1, 2, 3).normalized()));
  x << kW0_rad_s, q0.w(), q0.x(), q0.y(), q0.z();
  return x;
}
struct Invariants {
  double energy_J, h_mag_N_m_s;
  Eigen::Vector3d h_N;
};
Invariants invariants(const Vec7& x) {
  const Eigen::Vector3d w = x.head<3>(), Iw = kInertia_kg_m2.cwiseProduct(w);
  const Eigen::Quaterniond q_NB = Eigen::Quaterniond(x(3), x(4), x(5), x(6)).normalized();
  return {0.5 * w.dot(Iw), Iw.norm(), q_NB.toRotationMatrix() * Iw};
}
void renormalize(Vec7& x) { x.tail<4>().normalize(); }
struct Drift {
  double energy = 0, h_mag = 0, h_N = 0;  // max relative deviations from t = 0
  void update(const Invariants& i0, const Vec7& x) {
    const Invariants i = invariants(x);
    energy = std::max(energy, std::abs(i.energy_J / i0.energy_J - 1.0));
    h_mag = std::max(h_mag, std::abs(i.h_mag_N_m_s / i0.h_mag_N_m_s - 1.0));
    h_N = std::max(h_N, (i.h_N - i0.h_N).norm() / i0.h_N.norm());
  }
};
constexpr double kRigidBodyT_s = 100.0;

// =====================================================================  RK4

TEST(Rk4, ObservedOrderIsFourOnDecayingRotation) {
  std::vector<double> e;
  for (int n : {20, 40, 80, 160, 320}) {
    const Vec2 x = aero::rk4_integrate(rotation_rhs, 0.0, kX0, 2.0, n);
    e.push_back((x - rotation_exact(2.0)).norm());
  }
  expect_orders_near(e, 4.0, 0.3, "RK4 rotation");
}

TEST(Rk4, ObservedOrderIsFourOnNonAutonomousProblem) {
  std::vector<double> e;
  for (int n : {20, 40, 80, 160, 320}) {
    const Vec1 y = aero::rk4_integrate(riccati_rhs, 0.0, Vec1(1.0), 3.0, n);
    e.push_back(std::abs(y(0) - riccati_exact(3.0)));
  }
  expect_orders_near(e, 4.0, 0.3, "RK4 y' = -2ty^2");
}

TEST(Rk4, ConceptsRejectExpressionsAndNonVectors) {
  auto returns_expression = [](double, const Vec2& x) { return 2.0 * x; };  // would dangle in general
  auto returns_state = [](double, const Vec2& x) -> Vec2 { return 2.0 * x; };
  static_assert(!aero::OdeRhs<decltype(returns_expression), Vec2>);
  static_assert(aero::OdeRhs<decltype(returns_state), Vec2>);
  static_assert(aero::OdeRhs<decltype(rotation_rhs), Vec2>);
  static_assert(!aero::OdeRhs<decltype(rotation_rhs), Vec1>);
  static_assert(aero::OdeState<Eigen::VectorXd> && aero::OdeState<Vec13>);
  static_assert(!aero::OdeState<Eigen::Matrix3d> && !aero::OdeState<Eigen::Vector3f>);
  SUCCEED();
}

TEST(Rk4, DynamicSizeStateGivesTheSameResult) {
  auto f_dyn = [](double t, const Eigen::VectorXd& x) -> Eigen::VectorXd { return rotation_rhs(t, Vec2(x)); };
  const Eigen::VectorXd x0 = kX0;
  const Eigen::VectorXd xd = aero::rk4_integrate(f_dyn, 0.0, x0, 2.0, 50);
  const Vec2 xf = aero::rk4_integrate(rotation_rhs, 0.0, kX0, 2.0, 50);
  EXPECT_LT((xd - Eigen::VectorXd(xf)).norm(), 1e-15);
  EXPECT_THROW(aero::rk4_integrate(rotation_rhs, 0.0, kX0, 2.0, 0), std::invalid_argument);
}

TEST(Rk4, RigidBodyConservesEnergyAndAngularMomentum) {
  // GIVEN the torque-free body I = diag(1, 2, 3) kg m^2, w0 = (1, 0.1, 0.5) rad/s
  Vec7 x = rigid_body_x0();
  const Invariants i0 = invariants(x);
  Drift drift;
  // WHEN RK4 with h = 1e-3 s runs 100 s, renormalizing the quaternion after each step (as an engine does)
  const double h = 1e-3;
  const int n = static_cast<int>(std::lround(kRigidBodyT_s / h));
  for (int i = 0; i < n; ++i) {
    x = aero::rk4_step(rigid_body_rhs, i * h, x, h);
    renormalize(x);
    drift.update(i0, x);
  }
  // THEN energy, |H| and the inertial vector H_N stay put (measured ~1e-13: the
  // truncation error (h w)^5 per step is below round-off here; see the next test for teeth)
  EXPECT_LT(drift.energy, 1e-11);
  EXPECT_LT(drift.h_mag, 1e-11);
  EXPECT_LT(drift.h_N, 1e-11);
  std::printf("[ info ] RK4 h=1e-3, 100 s: max rel. drift energy %.2e, |H| %.2e, H_N %.2e\n", drift.energy,
              drift.h_mag, drift.h_N);
}

// Max relative energy drift over 100 s of fixed steps of h (quaternion renormalized each step).
template <class Step>
double energy_drift(Step&& step, double h) {
  Vec7 x = rigid_body_x0();
  const Invariants i0 = invariants(x);
  Drift drift;
  const int n = static_cast<int>(std::lround(kRigidBodyT_s / h));
  for (int i = 0; i < n; ++i) {
    x = step(i * h, x);
    renormalize(x);
    drift.update(i0, x);
  }
  return drift.energy;
}

TEST(Rk4, RigidBodyEnergyErrorShrinksAtFourthOrder) {
  // The conservation check has teeth: at coarse steps the drift is visible and
  // falls at least as h^4 (measured: 1.4e-10 at h = 0.02 s, 6.6e-12 at 0.01 s).
  auto drift = [](double h) {
    return energy_drift([h](double t, const Vec7& x) { return aero::rk4_step(rigid_body_rhs, t, x, h); }, h);
  };
  const double d2 = drift(0.02), d1 = drift(0.01);
  EXPECT_GT(d2, 1e-11);
  EXPECT_GT(std::log2(d2 / d1), 3.7);
}

// ===========================================================  Dormand-Prince

TEST(DormandPrince, FixedStepObservedOrderIsFive) {
  auto dp = [](auto&& f) {
    return [&f](double t, const auto& x, double h) { return aero::dormand_prince_step(f, t, x, h); };
  };
  std::vector<double> e_rot, e_ric;
  for (int n : {10, 20, 40, 80}) {
    e_rot.push_back((fixed_steps(dp(rotation_rhs), 0.0, kX0, 2.0, n) - rotation_exact(2.0)).norm());
    e_ric.push_back(std::abs(fixed_steps(dp(riccati_rhs), 0.0, Vec1(1.0), 1.0, n)(0) - riccati_exact(1.0)));
  }
  expect_orders_near(e_rot, 5.0, 0.3, "DP5 fixed step, rotation");
  expect_orders_near(e_ric, 5.0, 0.3, "DP5 fixed step, y' = -2ty^2");
}

TEST(DormandPrince, AchievedErrorTracksTolerance) {
  // Error at t = 10 for rtol = atol = tol: below a small multiple of tol and
  // falling about as fast as tol (log-log slope near 1) over 1e-3 .. 1e-9.
  std::vector<double> tols = {1e-3, 1e-5, 1e-7, 1e-9}, errs;
  for (double tol : tols) {
    aero::DormandPrince<Vec2> dp({.rtol = tol, .atol = tol});
    const auto r = dp.integrate(rotation_rhs, 0.0, kX0, 10.0);
    ASSERT_TRUE(r.ok()) << r.message;
    EXPECT_EQ(r.t, 10.0);
    errs.push_back((r.x - rotation_exact(10.0)).norm());
    EXPECT_LT(errs.back(), 10 * tol) << "tol " << tol;
    std::printf("[ info ] DP tol %.0e: error %.2e, %ld steps (%ld rejected), %ld f evals\n", tol, errs.back(),
                r.stats.n_accepted, r.stats.n_rejected, r.stats.n_f_evals);
  }
  for (std::size_t i = 0; i + 1 < tols.size(); ++i) {
    const double slope = std::log(errs[i] / errs[i + 1]) / std::log(tols[i] / tols[i + 1]);
    EXPECT_GT(slope, 0.7) << "tol " << tols[i];
    EXPECT_LT(slope, 1.3) << "tol " << tols[i];
  }
}

TEST(DormandPrince, NonAutonomousProblemToTolerance) {
  aero::DormandPrince<Vec1> dp({.rtol = 1e-10, .atol = 1e-12});
  const auto r = dp.integrate(riccati_rhs, 0.0, Vec1(1.0), 3.0);
  ASSERT_TRUE(r.ok()) << r.message;
  EXPECT_NEAR(r.x(0), riccati_exact(3.0), 1e-10);
}

// A purely relative tolerance (atol = 0, allowed) on a state with a component
// that stays exactly 0: its scale rtol |x_i| is 0, and 0 / 0 made the error
// norm NaN (a review: "step size too small" at t = 0, |h| = nan). Exact:
// x_0(t) = e^-t, x_1 = 0.
TEST(DormandPrince, PureRelativeToleranceOnAnExactZeroComponent) {
  const auto f = [](double, const Vec2& x) { return Vec2(-x(0), 0.0); };
  for (const double h_init : {0.0, 0.01}) {  // the automatic first step, and a given one
    aero::DormandPrince<Vec2> dp({.rtol = 1e-8, .atol = 0.0, .h_init = h_init});
    const auto r = dp.integrate(f, 0.0, Vec2(1.0, 0.0), 1.0);
    ASSERT_TRUE(r.ok()) << r.message;
    EXPECT_NEAR(r.x(0), std::exp(-1.0), 10 * 1e-8 * std::exp(-1.0)) << "h_init " << h_init;
    EXPECT_EQ(r.x(1), 0.0);
  }
}

TEST(DormandPrince, DenseOutputMatchesClosedFormBetweenSteps) {
  // GIVEN rtol = atol = 1e-8 on y' = -2ty^2 and 301 output times on [0, 3]
  const double tol = 1e-8;
  std::vector<double> t_out;
  for (int i = 0; i <= 300; ++i) t_out.push_back(0.01 * i);
  t_out.back() = 3.0;
  aero::DormandPrince<Vec1> dp({.rtol = tol, .atol = tol});
  double max_err = 0.0;
  std::size_t n_out = 0;
  const auto r = dp.integrate(riccati_rhs, 0.0, Vec1(1.0), 3.0, t_out, [&](double t, const Vec1& y) {
    EXPECT_EQ(t, t_out[n_out++]);
    max_err = std::max(max_err, std::abs(y(0) - riccati_exact(t)));
  });
  ASSERT_TRUE(r.ok()) << r.message;
  // THEN every output was emitted, matches the closed form to the tolerance,
  EXPECT_EQ(n_out, t_out.size());
  EXPECT_LT(max_err, 10 * tol);
  // AND sampling did not shorten the steps (far fewer steps than outputs; same steps as without outputs)
  aero::DormandPrince<Vec1> dp_plain({.rtol = tol, .atol = tol});
  const auto r_plain = dp_plain.integrate(riccati_rhs, 0.0, Vec1(1.0), 3.0);
  EXPECT_EQ(r.stats.n_accepted, r_plain.stats.n_accepted);
  EXPECT_LT(r.stats.n_accepted, 100);
  std::printf("[ info ] DP dense output tol 1e-8: max error %.2e over 301 samples, %ld steps\n", max_err,
              r.stats.n_accepted);
}

TEST(DormandPrince, DenseOutputIsOrderFourInterpolant) {
  // One step of size h from the exact state; the interpolant error at mid-step
  // is the continuous extension's local error O(h^5) (a cubic Hermite would be O(h^4)).
  // The step is forced to h (tolerance 1, h_init = h_max = h).
  std::vector<double> e_rot, e_ric;
  for (double h : {0.2, 0.1, 0.05, 0.025, 0.0125}) {
    const double t0 = 0.5;
    aero::DormandPrince<Vec2> dp({.rtol = 1.0, .atol = 1.0, .h_init = h, .h_max = h});
    ASSERT_EQ(dp.initialize(rotation_rhs, t0, rotation_exact(t0)), IntegrationStatus::ok);
    ASSERT_EQ(dp.step(rotation_rhs, t0 + 10 * h), IntegrationStatus::ok);
    ASSERT_EQ(dp.t(), t0 + h);
    EXPECT_EQ(dp.dense(t0), rotation_exact(t0));  // interpolates both ends
    EXPECT_LT((dp.dense(t0 + h) - dp.x()).norm(), 1e-15);
    e_rot.push_back((dp.dense(t0 + 0.5 * h) - rotation_exact(t0 + 0.5 * h)).norm());

    const double s0 = 2.0;
    aero::DormandPrince<Vec1> dq({.rtol = 1.0, .atol = 1.0, .h_init = h, .h_max = h});
    ASSERT_EQ(dq.initialize(riccati_rhs, s0, Vec1(riccati_exact(s0))), IntegrationStatus::ok);
    ASSERT_EQ(dq.step(riccati_rhs, s0 + 10 * h), IntegrationStatus::ok);
    e_ric.push_back(std::abs(dq.dense(s0 + 0.3 * h)(0) - riccati_exact(s0 + 0.3 * h)));
  }
  expect_orders_near(e_rot, 5.0, 0.3, "DP dense output, local, rotation");
  expect_orders_near(e_ric, 5.0, 0.3, "DP dense output, local, y' = -2ty^2");
}

TEST(DormandPrince, StepInterfaceDenseSamplingAndBackwardIntegration) {
  aero::DormandPrince<Vec2> dp({.rtol = 1e-9, .atol = 1e-12});
  ASSERT_EQ(dp.initialize(rotation_rhs, 0.0, kX0), IntegrationStatus::ok);
  double t_s = 0.0, max_err = 0.0;
  while (dp.t() < 5.0 && dp.step(rotation_rhs, 5.0) == IntegrationStatus::ok)
    for (; t_s <= dp.t(); t_s += 0.05)
      max_err = std::max(max_err, (dp.dense(t_s) - rotation_exact(t_s)).norm());
  EXPECT_EQ(dp.t(), 5.0);
  EXPECT_LT(max_err, 1e-8);
  EXPECT_THROW(dp.dense(dp.t_prev() - 0.1), std::out_of_range);
  // Backward: from the exact x(5) to t = 0 recovers x0.
  const auto r = dp.integrate(rotation_rhs, 5.0, rotation_exact(5.0), 0.0);
  ASSERT_TRUE(r.ok()) << r.message;
  EXPECT_EQ(r.t, 0.0);
  EXPECT_LT((r.x - kX0).norm(), 1e-8);
  EXPECT_LT(dp.h_last(), 0.0);
}

TEST(DormandPrince, RigidBodyConservesEnergyAndAngularMomentum) {
  aero::DormandPrince<Vec7> dp({.rtol = 1e-10, .atol = 1e-12});
  const Vec7 x0 = rigid_body_x0();
  const Invariants i0 = invariants(x0);
  Drift drift;
  ASSERT_EQ(dp.initialize(rigid_body_rhs, 0.0, x0), IntegrationStatus::ok);
  while (dp.t() < kRigidBodyT_s) {
    ASSERT_EQ(dp.step(rigid_body_rhs, kRigidBodyT_s), IntegrationStatus::ok) << dp.message();
    drift.update(i0, dp.x());
  }
  EXPECT_LT(drift.energy, 1e-9);
  EXPECT_LT(drift.h_mag, 1e-9);
  EXPECT_LT(drift.h_N, 1e-9);
  std::printf("[ info ] DP rtol=1e-10, 100 s: %ld steps, max rel. drift energy %.2e, |H| %.2e, H_N %.2e\n",
              dp.stats().n_accepted, drift.energy, drift.h_mag, drift.h_N);
}

TEST(DormandPrince, AgreesWithRk4OnRigidBody) {
  // One engine against another: w_B and q_NB at t = 20 s.
  aero::DormandPrince<Vec7> dp({.rtol = 1e-11, .atol = 1e-13});
  const auto r = dp.integrate(rigid_body_rhs, 0.0, rigid_body_x0(), 20.0);
  ASSERT_TRUE(r.ok()) << r.message;
  const Vec7 x_rk4 = aero::rk4_integrate(rigid_body_rhs, 0.0, rigid_body_x0(), 20.0, 20000);
  EXPECT_LT((r.x - x_rk4).norm(), 1e-8);
}

TEST(DormandPrince, DynamicSizeStateAgreesWithFixedSize) {
  auto f_dyn = [](double t, const Eigen::VectorXd& x) -> Eigen::VectorXd { return rotation_rhs(t, Vec2(x)); };
  aero::DormandPrince<Eigen::VectorXd> dd({.rtol = 1e-9, .atol = 1e-12});
  aero::DormandPrince<Vec2> df({.rtol = 1e-9, .atol = 1e-12});
  const auto rd = dd.integrate(f_dyn, 0.0, Eigen::VectorXd(kX0), 3.0);
  const auto rf = df.integrate(rotation_rhs, 0.0, kX0, 3.0);
  ASSERT_TRUE(rd.ok() && rf.ok());
  EXPECT_EQ(rd.stats.n_accepted, rf.stats.n_accepted);
  EXPECT_LT((rd.x - Eigen::VectorXd(rf.x)).norm(), 1e-15);
  const double t_mid = 0.5 * (dd.t_prev() + dd.t());
  EXPECT_LT((dd.dense(t_mid) - Eigen::VectorXd(rotation_exact(t_mid))).norm(), 1e-8);
}

TEST(DormandPrince, FiniteTimeBlowUpReportsFailureWithTime) {
  // x' = x^2, x(0) = 1: x = 1 / (1 - t) leaves every bound at t = 1.
  auto f = [](double, const Vec1& x) -> Vec1 { return Vec1(x(0) * x(0)); };
  aero::DormandPrince<Vec1> dp;
  const auto r = dp.integrate(f, 0.0, Vec1(1.0), 2.0);
  ASSERT_FALSE(r.ok());
  EXPECT_TRUE(r.status == IntegrationStatus::step_size_too_small || r.status == IntegrationStatus::non_finite)
      << aero::to_string(r.status);
  // The numerical pole sits within O(rtol) of t = 1 (the global error shifts it).
  EXPECT_NEAR(r.t, 1.0, 1e-5);
  // stopped by the step-size floor, not by max_steps
  EXPECT_LT(r.stats.n_accepted + r.stats.n_rejected, dp.options().max_steps);
  EXPECT_NE(r.message.find("at t = 1.0000"), std::string::npos) << r.message;
  EXPECT_NE(r.message.find("step size too small"), std::string::npos) << r.message;
  EXPECT_TRUE(r.x.allFinite());  // the last accepted state, not garbage
  EXPECT_GT(r.x(0), 1e9);
  try {
    r.value_or_throw();
    FAIL() << "value_or_throw did not throw";
  } catch (const aero::IntegrationError& e) {
    EXPECT_EQ(e.t(), r.t);
    EXPECT_EQ(e.status(), r.status);
    EXPECT_NE(std::string(e.what()).find("Dormand-Prince"), std::string::npos);
  }
  // The failure is sticky: another step does nothing.
  EXPECT_EQ(dp.step(f, 2.0), r.status);
  EXPECT_EQ(dp.t(), r.t);
  std::printf("[ info ] blow-up: %s\n", r.message.c_str());
}

TEST(DormandPrince, MaxStepsAndNonFiniteAreReported) {
  aero::DormandPrince<Vec2> few({.max_steps = 20});
  const auto r = few.integrate(rotation_rhs, 0.0, kX0, 1000.0);
  EXPECT_EQ(r.status, IntegrationStatus::max_steps_exceeded);
  EXPECT_NE(r.message.find("max_steps"), std::string::npos) << r.message;
  EXPECT_GT(r.t, 0.0);

  // f is NaN beyond t = 0.5: the integration stops there, status non_finite.
  auto nan_after = [](double t, const Vec1& x) -> Vec1 { return Vec1(t > 0.5 ? std::nan("") : -x(0)); };
  aero::DormandPrince<Vec1> dp;
  const auto rn = dp.integrate(nan_after, 0.0, Vec1(1.0), 1.0);
  EXPECT_EQ(rn.status, IntegrationStatus::non_finite) << rn.message;
  EXPECT_NEAR(rn.t, 0.5, 1e-9);
  EXPECT_TRUE(rn.x.allFinite());

  const auto r0 = dp.integrate(riccati_rhs, 0.0, Vec1(std::nan("")), 1.0);
  EXPECT_EQ(r0.status, IntegrationStatus::non_finite);
  EXPECT_EQ(r0.t, 0.0);
}

TEST(DormandPrince, MisuseThrows) {
  EXPECT_THROW(aero::DormandPrince<Vec2>({.rtol = 0.0, .atol = 0.0}), std::invalid_argument);
  EXPECT_THROW(aero::DormandPrince<Vec2>({.fac_max = 0.5}), std::invalid_argument);
  aero::DormandPrince<Vec2> dp;
  EXPECT_THROW(dp.step(rotation_rhs, 1.0), std::logic_error);
  dp.initialize(rotation_rhs, 0.0, kX0);
  EXPECT_THROW(dp.dense(0.0), std::logic_error);  // no step yet
  const std::vector<double> bad = {0.5, 0.2};
  EXPECT_THROW(dp.integrate(rotation_rhs, 0.0, kX0, 1.0, bad, [](double, const Vec2&) {}),
               std::invalid_argument);
}

TEST(DormandPrince, RestartAfterInputJumpKeepsAccuracy) {
  // x' = u - x with u switching 0 -> 1 at t = 1 (controls held per interval):
  // integrate per interval, restart() at the switch. Exact: e^{-t}, then 1 + (e^{-1} - 1) e^{-(t-1)}.
  double u = 0.0;
  auto f = [&u](double, const Vec1& x) -> Vec1 { return Vec1(u - x(0)); };
  aero::DormandPrince<Vec1> dp({.rtol = 1e-10, .atol = 1e-12});
  dp.initialize(f, 0.0, Vec1(1.0));
  while (dp.t() < 1.0) ASSERT_EQ(dp.step(f, 1.0), IntegrationStatus::ok);
  EXPECT_NEAR(dp.x()(0), std::exp(-1.0), 1e-10);
  u = 1.0;
  ASSERT_EQ(dp.restart(f), IntegrationStatus::ok);
  EXPECT_EQ(dp.dxdt()(0), 1.0 - dp.x()(0));
  while (dp.t() < 2.0) ASSERT_EQ(dp.step(f, 2.0), IntegrationStatus::ok);
  EXPECT_NEAR(dp.x()(0), 1.0 + (std::exp(-1.0) - 1.0) * std::exp(-1.0), 1e-10);
}

// ================================================  Adams-Bashforth-Moulton

template <class State, class F>
State abm_integrate(F&& f, double t0, State x, double t_end, int n) {
  const double h = (t_end - t0) / n;
  aero::AdamsBashforthMoulton4<State> abm(h);
  for (int i = 0; i < n; ++i) x = abm.step(f, t0 + i * h, x);
  return x;
}

TEST(AdamsBashforthMoulton, ObservedOrderIsFour) {
  std::vector<double> e_rot, e_ric;
  for (int n : {20, 40, 80, 160, 320}) {
    e_rot.push_back((abm_integrate(rotation_rhs, 0.0, kX0, 2.0, n) - rotation_exact(2.0)).norm());
    e_ric.push_back(std::abs(abm_integrate(riccati_rhs, 0.0, Vec1(1.0), 1.0, n)(0) - riccati_exact(1.0)));
  }
  expect_orders_near(e_rot, 4.0, 0.3, "ABM4 rotation");
  expect_orders_near(e_ric, 4.0, 0.3, "ABM4 y' = -2ty^2");
}

TEST(AdamsBashforthMoulton, DynamicSizeStateAgreesWithFixedSize) {
  auto f_dyn = [](double t, const Eigen::VectorXd& x) -> Eigen::VectorXd { return rotation_rhs(t, Vec2(x)); };
  const Eigen::VectorXd xd = abm_integrate(f_dyn, 0.0, Eigen::VectorXd(kX0), 2.0, 100);
  const Vec2 xf = abm_integrate(rotation_rhs, 0.0, kX0, 2.0, 100);
  EXPECT_LT((xd - Eigen::VectorXd(xf)).norm(), 1e-15);
}

TEST(AdamsBashforthMoulton, TwoEvaluationsPerStepAfterRk4Start) {
  auto f = [](double t, const Vec2& x) { return rotation_rhs(t, x); };
  aero::AdamsBashforthMoulton4<Vec2> abm(0.01);
  Vec2 x = kX0;
  for (int i = 0; i < 3; ++i) {
    EXPECT_FALSE(abm.started());
    x = abm.step(f, i * 0.01, x);
  }
  EXPECT_TRUE(abm.started());
  EXPECT_EQ(abm.n_f_evals(), 12);  // three RK4 steps
  for (int i = 3; i < 13; ++i) x = abm.step(f, i * 0.01, x);
  EXPECT_EQ(abm.n_f_evals(), 12 + 1 + 10 * 2);          // f(t3, x3) once, then P-E-C-E re-using the last E
  EXPECT_THROW(abm.step(f, 0.5, x), std::logic_error);  // time does not follow
  EXPECT_THROW(aero::AdamsBashforthMoulton4<Vec2>(0.0), std::invalid_argument);
}

TEST(AdamsBashforthMoulton, RigidBodyConservesEnergyAndAngularMomentum) {
  for (bool reuse : {false, true}) {
    Vec7 x = rigid_body_x0();
    const Invariants i0 = invariants(x);
    Drift drift;
    const double h = 1e-3;
    aero::AdamsBashforthMoulton4<Vec7> abm(h, reuse);
    const int n = static_cast<int>(std::lround(kRigidBodyT_s / h));
    for (int i = 0; i < n; ++i) {
      x = abm.step(rigid_body_rhs, i * h, x);
      renormalize(x);
      drift.update(i0, x);
    }
    EXPECT_LT(drift.energy, 1e-11) << "reuse " << reuse;
    EXPECT_LT(drift.h_mag, 1e-11) << "reuse " << reuse;
    EXPECT_LT(drift.h_N, 1e-11) << "reuse " << reuse;
    std::printf(
        "[ info ] ABM4 h=1e-3 (reuse_f_after_projection=%d), 100 s, %ld f evals: max rel. drift energy "
        "%.2e, |H| %.2e, H_N %.2e\n",
        reuse, abm.n_f_evals(), drift.energy, drift.h_mag, drift.h_N);
  }
}

TEST(AdamsBashforthMoulton, RigidBodyEnergyErrorShrinksAtFourthOrder) {
  // measured: 5.8e-9 at h = 0.02 s, 3.7e-10 at 0.01 s
  auto drift = [](double h) {
    aero::AdamsBashforthMoulton4<Vec7> abm(h);
    return energy_drift([&abm](double t, const Vec7& x) { return abm.step(rigid_body_rhs, t, x); }, h);
  };
  const double d2 = drift(0.02), d1 = drift(0.01);
  EXPECT_GT(d2, 1e-10);
  EXPECT_GT(std::log2(d2 / d1), 3.7);
}

TEST(AdamsBashforthMoulton, ResetAfterDiscontinuousInput) {
  // x' = u - x, u: 0 -> 1 at t = 1 (held input). Exact at t = 2: 1 + (e^{-1} - 1) e^{-1}.
  const double exact = 1.0 + (std::exp(-1.0) - 1.0) * std::exp(-1.0), h = 0.01;
  auto run = [&](bool reset) {
    double u = 0.0;
    auto f = [&u](double, const Vec1& x) -> Vec1 { return Vec1(u - x(0)); };
    aero::AdamsBashforthMoulton4<Vec1> abm(h);
    Vec1 x(1.0);
    for (int i = 0; i < 200; ++i) {
      if (i == 100) {
        u = 1.0;
        if (reset) abm.reset();
      }
      x = abm.step(f, i * h, x);
    }
    return std::abs(x(0) - exact);
  };
  const double e_reset = run(true), e_stale = run(false);
  EXPECT_LT(e_reset, 1e-9);
  EXPECT_GT(e_stale, 100 * e_reset);  // without reset the history differences across the jump
  std::printf("[ info ] ABM4 input step: error with reset %.2e, without %.2e\n", e_reset, e_stale);
}

// ============================================  no heap allocation per step

Vec13 linear13_rhs(double, const Vec13& x) {
  Vec13 d;
  for (int i = 0; i < 13; ++i) d(i) = -0.1 * (i + 1) * x(i) + 0.5 * x((i + 1) % 13);
  return d;
}

TEST(Rk4, NoHeapAllocationPerStepForFixedSizeState) {
  Vec13 x = Vec13::Ones();
  aero::DormandPrince<Vec13> dp({.rtol = 1e-8, .atol = 1e-10});
  aero::AdamsBashforthMoulton4<Vec13> abm(1e-3);
  Vec13 y = x, z = x;
  dp.initialize(linear13_rhs, 0.0, x);
  int n_failed = 0;
  const long before = g_heap_allocations;
  for (int i = 0; i < 1000; ++i) {
    x = aero::rk4_step(linear13_rhs, i * 1e-3, x, 1e-3);
    y = abm.step(linear13_rhs, i * 1e-3, y);
    n_failed += dp.step(linear13_rhs, 10.0) != IntegrationStatus::ok;
    z = dp.dense(0.5 * (dp.t_prev() + dp.t()));
  }
  const long allocations = g_heap_allocations - before;
  EXPECT_EQ(allocations, 0);
  EXPECT_EQ(n_failed, 0);
  EXPECT_TRUE(x.allFinite() && y.allFinite() && z.allFinite());
}

}  // namespace
