#include "plugin/aero_world_registry.h"

#include <algorithm>
#include <atomic>
#include <mutex>
#include <stdexcept>
#include <utility>
#include <vector>

namespace plugin::detail {

namespace {

std::mutex& registry_mutex() {
  static std::mutex m;
  return m;
}
std::vector<std::pair<const btDynamicsWorld*, AeroWorld*>>& registry() {
  static std::vector<std::pair<const btDynamicsWorld*, AeroWorld*>> r;
  return r;
}
// Bumped (under the mutex) on every registry change. A thread's cached
// (world -> AeroWorld) pair is valid while the count is the one it was read at.
std::atomic<unsigned long long> registry_generation{1};
struct RegistryCache {
  unsigned long long generation = 0;
  const btDynamicsWorld* world = nullptr;
  AeroWorld* self = nullptr;
};
thread_local RegistryCache registry_cache;

}  // namespace

void register_aero_world(const btDynamicsWorld& world, AeroWorld& self) {
  std::lock_guard<std::mutex> lock(registry_mutex());
  for (const auto& e : registry())
    if (e.first == &world) throw std::logic_error("AeroWorld: this btDiscreteDynamicsWorld already has an AeroWorld");
  registry().emplace_back(&world, &self);
  registry_generation.fetch_add(1, std::memory_order_release);
}

void unregister_aero_world(const AeroWorld& self) {
  std::lock_guard<std::mutex> lock(registry_mutex());
  auto& r = registry();
  r.erase(std::remove_if(r.begin(), r.end(), [&self](const auto& e) { return e.second == &self; }), r.end());
  registry_generation.fetch_add(1, std::memory_order_release);
}

AeroWorld* find_aero_world(const btDynamicsWorld* world) {
  RegistryCache& c = registry_cache;
  const unsigned long long gen = registry_generation.load(std::memory_order_acquire);
  if (c.generation != gen || c.world != world) {
    std::lock_guard<std::mutex> lock(registry_mutex());
    c.generation = registry_generation.load(std::memory_order_relaxed);
    c.world = world;
    c.self = nullptr;
    for (const auto& e : registry())
      if (e.first == world) c.self = e.second;
  }
  return c.self;
}

}  // namespace plugin::detail
