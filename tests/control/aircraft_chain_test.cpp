// control/aircraft_chain.h: the open-loop chain against the closed-loop one
// (the same command, actuators and gust must come out of both begin_step
// forms), and the checks on the command a chain applies.
#include "control/aircraft_chain.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <memory>
#include <stdexcept>
#include <string>

#include "aero/aircraft_loader.h"
#include "aero/coefficient_model.h"
#include "aero/rotation.h"
#include "tests/test_constants.h"

namespace {

struct Parts {
  aero::Aircraft ac = aero::load_aircraft(kWorlds + "/aircraft/navion.yaml");
  std::shared_ptr<const aero::AeroModel> model = std::make_shared<aero::CoefficientModel>(ac);
  aero::SixDofParams params = [this] {
    aero::SixDofParams p;
    p.mass = ac.mass;
    p.wind_N_m_s = {3.0, -2.0, 0.5};
    return p;
  }();
  // Unlimited actuators (ActuatorParams' defaults) with a lag.
  aero::ActuatorSet unlimited() const {
    aero::ActuatorParams a;
    a.lag_s = 0.1;
    return {a, a, a, a, {}};
  }
};

aero::Controls doublet(double t) {
  aero::Controls u;
  u.delta_e_rad = t < 0.1 ? 0.02 : -0.02;
  u.thrust_N = 500.0 * t;
  return u;
}

TEST(AircraftChain, OpenLoopFromRnbEqualsClosedLoopFromTheQuaternion) {
  const Parts k;
  // The gust records the airspeed it is given: the two chains must see the same.
  auto gust = [](double, double V, double h) { return Eigen::Vector3d(1e-3 * V, 0.0, 1e-6 * h); };
  control::AircraftChain open(k.model, k.params, k.unlimited(), control::OpenLoopCommand(doublet), gust);
  control::AircraftChain closed(k.model, k.params, k.unlimited(),
                                control::CommandSource([](double t, const aero::RigidBodyState&) { return doublet(t); }),
                                gust);
  EXPECT_FALSE(open.command_reads_state());
  EXPECT_TRUE(closed.command_reads_state());
  aero::RigidBodyState s;
  s.p_N_m = {0.0, 0.0, -1500.0};
  s.q_NB = aero::quaternion_from_euler({0.3, 0.1, 2.0});
  s.v_B_m_s = {50.0, 2.0, 3.0};
  const Eigen::Matrix3d R_NB = s.q_NB.toRotationMatrix();
  for (int k_step = 0; k_step < 20; ++k_step) {
    const double t = 0.01 * k_step;
    open.begin_step(t, 0.01, R_NB, s.v_B_m_s, s.altitude_m());
    closed.begin_step(t, 0.01, s);
    EXPECT_EQ(open.deflections().as_vector(), closed.deflections().as_vector()) << "t = " << t;
    EXPECT_NEAR((open.gust_B_m_s() - closed.gust_B_m_s()).norm(), 0.0, 1e-15) << "t = " << t;
  }
  EXPECT_THROW(closed.begin_step(0.3, 0.01, R_NB, s.v_B_m_s, s.altitude_m()), std::logic_error);
}

TEST(AircraftChain, AnInfiniteCommandIsRejectedEvenWithoutLimits) {
  // Unlimited channels: +inf lies "within" [-inf, inf], but it is no command.
  const Parts k;
  control::AircraftChain chain(k.model, k.params, k.unlimited(), control::OpenLoopCommand([](double) {
                                 aero::Controls u;
                                 u.thrust_N = std::numeric_limits<double>::infinity();
                                 return u;
                               }));
  try {
    chain.begin_step(0.0, 0.01, aero::RigidBodyState{});
    FAIL() << "no exception";
  } catch (const std::domain_error& e) {
    EXPECT_NE(std::string(e.what()).find("controller output not finite: command thrust = inf"), std::string::npos)
        << e.what();
  }
  EXPECT_EQ(chain.deflections().thrust_N, 0.0);  // nothing moved
}

TEST(AircraftChain, AnEmptyCommandSourceIsRefusedAtConstruction) {
  const Parts k;
  EXPECT_THROW(control::AircraftChain(k.model, k.params, k.unlimited(), control::OpenLoopCommand{}),
               std::invalid_argument);
  EXPECT_THROW(control::AircraftChain(k.model, k.params, k.unlimited(), control::CommandSource{}),
               std::invalid_argument);
}

}  // namespace
