// Tests for control/root_locus.h.
// Independent truth:
//  * G = 1/(s(s+1)(s+2)) (Ogata, Modern Control Engineering, example 6-1):
//    breakaway where dK/ds = 0, K = -(s^3 + 3s^2 + 2s): 3s^2 + 6s + 2 = 0,
//    s = -1 + 1/sqrt(3) = -0.42265, K = 2/(3 sqrt 3) = 0.3849; Routh array of
//    s^3 + 3s^2 + 2s + K: marginal at K = 6 with auxiliary 3s^2 + 6 = 0,
//    omega = sqrt 2; asymptotes through sigma = -1 at +-60 deg, 180 deg.
//  * rules 1-5 of thesis 5.2.3 checked against the computed branches;
//  * closed-loop eigenvalues vs roots of Delta(s) + K N(s) (the thesis's
//    characteristic polynomial of the loop, 5.2.2);
//  * gain design against a brute-force scan; the thesis's design K_theta = 0.1
//    (example 5.4) on its printed F-4C matrices;
//  * the F-4C file's roll loop phi -> delta_a, where modal_analysis moves the
//    "dutch_roll" label to the roll-spiral pair near K = 0.375: the design
//    against an independent brute-force tracking of the branch on a fine grid
//    (nearest eigenvalue to the previous one, step 1e-4), and the spiral root
//    crossing s = 0 at the closed-form gain K = -Delta'(0)/N'(0).
#include "control/root_locus.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <vector>

#include "aero/routh_hurwitz.h"
#include "control/feedback.h"
#include "control/gain_design.h"
#include "tests/aero/thesis_f4c_example.h"
#include "tests/control/f4c_fixture.h"

