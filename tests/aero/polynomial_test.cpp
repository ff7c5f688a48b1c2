// Tests of aero/polynomial.h.  Truth: closed forms (Vieta, the 2x2
// characteristic polynomial s^2 - tr s + det, the companion-matrix identity),
// an independent algorithm (Faddeev-LeVerrier), and invariants (Cayley-Hamilton,
// similarity invariance).
#include "aero/polynomial.h"

#include <gtest/gtest.h>

#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "tests/aero/faddeev_leverrier.h"
#include "tests/aero/thesis_f4c_example.h"

namespace {

using aero::Polynomial;
using cd = std::complex<double>;

using test_support::faddeev_leverrier;

std::vector<cd> sorted(const Eigen::VectorXcd& v) {
  std::vector<cd> s(v.data(), v.data() + v.size());
  std::sort(s.begin(), s.end(), [](cd a, cd b) { return a.real() != b.real() ? a.real() < b.real() : a.imag() < b.imag(); });
  return s;
}

Eigen::MatrixXd companion(const Eigen::VectorXd& monic) {  // first-row companion of s^n + c1 s^{n-1} + ...
  const Eigen::Index n = monic.size() - 1;
  Eigen::MatrixXd C = Eigen::MatrixXd::Zero(n, n);
  C.row(0) = -monic.tail(n).transpose();
  for (Eigen::Index i = 1; i < n; ++i) C(i, i - 1) = 1.0;
  return C;
}

TEST(Polynomial, EvaluationHighestPowerFirst) {
  const Polynomial p{1, 2, 8};  // s^2 + 2 s + 8
  EXPECT_EQ(p.degree(), 2);
  EXPECT_DOUBLE_EQ(p(2.0), 16.0);
  const cd v = p(cd(0.0, 1.0));  // -1 + 2i + 8
  EXPECT_DOUBLE_EQ(v.real(), 7.0);
  EXPECT_DOUBLE_EQ(v.imag(), 2.0);
  EXPECT_DOUBLE_EQ(p.coefficient_of_power(0), 8.0);
  EXPECT_DOUBLE_EQ(p.coefficient_of_power(2), 1.0);
  EXPECT_DOUBLE_EQ(p.coefficient_of_power(5), 0.0);
}

TEST(Polynomial, DegreeTrimAndArithmetic) {
  const Polynomial p{0, 0, 3, 1};
  EXPECT_EQ(p.degree(), 1);
  EXPECT_EQ(aero::trim_leading_zeros(p).coefficients.size(), 2);
  EXPECT_EQ(Polynomial().degree(), -1);
  EXPECT_EQ((Polynomial{0, 0}.degree()), -1);
  EXPECT_EQ((aero::trim_leading_zeros(Polynomial{1e-20, 1, 2}, 1e-12).degree()), 1);

  const Polynomial prod = Polynomial{1, 1} * Polynomial{1, -1};  // (s+1)(s-1) = s^2 - 1
  EXPECT_EQ(prod.coefficients, (Eigen::Vector3d(1, 0, -1)));
  const Polynomial sum = Polynomial{1, 0, 0} + Polynomial{2, 3};  // s^2 + 2 s + 3
  EXPECT_EQ(sum.coefficients, (Eigen::Vector3d(1, 2, 3)));
  const Polynomial diff = Polynomial{1, 2} - Polynomial{1, 0, 0};
  EXPECT_EQ(diff.coefficients, (Eigen::Vector3d(-1, 1, 2)));
  const Polynomial d = aero::derivative(Polynomial{1, 2, 3, 4});  // 3 s^2 + 4 s + 3
  EXPECT_EQ(d.coefficients, (Eigen::Vector3d(3, 4, 3)));
  EXPECT_EQ(aero::derivative(Polynomial{5}).degree(), -1);
}

TEST(Polynomial, FromRootsIsVieta) {
  Eigen::VectorXcd r(3);
  r << -1.0, -2.0, -3.0;  // (s+1)(s+2)(s+3) = s^3 + 6 s^2 + 11 s + 6
  EXPECT_EQ(aero::from_roots(r).coefficients, (Eigen::Vector4d(1, 6, 11, 6)));
  Eigen::VectorXcd pair(2);
  pair << cd(-1, 2), cd(-1, -2);  // s^2 + 2 s + 5, exactly real
  EXPECT_EQ(aero::from_roots(pair).coefficients, (Eigen::Vector3d(1, 2, 5)));
  Eigen::VectorXcd lonely(2);
  lonely << cd(-1, 2), cd(-1, 3);
  EXPECT_THROW(aero::from_roots(lonely), std::invalid_argument);
}

TEST(CharacteristicPolynomial, TwoByTwoClosedForm) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> U(-3, 3);
  for (int t = 0; t < 50; ++t) {
    Eigen::Matrix2d A;
    A << U(rng), U(rng), U(rng), U(rng);
    const Polynomial p = aero::characteristic_polynomial(A);
    ASSERT_EQ(p.coefficients.size(), 3);
    EXPECT_DOUBLE_EQ(p.coefficients(0), 1.0);
    EXPECT_NEAR(p.coefficients(1), -A.trace(), 1e-13);
    EXPECT_NEAR(p.coefficients(2), A.determinant(), 1e-13);
  }
}

