#pragma once
// A default btDiscreteDynamicsWorld (dbvt broadphase, sequential-impulse
// solver) for the plugin tests; its members outlive the world that uses them.
#include <btBulletDynamicsCommon.h>

namespace test_bullet {

struct Bullet {
  btDefaultCollisionConfiguration config;
  btCollisionDispatcher dispatcher{&config};
  btDbvtBroadphase broadphase;
  btSequentialImpulseConstraintSolver solver;
  btDiscreteDynamicsWorld world{&dispatcher, &broadphase, &solver, &config};
};

}  // namespace test_bullet
