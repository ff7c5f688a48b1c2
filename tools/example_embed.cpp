// Embedding an aircraft in your own Bullet world (the README's quick start).
// Build target: aerobullet_example_embed; run with the path of an aircraft file.
#include <btBulletDynamicsCommon.h>

#include <iostream>
#include <memory>

#include "aero/actuator.h"
#include "aero/aircraft_loader.h"
#include "aero/coefficient_model.h"
#include "aero/trim.h"
#include "control/aircraft_chain.h"
#include "plugin/aero_world.h"
#include "plugin/chain_provider.h"

int main(int argc, char** argv) {
  const std::string file = argc > 1 ? argv[1] : "worlds/aircraft/navion.yaml";
  // Your world, as you already have it.
  btDefaultCollisionConfiguration config;
  btCollisionDispatcher dispatcher(&config);
  btDbvtBroadphase broadphase;
  btSequentialImpulseConstraintSolver solver;
  btDiscreteDynamicsWorld world(&dispatcher, &broadphase, &solver, &config);

  // 1. The aircraft, its aero model, and its trim.
  const aero::Aircraft ac = aero::load_aircraft(file);
  auto model = std::make_shared<aero::CoefficientModel>(ac);
  aero::SixDofParams params;
  params.mass = ac.mass;
  aero::TrimRequest request = aero::reference_trim_request(ac);  // the file's speed, level flight
  request.altitude_m = 1000.0;  // trimmed where it will fly: the air's density is the altitude's
  const aero::TrimResult trim = aero::trim(ac, *model, params, request);
  if (!trim.converged) {
    std::cerr << trim.message << "\n";
    return 1;
  }
  // 2. The per-step chain: commands (here open loop: the trim plus a 1-deg elevator pulse; a
  //    control::CommandSource taking (t, state) closes a loop), actuators, aero.
  const aero::Controls u0 = trim.controls;
  //    The provider below shares the chain's ownership, so the chain lives as long as the aircraft.
  auto chain = std::make_shared<control::AircraftChain>(model, params,
                                                        aero::ActuatorSet(ac, {0.05, 0.05, 0.05, 0.5}, u0),
                                                        control::OpenLoopCommand([u0](double t) {
                                                          aero::Controls u = u0;
                                                          if (t > 1.0 && t < 2.0) u.delta_e_rad -= 1.0 * M_PI / 180;
                                                          return u;
                                                        }));
  // 3. Attach the plugin to the world (Z up) and add the aircraft at its trim point
  //    (p_N = (0, 0, -1000 m): above the origin at the trim's altitude).
  plugin::AeroWorld aero_world(world, plugin::UpAxis::Z);
  const int id = aero_world.add_aircraft(ac.mass, trim.point.state, std::make_shared<plugin::ChainProvider>(chain));

  // 4. Step your world as usual; any dt / substeps is correct.
  for (int i = 0; i < 600; ++i) {
    world.stepSimulation(1.0 / 60, 4, 1.0 / 240);
    if (!aero_world.status().ok) {
      std::cerr << aero_world.status().reason << "\n";
      return 1;
    }
  }
  const aero::RigidBodyState s = aero_world.state(id);
  std::cout << "after 10 s: altitude " << s.altitude_m() << " m, airspeed " << s.v_B_m_s.norm() << " m/s\n";
  aero_world.remove_aircraft(id);
  return 0;
}
