#include "plugin/bullet_engine.h"

#include <exception>
#include <memory>
#include <string>

#include "plugin/chain_provider.h"

namespace plugin {

std::vector<control::FlightLog> run_bullet(const std::vector<BulletBody>& bodies, const BulletOptions& o) {
  btDefaultCollisionConfiguration config;
  btCollisionDispatcher dispatcher(&config);
  btDbvtBroadphase broadphase;
  btSequentialImpulseConstraintSolver solver;
  btDiscreteDynamicsWorld world(&dispatcher, &broadphase, &solver, &config);

  std::unique_ptr<btStaticPlaneShape> ground_shape;
  std::unique_ptr<btRigidBody> ground_body;
  std::vector<control::FlightLog> logs;
  std::vector<int> ids;
  {
    AeroWorld aw(world, o.up_axis, o.g_m_s2);
    if (o.ground) {
      const btVector3 up = aw.frame().to_world(Eigen::Vector3d(0, 0, -1));
      ground_shape = std::make_unique<btStaticPlaneShape>(up, o.ground_altitude_m);
      btRigidBody::btRigidBodyConstructionInfo info(0.0, nullptr, ground_shape.get());
      ground_body = std::make_unique<btRigidBody>(info);
      world.addRigidBody(ground_body.get());
    }
    for (const BulletBody& b : bodies) {
      AircraftOptions ao;
      ao.contact = o.contact;
      ao.gyroscopic = o.gyroscopic;
      ids.push_back(aw.add_aircraft(b.chain->constants().params.mass, b.initial,
                                    std::make_shared<ChainProvider>(ChainProvider::unowned(*b.chain)), ao));
      logs.push_back({b.name, "bullet", {}, {}, {}, {}});
      logs.back().samples.reserve(static_cast<size_t>(o.steps / std::max(o.log_every, 1) + 2));  // no 2x growth
    }
    const double h = o.dt_s / o.substeps;
    const int every = std::max(o.log_every, 1);
    control::RunStatus status;
    for (long k = 0; k <= o.steps && status.ok; ++k) {
      const double t = static_cast<double>(k) * o.dt_s;
      if (o.progress && k % std::max(o.progress_every, 1L) == 0) o.progress(t);
      if (o.stop_requested && o.stop_requested()) {
        status = {false, std::string(control::kInterruptedReason), t};
        break;
      }
      std::vector<aero::RigidBodyState> before;
      for (size_t i = 0; i < bodies.size(); ++i) {
        before.push_back(aw.state(ids[i]));
        std::string bad = control::check_state(before.back(), o.ground ? o.ground_altitude_m : -1e300);
        if (bad.empty()) bad = bodies[i].chain->check_guards(t, before.back());
        if (!bad.empty() && status.ok) status = {false, bodies[i].name + ": " + bad, t};
      }
      if (!status.ok) break;
      if (o.on_step) {
        try {
          o.on_step(t, before);
        } catch (const std::exception& e) {
          status = {false, std::string("step observer: ") + e.what(), t};
          break;
        }
      }
      // One substep per stepSimulation call: Bullet's own substep count,
      // int(dt / (dt / n)), rounds to n - 1 for some (dt, n) and would drop a substep.
      // The sample at t: the state before the step and the deflections held in its
      // first substep (exactly what the native engine logs at the same substep).
      for (int j = 0; j < (k < o.steps ? o.substeps : 0); ++j) {
        world.stepSimulation(h, 1, h);
        if (j == 0 && k % every == 0) {
          for (size_t i = 0; i < bodies.size(); ++i) {
            logs[i].samples.push_back(control::make_sample(t, before[i], bodies[i].chain->deflections(),
                                                           bodies[i].chain->constants().params));
          }
        }
      }
      aw.check_contacts();
      if (k == o.steps && k % every == 0) {
        for (size_t i = 0; i < bodies.size(); ++i) {
          bodies[i].chain->begin_step(t, h, before[i]);
          logs[i].samples.push_back(control::make_sample(t, before[i], bodies[i].chain->deflections(),
                                                         bodies[i].chain->constants().params));
        }
      }
      if (!aw.status().ok) {
        const RunStatus& a = aw.status();
        std::string reason = a.reason;
        for (size_t i = 0; i < bodies.size(); ++i) {
          if (ids[i] != a.aircraft_id) continue;
          reason = bodies[i].name + ": " +
                   (ground_body && a.other_body == ground_body->getWorldArrayIndex()
                        ? "ground contact: touched the ground plane at altitude " +
                              std::to_string(o.ground_altitude_m) + " m (" + a.reason + ")"
                        : a.reason);
        }
        status = {false, reason, a.t_s};
      }
    }
    for (size_t i = 0; i < logs.size(); ++i) {
      logs[i].status = status;
      logs[i].warnings = bodies[i].chain->warnings();
    }
    for (int id : ids) aw.remove_aircraft(id);
  }
  if (ground_body) world.removeRigidBody(ground_body.get());
  return logs;
}

}  // namespace plugin
