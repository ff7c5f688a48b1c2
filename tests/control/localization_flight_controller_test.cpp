// Tests of control/localization/localization_flight_controller.h, the
// localization law (seed 001, section 3) as a chain controller, on the F-4C
// trimmed at its reference (tests/control/f4c_fixture.h). Independent truths:
//  - at the trim (an equilibrium found by aero::trim, not by the law) F = 0 and
//    x'' = 0, so the law's output is its feedforward = the trim deflections,
//    and the ideal law (40) with the model's f, B gives the same (f + B delta_trim = 0);
//  - the schedule: offsets switch at their t_s, later entries replace earlier ones;
//  - the factory's requirements path equals design_parameters called directly;
//  - a law failure (u = 0: K1 of (17) undefined) becomes a std::runtime_error naming the time.
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <stdexcept>

#include "control/controller_factory.h"
#include "tests/test_constants.h"
#include "control/localization/euler_kinematics.h"
#include "control/localization/localization_flight_controller.h"
#include "control/localization/parameter_design.h"
#include "f4c_fixture.h"

namespace {

using namespace control::localization;

control::ControllerContext flight_controller_context() {
  const auto& f = test_f4c::f4c();
  control::ControllerContext cc;
  cc.model = f.model.get();
  cc.params = f.params;
  cc.trim = f.trim.point;
  cc.engine_dt_s = 0.01;
  cc.limits = f.ac.limits;
  return cc;
}

aero::ControllerSpec spec(aero::LocalizationDerivatives d) {
  aero::ControllerSpec s;
  s.kind = aero::ControllerKind::Localization;
  s.type = "localization";
  s.where = "test";
  s.localization.derivatives = d;
  s.localization.setpoints = {{2.0, {0, 30 * kDeg, 0}}, {20.0, {5 * kDeg, 0, 0}}};
  return s;
}

TEST(LocalizationFlightController, HoldsTheTrimWithTheTrimDeflections) {
  const auto& f = test_f4c::f4c();
  ASSERT_TRUE(f.trim.converged);
  const control::SignalFrame z = control::read_signals(f.trim.point.state, Eigen::Vector3d::Zero());
  const aero::Controls& ut = f.trim.point.controls;
  for (auto d : {aero::LocalizationDerivatives::Filters, aero::LocalizationDerivatives::Exact}) {
    auto c = make_localization_controller(spec(d), flight_controller_context(), 0.02);
    aero::Controls xi = ut;
    xi.thrust_N = 1234.0;  // passed through
    for (int n = 0; n < 50; ++n) {  // t < 2 s: setpoints = trim angles
      const aero::Controls u = c->update(0.02 * n, z, xi);
      EXPECT_NEAR(u.delta_e_rad, ut.delta_e_rad, 1e-6);
      EXPECT_NEAR(u.delta_a_rad, ut.delta_a_rad, 1e-6);
      EXPECT_NEAR(u.delta_r_rad, ut.delta_r_rad, 1e-6);
      EXPECT_EQ(u.thrust_N, 1234.0);
    }
  }
}

TEST(LocalizationFlightController, ScheduleSwitchesAtItsTimes) {
  auto c = make_localization_controller(spec(aero::LocalizationDerivatives::Filters), flight_controller_context(), 0.02);
  const Eigen::Vector3d trim = paper_order(aero::euler_from_quaternion(test_f4c::f4c().trim.point.state.q_NB));
  EXPECT_EQ(c->setpoints_at(1.99), trim);
  EXPECT_NEAR((c->setpoints_at(2.0) - trim - Eigen::Vector3d(0, 30 * kDeg, 0)).norm(), 0.0, 1e-15);
  EXPECT_NEAR((c->setpoints_at(25.0) - trim - Eigen::Vector3d(5 * kDeg, 0, 0)).norm(), 0.0, 1e-15);  // bank back to 0
}

TEST(LocalizationFlightController, RequirementsGiveTheDesignOfDesignParameters) {
  const auto& f = test_f4c::f4c();
  auto c = make_localization_controller(spec(aero::LocalizationDerivatives::Filters), flight_controller_context(), 0.02);
  DesignRequirements req;
  req.feedforward_rad = Eigen::Vector3d(f.trim.point.controls.delta_e_rad, f.trim.point.controls.delta_a_rad,
                                        f.trim.point.controls.delta_r_rad);
  const ParameterDesign d =
      design_parameters(req, *f.model, aero::RigidBodyConstants(f.params), {f.trim.point}, f.ac.limits);
  EXPECT_DOUBLE_EQ(c->config().law.k, d.k);
  EXPECT_EQ(c->config().law.kbar, d.kbar);
  EXPECT_EQ(c->config().d, d.d);
  EXPECT_EQ(c->config().mu_s, Eigen::Vector3d::Constant(d.mu_s));
  EXPECT_EQ(c->config().design_text, d.explanation);
  std::cout << c->describe() << "\n";
  EXPECT_NE(c->describe().find("k = "), std::string::npos);
}

TEST(LocalizationFlightController, LawFailureNamesTheTime) {
  const auto& f = test_f4c::f4c();
  auto c = make_localization_controller(spec(aero::LocalizationDerivatives::Filters), flight_controller_context(), 0.02);
  control::SignalFrame z = control::read_signals(f.trim.point.state, Eigen::Vector3d::Zero());
  z.airspeed_m_s = 0.0;  // u = 0: K1 = k u^-2 kbar undefined
  try {
    c->update(1.5, z, f.trim.point.controls);
    FAIL() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("localization controller at t = 1.5 s"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("u_m_s must be > 0"), std::string::npos) << e.what();
  }
}

TEST(LocalizationFlightController, RequirementsNeedATrimmedStart) {
  control::ControllerContext cc = flight_controller_context();
  cc.trimmed = false;
  EXPECT_THROW(make_localization_controller(spec(aero::LocalizationDerivatives::Filters), cc, 0.02),
               std::invalid_argument);
}

}  // namespace
