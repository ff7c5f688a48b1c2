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

constexpr int kGyroBits =
    BT_ENABLE_GYROSCOPIC_FORCE_EXPLICIT | BT_ENABLE_GYROSCOPIC_FORCE_IMPLICIT_WORLD | BT_ENABLE_GYROSCOPIC_FORCE_IMPLICIT_BODY;

int gyro_flag(GyroscopicMode mode) {
  switch (mode) {
    case GyroscopicMode::ImplicitBody: return BT_ENABLE_GYROSCOPIC_FORCE_IMPLICIT_BODY;
    case GyroscopicMode::ImplicitWorld: return BT_ENABLE_GYROSCOPIC_FORCE_IMPLICIT_WORLD;
    case GyroscopicMode::Explicit: return BT_ENABLE_GYROSCOPIC_FORCE_EXPLICIT;
    case GyroscopicMode::None: return 0;
  }
  return BT_ENABLE_GYROSCOPIC_FORCE_IMPLICIT_BODY;
}

// Solid uniform box with principal moments I_P: I_x = m/3 (b^2 + c^2), cyclic.
Eigen::Vector3d equivalent_box(double m, const Eigen::Vector3d& I) {
  Eigen::Vector3d h(I.y() + I.z() - I.x(), I.x() + I.z() - I.y(), I.x() + I.y() - I.z());
  h = (h * (1.5 / m)).cwiseMax(0.0).cwiseSqrt();
  return h.cwiseMax(0.01 * h.maxCoeff());
}

}  // namespace

using detail::finite;
using detail::read_state;
using detail::vec;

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
  if (set_world_gravity) world.setGravity(frame_.gravity_world(g_m_s2));
}

AeroWorld::~AeroWorld() {
  for (auto& [id, a] : aircraft_) detach(a);
  aircraft_.clear();
  hot_.clear();
  if (callback_installed()) world_.setInternalTickCallback(chained_, world_.getWorldUserInfo(), true);
  detail::unregister_aero_world(*this);
}

bool AeroWorld::callback_installed() const { return PreTickSlot::get(world_) == &AeroWorld::pre_tick; }

void AeroWorld::guard_not_stepping(const char* what) const {
  if (in_step_) throw std::logic_error(std::string("AeroWorld::") + what + " called inside stepSimulation");
}

int AeroWorld::add_aircraft(const aero::MassProperties& mass, const aero::RigidBodyState& initial,
                            std::shared_ptr<WrenchProvider> provider, const AircraftOptions& options) {
  guard_not_stepping("add_aircraft");
  if (!provider) throw std::invalid_argument("AeroWorld::add_aircraft: null wrench provider");
  if (!std::isfinite(mass.mass_kg) || !(mass.mass_kg > 0.0))
    throw std::invalid_argument("AeroWorld::add_aircraft: mass must be finite and > 0 kg, got " +
                                std::to_string(mass.mass_kg));
  if (!finite(initial) || initial.q_NB.norm() < 1e-12)
    throw std::invalid_argument("AeroWorld::add_aircraft: initial state is not finite (or q_NB is zero)");
  const PrincipalAxes axes = principal_axes(mass);  // throws for a bad inertia

  Aircraft a;
  a.q_BP = axes.q_BP;
  btCollisionShape* shape = options.shape;
  if (!shape) {
    Eigen::Vector3d h = options.box_half_extents_P_m;
    if (h.isZero(0.0)) h = equivalent_box(mass.mass_kg, axes.I_P_kg_m2);
    if (!h.allFinite() || !(h.minCoeff() > 0.0))
      throw std::invalid_argument("AeroWorld::add_aircraft: box half extents must be finite and > 0 m, got " + vec(h));
    a.owned_shape = std::make_unique<btBoxShape>(as_bt(h));
    shape = a.owned_shape.get();
  }
  const Eigen::Quaterniond q_NB = initial.q_NB.normalized();
  const btTransform T_U = frame_.world_transform(initial.p_N_m, q_NB, axes.q_BP);
  if (options.motion_state) a.owned_motion = std::make_unique<btDefaultMotionState>(T_U);
  btRigidBody::btRigidBodyConstructionInfo info(mass.mass_kg, a.owned_motion.get(), shape, bullet_local_inertia(axes));
  info.m_startWorldTransform = T_U;  // used when there is no motion state
  a.owned_body = std::make_unique<btRigidBody>(info);
  a.body = a.owned_body.get();
  a.body->setLinearVelocity(frame_.body_to_world(initial.v_B_m_s, q_NB));
  a.body->setAngularVelocity(frame_.body_to_world(initial.w_B_rad_s, q_NB));
  a.body->setInterpolationLinearVelocity(a.body->getLinearVelocity());
  a.body->setInterpolationAngularVelocity(a.body->getAngularVelocity());
  a.provider = std::move(provider);
  a.options = options;
  a.options.shape = shape;
  const int id = attach(std::move(a));
  world_.addRigidBody(aircraft_.at(id).body);  // after attach(): BT_DISABLE_WORLD_GRAVITY keeps our gravity
  return id;
}

