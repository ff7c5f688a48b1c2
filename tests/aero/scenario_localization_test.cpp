// Tests of the `type: localization` controller entry (aero/localization_spec.h,
// read by aero/scenario_localization_loader.cpp) and the speed_hold preset:
// fields load with units converted (deg -> rad by pi/180, scalars broadcast
// to the three angles), the defaults are the paper's section 3.11 values
// (seed 001: tau = 5 s, a = 0.7, d0 = 0.2, |Delta^s|max = 0.0174 rad), and bad
// entries name the file, the line, the field and the reason.
#include <gtest/gtest.h>

#include <cmath>

#include "scenario_test_support.h"

namespace aero {
namespace {

using namespace scenario_test;

const std::string kLocalizationHead = "aircraft:\n  - name: f4c\n    file: @AC\n    controllers:\n";  // lines 1-4
const std::string kLocalizationTail = "simulation: {duration_s: 10, dt_s: 0.01}\n";

TEST(ScenarioLocalization, RequirementsScheduleAndOptionsLoadWithUnits) {
  const Scenario s = load_text(kLocalizationHead +
                               "      - {type: speed_hold, gain: 2000, offset: 3}\n"
                               "      - type: localization\n"
                               "        sample_rate_hz: 50\n"
                               "        requirements: {tau_s: [4, 5, 6], a: 0.8, d0: 0.3, steady_error_max_deg: 2,"
                               " step_deg: [5, 10, 15], k: 50}\n"
                               "        derivatives: exact\n"
                               "        scheduling: dynamic_pressure\n"
                               "        filtered_signals: consistent\n"
                               "        moment_axes: wind\n"
                               "        feedforward: none\n"
                               "        setpoints:\n"
                               "          - {t_s: 2, phi_deg: 30}\n"
                               "          - {t_s: 20, theta_rad: 0.1, psi_deg: -10}\n" +
                               kLocalizationTail);
  const auto& c = s.aircraft.at(0).controllers;
  ASSERT_EQ(c.size(), 2u);
  EXPECT_EQ(c[0].kind, ControllerKind::Sas);
  ASSERT_EQ(c[0].loops.size(), 1u);
  EXPECT_EQ(c[0].loops[0].measured, "airspeed");
  EXPECT_EQ(c[0].loops[0].input, InputChannel::Thrust);
  EXPECT_DOUBLE_EQ(c[0].loops[0].gain, 2000.0);
  EXPECT_DOUBLE_EQ(c[0].loops[0].offset, 3.0);
  const LocalizationSpec& l = c[1].localization;
  EXPECT_EQ(c[1].kind, ControllerKind::Localization);
  EXPECT_TRUE(l.from_requirements);
  EXPECT_EQ(l.tau_s, Eigen::Vector3d(4, 5, 6));
  EXPECT_EQ(l.a, Eigen::Vector3d::Constant(0.8));
  EXPECT_DOUBLE_EQ(l.d0, 0.3);
  EXPECT_NEAR(l.steady_error_max_rad(1), 2.0 * M_PI / 180.0, 1e-15);
  EXPECT_NEAR(l.step_rad(2), 15.0 * M_PI / 180.0, 1e-15);
  EXPECT_DOUBLE_EQ(l.k_fixed, 50.0);
  EXPECT_EQ(l.derivatives, LocalizationDerivatives::Exact);
  EXPECT_EQ(l.scheduling, LocalizationScheduling::DynamicPressure);
  EXPECT_EQ(l.filtered_signals, LocalizationSignals::Consistent);
  EXPECT_EQ(l.moment_axes, LocalizationMomentAxes::Wind);
  EXPECT_FALSE(l.trim_feedforward);
  ASSERT_EQ(l.setpoints.size(), 2u);
  EXPECT_DOUBLE_EQ(l.setpoints[0].t_s, 2.0);
  EXPECT_NEAR(l.setpoints[0].offset_rad(1), 30.0 * M_PI / 180.0, 1e-15);
  EXPECT_DOUBLE_EQ(l.setpoints[0].offset_rad(0), 0.0);  // not named: offset 0
  EXPECT_DOUBLE_EQ(l.setpoints[1].offset_rad(0), 0.1);
  EXPECT_NEAR(l.setpoints[1].offset_rad(2), -10.0 * M_PI / 180.0, 1e-15);
  EXPECT_NE(c[1].where.find("test.yaml:6"), std::string::npos) << c[1].where;
}

TEST(ScenarioLocalization, DefaultsAreThePapersAndParametersLoad) {
  const Scenario s = load_text(kLocalizationHead +
                               "      - {type: localization}\n"
                               "      - type: localization\n"
                               "        parameters: {tau_s: 5, a: 0.7, mu_s: 0.5, d: [1.4, 3.3, 3.0],"
                               " kbar: [0.8, 4.4, 3.6], k: 100}\n" +
                               kLocalizationTail);
  const auto& c = s.aircraft.at(0).controllers;
  ASSERT_EQ(c.size(), 2u);
  const LocalizationSpec& d = c[0].localization;  // seed 001, section 3.11
  EXPECT_TRUE(d.from_requirements);
  EXPECT_EQ(d.tau_s, Eigen::Vector3d::Constant(5.0));
  EXPECT_EQ(d.a, Eigen::Vector3d::Constant(0.7));
  EXPECT_DOUBLE_EQ(d.d0, 0.2);
  EXPECT_EQ(d.steady_error_max_rad, Eigen::Vector3d::Constant(0.0174));
  EXPECT_EQ(d.derivatives, LocalizationDerivatives::Filters);
  EXPECT_EQ(d.scheduling, LocalizationScheduling::Paper);
  EXPECT_EQ(d.filtered_signals, LocalizationSignals::Paper);
  EXPECT_EQ(d.moment_axes, LocalizationMomentAxes::Body);
  EXPECT_TRUE(d.trim_feedforward);
  EXPECT_TRUE(d.setpoints.empty());
  const LocalizationSpec& p = c[1].localization;
  EXPECT_FALSE(p.from_requirements);
  EXPECT_EQ(p.mu_s, Eigen::Vector3d::Constant(0.5));
  EXPECT_EQ(p.d, Eigen::Vector3d(1.4, 3.3, 3.0));
  EXPECT_EQ(p.kbar, Eigen::Vector3d(0.8, 4.4, 3.6));
  EXPECT_DOUBLE_EQ(p.k, 100.0);
}

TEST(ScenarioLocalization, RobustnessFieldsLoadWithUnitsAndDefaults) {
  const Scenario s = load_text(kLocalizationHead +
                               "      - type: localization\n"
                               "        heading_setpoint: coordinated_turn\n"
                               "        model_error: {mass: 1.2, inertia: 0.8, control_derivatives: 1.2}\n"
                               "        measurement_noise: {sigma_deg: [0.1, 0, 0.2], seed: 7}\n"
                               "      - type: localization\n"
                               "        model_error: {inertia: 1.2}\n"
                               "        measurement_noise: {sigma_rad: 0.001}\n"
                               "      - {type: localization}\n" +
                               kLocalizationTail);
  const auto& c = s.aircraft.at(0).controllers;
  ASSERT_EQ(c.size(), 3u);
  const LocalizationSpec& a = c[0].localization;
  EXPECT_EQ(a.heading_setpoint, LocalizationHeadingSetpoint::CoordinatedTurn);
  EXPECT_DOUBLE_EQ(a.model_error.mass, 1.2);
  EXPECT_DOUBLE_EQ(a.model_error.inertia, 0.8);
  EXPECT_DOUBLE_EQ(a.model_error.control_derivatives, 1.2);
  EXPECT_NEAR(a.measurement_noise.sigma_rad(0), 0.1 * M_PI / 180.0, 1e-18);
  EXPECT_EQ(a.measurement_noise.sigma_rad(1), 0.0);  // 0 allowed: that angle is noise-free
  EXPECT_NEAR(a.measurement_noise.sigma_rad(2), 0.2 * M_PI / 180.0, 1e-18);
  EXPECT_EQ(a.measurement_noise.seed, 7u);
  const LocalizationSpec& b = c[1].localization;  // unnamed factors: 1 (no error); seed 0
  EXPECT_EQ(b.heading_setpoint, LocalizationHeadingSetpoint::Hold);
  EXPECT_DOUBLE_EQ(b.model_error.mass, 1.0);
  EXPECT_DOUBLE_EQ(b.model_error.inertia, 1.2);
  EXPECT_DOUBLE_EQ(b.model_error.control_derivatives, 1.0);
  EXPECT_EQ(b.measurement_noise.sigma_rad, Eigen::Vector3d::Constant(0.001));
  EXPECT_EQ(b.measurement_noise.seed, 0u);
  const LocalizationSpec& d = c[2].localization;  // defaults: no error, no noise, heading held
  EXPECT_FALSE(d.model_error.any());
  EXPECT_FALSE(d.measurement_noise.any());
  EXPECT_EQ(d.heading_setpoint, LocalizationHeadingSetpoint::Hold);
}

TEST(ScenarioLocalization, BadEntriesNameFileLineFieldAndReason) {
  const std::string f = "aircraft[0].controllers[0]";
  const std::string loc = kLocalizationHead + "      - type: localization\n";  // the entry is line 5
  std::vector<BadCase> c;
  c.push_back({"unknown option value", loc + "        derivatives: exakt  #<-\n" + kLocalizationTail, f + ".derivatives",
               "exakt", "exact"});
  c.push_back({"unknown key", loc + "        setpoint: []  #<-\n" + kLocalizationTail, f + ".setpoint", "unknown field",
               "setpoints"});
  c.push_back({"both forms", loc + "        requirements: {tau_s: 5}\n        parameters: {k: 1}  #<-\n" + kLocalizationTail,
               f + ".parameters", "together with 'requirements'"});
  c.push_back({"tau list of two", loc + "        requirements: {tau_s: [5, 5]}  #<-\n" + kLocalizationTail,
               f + ".requirements.tau_s", "2 entries, not 3"});
  c.push_back({"negative damping", loc + "        requirements: {a: [0.7, -0.7, 0.7]}  #<-\n" + kLocalizationTail,
               f + ".requirements.a[1]", "must be > 0"});
  c.push_back({"quoted number", loc + "        requirements: {d0: '0.2'}  #<-\n" + kLocalizationTail, f + ".requirements.d0",
               "quoted"});
  c.push_back({"two spellings", loc + "        requirements: {steady_error_max_rad: 0.01, steady_error_max_deg: 1}  #<-\n" +
                                    kLocalizationTail,
               f + ".requirements.steady_error_max_deg", "same quantity"});
  c.push_back({"unknown requirement", loc + "        requirements: {tau: 5}  #<-\n" + kLocalizationTail, f + ".requirements.tau",
               "unknown field", "tau_s"});
  c.push_back({"parameters incomplete", loc + "        parameters: {tau_s: 5, a: 0.7, mu_s: 0.5, d: 1, k: 100}  #<-\n" + kLocalizationTail,
               f + ".parameters.kbar", "missing"});
  c.push_back({"zero k", loc + "        parameters: {tau_s: 5, a: 0.7, mu_s: 0.5, d: 1, kbar: 1, k: 0}  #<-\n" + kLocalizationTail,
               f + ".parameters.k", "must be > 0"});
  c.push_back({"setpoint times not increasing",
               loc + "        setpoints:\n          - {t_s: 5, phi_deg: 10}\n          - {t_s: 5, phi_deg: 0}  #<-\n" +
                   kLocalizationTail,
               f + ".setpoints[1].t_s", "later than the previous"});
  c.push_back({"setpoint without time", loc + "        setpoints:\n          - {phi_deg: 10}  #<-\n" + kLocalizationTail,
               f + ".setpoints[0].t_s", "missing"});
  c.push_back({"setpoint negative time", loc + "        setpoints:\n          - {t_s: -1}  #<-\n" + kLocalizationTail,
               f + ".setpoints[0].t_s", "must be >= 0"});
  c.push_back({"pitch setpoint at the singularity", loc + "        setpoints:\n          - {t_s: 1, theta_deg: 85}  #<-\n" +
                                                        kLocalizationTail,
               f + ".setpoints[0].theta_deg", "must lie between"});
  c.push_back({"setpoint unknown angle", loc + "        setpoints:\n          - {t_s: 1, bank_deg: 30}  #<-\n" + kLocalizationTail,
               f + ".setpoints[0].bank_deg", "unknown field"});
  c.push_back({"empty setpoints", loc + "        setpoints: []  #<-\n" + kLocalizationTail, f + ".setpoints", "empty"});
  c.push_back({"speed hold with an angle offset", kLocalizationHead + "      - {type: speed_hold, gain: 1, offset_deg: 2}  #<-\n" + kLocalizationTail,
               f + ".offset_deg", "unknown field"});
  c.push_back({"localization key on a sas preset", kLocalizationHead + "      - {type: roll_damper, gain: 1, setpoints: []}  #<-\n" + kLocalizationTail,
               f + ".setpoints", "unknown field"});
  c.push_back({"model error factor zero", loc + "        model_error: {mass: 0}  #<-\n" + kLocalizationTail,
               f + ".model_error.mass", "between 0.1 and 10", "factor"});
  c.push_back({"model error as percent", loc + "        model_error: {inertia: 20}  #<-\n" + kLocalizationTail,
               f + ".model_error.inertia", "between 0.1 and 10"});
  c.push_back({"model error unknown key", loc + "        model_error: {inertias: 1.2}  #<-\n" + kLocalizationTail,
               f + ".model_error.inertias", "unknown field", "inertia"});
  c.push_back({"noise negative sigma", loc + "        measurement_noise: {sigma_deg: [0.1, -0.1, 0.1]}  #<-\n" + kLocalizationTail,
               f + ".measurement_noise.sigma_deg[1]", "must be >= 0"});
  c.push_back({"noise without sigma", loc + "        measurement_noise: {seed: 3}  #<-\n" + kLocalizationTail,
               f + ".measurement_noise.sigma_deg", "missing"});
  c.push_back({"noise negative seed", loc + "        measurement_noise: {sigma_deg: 0.1, seed: -1}  #<-\n" + kLocalizationTail,
               f + ".measurement_noise.seed", ""});
  c.push_back({"heading setpoint value", loc + "        heading_setpoint: turn  #<-\n" + kLocalizationTail,
               f + ".heading_setpoint", "turn", "coordinated_turn"});
  expect_load_errors(c);
}

}  // namespace
}  // namespace aero
