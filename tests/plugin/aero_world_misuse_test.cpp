// What AeroWorld does when an embedding user does what users do
// (plugin/aero_world.h, plugin/chain_provider.h; found by a user-side review):
// a chain that goes out of scope, one provider given to two aircraft, a
// trigger volume on the flight path, Bullet damping on an attached body, a
// pre-tick callback installed over AeroWorld's, a failed status cleared, the
// world's gravity after the AeroWorld. Expected values: a second flight of
// the same aircraft with the same chain (bit for bit), the Navion's trim
// (level flight holds its altitude), and free fall in closed form (Bullet's
// semi-implicit Euler from rest: v_k = -g h k).
#include "bullet_test_world.h"
#include "plugin/aero_world.h"

#include <btBulletDynamicsCommon.h>
#include <gtest/gtest.h>

#include <memory>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <utility>

#include "aero/actuator.h"
#include "aero/aircraft_loader.h"
#include "aero/coefficient_model.h"
#include "aero/trim.h"
#include "control/aircraft_chain.h"
#include "plugin/chain_provider.h"
#include "plugin/principal_axes.h"

// A named namespace around the anonymous one: in a unity build this file shares a
// translation unit with the other plugin tests, whose helpers have the same names.
namespace aero_world_misuse_test {
namespace {

using plugin::AeroWorld;
using plugin::ChainProvider;
using plugin::UpAxis;
using test_bullet::Bullet;

constexpr double kG = 9.80665;
constexpr double kH = 1.0 / 240.0;
constexpr double kAltitude_m = 1000.0;

// A reference alone let a provider outlive a local chain (use-after-free in
// a user's helper function): the constructor that took one is gone.
static_assert(!std::is_constructible_v<ChainProvider, control::AircraftChain&>,
              "a ChainProvider must not be made from a bare reference to a chain");

// The Navion trimmed level at 1000 m, and chains holding that trim.
struct Navion {
  aero::Aircraft ac = aero::load_aircraft(AEROBULLET_SOURCE_DIR "/worlds/aircraft/navion.yaml");
  std::shared_ptr<const aero::AeroModel> model = std::make_shared<aero::CoefficientModel>(ac);
  aero::SixDofParams params = [this] {
    aero::SixDofParams p;
    p.mass = ac.mass;
    return p;
  }();
  aero::TrimResult trim = [this] {
    aero::TrimRequest r = aero::reference_trim_request(ac);
    r.altitude_m = kAltitude_m;
    return aero::trim(ac, *model, params, r);
  }();
  control::AircraftChain chain() const {
    const aero::Controls u = trim.controls;
    return {model, params, aero::ActuatorSet(ac, {0.05, 0.05, 0.05, 0.5}, u),
            control::OpenLoopCommand([u](double) { return u; })};
  }
  aero::RigidBodyState start(double east_m = 0.0) const {
    aero::RigidBodyState x = trim.point.state;
    x.p_N_m.y() += east_m;
    return x;
  }
};

const Navion& navion() {
  static const Navion n;
  return n;
}

struct Zero final : plugin::WrenchProvider {
  plugin::Wrench wrench_B(double, double, const plugin::BodyState&) override { return {}; }
};

void step(Bullet& b, int n) {
  for (int i = 0; i < n; ++i) b.world.stepSimulation(kH, 1, kH);
}

// The helper a user with several aircraft writes: the chain is a local.
int add_navion(AeroWorld& aw, double east_m) {
  control::AircraftChain chain = navion().chain();
  return aw.add_aircraft(navion().ac.mass, navion().start(east_m), std::make_shared<ChainProvider>(std::move(chain)));
}

TEST(AeroWorldMisuse, AChainMovedIntoItsProviderFliesAsOneKeptAlive) {
  Bullet kept_world, moved_world;
  AeroWorld kept(kept_world.world, UpAxis::Z, kG), moved(moved_world.world, UpAxis::Z, kG);
  control::AircraftChain chain = navion().chain();
  const int a = kept.add_aircraft(navion().ac.mass, navion().start(),
                                  std::make_shared<ChainProvider>(ChainProvider::unowned(chain)));
  const int b = add_navion(moved, 0.0);  // its chain's scope has ended
  step(kept_world, 480);
  step(moved_world, 480);
  ASSERT_TRUE(kept.status().ok) << kept.status().reason;
  ASSERT_TRUE(moved.status().ok) << moved.status().reason;
  EXPECT_EQ(kept.state(a).p_N_m, moved.state(b).p_N_m);
  EXPECT_EQ(kept.state(a).v_B_m_s, moved.state(b).v_B_m_s);
  EXPECT_NEAR(moved.state(b).altitude_m(), kAltitude_m, 0.05);  // trimmed where it flies: 2 s level
  EXPECT_THROW(ChainProvider(std::shared_ptr<control::AircraftChain>()), std::invalid_argument);
}

// Two aircraft on one ChainProvider would step its chain twice per substep.
TEST(AeroWorldMisuse, OneProviderForTwoAircraftIsRefusedNamingTheFirst) {
  Bullet b;
  AeroWorld aw(b.world, UpAxis::Z, kG);
  auto provider = std::make_shared<ChainProvider>(navion().chain());
  const int first = aw.add_aircraft(navion().ac.mass, navion().start(), provider);
  try {
    aw.add_aircraft(navion().ac.mass, navion().start(100.0), provider);
    ADD_FAILURE() << "a provider was given to two aircraft";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("already flies aircraft " + std::to_string(first)), std::string::npos)
        << e.what();
  }
  EXPECT_EQ(aw.aircraft_ids().size(), 1U);
  aw.remove_aircraft(first);
  EXPECT_NO_THROW(aw.add_aircraft(navion().ac.mass, navion().start(), provider));  // free again once removed
}

// A waypoint trigger (no contact response) on the flight path: Bullet keeps
// a manifold with points but never resolves it, so it is no touch. The same
// box as a solid body stops the run (the test can fail both ways).
TEST(AeroWorldMisuse, ATriggerVolumeOnTheFlightPathIsNoContact) {
  for (const bool trigger : {true, false}) {
    Bullet b;
    AeroWorld aw(b.world, UpAxis::Z, kG);
    const int id = add_navion(aw, 0.0);
    btBoxShape box(btVector3(10, 10, 10));
    btRigidBody gate(btRigidBody::btRigidBodyConstructionInfo(0.0, nullptr, &box));
    const Eigen::Vector3d ahead_N(40.0, 0.0, -kAltitude_m);  // 40 m ahead on the flight path (heading north)
    gate.setWorldTransform(btTransform(btQuaternion::getIdentity(), aw.frame().position_to_world(ahead_N)));
    if (trigger) gate.setCollisionFlags(gate.getCollisionFlags() | btCollisionObject::CF_NO_CONTACT_RESPONSE);
    b.world.addRigidBody(&gate);
    step(b, 480);  // 2 s at ~53 m/s: through the gate
    if (trigger) {
      EXPECT_TRUE(aw.status().ok) << aw.status().reason;
      EXPECT_GT(aw.state(id).p_N_m.x(), 60.0);  // through and beyond (the gate spans 30..50 m)
      EXPECT_NEAR(aw.state(id).altitude_m(), kAltitude_m, 0.05);
    } else {
      EXPECT_FALSE(aw.status().ok);
      EXPECT_NE(aw.status().reason.find("(static)"), std::string::npos) << aw.status().reason;
    }
    b.world.removeRigidBody(&gate);
  }
}

// Bullet's damping on a user's body would add to the aero model's damping
// (a review: 0.05 on both left the trimmed Navion 66 m lower after 10 s).
TEST(AeroWorldMisuse, AnAttachedBodysDampingIsOffWhileItFliesAndRestoredAfter) {
  Bullet made_world, user_world;
  AeroWorld made(made_world.world, UpAxis::Z, kG), attached(user_world.world, UpAxis::Z, kG);
  const int a = add_navion(made, 0.0);
  btRigidBody& reference = made.body(a);  // the body AeroWorld makes, copied for the user's
  btRigidBody user(btRigidBody::btRigidBodyConstructionInfo(navion().ac.mass.mass_kg, nullptr,
                                                            reference.getCollisionShape(),
                                                            reference.getLocalInertia()));
  user.setWorldTransform(reference.getWorldTransform());
  user.setLinearVelocity(reference.getLinearVelocity());
  user.setAngularVelocity(reference.getAngularVelocity());
  user.setDamping(0.05, 0.05);
  user_world.world.addRigidBody(&user);
  const int b = attached.attach_aircraft(user, navion().ac.mass, std::make_shared<ChainProvider>(navion().chain()));
  step(made_world, 960);
  step(user_world, 960);
  ASSERT_TRUE(attached.status().ok) << attached.status().reason;
  // Damping 0: the same flight (to 2e-38 m in the lateral components, which
  // are zero but for the two bodies' construction; 0.05 would be metres).
  EXPECT_LT((made.state(a).p_N_m - attached.state(b).p_N_m).norm(), 1e-12);
  EXPECT_LT((made.state(a).v_B_m_s - attached.state(b).v_B_m_s).norm(), 1e-12);
  attached.remove_aircraft(b);
  EXPECT_EQ(user.getLinearDamping(), 0.05);
  EXPECT_EQ(user.getAngularDamping(), 0.05);
  user_world.world.removeRigidBody(&user);
}

void user_callback(btDynamicsWorld*, btScalar) {}

// Bullet has one pre-tick slot: a callback set over AeroWorld's silently cut
// every aircraft's wrench (a review: the Navion fell 19.65 m in 2 s with a
// status ok). The status now says so, and the callback can be put back.
TEST(AeroWorldMisuse, ACallbackSetOverAeroWorldsFailsTheStatusAndCanBeUndone) {
  Bullet b;
  AeroWorld aw(b.world, UpAxis::Z, kG);
  const int id = add_navion(aw, 0.0);
  step(b, 24);
  b.world.setInternalTickCallback(&user_callback, nullptr, true);
  step(b, 240);  // 1 s without aero: the aircraft falls
  ASSERT_FALSE(aw.status().ok);
  EXPECT_NE(aw.status().reason.find("set_chained_pre_tick"), std::string::npos) << aw.status().reason;
  EXPECT_LT(aw.state(id).altitude_m(), kAltitude_m - 3.0);

  aw.reinstall_pre_tick();
  EXPECT_TRUE(aw.callback_installed());
  EXPECT_EQ(aw.chained_pre_tick(), &user_callback);
  EXPECT_FALSE(aw.status().ok);  // stays failed until cleared
  aw.clear_status();
  const double sink_before_m_s = -aw.body(id).getLinearVelocity().z();
  step(b, 240);
  ASSERT_TRUE(aw.status().ok) << aw.status().reason;
  // With its wrench back, the aircraft no longer falls freely: its sink rate
  // grows far less than g t = 9.8 m/s over the second.
  EXPECT_LT(-aw.body(id).getLinearVelocity().z() - sink_before_m_s, 0.5 * kG);
}

// One aircraft's contact stops the run for all (a run stops whole); with it
// removed and the status cleared the other flies on, which in free fall it
// would not.
TEST(AeroWorldMisuse, AfterAContactTheOthersFlyOnOnceTheStatusIsCleared) {
  Bullet b;
  AeroWorld aw(b.world, UpAxis::Z, kG);
  const int flier = add_navion(aw, 0.0);
  btSphereShape ball(2.0);
  btRigidBody rock(btRigidBody::btRigidBodyConstructionInfo(0.0, nullptr, &ball));
  const Eigen::Vector3d rock_N(0.0, 500.0, 0.0);
  rock.setWorldTransform(btTransform(btQuaternion::getIdentity(), aw.frame().position_to_world(rock_N)));
  b.world.addRigidBody(&rock);
  aero::RigidBodyState on_rock = navion().start();
  on_rock.p_N_m = rock_N;
  const int crasher = aw.add_aircraft(navion().ac.mass, on_rock, std::make_shared<ChainProvider>(navion().chain()));
  step(b, 2);
  ASSERT_FALSE(aw.status().ok);
  EXPECT_EQ(aw.status().aircraft_id, crasher);
  const auto sink_m_s = [&] { return aw.frame().position_to_ned(aw.body(flier).getLinearVelocity()).z(); };
  const double sink0 = sink_m_s();
  step(b, 240);  // 1 s of gravity only for every aircraft
  EXPECT_NEAR(sink_m_s() - sink0, kG, 1e-6) << "the flier falls freely while the status is failed";

  aw.remove_aircraft(crasher);
  aw.clear_status();
  EXPECT_TRUE(aw.status().ok);
  const double sink1 = sink_m_s();
  step(b, 240);
  ASSERT_TRUE(aw.status().ok) << aw.status().reason;
  // Lift again: after a second of free fall the aircraft sinks at ~g m/s at a
  // raised alpha, and its wrench turns the sink back (without it, +g).
  EXPECT_LT(sink_m_s() - sink1, 0.0) << "the flier's wrench is back";
  b.world.removeRigidBody(&rock);
}

// The world's gravity is the user's again once the AeroWorld is gone.
TEST(AeroWorldMisuse, TheWorldsGravityIsRestoredWhenTheAeroWorldGoes) {
  Bullet b;
  b.world.setGravity(btVector3(0, -1.62, 0));  // the user's world: Y up, lunar
  { const AeroWorld aw(b.world, UpAxis::Z, kG); EXPECT_EQ(b.world.getGravity(), btVector3(0, 0, -kG)); }
  EXPECT_EQ(b.world.getGravity(), btVector3(0, -1.62, 0));
}

TEST(AeroWorldMisuse, AStaticBodyIsNamedStaticByTheMassCheckingAttach) {
  Bullet b;
  AeroWorld aw(b.world, UpAxis::Z, kG);
  btSphereShape ball(1.0);
  btRigidBody fixed(btRigidBody::btRigidBodyConstructionInfo(0.0, nullptr, &ball));
  try {
    aw.attach_aircraft(fixed, navion().ac.mass, std::make_shared<Zero>());
    ADD_FAILURE() << "a static body was attached";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("static"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace aero_world_misuse_test
