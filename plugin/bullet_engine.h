#pragma once
// The Bullet engine: every body of a run in one btDiscreteDynamicsWorld with an
// AeroWorld; each aircraft's AircraftChain runs once per Bullet substep
// (ChainProvider). One logged step of dt is `substeps` calls of
// stepSimulation(h, 1, h), h = dt / substeps (the same motion as one
// stepSimulation(dt, substeps, h) call, without Bullet's rounding of the
// substep count). Never throws for a failing run: the logs' status says what
// happened (non-finite state, provider error, ground contact), when, and where.
#include <functional>
#include <string>
#include <vector>

#include "control/aircraft_chain.h"
#include "control/flight_log.h"
#include "control/native_engine.h"
#include "plugin/aero_world.h"

namespace plugin {

struct BulletBody {
  std::string name;
  control::AircraftChain* chain = nullptr;  ///< not owned; its mass properties are used
  aero::RigidBodyState initial;
};

struct BulletOptions : control::RunOptions {
  int substeps = 1;
  UpAxis up_axis = UpAxis::Z;
  double g_m_s2 = 9.80665;
  bool ground = false;           ///< a static ground plane at ground_altitude_m
  ContactPolicy contact = ContactPolicy::StopRun;
  GyroscopicMode gyroscopic = GyroscopicMode::ImplicitBody;
  /// Optional: called at the start of every step k = 0 .. steps (t = k dt, also
  /// the last sample) with every body's state, in the order given, before the
  /// step is simulated (cameras render from it; plugin/camera_recorder.h).
  /// Must not throw (an exception stops the run with its message as the status).
  std::function<void(double t_s, const std::vector<aero::RigidBodyState>& states)> on_step;
};

/// One log per body, in the order given; all share the run's status.
std::vector<control::FlightLog> run_bullet(const std::vector<BulletBody>& bodies, const BulletOptions& options);

}  // namespace plugin
