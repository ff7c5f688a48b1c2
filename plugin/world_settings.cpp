#include "plugin/world_settings.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace plugin {

bool apply_aircraft_world_settings(btDiscreteDynamicsWorld& world, const AircraftWorldSettings& settings) {
  const double k = settings.dbvt_velocity_prediction;
  if (!std::isfinite(k) || k < 0.0)
    throw std::invalid_argument("apply_aircraft_world_settings: dbvt_velocity_prediction must be finite and >= 0, got " +
                                std::to_string(k));
  world.getDispatchInfo().m_useContinuous = settings.use_continuous;
  auto* dbvt = dynamic_cast<btDbvtBroadphase*>(world.getBroadphase());
  if (dbvt) dbvt->setVelocityPrediction(k);
  return dbvt != nullptr;
}

}  // namespace plugin
