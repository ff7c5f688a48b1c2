// Tests for plugin/world_settings.h and AircraftOptions::motion_state. Truth:
// the same world stepped without the settings (a second run). The settings
// touch only the broadphase's leaf sizes, the AABB sweep of CCD and the
// rendering interpolation, so trajectories must agree bit for bit without
// contacts, and a resting contact must settle at the same height.
#include "bullet_test_world.h"
#include "plugin/world_settings.h"

#include "plugin/aero_world.h"

#include <btBulletDynamicsCommon.h>
#include <gtest/gtest.h>

#include <memory>
#include <stdexcept>
#include <vector>

namespace {

using plugin::AeroWorld;
using plugin::AircraftOptions;
using plugin::UpAxis;

constexpr double kG0 = 9.80665;

using test_bullet::Bullet;

aero::MassProperties mass() {
  aero::MassProperties m;
  m.mass_kg = 1200.0;
  m.Ixx_kg_m2 = 1400.0;
  m.Iyy_kg_m2 = 3300.0;
  m.Izz_kg_m2 = 4200.0;
  m.Ixz_kg_m2 = 120.0;  // principal axes != body axes: the R_BP path too
  return m;
}

// A state-dependent wrench (a spring toward the origin plus a rate damper and a
// constant torque), so that any change in what Bullet integrates shows.
struct SpringDamper : plugin::WrenchProvider {
  plugin::Wrench wrench_B(double, double, const plugin::BodyState& x) override {
    plugin::Wrench w;
    w.F_B_N = x.R_NB.transpose() * (-50.0 * x.p_N_m) + Eigen::Vector3d(0, 0, -1200.0 * kG0);
    w.M_B_N_m = -300.0 * x.w_B_rad_s + Eigen::Vector3d(40.0, -25.0, 10.0);
    return w;
  }
};

std::vector<aero::RigidBodyState> fly_with_settings(bool settings) {
  Bullet b;
  if (settings) {
    EXPECT_TRUE(plugin::apply_aircraft_world_settings(b.world));
  }
  AeroWorld aw(b.world, UpAxis::Z, kG0);
  AircraftOptions o;
  o.motion_state = !settings;
  std::vector<int> ids;
  for (int i = 0; i < 9; ++i) {  // 3 x 3 grid 20 m apart, 60 m/s north: they never touch
    aero::RigidBodyState x;
    x.p_N_m = Eigen::Vector3d(20.0 * (i / 3), 20.0 * (i % 3), -500.0);
    x.v_B_m_s = Eigen::Vector3d(60.0, 1.0 * i, -0.5);
    x.w_B_rad_s = Eigen::Vector3d(0.3, -0.1 * i, 0.2);
    ids.push_back(aw.add_aircraft(mass(), x, std::make_shared<SpringDamper>(), o));
    EXPECT_EQ(aw.body(ids.back()).getMotionState() != nullptr, !settings);
  }
  for (int k = 0; k < 120; ++k) b.world.stepSimulation(1.0 / 60, 4, 1.0 / 240);  // 480 substeps
  EXPECT_TRUE(aw.status().ok) << aw.status().reason;
  std::vector<aero::RigidBodyState> out;
  for (int id : ids) out.push_back(aw.state(id));
  return out;
}

TEST(WorldSettings, SameTrajectoriesBitForBitWithoutContacts) {
  const std::vector<aero::RigidBodyState> ref = fly_with_settings(false), tuned = fly_with_settings(true);
  ASSERT_EQ(ref.size(), tuned.size());
  for (size_t i = 0; i < ref.size(); ++i) {
    EXPECT_EQ(ref[i].p_N_m, tuned[i].p_N_m) << "aircraft " << i;
    EXPECT_EQ(ref[i].q_NB.coeffs(), tuned[i].q_NB.coeffs()) << "aircraft " << i;
    EXPECT_EQ(ref[i].v_B_m_s, tuned[i].v_B_m_s) << "aircraft " << i;
    EXPECT_EQ(ref[i].w_B_rad_s, tuned[i].w_B_rad_s) << "aircraft " << i;
  }
  // The run did move: 480 substeps at ~60 m/s north (guards against a vacuous comparison).
  EXPECT_GT(ref[0].p_N_m.x(), 50.0);
}

// A 1 m cube dropped 0.5 m onto a static ground box settles at its half height
// in both worlds (truth: the default world, and the geometry: z = 0.5 m + the
// penetration Bullet allows, the same in both).
double settle(bool settings) {
  Bullet b;
  if (settings) plugin::apply_aircraft_world_settings(b.world);
  b.world.setGravity(btVector3(0, 0, -kG0));
  btBoxShape ground_shape(btVector3(50, 50, 1));
  btRigidBody ground(0.0, nullptr, &ground_shape);
  ground.setWorldTransform(btTransform(btQuaternion::getIdentity(), btVector3(0, 0, -1)));
  b.world.addRigidBody(&ground);
  btBoxShape cube(btVector3(0.5, 0.5, 0.5));
  btVector3 inertia;
  cube.calculateLocalInertia(10.0, inertia);
  btRigidBody::btRigidBodyConstructionInfo info(10.0, nullptr, &cube, inertia);
  info.m_startWorldTransform = btTransform(btQuaternion::getIdentity(), btVector3(0, 0, 1.0));
  btRigidBody body(info);
  body.forceActivationState(DISABLE_DEACTIVATION);
  b.world.addRigidBody(&body);
  for (int k = 0; k < 240; ++k) b.world.stepSimulation(1.0 / 240, 1, 1.0 / 240);
  const double z = body.getWorldTransform().getOrigin().z();
  b.world.removeRigidBody(&body);
  b.world.removeRigidBody(&ground);
  return z;
}

TEST(WorldSettings, ContactSettlesAtTheSameHeight) {
  const double z_ref = settle(false), z_tuned = settle(true);
  EXPECT_NEAR(z_ref, 0.5, 0.02);  // resting on the ground (Bullet's contact margin ~ 0.04 m)
  EXPECT_NEAR(z_tuned, z_ref, 1e-9);
}

TEST(WorldSettings, SetsTheDispatchInfoAndRejectsABadPrediction) {
  Bullet b;
  EXPECT_TRUE(b.world.getDispatchInfo().m_useContinuous);  // Bullet's default
  EXPECT_TRUE(plugin::apply_aircraft_world_settings(b.world));
  EXPECT_FALSE(b.world.getDispatchInfo().m_useContinuous);
  EXPECT_EQ(b.broadphase.getVelocityPrediction(), 1.0);
  plugin::AircraftWorldSettings bad;
  bad.dbvt_velocity_prediction = -1.0;
  EXPECT_THROW(plugin::apply_aircraft_world_settings(b.world, bad), std::invalid_argument);

  // Another broadphase: only the dispatch info is set, and the call says so.
  btDefaultCollisionConfiguration config;
  btCollisionDispatcher dispatcher(&config);
  btAxisSweep3 sweep(btVector3(-1000, -1000, -1000), btVector3(1000, 1000, 1000));
  btSequentialImpulseConstraintSolver solver;
  btDiscreteDynamicsWorld world(&dispatcher, &sweep, &solver, &config);
  EXPECT_FALSE(plugin::apply_aircraft_world_settings(world));
  EXPECT_FALSE(world.getDispatchInfo().m_useContinuous);
}

}  // namespace
