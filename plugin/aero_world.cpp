#include "plugin/aero_world.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <mutex>
#include <sstream>
#include <stdexcept>
#include <utility>

namespace plugin {

namespace {

// Bullet 3.24 has no getter for the pre-tick callback. A pointer to the
// protected member, formed through a derived class, reads it legally.
struct PreTickSlot : btDynamicsWorld {
  static btInternalTickCallback get(const btDynamicsWorld& w) { return w.*(&PreTickSlot::m_internalPreTickCallback); }
};

// Which AeroWorld serves which Bullet world (the world user pointer stays the user's).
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

// x * 0 is 0 for a finite x and NaN for an infinite or NaN x, so a sum of
// such products is NaN exactly when a term is not finite (no branch per term).
bool finite(const aero::RigidBodyState& x) {
  const double z = (x.p_N_m * 0.0).sum() + (x.q_NB.coeffs() * 0.0).sum() + (x.v_B_m_s * 0.0).sum() +
                   (x.w_B_rad_s * 0.0).sum();
  return z == z;
}
// R_NB is not tested itself: column i of R_UB (R_NB is a signed permutation
// of its rows) enters v_B(i) = sum_j R_UB(j, i) v_U(j), and a non-finite entry
// makes that sum non-finite whatever v_U is (inf * 0 = NaN, inf * v = +-inf,
// NaN * v = NaN). So finite p, v_B, w_B imply a finite R_NB.
bool finite(const BodyState& x) {
  const double z = (x.p_N_m * 0.0).sum() + (x.v_B_m_s * 0.0).sum() + (x.w_B_rad_s * 0.0).sum();
  return z == z;
}
bool finite(const Wrench& w) {
  const double z = (w.F_B_N * 0.0).sum() + (w.M_B_N_m * 0.0).sum();
  return z == z;
}

// btMatrix3x3 (rows) to Eigen.
Eigen::Matrix3d basis_of(const btMatrix3x3& m) {
  Eigen::Matrix3d R;
  R << m[0][0], m[0][1], m[0][2], m[1][0], m[1][1], m[1][2], m[2][0], m[2][1], m[2][2];
  return R;
}

std::string vec(const Eigen::Vector3d& v) {
  std::ostringstream os;
  os.precision(6);
  os << "(" << v.x() << ", " << v.y() << ", " << v.z() << ")";
  return os.str();
}

// The state of a body from its Bullet transform (p_U, R_UP) and velocities
// (in U): R_UB = R_UP R_BP^T (R_BP nullptr: identity, Ixz = 0), returned for
// the forces; R_NB = R_NU R_UB, column by column with the exact WorldFrame::
// to_ned; v_B = R_UB^T v_U, w_B = R_UB^T w_U. No quaternion is formed.
BodyState read_state(const WorldFrame& f, const btRigidBody& b, const Eigen::Matrix3d* R_BP, Eigen::Matrix3d& R_UB) {
  BodyState x;
  const btTransform& T = b.getWorldTransform();
  x.p_N_m = f.position_to_ned(T.getOrigin());
  R_UB = basis_of(T.getBasis());  // R_UP
  if (R_BP) R_UB = (R_UB * R_BP->transpose()).eval();
  for (int i = 0; i < 3; ++i) x.R_NB.col(i) = f.to_ned(btVector3(R_UB(0, i), R_UB(1, i), R_UB(2, i)));
  const btVector3& v = b.getLinearVelocity();
  const btVector3& w = b.getAngularVelocity();
  x.v_B_m_s = R_UB.transpose() * Eigen::Vector3d(v.x(), v.y(), v.z());
  x.w_B_rad_s = R_UB.transpose() * Eigen::Vector3d(w.x(), w.y(), w.z());
  return x;
}

BodyState read_state(const WorldFrame& f, const btRigidBody& b, const Eigen::Quaterniond& q_BP) {
  const bool identity = q_BP.coeffs() == Eigen::Quaterniond::Identity().coeffs();
  const Eigen::Matrix3d R_BP = q_BP.normalized().toRotationMatrix();
  Eigen::Matrix3d R_UB;
  return read_state(f, b, identity ? nullptr : &R_BP, R_UB);
}

// Solid uniform box with principal moments I_P: I_x = m/3 (b^2 + c^2), cyclic.
Eigen::Vector3d equivalent_box(double m, const Eigen::Vector3d& I) {
  Eigen::Vector3d h(I.y() + I.z() - I.x(), I.x() + I.z() - I.y(), I.x() + I.y() - I.z());
  h = (h * (1.5 / m)).cwiseMax(0.0).cwiseSqrt();
  return h.cwiseMax(0.01 * h.maxCoeff());
}

}  // namespace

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
  {
    std::lock_guard<std::mutex> lock(registry_mutex());
    for (const auto& e : registry())
      if (e.first == &world) throw std::logic_error("AeroWorld: this btDiscreteDynamicsWorld already has an AeroWorld");
    registry().emplace_back(&world, this);
    registry_generation.fetch_add(1, std::memory_order_release);
  }
  chained_ = PreTickSlot::get(world);
  world.setInternalTickCallback(&AeroWorld::pre_tick, world.getWorldUserInfo(), true);
  if (set_world_gravity) world.setGravity(frame_.gravity_world(g_m_s2));
}

