// The derived log columns (aero/derived_quantities.h) against closed forms and
// published values: the US Standard Atmosphere 1976's tables (NOAA-S/T 76-1562,
// Table I: sea level a = 340.294 m/s, rho = 1.2250 kg/m^3; 10 km geometric
// a = 299.532 m/s, rho = 0.41351 kg/m^3), the international knot and foot.
#include "aero/derived_quantities.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "aero/rotation.h"

namespace {

using aero::DerivedQuantity;

constexpr double kPi = std::numbers::pi;

aero::RigidBodyState state_at(double altitude_m, const aero::EulerAngles& e, const Eigen::Vector3d& v_B) {
  aero::RigidBodyState s;
  s.p_N_m = {0, 0, -altitude_m};
  s.q_NB = aero::quaternion_from_euler(e);
  s.v_B_m_s = v_B;
  return s;
}

double value(DerivedQuantity q, const aero::RigidBodyState& s, const aero::Controls& d = {},
             const aero::AirData& air = {}) {
  return aero::derived_quantity(q, s, d, air);
}

TEST(DerivedQuantities, EveryNameParsesToItsOwnQuantityAndNothingElseParses) {
  const auto& names = aero::derived_quantity_names();
  ASSERT_EQ(names.size(), static_cast<size_t>(DerivedQuantity::GroundSpeedMS) + 1);
  for (size_t i = 0; i < names.size(); ++i) {
    const auto q = aero::parse_derived_quantity(names[i]);
    ASSERT_TRUE(q.has_value()) << names[i];
    EXPECT_EQ(static_cast<size_t>(*q), i) << names[i];
  }
  EXPECT_FALSE(aero::parse_derived_quantity("alpha_rad").has_value());  // a standard column, not derived
  EXPECT_FALSE(aero::parse_derived_quantity("Alpha_deg").has_value());  // names are case-sensitive
  EXPECT_FALSE(aero::parse_derived_quantity("").has_value());
}

TEST(DerivedQuantities, DegreesAreTheRadianColumnsTimes180OverPi) {
  const aero::EulerAngles e{kPi / 6, -kPi / 12, 3 * kPi / 4};  // phi 30, theta -15, psi 135 deg
  aero::RigidBodyState s = state_at(1000, e, {100, 0, 0});
  s.w_B_rad_s = {kPi / 180, -2 * kPi / 180, 0.5 * kPi / 180};
  const aero::Controls d{-kPi / 36, kPi / 90, -kPi / 180, 1000};
  const aero::AirData air{120, kPi / 18, -kPi / 60};
  EXPECT_NEAR(value(DerivedQuantity::AlphaDeg, s, d, air), 10.0, 1e-12);
  EXPECT_NEAR(value(DerivedQuantity::BetaDeg, s, d, air), -3.0, 1e-12);
  EXPECT_NEAR(value(DerivedQuantity::PhiDeg, s), 30.0, 1e-12);
  EXPECT_NEAR(value(DerivedQuantity::ThetaDeg, s), -15.0, 1e-12);
  EXPECT_NEAR(value(DerivedQuantity::PsiDeg, s), 135.0, 1e-12);
  EXPECT_NEAR(value(DerivedQuantity::PDegS, s), 1.0, 1e-12);
  EXPECT_NEAR(value(DerivedQuantity::QDegS, s), -2.0, 1e-12);
  EXPECT_NEAR(value(DerivedQuantity::RDegS, s), 0.5, 1e-12);
  EXPECT_NEAR(value(DerivedQuantity::DeltaEDeg, s, d), -5.0, 1e-12);
  EXPECT_NEAR(value(DerivedQuantity::DeltaADeg, s, d), 2.0, 1e-12);
  EXPECT_NEAR(value(DerivedQuantity::DeltaRDeg, s, d), -1.0, 1e-12);
}

TEST(DerivedQuantities, KnotsAndFeetAreTheInternationalUnits) {
  const aero::RigidBodyState s = state_at(3048.0, {}, {100, 0, 0});
  EXPECT_NEAR(value(DerivedQuantity::AltFt, s), 10000.0, 1e-9);                          // 1 ft = 0.3048 m
  EXPECT_NEAR(value(DerivedQuantity::VKt, s, {}, {1852.0 / 36.0, 0, 0}), 100.0, 1e-12);  // 1 kt = 1852 m / h
}

TEST(DerivedQuantities, MachAndDynamicPressureFollowThePublishedAtmosphere) {
  const aero::RigidBodyState sea = state_at(0.0, {}, {340.294, 0, 0});
  EXPECT_NEAR(value(DerivedQuantity::Mach, sea, {}, {340.294, 0, 0}), 1.0, 2e-6);
  EXPECT_NEAR(value(DerivedQuantity::RhoKgM3, sea), 1.2250, 1e-4);
  EXPECT_NEAR(value(DerivedQuantity::QbarPa, sea, {}, {100, 0, 0}), 0.5 * 1.2250 * 100 * 100, 0.5);
  const aero::RigidBodyState high = state_at(10000.0, {}, {200, 0, 0});
  EXPECT_NEAR(value(DerivedQuantity::Mach, high, {}, {200, 0, 0}), 200 / 299.532, 2e-5);
  EXPECT_NEAR(value(DerivedQuantity::RhoKgM3, high), 0.41351, 1e-5);
}

TEST(DerivedQuantities, OutsideTheAtmosphereTheAtmosphericQuantitiesAreNaN) {
  const aero::RigidBodyState s = state_at(90000.0, {}, {100, 0, 0});
  EXPECT_TRUE(std::isnan(value(DerivedQuantity::Mach, s, {}, {100, 0, 0})));
  EXPECT_TRUE(std::isnan(value(DerivedQuantity::QbarPa, s, {}, {100, 0, 0})));
  EXPECT_TRUE(std::isnan(value(DerivedQuantity::RhoKgM3, s)));
  EXPECT_NEAR(value(DerivedQuantity::AltFt, s), 90000.0 / 0.3048, 1e-6);  // the others still are numbers
}

// gamma = theta - alpha in the vertical plane (wings level, no sideslip), and
// it is the flight path over the ground: a bank or a heading does not change it.
TEST(DerivedQuantities, FlightPathAngleIsThePitchOfTheGroundVelocity) {
  const double theta = 12 * kPi / 180, alpha = 4 * kPi / 180;
  const Eigen::Vector3d v_B(150 * std::cos(alpha), 0, 150 * std::sin(alpha));
  EXPECT_NEAR(value(DerivedQuantity::GammaDeg, state_at(500, {0, theta, 0}, v_B)), 8.0, 1e-10);
  // A velocity built in N from gamma = 8 deg and a track chi = 30 deg,
  // v_N = V (cos g cos chi, cos g sin chi, -sin g), seen from a banked, yawed
  // attitude: gamma and the ground speed V cos g whatever the attitude.
  const double g = 8 * kPi / 180, chi = kPi / 6, V = 150;
  const Eigen::Vector3d v_N(V * std::cos(g) * std::cos(chi), V * std::cos(g) * std::sin(chi), -V * std::sin(g));
  for (const aero::EulerAngles& e : {aero::EulerAngles{kPi / 3, theta, -kPi / 2}, aero::EulerAngles{-0.4, -0.2, 2.5}}) {
    const Eigen::Quaterniond q = aero::quaternion_from_euler(e);
    const aero::RigidBodyState s = state_at(500, e, q.conjugate() * v_N);
    EXPECT_NEAR(value(DerivedQuantity::GammaDeg, s), 8.0, 1e-10);
    EXPECT_NEAR(value(DerivedQuantity::GroundSpeedMS, s), V * std::cos(g), 1e-10);
  }
  EXPECT_EQ(value(DerivedQuantity::GammaDeg, state_at(500, {}, {0, 0, 0})), 0.0);  // at rest: 0, not NaN
}

}  // namespace
