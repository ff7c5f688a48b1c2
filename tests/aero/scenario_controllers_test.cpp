// Tests of the `controllers:` list of scenario aircraft (aero/controller_spec.h,
// read by aero/scenario_controller_loader.cpp): each type loads into the loop or
// design it names with units converted, and bad entries name file, line, field
// and reason.
#include <gtest/gtest.h>

#include <cmath>

#include "aero/linearize.h"
#include "aero/rotation.h"
#include "scenario_test_support.h"

namespace aero {
namespace {

using namespace scenario_test;

const std::string kControllersHead = "aircraft:\n  - name: f4c\n    file: @AC\n    controllers:\n";  // lines 1-4
const std::string kControllersTail = "simulation: {duration_s: 10, dt_s: 0.01}\n";

TEST(ScenarioControllers, PresetsAndLoopsLoadWithUnits) {
  const Scenario s = load_text(kControllersHead +
                               "      - {type: pitch_attitude, gain: -0.1, offset_deg: 2}\n"
                               "      - {type: yaw_damper, gain: 1.5}\n"
                               "      - {type: roll_damper, gain: 0.2, sample_rate_hz: 50}\n"
                               "      - type: sas\n"
                               "        loops:\n"
                               "          - {measured: psi, input: delta_a, gain: 0.5, offset_deg: -20}\n"
                               "          - {measured: airspeed, input: thrust, gain: -2000, offset: 3}\n" +
                               kControllersTail);
  const auto& c = s.aircraft.at(0).controllers;
  ASSERT_EQ(c.size(), 4u);
  EXPECT_EQ(c[0].type, "pitch_attitude");
  ASSERT_EQ(c[0].loops.size(), 1u);
  EXPECT_EQ(c[0].loops[0].measured, "theta");
  EXPECT_EQ(c[0].loops[0].input, InputChannel::DeltaE);
  EXPECT_DOUBLE_EQ(c[0].loops[0].gain, -0.1);
  EXPECT_DOUBLE_EQ(c[0].loops[0].offset, 2.0 * kDeg);
  EXPECT_EQ(c[1].loops[0].measured, "r");
  EXPECT_EQ(c[1].loops[0].input, InputChannel::DeltaR);
  EXPECT_DOUBLE_EQ(c[1].loops[0].washout_s, 1.0);  // the documented default washout
  EXPECT_DOUBLE_EQ(c[2].sample_rate_hz, 50.0);
  EXPECT_DOUBLE_EQ(c[3].loops[0].offset, -20.0 * kDeg);
  EXPECT_EQ(c[3].loops[1].input, InputChannel::Thrust);
  EXPECT_DOUBLE_EQ(c[3].loops[1].offset, 3.0);
  EXPECT_NE(c[0].where.find("test.yaml:5"), std::string::npos) << c[0].where;
}

TEST(ScenarioControllers, LqrBySubsystemOrStates) {
  const Scenario s = load_text(kControllersHead +
                               "      - type: lqr\n"
                               "        subsystem: lateral\n"
                               "        Q_diag: {phi: 1, psi: 4}\n"
                               "        R_diag: {delta_a: 10, delta_r: 10}\n"
                               "        setpoint: {psi_deg: 10}\n"
                               "      - type: lqr\n"
                               "        states: [u, w, q, theta]\n"
                               "        inputs: [delta_e, thrust]\n"
                               "        Q_diag: {theta: 10}\n"
                               "        R_diag: {delta_e: 1, thrust: 1e-8}\n"
                               "        discrete: false\n" +
                               kControllersTail);
  const auto& c = s.aircraft.at(0).controllers;
  ASSERT_EQ(c.size(), 2u);
  EXPECT_EQ(c[0].kind, ControllerKind::Lqr);
  EXPECT_EQ(c[0].states, (std::vector<std::string>{"v", "p", "r", "phi", "psi"}));
  EXPECT_EQ(c[0].inputs, (std::vector<std::string>{"delta_a", "delta_r"}));
  ASSERT_EQ(c[0].setpoint.size(), 1u);
  EXPECT_DOUBLE_EQ(c[0].setpoint[0].second, 10.0 * kDeg);
  EXPECT_TRUE(c[0].discrete);
  EXPECT_FALSE(c[1].discrete);
  EXPECT_EQ(c[1].R_diag.size(), 2u);
}

TEST(ScenarioControllers, LqTrackerReferenceSchedule) {
  const Scenario s = load_text(kControllersHead +
                               "      - type: lq_tracker\n"
                               "        subsystem: attitude\n"
                               "        Q_diag: {phi: 1}\n"
                               "        R_diag: {delta_e: 1, delta_a: 1, delta_r: 1, thrust: 1e-8}\n"
                               "        horizon_s: 30\n"
                               "        reference:\n"
                               "          - {t_s: 2, phi_deg: 10}\n"
                               "          - {t_s: 20, phi_deg: 10, theta_rad: 0.01}\n" +
                               kControllersTail);
  const ControllerSpec& c = s.aircraft.at(0).controllers.at(0);
  EXPECT_EQ(c.kind, ControllerKind::LqTracker);
  EXPECT_EQ(c.states.size(), 8u);
  EXPECT_EQ(c.inputs.size(), 4u);
  EXPECT_DOUBLE_EQ(c.horizon_s, 30.0);
  ASSERT_EQ(c.reference.size(), 2u);
  EXPECT_DOUBLE_EQ(c.reference[0].offsets.at(0).second, 10.0 * kDeg);
  EXPECT_EQ(c.reference[1].offsets.size(), 2u);
}

// An upset on a trim: degrees converted; the perturbed state keeps v_B (alpha, beta) and
// has exactly the offset Euler angles and rates (the inverse map of aero/linearize.h).
TEST(ScenarioControllers, PerturbationOfATrimLoadsAndApplies) {
  const Scenario s = load_text("aircraft:\n  - name: f4c\n    file: @AC\n    initial:\n"
                               "      trim: {mode: level}\n"
                               "      perturbation: {phi_deg: 30, theta_deg: -10, p_deg_s: 5}\n" + kControllersTail);
  const auto& p = s.aircraft.at(0).initial.perturbation;
  EXPECT_DOUBLE_EQ(p.phi_rad, 30.0 * kDeg);
  EXPECT_DOUBLE_EQ(p.theta_rad, -10.0 * kDeg);
  EXPECT_DOUBLE_EQ(p.w_B_rad_s.x(), 5.0 * kDeg);
  RigidBodyState trimmed;
  trimmed.q_NB = quaternion_from_euler({0.0, 0.164, 0.0});
  trimmed.v_B_m_s = {175.6, 0.0, 29.06};
  const RigidBodyState x = perturbed(trimmed, p);
  EXPECT_EQ(x.v_B_m_s, trimmed.v_B_m_s);
  const Eigen::Matrix<double, 12, 1> e = euler_state_of(x);
  EXPECT_NEAR(e(7), 30.0 * kDeg, 1e-12);
  EXPECT_NEAR(e(6), 0.164 - 10.0 * kDeg, 1e-12);
  EXPECT_NEAR(e(3), 5.0 * kDeg, 1e-15);
}

TEST(ScenarioControllers, BadControllersNameFileLineFieldAndReason) {
  const std::string f = "aircraft[0].controllers[0]";
  std::vector<BadCase> c;
  c.push_back({"unknown type", kControllersHead + "      - {type: pitch_atitude, gain: 1}  #<-\n" + kControllersTail, f + ".type",
               "pitch_atitude", "pitch_attitude"});
  c.push_back({"missing gain", kControllersHead + "      - {type: roll_damper}  #<-\n" + kControllersTail, f + ".gain", "missing"});
  c.push_back({"negative washout", kControllersHead + "      - {type: yaw_damper, gain: 1, washout_s: -1}  #<-\n" + kControllersTail,
               f + ".washout_s", "must be >= 0"});
  c.push_back({"rate loop with offset", kControllersHead + "      - {type: pitch_damper, gain: 1, offset_deg: 2}  #<-\n" + kControllersTail,
               f, "takes no offset"});
  c.push_back({"zero sample rate", kControllersHead + "      - {type: roll_damper, gain: 1, sample_rate_hz: 0}  #<-\n" + kControllersTail,
               f + ".sample_rate_hz", "must be > 0"});
  c.push_back({"unknown signal", kControllersHead + "      - type: sas\n        loops:\n          - {measured: thetta, input: delta_e, gain: 1}  #<-\n" + kControllersTail,
               f + ".loops[0].measured", "thetta", "theta"});
  c.push_back({"empty loops", kControllersHead + "      - type: sas\n        loops: []  #<-\n" + kControllersTail, f + ".loops", "empty"});
  c.push_back({"key of another type", kControllersHead + "      - {type: lqr, gain: 1, subsystem: lateral}  #<-\n" + kControllersTail,
               f + ".gain", "unknown field"});
  c.push_back({"lqr both forms",
               kControllersHead + "      - type: lqr  #<-\n        subsystem: lateral\n        states: [v]\n"
                       "        Q_diag: {v: 1}\n        R_diag: {delta_a: 1}\n" + kControllersTail,
               f, "both 'subsystem' and 'states'"});
  c.push_back({"lqr missing R",
               kControllersHead + "      - type: lqr\n        subsystem: lateral\n        Q_diag: {phi: 1}\n"
                       "        R_diag: {delta_a: 1}  #<-\n" + kControllersTail,
               f + ".R_diag", "no weight for input 'delta_r'"});
  c.push_back({"lqr R zero",
               kControllersHead + "      - type: lqr\n        subsystem: lateral\n        Q_diag: {phi: 1}\n"
                       "        R_diag: {delta_a: 1, delta_r: 0}  #<-\n" + kControllersTail,
               f + ".R_diag.delta_r", "must be > 0"});
  c.push_back({"lqr Q negative",
               kControllersHead + "      - type: lqr\n        subsystem: lateral\n        Q_diag: {phi: -1}  #<-\n"
                       "        R_diag: {delta_a: 1, delta_r: 1}\n" + kControllersTail,
               f + ".Q_diag.phi", "must be >= 0"});
  c.push_back({"lqr Q on a state not fed back",
               kControllersHead + "      - type: lqr\n        subsystem: lateral\n        Q_diag: {theta: 1}  #<-\n"
                       "        R_diag: {delta_a: 1, delta_r: 1}\n" + kControllersTail,
               f + ".Q_diag.theta", "unknown field"});
  c.push_back({"lqr state twice",
               kControllersHead + "      - type: lqr\n        states: [u, u]  #<-\n        inputs: [delta_e]\n"
                       "        Q_diag: {u: 1}\n        R_diag: {delta_e: 1}\n" + kControllersTail,
               f + ".states[1]", "listed twice"});
  c.push_back({"controllers not a list", kControllersHead + "      type: lqr  #<-\n" + kControllersTail, "aircraft[0].controllers",
               "must be a list"});
  const std::string lqt = kControllersHead + "      - type: lq_tracker\n        subsystem: lateral\n        Q_diag: {phi: 1}\n"
                                  "        R_diag: {delta_a: 1, delta_r: 1}\n";  // lines 5-8
  c.push_back({"tracker without reference",
               kControllersHead + "      - type: lq_tracker  #<-\n        subsystem: lateral\n        Q_diag: {phi: 1}\n"
                       "        R_diag: {delta_a: 1, delta_r: 1}\n" + kControllersTail,
               f + ".reference", "missing"});
  c.push_back({"tracker times not increasing",
               lqt + "        reference:\n          - {t_s: 5, phi_deg: 10}\n          - {t_s: 5}  #<-\n" + kControllersTail,
               f + ".reference[1].t_s", "strictly increase"});
  c.push_back({"tracker reference on a state not fed back",
               lqt + "        reference:\n          - {t_s: 5, theta_deg: 10}  #<-\n" + kControllersTail,
               f + ".reference[0].theta_deg", "unknown field"});
  c.push_back({"tracker zero horizon", lqt + "        horizon_s: 0  #<-\n        reference: [{t_s: 1}]\n" + kControllersTail,
               f + ".horizon_s", "must be > 0"});
  const std::string init = "aircraft:\n  - name: f4c\n    file: @AC\n    initial:\n";  // lines 1-4
  c.push_back({"perturbation of a state",
               init + "      state: {altitude_m: 1000, speed_m_s: 100}\n      perturbation: {phi_deg: 3}  #<-\n" + kControllersTail,
               "aircraft[0].initial.perturbation", "applies to a trim"});
  c.push_back({"pitch perturbation at the singularity",
               init + "      trim: {mode: level}\n      perturbation: {theta_deg: 95}  #<-\n" + kControllersTail,
               "aircraft[0].initial.perturbation.theta_deg", "must lie between"});
  expect_load_errors(c);
}

}  // namespace
}  // namespace aero
