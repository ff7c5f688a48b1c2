// Tests of aero/routh_hurwitz.h (thesis theorem 5.2).  Truth: textbook
// examples whose roots are known in closed form (each factorisation is written
// next to the case and checked against roots()), the closed-form Hurwitz
// determinants of cubics and quartics, and -- as a second method -- the
// eigenvalues of companion matrices of random polynomials built from roots
// placed by construction.
#include "aero/eigen_dense.h"

#include "aero/routh_hurwitz.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "aero/polynomial.h"
#include "tests/aero/thesis_f4c_example.h"

namespace {

using aero::Polynomial;
using aero::Stability;

struct Counts {
  int rhp = 0, axis = 0, lhp = 0;
};
// Second method: count root signs from roots() with a tolerance for the axis.
Counts count_roots(const Polynomial& p, double axis_tol = 1e-6) {
  Counts c;
  const Eigen::VectorXcd z_all = aero::roots(p);
  for (const auto& z : z_all) {
    if (z.real() > axis_tol) ++c.rhp;
    else if (z.real() < -axis_tol) ++c.lhp;
    else ++c.axis;
  }
  return c;
}

void expect_counts(const aero::RouthHurwitzResult& r, int rhp, int axis, int lhp) {
  EXPECT_EQ(r.rhp_roots, rhp);
  EXPECT_EQ(r.imaginary_axis_roots, axis);
  EXPECT_EQ(r.lhp_roots, lhp);
}

TEST(RouthHurwitz, CubicWithTwoRhpRoots) {
  // s^3 + s^2 + 2 s + 8 = (s + 2)(s^2 - s + 4): roots -2, 0.5 +- i sqrt(15)/2.
  const Polynomial p{1, 1, 2, 8};
  const auto r = aero::routh_hurwitz(p);
  EXPECT_EQ(r.first_column, (Eigen::Vector4d(1, 1, -6, 8)));  // hand-computed Routh array
  expect_counts(r, 2, 0, 1);
  EXPECT_EQ(r.verdict, Stability::Unstable);
  const Counts c = count_roots(p);
  EXPECT_EQ(c.rhp, 2);
  // Closed-form cubic Hurwitz determinants: D1 = a1, D2 = a1 a2 - a3, D3 = a3 D2.
  EXPECT_NEAR(r.hurwitz_determinants(0), 1.0, 1e-14);
  EXPECT_NEAR(r.hurwitz_determinants(1), 1 * 2 - 8.0, 1e-14);
  EXPECT_NEAR(r.hurwitz_determinants(2), 8.0 * -6.0, 1e-12);
  EXPECT_EQ(r.hurwitz_verdict, Stability::Unstable);
  EXPECT_TRUE(r.epsilon_rows.empty());
  EXPECT_TRUE(r.zero_rows.empty());
}

TEST(RouthHurwitz, QuarticWithTwoRhpRoots) {
  // Ogata, Modern Control Engineering, example 5-12: s^4 + 2 s^3 + 3 s^2 + 4 s + 5,
  // first column 1, 2, 1, -6, 5: two sign changes.
  const Polynomial p{1, 2, 3, 4, 5};
  const auto r = aero::routh_hurwitz(p);
  EXPECT_EQ(r.first_column, (Eigen::VectorXd(5) << 1, 2, 1, -6, 5).finished());
  expect_counts(r, 2, 0, 2);
  EXPECT_EQ(count_roots(p).rhp, 2);
  // Quartic: D3 = a1 a2 a3 - a3^2 - a1^2 a4 = 24 - 16 - 20, D4 = a4 D3.
  EXPECT_NEAR(r.hurwitz_determinants(2), -12.0, 1e-12);
  EXPECT_NEAR(r.hurwitz_determinants(3), -60.0, 1e-11);
}

TEST(RouthHurwitz, HurwitzMatrixLayoutOfTheorem52) {
  // H_4 = [a1 1 0 0; a3 a2 a1 1; 0 a4 a3 a2; 0 0 0 a4] (a_k = 0 for k > 4).
  Eigen::Matrix4d expected;
  expected << 2, 1, 0, 0, 4, 3, 2, 1, 0, 5, 4, 3, 0, 0, 0, 5;
  EXPECT_EQ((aero::hurwitz_matrix(Polynomial{1, 2, 3, 4, 5})), Eigen::MatrixXd(expected));
  // Non-monic input is normalised: 2 p has the same matrix.
  EXPECT_EQ((aero::hurwitz_matrix(Polynomial{2, 4, 6, 8, 10})), Eigen::MatrixXd(expected));
}

TEST(RouthHurwitz, EpsilonMethodZeroInFirstColumn) {
  // Nise, Control Systems Engineering, example 6.2: s^5 + 2 s^4 + 3 s^3 + 6 s^2 + 5 s + 3,
  // row s^3 starts with 0: epsilon method, two RHP roots.
  const Polynomial p{1, 2, 3, 6, 5, 3};
  const auto r = aero::routh_hurwitz(p);
  ASSERT_EQ(r.epsilon_rows.size(), 1u);
  EXPECT_EQ(r.epsilon_rows[0], 2);  // row k = 2 is s^3
  expect_counts(r, 2, 0, 3);
  const Counts c = count_roots(p);
  EXPECT_EQ(c.rhp, 2);
  EXPECT_EQ(c.lhp, 3);
  EXPECT_FALSE(r.notes.empty());
  // s^4 + s^3 + 2 s^2 + 2 s + 3: row s^2 = [0, 3] -> epsilon, two RHP roots (checked by roots()).
  const Polynomial q{1, 1, 2, 2, 3};
  const auto rq = aero::routh_hurwitz(q);
  EXPECT_EQ(rq.epsilon_rows.size(), 1u);
  expect_counts(rq, 2, 0, 2);
  EXPECT_EQ(count_roots(q).rhp, 2);
}

TEST(RouthHurwitz, RowOfZerosImaginaryPair) {
  // s^4 + s^3 + 3 s^2 + 2 s + 2 = (s^2 + 2)(s^2 + s + 1): roots +-i sqrt 2 and
  // -1/2 +- i sqrt(3)/2.  Row s^1 vanishes; auxiliary polynomial s^2 + 2.
  const Polynomial p{1, 1, 3, 2, 2};
  const auto r = aero::routh_hurwitz(p);
  ASSERT_EQ(r.zero_rows.size(), 1u);
  EXPECT_EQ(r.zero_rows[0], 3);
  EXPECT_EQ(r.auxiliary_polynomials[0].coefficients, (Eigen::Vector3d(1, 0, 2)));
  expect_counts(r, 0, 2, 2);
  EXPECT_EQ(r.verdict, Stability::Marginal);
  EXPECT_FALSE(r.repeated_symmetric_roots);
  EXPECT_FALSE(r.hurwitz_verdict.has_value());  // D3 = a1 a2 a3 - a3^2 - a1^2 a4 = 6 - 4 - 2 = 0: undecided
  EXPECT_NEAR(r.hurwitz_determinants(2), 0.0, 1e-12);
}

TEST(RouthHurwitz, TwoRowsOfZerosRepeatedImaginaryRoots) {
  // s^5 + 2 s^4 + 2 s^3 + 4 s^2 + s + 2 = (s + 2)(s^2 + 1)^2: +-i twice.  Rows
  // s^3 and s^1 both vanish; auxiliaries 2 s^4 + 4 s^2 + 2 and 2 s^2 + 2.
  const Polynomial p{1, 2, 2, 4, 1, 2};
  EXPECT_NEAR(std::abs(p(std::complex<double>(0, 1))), 0.0, 1e-14);
  const auto r = aero::routh_hurwitz(p);
  ASSERT_EQ(r.zero_rows.size(), 2u);
  EXPECT_EQ(r.auxiliary_polynomials[0].coefficients, (Eigen::VectorXd(5) << 2, 0, 4, 0, 2).finished());
  EXPECT_EQ(r.auxiliary_polynomials[1].coefficients, (Eigen::Vector3d(2, 0, 2)));
  expect_counts(r, 0, 4, 1);
  EXPECT_EQ(r.verdict, Stability::Marginal);
  EXPECT_TRUE(r.repeated_symmetric_roots);
}

TEST(RouthHurwitz, RowOfZerosWithSymmetricRealPair) {
  // Ogata: s^5 + 2 s^4 + 24 s^3 + 48 s^2 - 25 s - 50 = (s + 2)(s^2 - 1)(s^2 + 25):
  // roots 1, -1, -2, +-5i.  Auxiliary 2 s^4 + 48 s^2 - 50.
  const Polynomial p{1, 2, 24, 48, -25, -50};
  const auto r = aero::routh_hurwitz(p);
  ASSERT_EQ(r.zero_rows.size(), 1u);
  EXPECT_EQ(r.auxiliary_polynomials[0].coefficients, (Eigen::VectorXd(5) << 2, 0, 48, 0, -50).finished());
  expect_counts(r, 1, 2, 2);
  EXPECT_EQ(r.verdict, Stability::Unstable);
  // The determinants cannot tell: by Orlando's formula D_{n-1} is proportional
  // to prod_{i<j} (lambda_i + lambda_j), zero for the pairs +-1 and +-5i, so
  // D_4 = D_5 = 0, and D_2 = a_1 a_2 - a_3 = 48 - 48 = 0; none is negative.
  EXPECT_FALSE(r.hurwitz_verdict.has_value());
  EXPECT_NEAR(r.hurwitz_determinants(1), 0.0, 1e-12);
  // Nise example 6.4: s^5 + 7 s^4 + 6 s^3 + 42 s^2 + 8 s + 56 = (s + 7)(s^2 + 2)(s^2 + 4).
  const auto r2 = aero::routh_hurwitz(Polynomial{1, 7, 6, 42, 8, 56});
  expect_counts(r2, 0, 4, 1);
  EXPECT_EQ(r2.verdict, Stability::Marginal);
  EXPECT_FALSE(r2.repeated_symmetric_roots);
}

TEST(RouthHurwitz, ZeroRoots) {
  // s (s^2 + 1) = s^3 + s: the s^2 row is zero at once (odd polynomial); 0, +-i.
  const auto r = aero::routh_hurwitz(Polynomial{1, 0, 1, 0});
  expect_counts(r, 0, 3, 0);
  EXPECT_EQ(r.verdict, Stability::Marginal);
  // s^2 (s + 1): double root at 0 -> two rows of zeros, repeated.
  const auto r2 = aero::routh_hurwitz(Polynomial{1, 1, 0, 0});
  expect_counts(r2, 0, 2, 1);
  EXPECT_TRUE(r2.repeated_symmetric_roots);
  // s (s + 1)(s + 2): a single zero root.
  const auto r3 = aero::routh_hurwitz(Polynomial{1, 3, 2, 0});
  expect_counts(r3, 0, 1, 2);
  EXPECT_FALSE(r3.repeated_symmetric_roots);
}

TEST(RouthHurwitz, TrivialCasesAndNormalisation) {
  const auto c = aero::routh_hurwitz(Polynomial{3});
  EXPECT_EQ(c.verdict, Stability::Stable);
  EXPECT_EQ(c.hurwitz_determinants.size(), 0);
  // -(s^3 + s^2 + 2 s + 8): same roots, same answer.
  expect_counts(aero::routh_hurwitz(Polynomial{-1, -1, -2, -8}), 2, 0, 1);
  // (s + 1)(s + 2)(s + 3) with leading zeros stored.
  const auto s = aero::routh_hurwitz(Polynomial{0, 1, 6, 11, 6});
  EXPECT_EQ(s.verdict, Stability::Stable);
  EXPECT_EQ(s.hurwitz_verdict, Stability::Stable);
  EXPECT_THROW((aero::routh_hurwitz(Polynomial{0, 0})), std::invalid_argument);
  EXPECT_THROW((aero::routh_hurwitz(Polynomial{1, NAN})), std::invalid_argument);
}

TEST(RouthHurwitz, RandomPolynomialsAgreeWithCompanionEigenvalues) {
  // Roots placed by construction (|Re| >= 0.05 so no root is near the axis),
  // expanded with from_roots; the companion matrix's eigenvalues (Eigen,
  // independent of the Routh array) give the second count.
  std::mt19937 rng(2024);
  std::uniform_real_distribution<double> re(0.05, 3.0), im(0.1, 4.0), coin(0.0, 1.0);
  for (int trial = 0; trial < 300; ++trial) {
    const int n = 1 + trial % 10;
    Eigen::VectorXcd r(n);
    int rhp_truth = 0;
    for (int k = 0; k < n;) {
      const double sign = coin(rng) < 0.3 ? 1.0 : -1.0;
      const double x = sign * re(rng);
      if (k + 1 < n && coin(rng) < 0.5) {
        const double y = im(rng);
        r(k++) = {x, y};
        r(k++) = {x, -y};
        rhp_truth += sign > 0 ? 2 : 0;
      } else {
        r(k++) = x;
        rhp_truth += sign > 0 ? 1 : 0;
      }
    }
    const Polynomial p = aero::from_roots(r);
    Eigen::MatrixXd C = Eigen::MatrixXd::Zero(n, n);
    C.row(0) = -p.coefficients.tail(n).transpose();
    for (int i = 1; i < n; ++i) C(i, i - 1) = 1.0;
    const Eigen::VectorXcd eig = Eigen::EigenSolver<Eigen::MatrixXd>(C, false).eigenvalues();
    const int rhp_eig = static_cast<int>((eig.real().array() > 0).count());
    ASSERT_EQ(rhp_eig, rhp_truth) << "trial " << trial;

    const auto res = aero::routh_hurwitz(p);
    EXPECT_EQ(res.rhp_roots, rhp_truth) << "trial " << trial;
    EXPECT_EQ(res.imaginary_axis_roots, 0) << "trial " << trial;
    EXPECT_EQ(res.verdict, rhp_truth > 0 ? Stability::Unstable : Stability::Stable) << "trial " << trial;
    if (res.hurwitz_verdict) {
      EXPECT_EQ(*res.hurwitz_verdict, res.verdict) << "trial " << trial;
    }
    if (rhp_truth == 0) {
      // Regular stable case: first column = 1, D1, D2/D1, ..., Dn/D(n-1) (two computations of one test).
      ASSERT_TRUE(res.hurwitz_verdict.has_value());
      EXPECT_EQ(*res.hurwitz_verdict, Stability::Stable);
      double prev = 1.0;
      for (int k = 1; k <= n; ++k) {
        const double D = res.hurwitz_determinants(k - 1);
        EXPECT_NEAR(res.first_column(k), D / prev, 1e-8 * (1 + std::abs(D / prev))) << "trial " << trial;
        prev = D;
      }
    }
  }
}

TEST(RouthHurwitz, ThesisF4cMatrices) {
  // Longitudinal: all four roots in the LHP (eigenvalues in modes_test.cpp).
  const auto lon = aero::routh_hurwitz(f4c::longitudinal_A());
  EXPECT_EQ(lon.verdict, Stability::Stable);
  EXPECT_EQ(lon.hurwitz_verdict, Stability::Stable);
  // Lateral: det A = 0 exactly (heading root), the rest stable -> marginal,
  // found through the s^0 row of zeros (auxiliary polynomial of degree 1).
  const auto lat = aero::routh_hurwitz(f4c::lateral_A());
  EXPECT_EQ(lat.verdict, Stability::Marginal);
  expect_counts(lat, 0, 1, 4);
  ASSERT_EQ(lat.zero_rows.size(), 1u);
  EXPECT_EQ(lat.zero_rows[0], 5);
}

}  // namespace