TEST(CharacteristicPolynomial, CompanionMatrixGivesItsPolynomial) {
  // Companion identity: det(sI - C) is the polynomial whose coefficients fill C's first row.
  for (const Eigen::VectorXd& c : {Eigen::VectorXd((Eigen::VectorXd(5) << 1, 2, 3, 4, 5).finished()),
                                   Eigen::VectorXd((Eigen::VectorXd(4) << 1, 1, 2, 8).finished()),
                                   Eigen::VectorXd((Eigen::VectorXd(6) << 1, -0.5, 3.25, 0.125, -2, 0.75).finished())}) {
    const Polynomial p = aero::characteristic_polynomial(companion(c));
    ASSERT_EQ(p.coefficients.size(), c.size());
    for (Eigen::Index k = 0; k < c.size(); ++k) EXPECT_NEAR(p.coefficients(k), c(k), 1e-12 * (1 + std::abs(c(k))));
  }
}

TEST(CharacteristicPolynomial, AgreesWithFaddeevLeverrierAndCayleyHamilton) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> U(-2, 2);
  for (int n = 1; n <= 7; ++n) {
    const Eigen::MatrixXd A = Eigen::MatrixXd::NullaryExpr(n, n, [&] { return U(rng); });
    const Polynomial p = aero::characteristic_polynomial(A);
    const Eigen::VectorXd fl = faddeev_leverrier(A);
    ASSERT_EQ(p.coefficients.size(), n + 1);
    for (int k = 0; k <= n; ++k) EXPECT_NEAR(p.coefficients(k), fl(k), 1e-11 * (1 + std::abs(fl(k)))) << "n=" << n << " k=" << k;
    // Cayley-Hamilton: p(A) = 0 (Horner on matrices).
    Eigen::MatrixXd P = Eigen::MatrixXd::Zero(n, n);
    for (int k = 0; k <= n; ++k) P = P * A + p.coefficients(k) * Eigen::MatrixXd::Identity(n, n);
    EXPECT_LT(P.norm(), 1e-11 * std::pow(1 + A.norm(), n));
  }
}

TEST(CharacteristicPolynomial, SimilarityInvariant) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> U(-1, 1);
  const Eigen::MatrixXd A = Eigen::MatrixXd::NullaryExpr(6, 6, [&] { return U(rng); });
  const Eigen::MatrixXd T = Eigen::MatrixXd::Identity(6, 6) + 0.4 * Eigen::MatrixXd::NullaryExpr(6, 6, [&] { return U(rng); });
  const Polynomial p = aero::characteristic_polynomial(A);
  const Polynomial q = aero::characteristic_polynomial(T * A * T.inverse());
  for (int k = 0; k <= 6; ++k) EXPECT_NEAR(p.coefficients(k), q.coefficients(k), 1e-11);
}

TEST(CharacteristicPolynomial, ExactZeroRootsFromStructureAndSnapping) {
  // Defective Jordan block [[0,1],[0,0]]: s^2 exactly (deflation of the zero row/column).
  Eigen::Matrix2d J;
  J << 0, 1, 0, 0;
  EXPECT_EQ(aero::characteristic_polynomial(J).coefficients, (Eigen::Vector3d(1, 0, 0)));
  // A zero column (a position state nothing depends on): exact factor s.
  Eigen::Matrix3d A;
  A << -1, 2, 0, 0.5, -3, 0, 1, 1, 0;  // det(sI - A) = s (s^2 + 4 s + 2)
  const Polynomial p = aero::characteristic_polynomial(A);
  EXPECT_EQ(p.coefficients(3), 0.0);
  EXPECT_NEAR(p.coefficients(1), 4.0, 1e-14);
  EXPECT_NEAR(p.coefficients(2), 2.0, 1e-14);
  // The thesis's F-4C lateral matrix: columns phi and psi are parallel, so
  // det A = 0 exactly (exact rational arithmetic); the near-zero Schur root is
  // made exact and a_5 comes out exactly 0.
  const Polynomial lat = aero::characteristic_polynomial(f4c::lateral_A());
  EXPECT_EQ(lat.coefficients(5), 0.0);
  // Exact rational Faddeev-LeVerrier of the printed matrix (Python fractions):
  // s^5 + 0.9883 s^4 + 3.51696187 s^3 + 2.364760736125 s^2 + 0.091076678259 s.
  const double expected[] = {1.0, 0.9883, 3.51696187, 2.364760736125, 0.091076678259, 0.0};
  for (int k = 0; k < 6; ++k) EXPECT_NEAR(lat.coefficients(k), expected[k], 1e-12);
}