int AeroWorld::attach_aircraft(btRigidBody& body, const Eigen::Quaterniond& q_BP,
                               std::shared_ptr<WrenchProvider> provider, const AircraftOptions& options) {
  guard_not_stepping("attach_aircraft");
  if (!provider) throw std::invalid_argument("AeroWorld::attach_aircraft: null wrench provider");
  if (body.isStaticOrKinematicObject())
    throw std::invalid_argument("AeroWorld::attach_aircraft: the body is static or kinematic (needs mass > 0)");
  for (const auto& [id, a] : aircraft_)
    if (a.body == &body)
      throw std::invalid_argument("AeroWorld::attach_aircraft: the body is already aircraft " + std::to_string(id));
  if (!q_BP.coeffs().allFinite() || q_BP.norm() < 1e-12)
    throw std::invalid_argument("AeroWorld::attach_aircraft: q_BP is not a finite non-zero quaternion");
  Aircraft a;
  a.body = &body;
  a.q_BP = q_BP.normalized();
  a.provider = std::move(provider);
  a.options = options;
  a.options.shape = body.getCollisionShape();
  a.saved_flags = body.getFlags();
  a.saved_activation = body.getActivationState();
  a.saved_gravity = body.getGravity();
  return attach(std::move(a));
}

int AeroWorld::attach_aircraft(btRigidBody& body, const aero::MassProperties& mass,
                               std::shared_ptr<WrenchProvider> provider, const AircraftOptions& options) {
  guard_not_stepping("attach_aircraft");
  const PrincipalAxes axes = principal_axes(mass);  // throws for bad mass properties
  const double inv_mass = body.getInvMass();
  const auto off = [](double have, double want) { return !(std::abs(have - want) <= 1e-9 * std::abs(want)); };
  if (off(inv_mass, 1.0 / mass.mass_kg)) {
    std::ostringstream m;
    m << "AeroWorld::attach_aircraft: the body's mass " << (inv_mass > 0 ? 1.0 / inv_mass : 0.0)
      << " kg is not the aircraft's " << mass.mass_kg
      << " kg (the wrench is computed for the aircraft, Bullet divides by the body's)";
    throw std::invalid_argument(m.str());
  }
  const btVector3 I_body = body.getLocalInertia();
  for (int i = 0; i < 3; ++i) {
    if (off(I_body[i], axes.I_P_kg_m2(i))) {
      std::ostringstream m;
      m << "AeroWorld::attach_aircraft: the body's principal inertia (" << I_body.x() << ", " << I_body.y() << ", "
        << I_body.z() << ") kg m^2 is not the aircraft's (" << axes.I_P_kg_m2.x() << ", " << axes.I_P_kg_m2.y()
        << ", " << axes.I_P_kg_m2.z() << ") in principal axes P (plugin/principal_axes.h: build the body with "
        << "bullet_local_inertia(principal_axes(mass)))";
      throw std::invalid_argument(m.str());
    }
  }
  return attach_aircraft(body, axes.q_BP, std::move(provider), options);
}

int AeroWorld::attach(Aircraft a) {
  btRigidBody& b = *a.body;
  b.setFlags((b.getFlags() & ~kGyroBits) | gyro_flag(a.options.gyroscopic) | BT_DISABLE_WORLD_GRAVITY);
  b.setGravity(frame_.gravity_world(g_m_s2_));
  b.forceActivationState(DISABLE_DEACTIVATION);
  const int id = next_id_++;
  a.id = id;
  aircraft_.emplace(id, std::move(a));
  tables_stale_ = true;
  return id;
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

void AeroWorld::detach(Aircraft& a) {
  if (a.owned_body) {
    if (a.body->isInWorld()) world_.removeRigidBody(a.body);
    return;
  }
  btRigidBody& b = *a.body;
  b.setFlags(a.saved_flags);
  b.setGravity((a.saved_flags & BT_DISABLE_WORLD_GRAVITY) ? a.saved_gravity : world_.getGravity());
  // The saved state unless it was sleep: a body parked asleep, then flown, would
  // be put back to sleep in mid-air, and Bullet would freeze it there.
  const int saved = a.saved_activation;
  const bool was_asleep = saved == ISLAND_SLEEPING || saved == WANTS_DEACTIVATION;
  b.forceActivationState(was_asleep ? ACTIVE_TAG : saved);
  b.activate(true);  // also restarts the deactivation timer
}

void AeroWorld::remove_aircraft(int id) {
  guard_not_stepping("remove_aircraft");
  auto it = aircraft_.find(id);
  if (it == aircraft_.end()) throw std::out_of_range("AeroWorld::remove_aircraft: no aircraft " + std::to_string(id));
  detach(it->second);
  aircraft_.erase(it);
  tables_stale_ = true;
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
