// What the localization controller believes and sees (aero/localization_spec.h
// model_error and measurement_noise; control/localization/
// localization_flight_controller.h), on the trimmed F-4C (f4c_fixture.h).
// Independent truths:
//  - K0 of (16) = (S L B1)^-1 J T_omega^-1 (seed 001): believing the inertia
//    times i and the control derivatives times c gives K0 times i / c exactly,
//    and a mass error leaves the filtered law unchanged (no mass in (16), (17));
//  - the angle noise is N(0, sigma^2) per sample: its sample standard deviation
//    is sigma within the chi-square spread 1/sqrt(2N);
//  - the filter (37) H(s) = 1/(mu^2 s^2 + 2 d mu s + 1) fed with white noise of
//    two-sided PSD sigma^2 h (samples of variance sigma^2 every h): the variance of
//    x^' is sigma^2 h int |jw H|^2 dw / 2pi = sigma^2 h / (4 d mu^3) (the standard
//    second-order integral w_n^3 / (4 zeta) with w_n = 1/mu, zeta = d); x^'' has the
//    direct feedthrough 1/mu^2 of s^2 H (x^'' = (x - x^ - 2 d mu x^')/mu^2), so its
//    standard deviation is sigma/mu^2 to O(h/mu) (x^ and x^' add h/(4 d mu) + d h/mu,
//    about +2.5 % in variance here; the linear hold's G1 correlates x^ with the newest
//    sample and takes off about as much).
#include <gtest/gtest.h>

#include <cmath>

#include "control/localization/localization_flight_controller.h"
#include "tests/test_constants.h"
#include "f4c_fixture.h"

namespace {

using namespace control::localization;

control::ControllerContext context() {
  control::ControllerContext cc = test_f4c::context(0.01);
  cc.limits = test_f4c::f4c().ac.limits;
  return cc;
}

aero::ControllerSpec spec() {
  aero::ControllerSpec s;
  s.kind = aero::ControllerKind::Localization;
  s.type = "localization";
  s.where = "test";
  return s;
}

TEST(LocalizationBelief, ModelErrorScalesK0ByInertiaOverControlDerivatives) {
  const control::ControllerContext cc = context();
  const auto nominal = make_localization_controller(spec(), cc, 0.01);
  const LocalizationLaw law0(nominal->config().law);
  struct Case { double m, i, c; };
  for (const Case e : {Case{1.2, 1.0, 1.0}, Case{1.0, 1.2, 1.0}, Case{1.0, 1.0, 0.8}, Case{1.2, 0.8, 1.2}}) {
    aero::ControllerSpec s = spec();
    s.localization.model_error = {e.m, e.i, e.c};
    const auto c = make_localization_controller(s, cc, 0.01);
    const LocalizationLaw law(c->config().law);
    for (double phi : {0.0, 30 * kDeg, -60 * kDeg}) {
      const Eigen::Matrix3d K0 = law.K0(0.1, phi, 0.16, 0.01), K00 = law0.K0(0.1, phi, 0.16, 0.01);
      EXPECT_LT((K0 - (e.i / e.c) * K00).norm(), 1e-12 * K00.norm()) << e.m << " " << e.i << " " << e.c;
    }
    // the design used the true model: gains unchanged
    EXPECT_EQ(c->config().law.k, nominal->config().law.k);
    EXPECT_EQ(c->config().law.kbar, nominal->config().law.kbar);
    EXPECT_EQ(c->config().d, nominal->config().d);
    // the exact model's mass properties are the believed ones
    EXPECT_DOUBLE_EQ(c->config().params.mass.mass_kg, e.m * cc.params.mass.mass_kg);
    EXPECT_DOUBLE_EQ(c->config().params.mass.Iyy_kg_m2, e.i * cc.params.mass.Iyy_kg_m2);
    EXPECT_DOUBLE_EQ(c->config().control_derivative_factor, e.c);
  }
  aero::ControllerSpec bad = spec();
  bad.localization.model_error.inertia = 0.0;
  EXPECT_THROW(make_localization_controller(bad, cc, 0.01), std::invalid_argument);
}

struct Stats {
  Eigen::Vector3d angle_sd = Eigen::Vector3d::Zero(), rate_sd = Eigen::Vector3d::Zero(),
                  acc_sd = Eigen::Vector3d::Zero();
};

Stats noise_stats(const LocalizationFlightController& c, const Eigen::Vector3d& truth, std::size_t skip) {
  Stats s;
  const auto& tr = c.trace();
  const double n = static_cast<double>(tr.size() - skip);
  for (std::size_t k = skip; k < tr.size(); ++k) {
    s.angle_sd += (tr[k].angles_rad - truth).array().square().matrix();
    s.rate_sd += tr[k].rates_rad_s.array().square().matrix();
    s.acc_sd += tr[k].accelerations_rad_s2.array().square().matrix();
  }
  s.angle_sd = (s.angle_sd / n).cwiseSqrt();
  s.rate_sd = (s.rate_sd / n).cwiseSqrt();
  s.acc_sd = (s.acc_sd / n).cwiseSqrt();
  return s;
}

TEST(LocalizationBelief, AngleNoiseIsSeededWhiteAndTheFiltersAmplifyItAsTheirTransferFunction) {
  const auto& f = test_f4c::f4c();
  const control::ControllerContext cc = context();
  const control::SignalFrame z = control::read_signals(f.trim.point.state, Eigen::Vector3d::Zero());
  const Eigen::Vector3d truth(z.x(6), z.x(7), z.x(8));
  const Eigen::Vector3d sigma(0.05 * kDeg, 0.1 * kDeg, 0.2 * kDeg);
  aero::ControllerSpec s = spec();
  s.localization.measurement_noise = {sigma, 7};
  const double h = 0.01;
  const int N = 40000;  // 400 s: chi-square spread of a standard deviation 1/sqrt(2N) = 0.35 %
  auto run = [&](std::uint64_t seed) {
    s.localization.measurement_noise.seed = seed;
    auto c = make_localization_controller(s, cc, h);
    for (int k = 0; k < N; ++k) c->update(h * k, z, f.trim.point.controls);
    return c;
  };
  const auto a = run(7), b = run(7), other = run(8);
  ASSERT_EQ(a->trace().size(), static_cast<std::size_t>(N));
  for (std::size_t k = 0; k < a->trace().size(); k += 997) {
    EXPECT_EQ(a->trace()[k].angles_rad, b->trace()[k].angles_rad);  // deterministic for a seed
  }
  EXPECT_NE(a->trace()[5].angles_rad, other->trace()[5].angles_rad);
  const Stats st = noise_stats(*a, truth, 1000);  // skip the filters' first 10 s (5 mu / d << 10 s)
  const Eigen::Vector3d mu = a->config().mu_s, d = a->config().d;
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(st.angle_sd(i), sigma(i), 0.02 * sigma(i)) << i;
    const double rate = sigma(i) * std::sqrt(h / (4 * d(i) * std::pow(mu(i), 3)));
    const double acc = sigma(i) / (mu(i) * mu(i));  // measured 1.2, 1.1, 0.5 % below
    std::printf("angle %d: sd %.4g (sigma %.4g), x^' sd %.4g (TF %.4g), x^'' sd %.4g (TF %.4g)\n", i, st.angle_sd(i),
                sigma(i), st.rate_sd(i), rate, st.acc_sd(i), acc);
    EXPECT_NEAR(st.rate_sd(i), rate, 0.05 * rate) << i;  // measured -2.0, +0.6, -2.8 %
    EXPECT_NEAR(st.acc_sd(i), acc, 0.03 * acc) << i;
  }
}

}  // namespace
