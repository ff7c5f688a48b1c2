#include "plugin/aero_world.h"

#include <algorithm>
#include <functional>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <utility>

#include "plugin/aero_world_registry.h"
#include "plugin/body_state_reader.h"

namespace plugin {

namespace {

// Bullet 3.24 has no getter for the pre-tick callback. A pointer to the
// protected member, formed through a derived class, reads it legally.
struct PreTickSlot : btDynamicsWorld {
  static btInternalTickCallback get(const btDynamicsWorld& w) { return w.*(&PreTickSlot::m_internalPreTickCallback); }
};

}  // namespace

using detail::read_state;

const char* to_string(GyroscopicMode mode) {
  switch (mode) {
    case GyroscopicMode::ImplicitBody: return "implicit_body";
    case GyroscopicMode::ImplicitWorld: return "implicit_world";
    case GyroscopicMode::Explicit: return "explicit";
    case GyroscopicMode::None: return "none";
  }
  return "?";
}

AeroWorld::AeroWorld(btDiscreteDynamicsWorld& world, UpAxis up, double g_m_s2, bool set_world_gravity)
    : world_(world), frame_(up), g_m_s2_(g_m_s2) {
  if (!std::isfinite(g_m_s2) || g_m_s2 < 0.0)
    throw std::invalid_argument("AeroWorld: gravity must be finite and >= 0 m/s^2, got " + std::to_string(g_m_s2));
  detail::register_aero_world(world, *this);
  chained_ = PreTickSlot::get(world);
  world.setInternalTickCallback(&AeroWorld::pre_tick, world.getWorldUserInfo(), true);
  if (set_world_gravity) {
    saved_world_gravity_ = world.getGravity();
    world_gravity_set_ = true;
    world.setGravity(frame_.gravity_world(g_m_s2));
  }
}

AeroWorld::~AeroWorld() {
  for (auto& [id, a] : aircraft_) detach(a);
  aircraft_.clear();
  hot_.clear();
  // After the detaching: a user's body that followed the world's gravity
  // follows it back to the world's own.
  if (world_gravity_set_) world_.setGravity(saved_world_gravity_);
  if (callback_installed()) world_.setInternalTickCallback(chained_, world_.getWorldUserInfo(), true);
  detail::unregister_aero_world(*this);
}

bool AeroWorld::callback_installed() const { return PreTickSlot::get(world_) == &AeroWorld::pre_tick; }

// Bullet has one pre-tick slot: a callback set over AeroWorld's switches every
// aircraft's wrench off without a word, so the status reports it when read.
const RunStatus& AeroWorld::status() const {
  if (status_.ok && !callback_installed()) {
    status_.ok = false;
    status_.reason =
        "AeroWorld: the world's pre-tick callback was replaced (btDynamicsWorld::setInternalTickCallback with "
        "isPreTick); no aircraft has had its wrench since; call reinstall_pre_tick(), and give your callback to "
        "set_chained_pre_tick()";
    status_.t_s = t_s_;
    status_.aircraft_id = -1;
    status_.other_body = -1;
  }
  return status_;
}

void AeroWorld::clear_status() {
  guard_not_stepping("clear_status");
  status_ = RunStatus{};
  fail_substep_ = -1;
  fail_rank_ = 0;
}

void AeroWorld::reinstall_pre_tick() {
  guard_not_stepping("reinstall_pre_tick");
  if (callback_installed()) return;
  chained_ = PreTickSlot::get(world_);
  world_.setInternalTickCallback(&AeroWorld::pre_tick, world_.getWorldUserInfo(), true);
}

void AeroWorld::guard_not_stepping(const char* what) const {
  if (in_step_) throw std::logic_error(std::string("AeroWorld::") + what + " called inside stepSimulation");
}

void AeroWorld::refresh_tables() {
  if (!tables_stale_) return;
  rebuild_hot();
  tables_stale_ = false;
}

void AeroWorld::rebuild_hot() {
  // Built aside and swapped in, so a std::bad_alloc leaves the old tables whole.
  std::vector<Hot> hot;
  hot.reserve(aircraft_.size());
  std::vector<const void*> keys;  // provisional group g (before the renumbering below): key keys[g]
  std::vector<Eigen::Matrix3d> R_BP;
  for (auto& [id, a] : aircraft_) {  // ascending id, like the map
    Hot h;
    h.body = a.body;
    h.provider = a.provider.get();
    h.id = id;
    if (a.q_BP.coeffs() != Eigen::Quaterniond::Identity().coeffs()) {
      h.principal = static_cast<int>(R_BP.size());
      R_BP.push_back(a.q_BP.normalized().toRotationMatrix());
    }
    if (const void* key = h.provider->batch_key()) {
      const auto it = std::find(keys.begin(), keys.end(), key);
      h.group = static_cast<int>(it - keys.begin());
      if (it == keys.end()) keys.push_back(key);
    }
    hot.push_back(h);
  }
  // A key held by one aircraft only: that aircraft takes wrench_B (its batch
  // of one would skip the kernel anyway, after the lane copies), and the
  // other groups are renumbered in order.
  std::vector<int> members(keys.size(), 0), renumbered(keys.size(), -1);
  for (const Hot& h : hot)
    if (h.group >= 0) ++members[static_cast<size_t>(h.group)];
  int groups = 0;
  for (size_t g = 0; g < keys.size(); ++g)
    if (members[g] > 1) renumbered[g] = groups++;
  for (Hot& h : hot)
    if (h.group >= 0) h.group = renumbered[static_cast<size_t>(h.group)];
  std::vector<PendingBatch> batches(static_cast<size_t>(groups));
  std::vector<std::pair<const btCollisionObject*, const Aircraft*>> by_body;
  by_body.reserve(aircraft_.size());
  for (const auto& [id, a] : aircraft_) by_body.emplace_back(a.body, &a);
  std::sort(by_body.begin(), by_body.end(), [](const auto& x, const auto& y) {
    return std::less<const btCollisionObject*>()(x.first, y.first);
  });
  hot_.swap(hot);
  batches_.swap(batches);
  by_body_.swap(by_body);
  R_BP_.swap(R_BP);
}

std::vector<int> AeroWorld::aircraft_ids() const {
  std::vector<int> ids;
  for (const auto& [id, a] : aircraft_) ids.push_back(id);
  return ids;
}

const AeroWorld::Aircraft& AeroWorld::get(int id) const {
  auto it = aircraft_.find(id);
  if (it == aircraft_.end()) throw std::out_of_range("AeroWorld: no aircraft " + std::to_string(id));
  return it->second;
}

btRigidBody& AeroWorld::body(int id) const { return *get(id).body; }
const Eigen::Quaterniond& AeroWorld::q_BP(int id) const { return get(id).q_BP; }
aero::RigidBodyState AeroWorld::state(int id) const {
  const Aircraft& a = get(id);
  return read_state(frame_, *a.body, a.q_BP).rigid_body_state();
}

void AeroWorld::fail(const std::string& reason, int id, int other) {
  if (!status_.ok) return;
  status_.ok = false;
  status_.reason = reason;
  status_.t_s = t_s_;
  status_.aircraft_id = id;
  status_.other_body = other;
}

const AeroWorld::Aircraft* AeroWorld::aircraft_of(const btCollisionObject* body) const {
  const auto it = std::lower_bound(by_body_.begin(), by_body_.end(), body, [](const auto& entry, const auto* b) {
    return std::less<const btCollisionObject*>()(entry.first, b);
  });
  return it != by_body_.end() && it->first == body ? it->second : nullptr;
}

// Each manifold's two bodies are looked up among the aircraft (a sorted table,
// so the scan is O(manifolds log aircraft)); of two aircraft in one
// manifold the lower id is tested first.
void AeroWorld::check_contacts() {
  if (!status_.ok) return;
  refresh_tables();
  btDispatcher* d = world_.getDispatcher();
  for (int i = 0; i < d->getNumManifolds(); ++i) {
    const btPersistentManifold* m = d->getManifoldByIndexInternal(i);
    // A body without contact response (a trigger volume) is passed through,
    // not touched: Bullet keeps its manifold but never resolves it.
    if (!m->getBody0()->hasContactResponse() || !m->getBody1()->hasContactResponse()) continue;
    const Aircraft* pair[2] = {aircraft_of(m->getBody0()), aircraft_of(m->getBody1())};
    if (pair[0] && pair[1] && pair[1]->id < pair[0]->id) std::swap(pair[0], pair[1]);
    for (const Aircraft* a : pair) {
      if (!a || a->options.contact != ContactPolicy::StopRun) continue;
      const btCollisionObject* other = m->getBody0() == a->body ? m->getBody1() : m->getBody0();
      bool touching = false;
      for (int k = 0; k < m->getNumContacts() && !touching; ++k)
        touching = m->getContactPoint(k).getDistance() <= a->options.contact_distance_m;
      if (!touching) continue;
      std::string what = "body " + std::to_string(other->getWorldArrayIndex());
      if (const Aircraft* o = aircraft_of(other)) what = "aircraft " + std::to_string(o->id) + " (" + what + ")";
      if (other->isStaticObject()) what += " (static)";
      std::ostringstream os;
      os << "aircraft " << a->id << " touched " << what << " at t = " << t_s_ << " s, altitude "
         << read_state(frame_, *a->body, a->q_BP).altitude_m() << " m";
      fail(os.str(), a->id, other->getWorldArrayIndex());
      return;
    }
  }
}

}  // namespace plugin
