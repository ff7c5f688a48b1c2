// Tests of plugin::AeroWorld with the user's own bodies and callbacks
// (plugin/aero_world.h): attach_aircraft checked against the aircraft's mass
// properties, a body attached asleep and removed in flight, and the step guard
// inside the chained pre-tick callback. Expected values: Newton's law in
// closed form for a body under gravity alone (semi-implicit Euler, Bullet's
// scheme: v_k = v_0 - g h k, z_k = z_0 + v_0 h k - g h^2 k (k + 1) / 2).
#include "bullet_test_world.h"
#include "plugin/aero_world.h"

#include <btBulletDynamicsCommon.h>
#include <gtest/gtest.h>

#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "aero/aircraft.h"
#include "aero/aircraft_loader.h"
#include "plugin/principal_axes.h"

// A named namespace around the anonymous one: in a unity build this file shares a
// translation unit with the other plugin tests, whose helpers have the same names.
namespace aero_world_attach_test {
namespace {

using plugin::AeroWorld;
using plugin::UpAxis;
using test_bullet::Bullet;

constexpr double kG = 9.80665;

struct Zero final : plugin::WrenchProvider {
  plugin::Wrench wrench_B(double, double, const plugin::BodyState&) override { return {}; }
};

// The F-4C's mass and inertia (Ixz != 0: principal axes differ from B).
aero::MassProperties f4c_mass() { return aero::load_aircraft(AEROBULLET_SOURCE_DIR "/worlds/aircraft/f4c.yaml").mass; }

std::unique_ptr<btRigidBody> body_of(double mass_kg, const btVector3& inertia, btCollisionShape& shape) {
  return std::make_unique<btRigidBody>(btRigidBody::btRigidBodyConstructionInfo(mass_kg, nullptr, &shape, inertia));
}

// A body whose mass or inertia is not the aircraft's would fly another
// aircraft's dynamics under the provider's wrench (a review found a Navion
// body with 1.3x mass descending 54 m more in 10 s, accepted silently).
TEST(AeroWorldAttach, TheMassPropertiesOverloadChecksTheBodyAgainstTheAircraft) {
  Bullet b;
  AeroWorld aw(b.world, UpAxis::Z, kG);
  btSphereShape sphere(1.0);
  const aero::MassProperties m = f4c_mass();
  const plugin::PrincipalAxes ax = plugin::principal_axes(m);
  auto good = body_of(m.mass_kg, plugin::bullet_local_inertia(ax), sphere);
  const int id = aw.attach_aircraft(*good, m, std::make_shared<Zero>());
  EXPECT_TRUE(aw.q_BP(id).isApprox(ax.q_BP, 1e-15));  // the q_BP of principal_axes, as by hand
  aw.remove_aircraft(id);

  auto heavy = body_of(1.3 * m.mass_kg, plugin::bullet_local_inertia(ax), sphere);
  try {
    aw.attach_aircraft(*heavy, m, std::make_shared<Zero>());
    ADD_FAILURE() << "a body of 1.3 times the mass was attached";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("mass"), std::string::npos) << e.what();
  }
  // B's moments instead of the principal ones (Ixz dropped): the inertia is named
  auto body_axes = body_of(m.mass_kg, btVector3(m.Ixx_kg_m2, m.Iyy_kg_m2, m.Izz_kg_m2), sphere);
  try {
    aw.attach_aircraft(*body_axes, m, std::make_shared<Zero>());
    ADD_FAILURE() << "a body with the body-axis moments was attached";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("principal inertia"), std::string::npos) << e.what();
  }
  EXPECT_TRUE(aw.aircraft_ids().empty());
}

// A body parked asleep, attached, flown and removed keeps flying as a free
// body: it was put back to sleep in mid-air, and Bullet froze it there.
TEST(AeroWorldAttach, ABodyAttachedAsleepIsLeftAwakeWhenRemoved) {
  Bullet b;
  b.world.setGravity(btVector3(0, 0, -kG));
  btSphereShape sphere(1.0);
  auto body = body_of(100.0, btVector3(40, 40, 40), sphere);
  body->setWorldTransform(btTransform(btQuaternion::getIdentity(), btVector3(0, 0, 500)));
  b.world.addRigidBody(body.get());
  body->forceActivationState(ISLAND_SLEEPING);  // as Bullet leaves a parked body
  const double h = 1.0 / 60;
  int k = 0;
  {
    AeroWorld aw(b.world, UpAxis::Z, kG);
    const int id = aw.attach_aircraft(*body, Eigen::Quaterniond::Identity(), std::make_shared<Zero>());
    for (; k < 60; ++k) b.world.stepSimulation(h, 1, h);
    aw.remove_aircraft(id);
  }
  EXPECT_NE(body->getActivationState(), ISLAND_SLEEPING);
  for (; k < 120; ++k) b.world.stepSimulation(h, 1, h);
  // free fall from rest at 500 m, 120 steps, gravity from the plugin and then the world: the same g
  const double z = 500.0 - kG * h * h * k * (k + 1) / 2.0, v = -kG * h * k;
  EXPECT_NEAR(body->getWorldTransform().getOrigin().z(), z, 1e-9);
  EXPECT_NEAR(body->getLinearVelocity().z(), v, 1e-9);
  b.world.removeRigidBody(body.get());
}

// The chained callback runs inside the step: adding or removing an aircraft
// there is refused (it was accepted: the aircraft's first substep had neither
// gravity nor wrench, and a removal deleted a body within Bullet's substep).
struct Chained {
  AeroWorld* aw = nullptr;
  int refused = 0, calls = 0;
};
void chained_tick(btDynamicsWorld* w, btScalar) {
  auto* c = static_cast<Chained*>(w->getWorldUserInfo());
  ++c->calls;
  aero::MassProperties m;
  m.mass_kg = 1.0;
  m.Ixx_kg_m2 = m.Iyy_kg_m2 = m.Izz_kg_m2 = 1.0;
  aero::RigidBodyState x;
  x.p_N_m = Eigen::Vector3d(0, 0, -100);
  try {
    c->aw->add_aircraft(m, x, std::make_shared<Zero>());
  } catch (const std::logic_error&) {
    ++c->refused;
  }
  try {
    c->aw->remove_aircraft(0);
  } catch (const std::logic_error&) {
    ++c->refused;
  }
}

TEST(AeroWorldAttach, AddingOrRemovingAircraftInTheChainedCallbackIsRefused) {
  Bullet b;
  Chained c;
  b.world.setInternalTickCallback(&chained_tick, &c, true);
  AeroWorld aw(b.world, UpAxis::Z, kG);
  c.aw = &aw;
  aero::MassProperties m;
  m.mass_kg = 1.0;
  m.Ixx_kg_m2 = m.Iyy_kg_m2 = m.Izz_kg_m2 = 1.0;
  aero::RigidBodyState x;
  x.p_N_m = Eigen::Vector3d(0, 0, -100);
  const int id = aw.add_aircraft(m, x, std::make_shared<Zero>());
  b.world.stepSimulation(1.0 / 60, 4, 1.0 / 240);
  EXPECT_EQ(c.calls, 4);
  EXPECT_EQ(c.refused, 8);  // both calls, every substep (remove_aircraft's std::out_of_range is no logic_error)
  EXPECT_EQ(aw.aircraft_ids(), std::vector<int>{id});
  aw.remove_aircraft(id);  // between steps: allowed
}

}  // namespace
}  // namespace aero_world_attach_test