AeroWorld::~AeroWorld() {
  for (auto& [id, a] : aircraft_) detach(a);
  aircraft_.clear();
  hot_.clear();
  if (callback_installed()) world_.setInternalTickCallback(chained_, world_.getWorldUserInfo(), true);
  std::lock_guard<std::mutex> lock(registry_mutex());
  auto& r = registry();
  r.erase(std::remove_if(r.begin(), r.end(), [this](const auto& e) { return e.second == this; }), r.end());
  registry_generation.fetch_add(1, std::memory_order_release);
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

int AeroWorld::attach(Aircraft a) {
  btRigidBody& b = *a.body;
  b.setFlags((b.getFlags() & ~kGyroBits) | gyro_flag(a.options.gyroscopic) | BT_DISABLE_WORLD_GRAVITY);
  b.setGravity(frame_.gravity_world(g_m_s2_));
  b.forceActivationState(DISABLE_DEACTIVATION);
  const int id = next_id_++;
  a.id = id;
  aircraft_.emplace(id, std::move(a));
  rebuild_hot();
  return id;
}

void AeroWorld::rebuild_hot() {
  hot_.clear();
  hot_.reserve(aircraft_.size());
  for (auto& [id, a] : aircraft_) {  // ascending id, like the map
    Hot h;
    h.body = a.body;
    h.provider = a.provider.get();
    h.id = id;
    h.principal_is_body = a.q_BP.coeffs() == Eigen::Quaterniond::Identity().coeffs();
    h.R_BP = a.q_BP.normalized().toRotationMatrix();
    hot_.push_back(h);
  }
}

void AeroWorld::detach(Aircraft& a) {
  if (a.owned_body) {
    if (a.body->isInWorld()) world_.removeRigidBody(a.body);
    return;
  }
  btRigidBody& b = *a.body;
  b.setFlags(a.saved_flags);
  b.setGravity((a.saved_flags & BT_DISABLE_WORLD_GRAVITY) ? a.saved_gravity : world_.getGravity());
  b.forceActivationState(a.saved_activation);
}

void AeroWorld::remove_aircraft(int id) {
  guard_not_stepping("remove_aircraft");
  auto it = aircraft_.find(id);
  if (it == aircraft_.end()) throw std::out_of_range("AeroWorld::remove_aircraft: no aircraft " + std::to_string(id));
  detach(it->second);
  aircraft_.erase(it);
  rebuild_hot();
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

void AeroWorld::check_contacts() {
  if (!status_.ok) return;
  btDispatcher* d = world_.getDispatcher();
  for (int i = 0; i < d->getNumManifolds(); ++i) {
    const btPersistentManifold* m = d->getManifoldByIndexInternal(i);
    for (const auto& [id, a] : aircraft_) {
      if (a.options.contact != ContactPolicy::StopRun) continue;
      const btCollisionObject* other = m->getBody0() == a.body ? m->getBody1()
                                       : m->getBody1() == a.body ? m->getBody0()
                                                                 : nullptr;
      if (!other) continue;
      bool touching = false;
      for (int k = 0; k < m->getNumContacts() && !touching; ++k)
        touching = m->getContactPoint(k).getDistance() <= a.options.contact_distance_m;
      if (!touching) continue;
      std::string what = "body " + std::to_string(other->getWorldArrayIndex());
      for (const auto& [other_id, o] : aircraft_)
        if (o.body == other) what = "aircraft " + std::to_string(other_id) + " (" + what + ")";
      if (other->isStaticObject()) what += " (static)";
      std::ostringstream os;
      os << "aircraft " << id << " touched " << what << " at t = " << t_s_
         << " s, altitude " << read_state(frame_, *a.body, a.q_BP).altitude_m() << " m";
      fail(os.str(), id, other->getWorldArrayIndex());
      return;
    }
  }
}

void AeroWorld::pre_tick(btDynamicsWorld* world, btScalar dt) {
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
  AeroWorld* self = c.self;
  if (!self) return;
  self->on_pre_tick(dt);
  if (self->chained_) self->chained_(world, dt);
}

void AeroWorld::on_pre_tick(btScalar dt) noexcept {
  in_step_ = true;
  try {
    check_contacts();
  } catch (...) {  // std::bad_alloc from a message: keep Bullet clean
    fail("AeroWorld: exception while checking contacts", -1);
  }
  // One pass over the aircraft: net force of this substep = gravity + wrench,
  // whatever was accumulated before. A failure in any aircraft zeroes the
  // wrenches of ALL aircraft in this substep: the ones already done are reset
  // to gravity only (rare path), the later ones get gravity only (!status_.ok).
  const bool ok_before = status_.ok;
  for (Hot& a : hot_) {
    btRigidBody& b = *a.body;
    if (!b.isInWorld()) continue;
    b.clearForces();
    b.applyGravity();
    if (!status_.ok) continue;
    const int id = a.id;
    try {
      Eigen::Matrix3d R_UB;
      const BodyState x = read_state(frame_, b, a.principal_is_body ? nullptr : &a.R_BP, R_UB);
      if (!finite(x)) {
        fail("aircraft " + std::to_string(id) + ": non-finite state from Bullet: p_N = " + vec(x.p_N_m) +
                 " m, v_B = " + vec(x.v_B_m_s) + " m/s, w_B = " + vec(x.w_B_rad_s) + " rad/s",
             id);
        continue;
      }
      const Wrench w = a.provider->wrench_B(t_s_, dt, x);
      if (!finite(w)) {
        fail("aircraft " + std::to_string(id) + ": wrench provider returned a non-finite wrench F_B = " +
                 vec(w.F_B_N) + " N, M_B = " + vec(w.M_B_N_m) + " N m",
             id);
        continue;
      }
      const Eigen::Vector3d F_U = R_UB * w.F_B_N, M_U = R_UB * w.M_B_N_m;
      b.applyCentralForce(btVector3(F_U.x(), F_U.y(), F_U.z()));
      b.applyTorque(btVector3(M_U.x(), M_U.y(), M_U.z()));
    } catch (const std::exception& e) {
      fail("aircraft " + std::to_string(id) + ": wrench provider threw: " + e.what(), id);
    } catch (...) {
      fail("aircraft " + std::to_string(id) + ": wrench provider threw a non-std exception", id);
    }
  }
  if (ok_before && !status_.ok) {
    for (Hot& a : hot_) {
      btRigidBody& b = *a.body;
      if (!b.isInWorld()) continue;
      b.clearForces();
      b.applyGravity();
    }
  }
  // Time as t_base + k dt over each run of equal substeps: one rounding, so
  // 120 substeps of 1/240 s give exactly 0.5 s (a running sum gives 0.49999...).
  if (dt != run_dt_) {
    run_t0_ = t_s_;
    run_dt_ = dt;
    run_k_ = 0;
  }
  t_s_ = run_t0_ + static_cast<double>(++run_k_) * run_dt_;
  ++substeps_;
  in_step_ = false;
}

}  // namespace plugin
