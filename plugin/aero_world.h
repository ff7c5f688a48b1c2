#pragma once
// AeroWorld: aircraft in an existing btDiscreteDynamicsWorld, with the
// aerodynamic wrench applied correctly in every Bullet substep
// (design.md "Known traps (measured or read in Bullet 3.24)").
//
// ---- What Bullet 3.24 does in stepSimulation(timeStep, maxSubSteps, fixedTimeStep)
//   n = number of substeps (m_localTime / fixedTimeStep, clamped to maxSubSteps;
//       the return value is the UNclamped n; with maxSubSteps == 0, one substep
//       of timeStep)
//   applyGravity()                      once, before the substeps (active bodies)
//   repeat n times (internalSingleStepSimulation(fixedTimeStep)):
//     pre-tick callback(world, fixedTimeStep)      <- AeroWorld runs here
//     predictUnconstraintMotion, collision detection, solveConstraints:
//       v += F_total / m dt,  w += I_U^-1 T_total dt (+ gyroscopic term)
//     integrateTransforms: p += v dt, q <- exp(w dt / 2) q   (semi-implicit Euler)
//     post-tick callback
//   clearForces()                       once, after all substeps
// So a force applied in the pre-tick callback stays in F_total for the rest
// of the call: substep k would see k times the force. AeroWorld therefore, in
// every substep and for every aircraft, CLEARS the body's force and torque and
// applies exactly  m g (down) + wrench.  The first substep is no special case:
// Bullet's own applyGravity() is cleared and gravity is re-applied once.
// Consequence: any force the user applies to an aircraft body outside the
// provider (applyCentralForce before stepSimulation) is discarded; route every
// force on an aircraft through its WrenchProvider.
//
// ---- The pre-tick callback slot
// Bullet has ONE pre-tick callback per world (btDynamicsWorld::
// setInternalTickCallback(cb, userInfo, true) replaces it) and ONE world user
// pointer shared by the pre- and post-tick callbacks. AeroWorld:
//   - never changes the world user pointer (it finds itself through a small
//     process-wide registry keyed by the world's address; the callback reads
//     it through a per-thread cache that is revalidated by a generation count,
//     so a substep takes no lock unless an AeroWorld was made or destroyed
//     since the thread's last substep);
//   - remembers the pre-tick callback installed before it and calls it after
//     its own work in every substep (so it sees, and may add to, the forces
//     AeroWorld applied); set_chained_pre_tick() replaces that callback;
//   - restores the previous callback in its destructor (if its own is still
//     installed). Do not call world.setInternalTickCallback(..., true) while an
//     AeroWorld is attached: use set_chained_pre_tick(). callback_installed()
//     tells whether the slot still holds AeroWorld.
// At most one AeroWorld per world (the constructor throws std::logic_error).
//
// ---- Gyroscopic term (per aircraft, GyroscopicMode). Bullet integrates
// I w' + w x I w = T semi-implicitly, first order in dt:
//   ImplicitBody  (Bullet's default flag): one Newton step of backward Euler of
//                 the torque-free equation in the body's principal axes.
//   ImplicitWorld: the same in world axes.
//   Explicit:     forward Euler of -w x I w, CLAMPED to
//                 world.getSolverInfo().m_maxGyroscopicForce (default 100 N m:
//                 far too small for an aircraft; raise it if you choose this).
//   None:         the w x I w term is dropped (wrong for any tumbling body;
//                 for comparisons only).
// Measured (F-4C, w = 0.6 rad/s, 20 s, ImplicitBody): energy -0.93 % at 240 Hz,
// -0.22 % at 1000 Hz (implicit loses energy, explicit unclamped gains as much),
// |L_N| drift 5.7e-3 / 1.4e-3: first order, falling as dt. See
// tests/plugin/aero_world_test.cpp (AeroWorld.TorqueFree*).
// Bullet also clamps the rotation per substep to pi/4 (ANGULAR_MOTION_THRESHOLD):
// |w| dt must stay below 0.785 rad (|w| < 188 rad/s at 240 Hz).
// No CCD is set: a fast aircraft moves v dt per substep (1 m at 240 m/s and
// 240 Hz) and can pass through thin bodies; ground planes are safe.
//
// ---- Batched providers (plugin/wrench_provider.h "Batched evaluation"):
// providers with the same batch key (ChainProvider: the shared coefficient
// model) are begun in aircraft order like the others, collected up to
// aero::WrenchBatch::kLanes per key, evaluated together when a batch is full
// and at the end of the pass, and their wrenches applied then. A key that
// no other aircraft of the world holds is not batched (wrench_B). Gravity and
// the clearing come first for every aircraft, so the net force is the same.
//
// ---- Frames: see plugin/world_frame.h (U, N, B) and plugin/principal_axes.h (P).
// A Bullet aircraft body's local frame is P, its origin the CG.
#include "aero/aircraft.h"
#include "aero/six_dof.h"
#include "plugin/principal_axes.h"
#include "plugin/world_frame.h"
#include "plugin/wrench_provider.h"

