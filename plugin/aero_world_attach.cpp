// AeroWorld's aircraft coming and going: bodies made for an aircraft, user
// bodies attached as aircraft, and what is overridden on them and restored
// on removal (plugin/aero_world.h).
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <utility>

#include "plugin/aero_world.h"
#include "plugin/body_state_reader.h"

namespace plugin {

namespace {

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
using detail::vec;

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
  a.saved_linear_damping = body.getLinearDamping();
  a.saved_angular_damping = body.getAngularDamping();
  return attach(std::move(a));
}

int AeroWorld::attach_aircraft(btRigidBody& body, const aero::MassProperties& mass,
                               std::shared_ptr<WrenchProvider> provider, const AircraftOptions& options) {
  guard_not_stepping("attach_aircraft");
  if (body.isStaticOrKinematicObject())  // before the mass check, which would report a static body's mass as 0 kg
    throw std::invalid_argument("AeroWorld::attach_aircraft: the body is static or kinematic (needs mass > 0)");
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

// A provider serves one aircraft: it may keep that aircraft's state (a
// ChainProvider's chain: shared by two aircraft, it would be stepped twice per
// substep, and each would fly the other's actuators).
int AeroWorld::attach(Aircraft a) {
  if (providers_.count(a.provider.get()) != 0) {
    int holder = -1;
    for (const auto& [id, other] : aircraft_)
      if (other.provider == a.provider) holder = id;
    throw std::invalid_argument("AeroWorld: the wrench provider already flies aircraft " + std::to_string(holder) +
                                " (a provider serves one aircraft: make one per aircraft)");
  }
  btRigidBody& b = *a.body;
  // Bullet's damping, v *= (1 - d)^dt per substep, would add to the aero
  // model's damping: off while the body is an aircraft (restored by detach).
  b.setDamping(0.0, 0.0);
  b.setFlags((b.getFlags() & ~kGyroBits) | gyro_flag(a.options.gyroscopic) | BT_DISABLE_WORLD_GRAVITY);
  b.setGravity(frame_.gravity_world(g_m_s2_));
  b.forceActivationState(DISABLE_DEACTIVATION);
  const int id = next_id_++;
  a.id = id;
  providers_.insert(a.provider.get());
  aircraft_.emplace(id, std::move(a));
  tables_stale_ = true;
  return id;
}

void AeroWorld::detach(Aircraft& a) {
  if (a.owned_body) {
    if (a.body->isInWorld()) world_.removeRigidBody(a.body);
    return;
  }
  btRigidBody& b = *a.body;
  b.setFlags(a.saved_flags);
  b.setDamping(a.saved_linear_damping, a.saved_angular_damping);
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
  providers_.erase(it->second.provider.get());
  aircraft_.erase(it);
  tables_stale_ = true;
}

}  // namespace plugin
