// Tests of control/localization/setpoint_schedule.h: the setpoints of the
// localization controller, with the heading following a coordinated turn.
// Independent truths:
//  - Hold: the schedule's piecewise-constant offsets from the trim;
//  - phi_ref: the closed-form step responses of (15) (desired_dynamics.h);
//  - the steady turn rate psi' = g tan(phi) / V of a coordinated level turn
//    (thesis seed 000, section 3.2.3, derived in the header);
//  - for a small bank A (tan phi = phi + O(phi^3)) the integral of the (15) step
//    response, int_0^t x ds = A (t - 2 a tau) + O(e^{-a t / tau}): the area between a
//    second-order step response and its final value is 2 zeta / omega_n = 2 a tau.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "control/localization/setpoint_schedule.h"
#include "tests/test_constants.h"

namespace {

using namespace control::localization;
constexpr double kG = 9.80665, kV = 178.0;

SetpointScheduleConfig turn(double bank_rad, double t_s = 2.0) {
  SetpointScheduleConfig c;
  c.trim_angles_rad = {0.164, 0.0, 0.3};
  c.entries = {{t_s, {0.0, bank_rad, 0.0}}};
  c.heading = aero::LocalizationHeadingSetpoint::CoordinatedTurn;
  c.bank_dynamics = {5.0, 0.7};
  c.V_ref_m_s = kV;
  c.g_m_s2 = kG;
  return c;
}

TEST(LocalizationSetpointSchedule, HoldIsTheSteppedScheduleFromTheTrim) {
  SetpointScheduleConfig c = turn(30 * kDeg);
  c.heading = aero::LocalizationHeadingSetpoint::Hold;
  c.entries.push_back({20.0, {5 * kDeg, 0.0, 20 * kDeg}});
  SetpointSchedule s(c);
  EXPECT_EQ(s.advance(1.0), c.trim_angles_rad);
  EXPECT_EQ(s.advance(2.0), c.trim_angles_rad + Eigen::Vector3d(0, 30 * kDeg, 0));
  EXPECT_EQ(s.advance(25.0), c.trim_angles_rad + Eigen::Vector3d(5 * kDeg, 0, 20 * kDeg));
  EXPECT_EQ(s.turn_heading_rad(), 0.0);
  EXPECT_EQ(s.turn_rate_rad_s(10.0), 0.0);
}

TEST(LocalizationSetpointSchedule, BankReferenceIsTheClosedFormResponseOfFifteen) {
  SetpointScheduleConfig c = turn(30 * kDeg);
  c.entries.push_back({20.0, {0.0, 10 * kDeg, 0.0}});
  const SetpointSchedule s(c);
  EXPECT_EQ(s.bank_reference_rad(1.9), 0.0);
  for (double t : {3.0, 10.0, 19.9, 25.0}) {
    double expect = desired_step_response(c.bank_dynamics, 30 * kDeg, t - 2.0)(0);
    if (t >= 20.0) expect += desired_step_response(c.bank_dynamics, -20 * kDeg, t - 20.0)(0);
    EXPECT_NEAR(s.bank_reference_rad(t), expect, 1e-15);
  }
}

TEST(LocalizationSetpointSchedule, SmallBankTurnIntegratesTheDesiredBankArea) {
  const double A = 0.5 * kDeg, tau = 5.0, a = 0.7;
  SetpointSchedule s(turn(A));
  for (int k = 1; k <= 6200; ++k) s.advance(0.01 * k);  // to t = 62 s, as the controller calls it
  // int_0^62 g tan(phi_ref) / V = g/V A (60 - 2 a tau) (1 + O(A^2)), transient e^{-0.14 * 60} = 2e-4 of the area
  const double expect = kG / kV * A * (60.0 - 2 * a * tau);
  EXPECT_NEAR(s.turn_heading_rad(), expect, 5e-4 * expect);
  EXPECT_NEAR(s.advance(62.0)(2), 0.3 + s.turn_heading_rad(), 1e-15);
}

TEST(LocalizationSetpointSchedule, SteadyTurnRateIsGTanPhiOverVAndIndependentOfTheCallPattern) {
  SetpointSchedule fine(turn(30 * kDeg)), coarse(turn(30 * kDeg));
  for (int k = 1; k <= 8000; ++k) fine.advance(0.01 * k);
  const double psi80 = fine.turn_heading_rad();
  for (int k = 8001; k <= 9000; ++k) fine.advance(0.01 * k);
  const double rate = (fine.turn_heading_rad() - psi80) / 10.0;
  // 78 s after the step the bank reference is within 2e-5 of 30 deg
  EXPECT_NEAR(rate, kG * std::tan(30 * kDeg) / kV, 1e-4 * rate);
  coarse.advance(37.3);
  coarse.advance(90.0);
  EXPECT_NEAR(coarse.turn_heading_rad(), fine.turn_heading_rad(), 1e-10);
}

TEST(LocalizationSetpointSchedule, BadConfigurationsThrow) {
  SetpointScheduleConfig c = turn(30 * kDeg);
  c.V_ref_m_s = 0.0;
  EXPECT_THROW(SetpointSchedule{c}, std::invalid_argument);
  c = turn(80 * kDeg);  // 1.2 * 80 deg >= 90 deg: tan(phi_ref) may be singular
  EXPECT_THROW(SetpointSchedule{c}, std::invalid_argument);
  c.heading = aero::LocalizationHeadingSetpoint::Hold;  // no tan: allowed
  EXPECT_NO_THROW(SetpointSchedule{c});
  c = turn(30 * kDeg);
  c.entries.push_back({1.0, {0, 0, 0}});  // not increasing
  EXPECT_THROW(SetpointSchedule{c}, std::invalid_argument);
  SetpointSchedule s(turn(30 * kDeg));
  s.advance(5.0);
  EXPECT_THROW(s.advance(4.0), std::invalid_argument);
  EXPECT_THROW(s.advance(NAN), std::invalid_argument);
}

}  // namespace