#include <btBulletDynamicsCommon.h>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <array>
#include <exception>
#include <map>
#include <memory>
#include <set>
#include <string>
#include <utility>
#include <vector>

namespace plugin {

enum class GyroscopicMode { ImplicitBody, ImplicitWorld, Explicit, None };
enum class ContactPolicy {
  StopRun,   ///< contact with any other body that has a contact response (not a trigger volume,
             ///< CF_NO_CONTACT_RESPONSE) sets a failed RunStatus (wrenches stop)
  Physical,  ///< Bullet resolves the contact; AeroWorld ignores it
};

const char* to_string(GyroscopicMode mode);

struct AircraftOptions {
  GyroscopicMode gyroscopic = GyroscopicMode::ImplicitBody;
  ContactPolicy contact = ContactPolicy::StopRun;
  /// A contact point counts as a touch when its distance is <= this (m;
  /// Bullet keeps points up to its contact breaking threshold, ~0.02 m, apart).
  double contact_distance_m = 0.0;
  /// add_aircraft only. The collision shape in P (not owned, must outlive the
  /// aircraft). nullptr: AeroWorld makes and owns a btBoxShape with half
  /// extents box_half_extents_P_m.
  btCollisionShape* shape = nullptr;
  /// Half extents (m) of the default box along x_P, y_P, z_P. All zero (the
  /// default): the solid box of uniform density with the aircraft's principal
  /// inertia, a^2 = 3 (I_yP + I_zP - I_xP) / (2 m) and cyclic (each half
  /// extent at least 1 % of the largest).
  Eigen::Vector3d box_half_extents_P_m = Eigen::Vector3d::Zero();
  /// add_aircraft only. true: the body gets a btDefaultMotionState (Bullet
  /// then writes an interpolated transform to it after every stepSimulation
  /// call, for rendering). false: no motion state, which saves Bullet that
  /// work per body and call (plugin/world_settings.h); the body's transform
  /// and state(id) are the same either way.
  bool motion_state = true;
};

/// Why a run must stop. ok == true until the first failure; later failures do
/// not overwrite it. Once !ok, AeroWorld stops calling providers (of every
/// aircraft: a run stops whole) and applies gravity only; Bullet keeps
/// stepping (the caller stops the run, or removes or mends what failed and
/// calls AeroWorld::clear_status()).
struct RunStatus {
  bool ok = true;
  std::string reason;    ///< one sentence: what, which aircraft, when
  double t_s = 0.0;      ///< simulated time the failure was seen (start of the failing substep; for a
                         ///< contact up to one substep after the touch, see check_contacts)
  int aircraft_id = -1;  ///< aircraft concerned (-1: none)
  int other_body = -1;   ///< contacts: the other body's btCollisionObject::getWorldArrayIndex()
};

class AeroWorld {
 public:
  /// Attaches to `world` (not owned; must outlive this: destroy the AeroWorld
  /// first) and installs the pre-tick callback (see header comment). Gravity
  /// on aircraft is g_m_s2 along +z_N; with set_world_gravity,
  /// world.setGravity(frame.gravity_world(g)) too, for the other bodies (the
  /// world's previous gravity is restored by the destructor). Throws std::logic_error if another AeroWorld is
  /// attached to `world`, std::invalid_argument for a non-finite or negative g.
  AeroWorld(btDiscreteDynamicsWorld& world, UpAxis up, double g_m_s2 = 9.80665, bool set_world_gravity = true);
  ~AeroWorld();  ///< removes/detaches every aircraft, restores the previous pre-tick callback
  AeroWorld(const AeroWorld&) = delete;
  AeroWorld& operator=(const AeroWorld&) = delete;

  /// Creates a btRigidBody (owned) for `mass` in its principal axes P
  /// (plugin/principal_axes.h), mass mass_kg, local inertia I_P, at `initial`
  /// (world transform (q_UP = q_UN q_NB q_BP, p_U), linear velocity
  /// R_UN R_NB v_B, angular velocity R_UN R_NB w_B), never deactivating, and
  /// adds it to the world. Returns the aircraft id (0, 1, 2, ... never reused).
  /// Throws std::invalid_argument for mass <= 0, non-finite state, bad inertia
  /// (message from principal_axes) or a non-positive box half extent;
  /// std::invalid_argument for a null provider or one that already flies an
  /// aircraft (a provider serves one aircraft: it may hold that aircraft's
  /// state); std::logic_error inside a step.
  int add_aircraft(const aero::MassProperties& mass, const aero::RigidBodyState& initial,
                   std::shared_ptr<WrenchProvider> provider, const AircraftOptions& options = {});