namespace {

using aero::Polynomial;
constexpr double kPi = std::numbers::pi;

const Polynomial kN{1.0};
const Polynomial kDelta{1.0, 3.0, 2.0, 0.0};  // s(s+1)(s+2)

control::StateSpace locus_f4c_longitudinal() {
  return control::make_state_space(f4c::longitudinal_A(), f4c::longitudinal_B(), f4c::longitudinal_states(),
                                   {"delta_e", "thrust"});
}
control::StateSpace f4c_lateral() {
  return control::make_state_space(f4c::lateral_A(), f4c::lateral_B(), f4c::lateral_states(), {"delta_a", "delta_r"});
}

bool in_segments(double x, const std::vector<control::RealInterval>& segs, double tol) {
  for (const auto& s : segs)
    if (x >= s.left - tol && x <= s.right + tol) return true;
  return false;
}

TEST(RootLocusRules, TextbookThirdOrder) {
  const control::RootLocusRules r = control::root_locus_rules(kN, kDelta);
  EXPECT_EQ(r.branches, 3);
  EXPECT_EQ(r.q, 3);
  EXPECT_NEAR(r.centroid, -1.0, 1e-12);
  ASSERT_EQ(r.asymptote_angles_rad.size(), 3u);
  EXPECT_NEAR(r.asymptote_angles_rad[0], -kPi / 3, 1e-12);
  EXPECT_NEAR(r.asymptote_angles_rad[1], kPi / 3, 1e-12);
  EXPECT_NEAR(r.asymptote_angles_rad[2], kPi, 1e-12);
  ASSERT_EQ(r.breakaway_points.size(), 1u);  // -1 - 1/sqrt 3 needs K < 0
  EXPECT_NEAR(r.breakaway_points[0], -1.0 + 1.0 / std::sqrt(3.0), 1e-12);
  // Crossings: the start at s = 0 (K = 0) and the Routh gain K = 6 at omega = sqrt 2.
  ASSERT_EQ(r.imaginary_axis_crossings.size(), 2u);
  EXPECT_NEAR(r.imaginary_axis_crossings[0].gain, 0.0, 1e-12);
  EXPECT_NEAR(r.imaginary_axis_crossings[1].gain, 6.0, 1e-10);
  EXPECT_NEAR(r.imaginary_axis_crossings[1].omega_rad_s, std::sqrt(2.0), 1e-10);
  // Rule 5: left of 1 (s in [-1, 0]) or 3 ((-inf, -2]) real poles.
  ASSERT_EQ(r.real_axis_segments.size(), 2u);
  EXPECT_TRUE(std::isinf(r.real_axis_segments[0].left));
  EXPECT_NEAR(r.real_axis_segments[0].right, -2.0, 1e-12);
  EXPECT_NEAR(r.real_axis_segments[1].left, -1.0, 1e-12);
  EXPECT_NEAR(r.real_axis_segments[1].right, 0.0, 1e-12);
  // Routh-Hurwitz agrees: stable just below K = 6, two RHP roots just above.
  EXPECT_EQ(aero::routh_hurwitz(Polynomial{1, 3, 2, 5.99}).rhp_roots, 0);
  EXPECT_EQ(aero::routh_hurwitz(Polynomial{1, 3, 2, 6.01}).rhp_roots, 2);
}

TEST(RootLocusRules, NegativeGainComplementaryLocus) {
  const control::RootLocusRules r = control::root_locus_rules(kN, kDelta, /*positive_gain=*/false);
  ASSERT_EQ(r.asymptote_angles_rad.size(), 3u);  // 0, +-120 deg
  EXPECT_NEAR(r.asymptote_angles_rad[0], -2 * kPi / 3, 1e-12);
  EXPECT_NEAR(r.asymptote_angles_rad[1], 0.0, 1e-12);
  EXPECT_NEAR(r.asymptote_angles_rad[2], 2 * kPi / 3, 1e-12);
  ASSERT_EQ(r.real_axis_segments.size(), 2u);  // even count: [-2, -1] and [0, inf)
  EXPECT_NEAR(r.real_axis_segments[0].left, -2.0, 1e-12);
  EXPECT_NEAR(r.real_axis_segments[0].right, -1.0, 1e-12);
  EXPECT_NEAR(r.real_axis_segments[1].left, 0.0, 1e-12);
  EXPECT_TRUE(std::isinf(r.real_axis_segments[1].right));
  ASSERT_EQ(r.breakaway_points.size(), 1u);
  EXPECT_NEAR(r.breakaway_points[0], -1.0 - 1.0 / std::sqrt(3.0), 1e-12);
}

// Rules 4 and 5 for leading coefficients of opposite sign, against brute force:
// N = -(s + 1), Delta = s (s + 2). For K > 0 the closed loop s^2 + (2 - K) s - K
// has a root in (0, inf) and one in [-2, -1] (K = 10: 9.099 and -1.099), so
// the locus is [-2, -1] and [0, inf) with its asymptote at 0 deg; for K < 0
// the textbook K > 0 picture: (-inf, -2] and [-1, 0], asymptote 180 deg.
TEST(RootLocusRules, OppositeLeadingSignsSwapTheRulesForms) {
  const Polynomial N{-1, -1}, D{1, 2, 0};
  for (const bool positive : {true, false}) {
    const control::RootLocusRules r = control::root_locus_rules(N, D, positive);
    ASSERT_EQ(r.asymptote_angles_rad.size(), 1u);
    EXPECT_NEAR(r.asymptote_angles_rad[0], positive ? 0.0 : kPi, 1e-12);
    ASSERT_EQ(r.real_axis_segments.size(), 2u);
    for (double k = 0.05; k < 100; k *= 1.3) {
      const Eigen::VectorXcd z = aero::roots(D + (positive ? k : -k) * N);
      for (Eigen::Index i = 0; i < z.size(); ++i) {
        if (std::abs(z(i).imag()) > 1e-9) continue;
        bool on = false;
        for (const auto& seg : r.real_axis_segments) on = on || (z(i).real() >= seg.left - 1e-9 && z(i).real() <= seg.right + 1e-9);
        EXPECT_TRUE(on) << "K = " << (positive ? k : -k) << ": real root " << z(i).real() << " off the rules' segments";
      }
    }
  }
  const Eigen::VectorXcd at10 = aero::roots(D + 10.0 * N);
  EXPECT_NEAR(std::max(at10(0).real(), at10(1).real()), 4.0 + std::sqrt(26.0), 1e-9);  // (K-2 + sqrt((K-2)^2+4K))/2
}

TEST(RootLocus, TextbookBranchesFollowTheRules) {
  const control::RootLocus rl = control::root_locus(kN, kDelta, 0.0, 20.0);
  const control::RootLocusRules rules = control::root_locus_rules(kN, kDelta);
  ASSERT_EQ(rl.branches(), 3);  // rule 2
  // Rule 3: K = 0 starts at the poles 0, -1, -2.
  std::vector<double> start;
  for (int b = 0; b < 3; ++b) start.push_back(rl.poles.front()(b).real());
  std::sort(start.begin(), start.end());
  EXPECT_NEAR(start[0], -2.0, 1e-12);
  EXPECT_NEAR(start[1], -1.0, 1e-12);
  EXPECT_NEAR(start[2], 0.0, 1e-12);

  double k_leave = NAN, k_cross = NAN, w_cross = NAN;
  for (std::size_t i = 0; i < rl.gains.size(); ++i) {
    const Eigen::VectorXcd& p = rl.poles[i];
    std::vector<std::complex<double>> sorted(p.data(), p.data() + p.size());
    std::sort(sorted.begin(), sorted.end(), [](auto a, auto b) { return a.imag() < b.imag(); });
    // Rule 1: symmetry, the lowest and highest are conjugates (or all real).
    EXPECT_NEAR(sorted.front().imag(), -sorted.back().imag(), 1e-9);
    for (const auto& z : sorted) {  // rule 5: real closed-loop poles lie on the predicted segments
      if (std::abs(z.imag()) < 1e-9) {
        EXPECT_TRUE(in_segments(z.real(), rules.real_axis_segments, 1e-9)) << z;
      }
    }
    if (std::isnan(k_leave) && std::abs(sorted.back().imag()) > 1e-6) k_leave = rl.gains[i];
    if (i > 0 && std::isnan(k_cross)) {
      // the upper branch crosses Re = 0: interpolate linearly between neighbouring gains
      const auto up = [&](std::size_t j) {
        const Eigen::VectorXcd& q = rl.poles[j];
        Eigen::Index k;
        q.imag().maxCoeff(&k);
        return q(k);
      };
      const auto a = up(i - 1), b = up(i);
      if (a.real() < 0.0 && b.real() >= 0.0) {
        const double t = -a.real() / (b.real() - a.real());
        k_cross = rl.gains[i - 1] + t * (rl.gains[i] - rl.gains[i - 1]);
        w_cross = a.imag() + t * (b.imag() - a.imag());
      }
    }
  }
  // Breakaway from the real axis at K = 2/(3 sqrt 3) = 0.3849 (adaptive spacing resolves it).
  EXPECT_NEAR(k_leave, 2.0 / (3.0 * std::sqrt(3.0)), 2e-3);
  // Imaginary-axis crossing at the Routh gain K = 6, omega = sqrt 2.
  EXPECT_NEAR(k_cross, 6.0, 2e-3);
  EXPECT_NEAR(w_cross, std::sqrt(2.0), 2e-3);
  // Smoothness (default options): between neighbouring gains no branch moves more than
  // max_pole_step_rel (0.02) * (|p| + floor), floor = scale_floor_rel (0.01) * largest |pole| (2).
  const double floor = 0.01 * 2.0;
  for (std::size_t i = 1; i < rl.gains.size(); ++i)
    for (int b = 0; b < 3; ++b)
      EXPECT_LE(std::abs(rl.poles[i](b) - rl.poles[i - 1](b)), 0.02 * (std::abs(rl.poles[i - 1](b)) + floor) + 1e-12)
          << "K " << rl.gains[i];
  EXPECT_LT(rl.gains.size(), 2000u);  // adaptive: a few hundred gains suffice
}

TEST(RootLocus, AsymptotesAtLargeGain) {
  const control::RootLocus rl = control::root_locus(kN, kDelta, 0.0, 1e6);
  const Eigen::VectorXcd& p = rl.poles.back();
  std::vector<double> angles;
  for (int b = 0; b < 3; ++b) angles.push_back(std::arg(p(b) - std::complex<double>(-1.0, 0.0)));
  std::sort(angles.begin(), angles.end());
  // |p| ~ K^(1/3) = 100; the deviation from the asymptote decays like 1/|p|^2.
  EXPECT_NEAR(angles[0], -kPi / 3, 1e-3);
  EXPECT_NEAR(angles[1], kPi / 3, 1e-3);
  EXPECT_NEAR(std::abs(angles[2]), kPi, 1e-3);
}

TEST(RootLocus, BranchesEndAtZerosAndCentroidWithZero) {
  // G = (s + 3)/(s (s + 1)(s + 2)(s + 4)): q = 3, sigma = (-7 - (-3))/3 = -4/3.
  const Polynomial N{1.0, 3.0};
  const Polynomial D = Polynomial{1.0, 3.0, 2.0, 0.0} * Polynomial{1.0, 4.0};
  const control::RootLocusRules r = control::root_locus_rules(N, D);
  EXPECT_NEAR(r.centroid, -4.0 / 3.0, 1e-12);
  const control::RootLocus rl = control::root_locus(N, D, 0.0, 1e6);
  double nearest = 1e9;
  for (int b = 0; b < 4; ++b) nearest = std::min(nearest, std::abs(rl.poles.back()(b) + 3.0));
  EXPECT_LT(nearest, 1e-3);  // one branch ends at the zero s = -3 (residual ~ 1/K scale)
}

TEST(RootLocus, StateSpaceEigenvaluesMatchCharacteristicPolynomialRoots) {
  // Second method (thesis 5.2.2): closed-loop poles = roots of Delta(s) + K N(s).
  const control::StateSpace sys = locus_f4c_longitudinal();
  const control::RootLocus rl = control::root_locus(sys, "theta", "delta_e", -0.5, 0.5);
  ASSERT_EQ(rl.branches(), 4);
  for (std::size_t i = 0; i < rl.gains.size(); i += 7) {
    const Polynomial cl = rl.denominator + rl.gains[i] * rl.numerator;
    const Eigen::VectorXcd r = aero::roots(cl);
    for (int b = 0; b < 4; ++b) {
      double d = 1e9;
      for (int j = 0; j < 4; ++j) d = std::min(d, std::abs(rl.poles[i](b) - r(j)));
      EXPECT_LT(d, 1e-7) << "K = " << rl.gains[i];
    }
  }
  // The same loop written as polynomials (Delta + K N roots) gives the same end poles.
  const control::RootLocus rp = control::root_locus(rl.numerator, rl.denominator, -0.5, 0.5);
  for (int b = 0; b < 4; ++b) {
    double d = 1e9;
    for (int j = 0; j < 4; ++j) d = std::min(d, std::abs(rp.poles.back()(b) - rl.poles.back()(j)));
    EXPECT_LT(d, 1e-7);
  }
  // K = 0 starts at the open-loop poles (rule 3).
  const control::RootLocus at0 = control::root_locus(sys, "theta", "delta_e", 0.0, 0.5);
  for (int b = 0; b < 4; ++b) {
    double d = 1e9;
    for (int j = 0; j < 4; ++j) d = std::min(d, std::abs(at0.poles.front()(b) - rl.open_loop_poles(j)));
    EXPECT_LT(d, 1e-12);
  }
}

TEST(RootLocus, ThesisF4CPitchLocusRulesHold) {
  // theta/delta_e = N/Delta with deg N = 2: two branches end at the zeros of N, q = 2 asymptotes
  // vertical through the centroid.  With our elevator sign (m_de < 0) the stabilizing branch is K < 0.
  const control::StateSpace sys = locus_f4c_longitudinal();
  const control::RootLocus rl = control::root_locus(sys, "theta", "delta_e", -1000.0, 0.0);
  const control::RootLocusRules r = control::root_locus_rules(rl.numerator, rl.denominator, false);
  EXPECT_EQ(r.branches, 4);
  EXPECT_EQ(r.q, 2);
  // rule 4: K < 0 with lead(N) < 0 (M_de < 0) is K lead(N) > 0, the K > 0 form:
  // +-90 deg, vertical through the centroid (it asserted 0 and 180 deg before:
  // the closed loop at K = -1e4 has -0.23 +- 221i, an external review).
  ASSERT_LT(rl.numerator.coefficients(0), 0.0);
  ASSERT_EQ(r.asymptote_angles_rad.size(), 2u);
  EXPECT_NEAR(r.asymptote_angles_rad[0], -kPi / 2, 1e-12);
  EXPECT_NEAR(r.asymptote_angles_rad[1], kPi / 2, 1e-12);
  const Eigen::VectorXcd far = aero::roots(rl.denominator + (-1e4) * rl.numerator);
  for (Eigen::Index b = 0; b < far.size(); ++b) {
    if (std::abs(far(b)) < 10) continue;  // the two near the zeros
    EXPECT_NEAR(far(b).real(), r.centroid, 0.01 * std::abs(far(b))) << far(b);
  }
  // At K = -1000 two poles are near the zeros of N (the short-term attitude zeros).
  for (Eigen::Index z = 0; z < r.zeros.size(); ++z) {
    double d = 1e9;
    for (int b = 0; b < 4; ++b) d = std::min(d, std::abs(rl.poles.front()(b) - r.zeros(z)));
    EXPECT_LT(d, 0.02 * (std::abs(r.zeros(z)) + 0.05)) << r.zeros(z);
  }
}

TEST(RootLocus, ThesisF4CLateralHeadingLoop) {
  // Thesis figure 19: psi -> delta_a.  With the printed B (L_da > 0, p' = +4.70 per rad) K_psi > 0
  // is negative feedback: the heading root and the spiral merge and move left, the dutch roll moves
  // slightly left.  K < 0 drives a real root into the right half plane.
  const control::StateSpace sys = f4c_lateral();
  const control::RootLocus rl = control::root_locus(sys, "psi", "delta_a", 0.0, 0.5);
  ASSERT_EQ(rl.branches(), 5);
  for (std::size_t i = 1; i < rl.gains.size(); ++i)
    for (int b = 0; b < 5; ++b) EXPECT_LT(rl.poles[i](b).real(), 1e-12) << "K = " << rl.gains[i];
  const auto dutch = [](const Eigen::VectorXcd& p) {
    Eigen::Index k;
    p.imag().maxCoeff(&k);
    return p(k);
  };
  EXPECT_LT(dutch(rl.poles.back()).real(), dutch(rl.poles.front()).real());
  const auto cl = control::close_loop(sys, {"psi", "delta_a", -0.1});
  EXPECT_GT(control::poles(cl).real().maxCoeff(), 0.1);
}

TEST(GainDesign, ThesisPhugoidDampingLandsNearKTheta0p1) {
  const control::StateSpace sys = locus_f4c_longitudinal();
  const control::GainDesign d =
      control::design_gain_for_damping(sys, "theta", "delta_e", "phugoid", 0.49, -0.5, 0.0, f4c::kV0_m_s);
  ASSERT_TRUE(d.found) << d.report;
  EXPECT_NEAR(d.gain, -0.1, 0.002) << d.report;  // computed -0.09974: |K| = 0.1 as in the thesis
  EXPECT_NEAR(d.zeta, 0.49, 1e-8);
  ASSERT_NE(aero::find_mode(d.modes, "short_period"), nullptr);
  EXPECT_NEAR(aero::find_mode(d.modes, "short_period")->zeta, 0.628, 0.002);
  EXPECT_NE(d.report.find("phugoid"), std::string::npos);
  // Brute force: the first scan gain (from 0 downwards) with zeta_p >= 0.49.
  double brute = NAN;
  for (int i = 0; i <= 5000; ++i) {
    const double k = -0.5 * i / 5000.0;
    const auto cl = control::close_loop(sys, {"theta", "delta_e", k});
    // The modes are kept: find_mode points into them (a temporary vector here read freed memory, ASan).
    const std::vector<aero::Mode> modes = aero::modal_analysis(cl.A, cl.state_names, f4c::kV0_m_s);
    const auto* m = aero::find_mode(modes, "phugoid");
    if (m && m->zeta >= 0.49) {
      brute = k;
      break;
    }
  }
  EXPECT_NEAR(d.gain, brute, 1e-4);
  // The thesis's sign as written (K > 0 with m_de < 0) cannot reach it: the phugoid destabilizes.
  const control::GainDesign wrong =
      control::design_gain_for_damping(sys, "theta", "delta_e", "phugoid", 0.49, 0.0, 0.5, f4c::kV0_m_s);
  EXPECT_FALSE(wrong.found);
  EXPECT_NE(wrong.report.find("no gain"), std::string::npos) << wrong.report;
}

TEST(GainDesign, MaxMinDampingAgainstBruteForce) {
  const control::StateSpace sys = locus_f4c_longitudinal();
  const control::GainDesign d = control::design_gain_max_min_damping(sys, "theta", "delta_e", -0.5, 0.5, f4c::kV0_m_s);
  double best = -2.0, kbest = 0.0;
  for (int i = 0; i <= 4000; ++i) {
    const double k = -0.5 + i / 4000.0;
    const auto cl = control::close_loop(sys, {"theta", "delta_e", k});
    const Eigen::VectorXcd p = control::poles(cl);
    double z = 2.0;
    for (Eigen::Index j = 0; j < p.size(); ++j) z = std::min(z, -p(j).real() / std::abs(p(j)));
    if (z > best) best = z, kbest = k;
  }
  EXPECT_GE(d.zeta, best - 1e-9) << d.report;
  EXPECT_NEAR(d.gain, kbest, 2.5e-4) << d.report;  // computed K = -0.1327, zeta_min = 0.607 (short period)
  EXPECT_EQ(d.mode, "short_period");
  EXPECT_LT(d.gain, 0.0);
}

// ---------------------------------------------------------------- F-4C roll loop, labels that move

struct RollLoop {
  control::StateSpace sys;
  double V_m_s;
};
RollLoop f4c_file_lateral() {
  const aero::LinearModel lat = aero::lateral(test_f4c::f4c().full);
  return {control::make_state_space(lat.A, lat.B, lat.states, lat.inputs),
          test_f4c::f4c().trim.point.state.v_B_m_s.norm()};
}

// Independent tracking: closed-loop eigenvalues on a uniform grid k0 -> k1 (step |k1 - k0| / steps),
// each grid point's pole = the eigenvalue nearest the previous one, starting from p0 at k0.
struct Track {
  std::vector<double> k;
  std::vector<std::complex<double>> p;
};
Track brute_track(const control::StateSpace& sys, const std::string& z, const std::string& u, std::complex<double> p0,
                  double k0, double k1, int steps) {
  Track t;
  std::complex<double> prev = p0;
  for (int i = 0; i <= steps; ++i) {
    const double k = k0 + (k1 - k0) * i / steps;
    const Eigen::VectorXcd ev = control::poles(control::close_loop(sys, {z, u, k}));
    Eigen::Index j;
    (ev.array() - prev).abs().minCoeff(&j);
    prev = ev(j);
    t.k.push_back(k);
    t.p.push_back(prev);
  }
  return t;
}
double damping_of(std::complex<double> p) { return std::abs(p) <= 1e-6 ? 0.0 : -p.real() / std::abs(p); }

TEST(GainDesign, F4cRollLoopFollowsTheDutchRollBranchNotItsLabel) {
  const RollLoop s = f4c_file_lateral();
  const auto open = aero::modal_analysis(s.sys.A, s.sys.state_names, s.V_m_s);
  ASSERT_NE(aero::find_mode(open, "dutch_roll"), nullptr);
  const Track t = brute_track(s.sys, "phi", "delta_a", aero::find_mode(open, "dutch_roll")->eigenvalue, 0.0, 2.0, 20000);
  // The brute-force branch: the label "dutch_roll" leaves it for the roll-spiral pair (computed near
  // K = 0.375, where the labelled zeta jumps from 0.115 to 0.289: the old design's false answer
  // K = 0.375 for a target 0.2; at K = 0.4 the labelled pair has zeta 0.277, the branch 0.116).
  double z_max = -2.0;
  for (const auto& p : t.p) z_max = std::max(z_max, damping_of(p));
  EXPECT_LT(z_max, 0.2);  // computed 0.1258 near K = 0.8
  {
    const double k = 0.4;
    const auto cl = control::close_loop(s.sys, {"phi", "delta_a", k});
    const std::vector<aero::Mode> modes = aero::modal_analysis(cl.A, cl.state_names, s.V_m_s);  // kept: dr points into it
    const auto* dr = aero::find_mode(modes, "dutch_roll");
    ASSERT_NE(dr, nullptr);
    EXPECT_GT(std::abs(dr->zeta - damping_of(t.p[3750])), 0.1) << "label on another pair at K = 0.375";
  }

  // Target 0.2 is not reachable on the tracked branch: a clear "not reachable".
  const control::GainDesign d2 =
      control::design_gain_for_damping(s.sys, "phi", "delta_a", "dutch_roll", 0.2, 0.0, 2.0, s.V_m_s);
  EXPECT_FALSE(d2.found) << d2.report;
  EXPECT_NE(d2.report.find("not reachable"), std::string::npos) << d2.report;

  // Target 0.12 is reached twice on the branch (rising, then falling): the design returns the
  // first (smallest |K|) crossing of the brute-force track.
  const double target = 0.12;
  std::vector<double> crossings;  // linear interpolation between grid points
  for (std::size_t i = 0; i + 1 < t.k.size(); ++i) {
    const double f0 = damping_of(t.p[i]) - target, f1 = damping_of(t.p[i + 1]) - target;
    if (f0 * f1 < 0.0) crossings.push_back(t.k[i] + f0 / (f0 - f1) * (t.k[i + 1] - t.k[i]));
  }
  ASSERT_EQ(crossings.size(), 2u);  // computed K = 0.4829 and 1.447
  const control::GainDesign d =
      control::design_gain_for_damping(s.sys, "phi", "delta_a", "dutch_roll", target, 0.0, 2.0, s.V_m_s);
  ASSERT_TRUE(d.found) << d.report;
  EXPECT_NEAR(d.gain, crossings[0], 1e-6) << d.report;
  // Recomputed there: the closed-loop eigenvalue continuing the brute-force branch has zeta = target.
  const Track t2 = brute_track(s.sys, "phi", "delta_a", t.p[0], 0.0, d.gain, 20000);
  EXPECT_NEAR(damping_of(t2.p.back()), target, 1e-6);
  EXPECT_NEAR(std::abs(t2.p.back() - d.pole), 0.0, 1e-6);
  EXPECT_NEAR(d.zeta, target, 1e-6);
  // modal_analysis names this pair otherwise there (the label moved); the design says so.
  EXPECT_NE(d.label_at_gain, "dutch_roll");
  EXPECT_NE(d.report.find(d.label_at_gain), std::string::npos);
}

TEST(GainDesign, JumpIsRejectedExactZeroAccepted) {
  // phi -> delta_a with K < 0 (positive feedback): the spiral root (real) runs through s = 0 into the
  // right half plane, its zeta jumps from +1 to -1: a sign change for any target but no crossing.
  const RollLoop s = f4c_file_lateral();
  const control::GainDesign d =
      control::design_gain_for_damping(s.sys, "phi", "delta_a", "spiral", 0.5, -2.0, 0.0, s.V_m_s);
  EXPECT_FALSE(d.found) << d.report;
  EXPECT_NE(d.report.find("jump"), std::string::npos) << d.report;
  // Target 0 (neutral, modes.h convention for a zero root) is met where the root is at s = 0:
  // Delta(s) = s Delta4(s), N(s) = s N4(s) (psi is a free integrator), the spiral root is at 0 when
  // Delta4(0) + K N4(0) = 0, i.e. K = -Delta'(0) / N'(0) (s^1 coefficients).
  const aero::TransferFunction g = control::loop_transfer_function(s.sys, "phi", "delta_a");
  ASSERT_NEAR(g.denominator.coefficient_of_power(0), 0.0, 1e-12);
  ASSERT_NEAR(g.numerator.coefficient_of_power(0), 0.0, 1e-12);
  const double k0 = -g.denominator.coefficient_of_power(1) / g.numerator.coefficient_of_power(1);
  const control::GainDesign d0 =
      control::design_gain_for_damping(s.sys, "phi", "delta_a", "spiral", 0.0, -2.0, 0.0, s.V_m_s);
  ASSERT_TRUE(d0.found) << d0.report;
  EXPECT_NEAR(d0.gain, k0, 1e-6) << d0.report;  // computed -0.004173
  EXPECT_LE(std::abs(d0.pole), 1e-6);
}

TEST(GainDesign, MaxMinDampingRollLoopAgainstBruteForce) {
  // The objective uses no labels: brute force over raw eigenvalues (zero root excluded) agrees.
  const RollLoop s = f4c_file_lateral();
  const control::GainDesign d = control::design_gain_max_min_damping(s.sys, "phi", "delta_a", 0.0, 2.0, s.V_m_s);
  double best = -2.0, kbest = 0.0;
  for (int i = 0; i <= 4000; ++i) {
    const double k = 2.0 * i / 4000.0;
    const Eigen::VectorXcd p = control::poles(control::close_loop(s.sys, {"phi", "delta_a", k}));
    double z = 2.0;
    for (Eigen::Index j = 0; j < p.size(); ++j)
      if (std::abs(p(j)) > 1e-6) z = std::min(z, -p(j).real() / std::abs(p(j)));
    if (z > best) best = z, kbest = k;
  }
  EXPECT_GE(d.zeta, best - 1e-9) << d.report;
  EXPECT_NEAR(d.gain, kbest, 1e-3) << d.report;
}

TEST(RootLocus, ErrorsAreClear) {
  EXPECT_THROW(control::root_locus(kN, kDelta, 1.0, 1.0), std::invalid_argument);
  EXPECT_THROW(control::root_locus(kN, kDelta, std::vector<double>{0.0, 2.0, 1.0}), std::invalid_argument);
  EXPECT_THROW(control::root_locus_rules(Polynomial{1, 0, 0}, Polynomial{1, 1}), std::invalid_argument);
  EXPECT_THROW(control::root_locus_rules(Polynomial{}, Polynomial{1, 1}), std::invalid_argument);
  // deg N = deg Delta: at K = -1 the s^1 coefficient of (s + 1) + K s vanishes.
  EXPECT_THROW(control::root_locus(Polynomial{1, 0}, Polynomial{1, 1}, std::vector<double>{-2.0, -1.0, 0.0}),
               std::domain_error);
  const control::StateSpace sys = locus_f4c_longitudinal();
  EXPECT_THROW(control::design_gain_for_damping(sys, "theta", "delta_e", "phugoid", 1.5, -1, 0, f4c::kV0_m_s),
               std::invalid_argument);
}

}  // namespace