TEST(CharacteristicPolynomial, F4cLongitudinalExactCoefficients) {
  // Exact rational Faddeev-LeVerrier of thesis example 5.4's printed matrix.
  const Polynomial p = aero::characteristic_polynomial(f4c::longitudinal_A());
  const double expected[] = {1.0, 2.0001, 2.01382901, 0.042341265325, 50759861.0 / 4e9};
  for (int k = 0; k < 5; ++k) EXPECT_NEAR(p.coefficients(k), expected[k], 1e-13);
}

TEST(CharacteristicPolynomial, Throws) {
  EXPECT_THROW(aero::characteristic_polynomial(Eigen::MatrixXd(2, 3)), std::invalid_argument);
  Eigen::Matrix2d A = Eigen::Matrix2d::Identity();
  A(0, 1) = NAN;
  EXPECT_THROW(aero::characteristic_polynomial(A), std::invalid_argument);
  EXPECT_EQ(aero::characteristic_polynomial(Eigen::MatrixXd(0, 0)).coefficients, Eigen::VectorXd::Ones(1));
}

TEST(Roots, KnownRoots) {
  const auto r = sorted(aero::roots(Polynomial{1, -6, 11, -6}));  // (s-1)(s-2)(s-3)
  ASSERT_EQ(r.size(), 3u);
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(r[static_cast<std::size_t>(i)].real(), i + 1.0, 1e-12);
    EXPECT_EQ(r[static_cast<std::size_t>(i)].imag(), 0.0);
  }
  const auto j = sorted(aero::roots(Polynomial{1, 0, 1}));  // +-i
  EXPECT_NEAR(j[0].imag(), -1.0, 1e-14);
  EXPECT_NEAR(j[1].imag(), 1.0, 1e-14);
  EXPECT_NEAR(j[0].real(), 0.0, 1e-14);
  // Trailing zeros: exact zero roots; leading zeros: ignored.
  const Eigen::VectorXcd z = aero::roots(Polynomial{0, 1, 3, 0, 0});  // s^2 (s + 3)
  ASSERT_EQ(z.size(), 3);
  EXPECT_EQ((z.array() == cd(0.0)).count(), 2);
  EXPECT_EQ(aero::roots(Polynomial{4}).size(), 0);
  EXPECT_THROW((aero::roots(Polynomial{0, 0})), std::invalid_argument);
}

TEST(Roots, BadlyScaledRootsKeepRelativeAccuracy) {
  // Roots 1e-3, 1, 1e3 (coefficients span 9 decades): balancing of the companion matrix.
  Eigen::VectorXcd r(3);
  r << 1e-3, 1.0, 1e3;
  const auto got = sorted(aero::roots(aero::from_roots(r)));
  EXPECT_NEAR(got[0].real(), 1e-3, 1e-3 * 1e-10);
  EXPECT_NEAR(got[1].real(), 1.0, 1e-10);
  EXPECT_NEAR(got[2].real(), 1e3, 1e3 * 1e-12);
}

TEST(Roots, RoundTripRandomConjugateSets) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> U(-3, 3);
  for (int t = 0; t < 40; ++t) {
    const int pairs = t % 3, reals = 1 + t % 4;
    Eigen::VectorXcd r(2 * pairs + reals);
    int k = 0;
    for (int i = 0; i < pairs; ++i) {
      const cd z(U(rng), 0.2 + std::abs(U(rng)));
      r(k++) = z;
      r(k++) = std::conj(z);
    }
    for (int i = 0; i < reals; ++i) r(k++) = U(rng);
    const Polynomial p = aero::from_roots(r);
    const Eigen::VectorXcd got = aero::roots(p);
    // Every true root has a computed root nearby (simple, separated roots).
    for (Eigen::Index i = 0; i < r.size(); ++i) {
      double best = 1e300;
      for (Eigen::Index j = 0; j < got.size(); ++j) best = std::min(best, std::abs(got(j) - r(i)));
      EXPECT_LT(best, 1e-7) << "trial " << t;
    }
  }
}

}  // namespace