  /// Makes the user's dynamic body an aircraft. Its local frame must be the
  /// aircraft's principal frame P with origin at the CG, and q_BP (v_B = q_BP v_P)
  /// gives P in B (PrincipalAxes::q_BP). AeroWorld overrides its gravity
  /// (flag BT_DISABLE_WORLD_GRAVITY), gyroscopic flag, activation state
  /// (DISABLE_DEACTIVATION) and damping (0: the aero model is the aircraft's
  /// damping), restoring them on removal; its linear and angular factors stay
  /// the user's (a locked axis changes the flight); options.shape is unused.
  /// The body need not be in the world yet; it must stay alive until
  /// remove_aircraft(id) or the AeroWorld's destruction. Throws
  /// std::invalid_argument for a static/kinematic body, a body already
  /// attached, a null provider, or a provider that flies another aircraft.
  /// The body's mass and inertia are taken as given: they must be the
  /// aircraft's (its provider computes the wrench for the aircraft, Bullet
  /// divides by the body's). The overload below checks them.
  int attach_aircraft(btRigidBody& body, const Eigen::Quaterniond& q_BP,
                      std::shared_ptr<WrenchProvider> provider, const AircraftOptions& options = {});

  /// attach_aircraft with q_BP from principal_axes(mass), after checking the
  /// body against `mass`: its mass and its local (principal) inertia equal
  /// mass_kg and I_P to 1e-9 relative, else std::invalid_argument naming both.
  int attach_aircraft(btRigidBody& body, const aero::MassProperties& mass,
                      std::shared_ptr<WrenchProvider> provider, const AircraftOptions& options = {});

  /// Removes aircraft `id`: an owned body is taken out of the world (unless
  /// the user already did) and deleted; an attached body is only detached.
  /// Call between stepSimulation calls. Throws std::out_of_range for an
  /// unknown id, std::logic_error inside a step.
  void remove_aircraft(int id);

  bool has_aircraft(int id) const { return aircraft_.count(id) != 0; }
  std::vector<int> aircraft_ids() const;  ///< ascending
  btRigidBody& body(int id) const;        ///< throws std::out_of_range
  const Eigen::Quaterniond& q_BP(int id) const;
  /// The aircraft's state read from its body now (p_N, q_NB, v_B, w_B).
  aero::RigidBodyState state(int id) const;

  /// The run's status; also reports a failure when the world's pre-tick slot
  /// no longer holds AeroWorld's callback (replaced by the user).
  const RunStatus& status() const;
  /// Clears a failed status: providers are called again from the next
  /// substep. For after removing or mending what failed (a contact that is
  /// still there fails again at the next substep). std::logic_error inside a step.
  void clear_status();
  /// Scans the dispatcher's contact manifolds for StopRun aircraft touching
  /// any other body and records the first as a failed status. Runs at the
  /// start of every substep (manifolds are those of the previous substep's
  /// collision phase: one substep of latency); call it after stepSimulation
  /// to see a contact found in the last substep.
  void check_contacts();

  double time_s() const { return t_s_; }           ///< simulated time: sum of substeps run (one rounding per run of equal substeps)
  long long substeps() const { return substeps_; }  ///< substeps run since construction
  const WorldFrame& frame() const { return frame_; }
  double g_m_s2() const { return g_m_s2_; }
  btDiscreteDynamicsWorld& world() const { return world_; }

  /// The pre-tick callback called after AeroWorld's work in every substep
  /// (initially the one installed before construction; nullptr: none).
  void set_chained_pre_tick(btInternalTickCallback cb) { chained_ = cb; }
  btInternalTickCallback chained_pre_tick() const { return chained_; }
  /// True while the world's pre-tick slot holds AeroWorld's callback.
  bool callback_installed() const;
  /// Puts AeroWorld's callback back into the world's pre-tick slot after
  /// something replaced it; the replacing callback becomes the chained one
  /// (in place of the one chained before).
  /// (A status failed by the replacement stays failed: clear_status().)
  void reinstall_pre_tick();

