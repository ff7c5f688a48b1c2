#pragma once
// Bullet settings that make a world of many fast aircraft cheaper to step,
// for the user to apply to THEIR world (AeroWorld never changes them itself).
// None changes the integration (forces, velocities, positions: bit for bit
// the same trajectories, tests/plugin/world_settings_test.cpp); they change
// only how early the broadphase finds pairs and what Bullet does for
// rendering. Measured (tests/bench/bullet_bench.cpp, README "Measured
// figures"): plain Bullet and Bullet with the plugin both get faster, and the
// benchmarks report the ratio with the same settings on both sides.
//
//   1. btDbvtBroadphase velocity prediction (btDbvtBroadphase::
//      setVelocityPrediction). Bullet's default 0 fattens a leaf by only
//      gDbvtMargin = 0.05 m, so a body moving more than that per substep
//      (an aircraft at 50 m/s and 240 Hz moves 0.2 m) re-inserts its leaf
//      and queries both trees in EVERY substep. With prediction k the leaf
//      is also stretched by k times the body's half extent in its direction
//      of motion, so it is re-inserted only every ~k * half extent / (v dt)
//      substeps. Cost: the broadphase reports pairs up to that much earlier;
//      the narrowphase then finds no contact points until the bodies are
//      within the contact threshold, so contacts, and the forces they give,
//      are the same.
//   2. dispatchInfo.m_useContinuous = false. With it true (Bullet's default)
//      every dynamic body's AABB is the union of its boxes at the current and
//      the predicted pose (a second getAabb per body and substep), needed
//      only for continuous collision detection (btRigidBody::
//      setCcdMotionThreshold > 0), which AeroWorld's bodies do not use.
//      Do not apply it if any body of the world relies on CCD.
//   3. (Per body, not here) no btMotionState: AircraftOptions::motion_state =
//      false, or a body made with a null motion state for attach_aircraft.
//      Bullet then skips synchronizeMotionStates (an interpolated transform
//      per body and stepSimulation call, for rendering between substeps).
#include <btBulletDynamicsCommon.h>

namespace plugin {

struct AircraftWorldSettings {
  /// Passed to btDbvtBroadphase::setVelocityPrediction (>= 0). Ignored, and
  /// left as it is, when the world's broadphase is not a btDbvtBroadphase.
  double dbvt_velocity_prediction = 1.0;
  bool use_continuous = false;  ///< dispatchInfo.m_useContinuous (see 2.)
};

/// Applies `settings` to `world` (see the header comment). Returns true when
/// the broadphase is a btDbvtBroadphase (the prediction was set). Throws
/// std::invalid_argument for a negative or non-finite prediction.
bool apply_aircraft_world_settings(btDiscreteDynamicsWorld& world, const AircraftWorldSettings& settings = {});

}  // namespace plugin
