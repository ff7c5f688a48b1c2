#pragma once
// The F-4C of worlds/aircraft/f4c.yaml (thesis example 5.4, Cook form),
// trimmed at its reference condition, for the controller tests.
#include <memory>

#include "aero/aircraft_loader.h"
#include "aero/linearize.h"
#include "aero/perturbation_model.h"
#include "aero/trim.h"
#include "control/controller_factory.h"

namespace test_f4c {

struct F4c {
  aero::Aircraft ac = aero::load_aircraft(AEROBULLET_SOURCE_DIR "/worlds/aircraft/f4c.yaml");
  std::shared_ptr<const aero::AeroModel> model = std::make_shared<aero::PerturbationModel>(ac, 9.80665);
  aero::SixDofParams params = [this] {
    aero::SixDofParams p;
    p.mass = ac.mass;
    return p;
  }();
  aero::TrimResult trim = aero::trim(ac, *model, params, aero::reference_trim_request(ac));
  aero::LinearModel full = aero::linearize(*model, aero::RigidBodyConstants(params), trim.point);
};

inline const F4c& f4c() {
  static const F4c f;
  return f;
}

/// The controller context of the trimmed F-4C for an engine step dt.
inline control::ControllerContext context(double dt_s) {
  control::ControllerContext cc;
  cc.model = f4c().model.get();
  cc.params = f4c().params;
  cc.trim = f4c().trim.point;
  cc.engine_dt_s = dt_s;
  return cc;
}

}  // namespace test_f4c
