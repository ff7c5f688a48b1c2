#pragma once
// Which AeroWorld serves which Bullet world: AeroWorld's pre-tick callback
// finds itself here by the world's address, since the world's one user
// pointer stays the user's (plugin/aero_world.h, "The pre-tick callback slot").
#include <btBulletDynamicsCommon.h>

namespace plugin {
class AeroWorld;
}

namespace plugin::detail {

/// Records `self` for `world`; throws std::logic_error if `world` already has one.
void register_aero_world(const btDynamicsWorld& world, AeroWorld& self);
/// Forgets `self` (every world it was recorded for).
void unregister_aero_world(const AeroWorld& self);
/// The AeroWorld of `world`, or nullptr. Takes no lock unless the registry
/// changed since this thread's last lookup (a per-thread cache, revalidated
/// by a generation count).
AeroWorld* find_aero_world(const btDynamicsWorld* world);

}  // namespace plugin::detail