 private:
  struct Aircraft {
    btRigidBody* body = nullptr;
    std::unique_ptr<btRigidBody> owned_body;
    std::unique_ptr<btCollisionShape> owned_shape;
    std::unique_ptr<btMotionState> owned_motion;
    Eigen::Quaterniond q_BP = Eigen::Quaterniond::Identity();
    std::shared_ptr<WrenchProvider> provider;
    AircraftOptions options;
    int saved_flags = 0, saved_activation = 0;  // attached bodies: restored on removal
    btVector3 saved_gravity{0, 0, 0};
    double saved_linear_damping = 0.0, saved_angular_damping = 0.0;
    int id = -1;
  };
  /// What a substep touches, per aircraft, in one flat array in ascending id
  /// (rebuilt on every add/remove; body and provider are owned by the
  /// Aircraft). 32 bytes: two aircraft per cache line.
  struct Hot {
    btRigidBody* body = nullptr;
    WrenchProvider* provider = nullptr;  // owned by the Aircraft's shared_ptr
    int id = -1;
    int group = -1;                      // index in batches_ (providers of one batch key), -1: unbatched
    int principal = -1;                  // index of R_BP in R_BP_; -1: q_BP == identity (Ixz = 0), skipped
  };
  /// The aircraft of one batch key collected in the current substep (up to
  /// kLanes; evaluated and applied when full and at the end of the pass).
  struct PendingBatch {
    struct Slot {
      Hot* hot = nullptr;
      size_t rank = 0;      // hot == &hot_[rank]
      BodyState x;          // the state the provider began the substep with
      Eigen::Matrix3d R_UB;  // for the force's rotation to U
    };
    aero::WrenchBatch batch;
    std::array<Slot, aero::WrenchBatch::kLanes> slots;
  };

  static void pre_tick(btDynamicsWorld* world, btScalar dt);
  void on_pre_tick(btScalar dt) noexcept;
  // In the pass, aircraft are named by rank, their position in hot_.
  void apply(size_t rank, const Eigen::Matrix3d& R_UB, const Wrench& w);  // R_UB w, or a failure if not finite
  void apply_lane(size_t rank, const Eigen::Matrix3d& R_UB, const aero::WrenchBatch& b, int lane);  // apply(lane)
  [[gnu::cold, gnu::noinline]] void fail_non_finite(size_t rank, const Wrench& w);  // apply's failure
  void finish_batch(PendingBatch& p);
  void fail_at(size_t rank, const std::string& reason, int id);  // keeps the lowest rank's failure of a substep
  void fail_threw(size_t rank, const std::exception* e);           // e nullptr: a non-std exception
  bool still_counts(size_t rank) const;
  void fail(const std::string& reason, int id, int other = -1);
  int attach(Aircraft a);
  void detach(Aircraft& a);
  void guard_not_stepping(const char* what) const;
  const Aircraft& get(int id) const;
  void rebuild_hot();
  // The tables (hot_, R_BP_, batches_, by_body_) are rebuilt once after any
  // number of adds and removes, when next read (a substep, check_contacts):
  // adding N aircraft costs O(N log N), not N rebuilds.
  void refresh_tables();
  const Aircraft* aircraft_of(const btCollisionObject* body) const;  // nullptr: not an aircraft's body

  btDiscreteDynamicsWorld& world_;
  WorldFrame frame_;
  double g_m_s2_;
  btInternalTickCallback chained_ = nullptr;
  std::map<int, Aircraft> aircraft_;
  std::vector<Hot> hot_;  // one per aircraft, ascending id (see Hot)
  std::vector<Eigen::Matrix3d> R_BP_;  // principal axes of the aircraft with Ixz != 0 (Hot::principal)
  std::vector<PendingBatch> batches_;  // one per batch key held by two or more aircraft
  BodyState single_x_;                 // the pass's scratch for an aircraft outside a batch (no init per substep)
  Eigen::Matrix3d single_R_UB_ = Eigen::Matrix3d::Identity();
  std::vector<std::pair<const btCollisionObject*, const Aircraft*>> by_body_;  // sorted by body: aircraft_of
  int next_id_ = 0;
  mutable RunStatus status_;  // mutable: status() records a replaced callback when it is read
  std::set<const WrenchProvider*> providers_;  // one aircraft per provider (attach)
  btVector3 saved_world_gravity_{0, 0, 0};
  bool world_gravity_set_ = false;
  double t_s_ = 0.0;          // start of the next substep
  double run_t0_ = 0.0, run_dt_ = 0.0;  // current run of equal substeps
  long long run_k_ = 0, substeps_ = 0;
  long long fail_substep_ = -1;  // substep whose pass recorded status_'s failure (fail_at)
  size_t fail_rank_ = 0;         // and the rank of its aircraft
  bool in_step_ = false;
  bool tables_stale_ = false;  // aircraft_ changed since the tables were built (refresh_tables)
};

}  // namespace plugin
