// AeroWorld's work in every Bullet substep (the pre-tick callback): the
// contact scan, then for every aircraft its state, its provider's wrench and
// the net force gravity + wrench (plugin/aero_world.h). Providers with a batch
// key (plugin/wrench_provider.h) that two or more aircraft hold are evaluated
// up to WrenchBatch::kLanes at a time.
#include <string>

#include "plugin/aero_world.h"
#include "plugin/aero_world_registry.h"
#include "plugin/body_state_reader.h"

namespace plugin {

using detail::vec;

namespace {

// F_B, M_B (N, N m; B axes) rotated to U and added to the body's force and torque.
// In scalars, sums in Eigen's order (R_UB * F_B): see detail::read_state.
inline void apply_finite(btRigidBody& b, const Eigen::Matrix3d& R_UB, const double (&F_B)[3], const double (&M_B)[3]) {
  double F_U[3], M_U[3];
  for (int i = 0; i < 3; ++i) {
    F_U[i] = R_UB(i, 0) * F_B[0] + R_UB(i, 1) * F_B[1] + R_UB(i, 2) * F_B[2];
    M_U[i] = R_UB(i, 0) * M_B[0] + R_UB(i, 1) * M_B[1] + R_UB(i, 2) * M_B[2];
  }
  b.applyCentralForce(btVector3(F_U[0], F_U[1], F_U[2]));
  b.applyTorque(btVector3(M_U[0], M_U[1], M_U[2]));
}

inline Eigen::Vector3d lane_vector(const double (&rows)[3][aero::WrenchBatch::kLanes], int lane) {
  return {rows[0][lane], rows[1][lane], rows[2][lane]};
}

// x * 0 summed: NaN exactly when a term is not finite (detail::finite).
inline bool finite3(const double (&a)[3], const double (&b)[3]) {
  const double z = ((a[0] * 0.0 + a[1] * 0.0) + a[2] * 0.0) + ((b[0] * 0.0 + b[1] * 0.0) + b[2] * 0.0);
  return z == z;
}

constexpr size_t kPrefetchAhead = 4;  // aircraft: ~0.2 us ahead, an L3 / DRAM latency

// The cache lines of a body the pass reads and writes (btRigidBody is 1.3 kB;
// these are the members the state read, clearForces, applyGravity,
// applyCentralForce and applyTorque touch; the anisotropic friction shares
// its line with the broadphase handle isInWorld reads).
inline void prefetch_body(const btRigidBody& b) {
  __builtin_prefetch(&b.getWorldTransform());
  __builtin_prefetch(&b.getWorldTransform().getOrigin());
  __builtin_prefetch(&b.getAnisotropicFriction());
  __builtin_prefetch(&b.getLinearVelocity());
  __builtin_prefetch(&b.getLinearFactor());
  __builtin_prefetch(&b.getTotalForce(), 1);
  __builtin_prefetch(&b.getTotalTorque().z(), 1);
  __builtin_prefetch(&b.getAngularFactor());
}

}  // namespace

void AeroWorld::pre_tick(btDynamicsWorld* world, btScalar dt) {
  AeroWorld* self = detail::find_aero_world(world);
  if (!self) return;
  self->on_pre_tick(dt);
  if (!self->chained_) return;
  // Still inside the step for the user's chained callback: adding or removing
  // an aircraft there (guard_not_stepping) would give it a substep without
  // gravity and wrench, or delete a body in the middle of Bullet's substep.
  self->in_step_ = true;
  try {
    self->chained_(world, dt);
  } catch (...) {
    self->in_step_ = false;
    throw;
  }
  self->in_step_ = false;
}

// Batched wrenches are applied after later aircraft have begun their
// substep, so failures can be seen out of aircraft order: the one reported is
// the failure of the lowest aircraft (by position in hot_) in this substep,
// as without batching. A failure recorded before the pass (a contact) stays.
void AeroWorld::fail_at(size_t rank, const std::string& reason, int id) {
  if (status_.ok) {
    fail(reason, id);
    fail_rank_ = rank;
    fail_substep_ = substeps_;
  } else if (fail_substep_ == substeps_ && rank < fail_rank_) {
    status_.reason = reason;
    status_.aircraft_id = id;
    status_.other_body = -1;
    fail_rank_ = rank;
  }
}

// True when aircraft `rank` may still change this substep's outcome.
bool AeroWorld::still_counts(size_t rank) const {
  return status_.ok || (fail_substep_ == substeps_ && rank < fail_rank_);
}

void AeroWorld::fail_non_finite(size_t rank, const Wrench& w) {
  const int id = hot_[rank].id;
  fail_at(rank,
          "aircraft " + std::to_string(id) + ": wrench provider returned a non-finite wrench F_B = " + vec(w.F_B_N) +
              " N, M_B = " + vec(w.M_B_N_m) + " N m",
          id);
}

void AeroWorld::apply(size_t rank, const Eigen::Matrix3d& R_UB, const Wrench& w) {
  const double F_B[3] = {w.F_B_N(0), w.F_B_N(1), w.F_B_N(2)}, M_B[3] = {w.M_B_N_m(0), w.M_B_N_m(1), w.M_B_N_m(2)};
  if (!finite3(F_B, M_B)) {
    fail_non_finite(rank, w);
    return;
  }
  if (!status_.ok) return;  // a later aircraft failed already: gravity only for all (on_pre_tick)
  apply_finite(*hot_[rank].body, R_UB, F_B, M_B);
}

// apply() for a lane of an evaluated batch, read from the batch's rows as
// scalars: a Wrench built from them on the stack and reloaded as vectors
// stalled store forwarding for every aircraft (perf annotate).
void AeroWorld::apply_lane(size_t rank, const Eigen::Matrix3d& R_UB, const aero::WrenchBatch& b, int lane) {
  const double F_B[3] = {b.F_B_N[0][lane], b.F_B_N[1][lane], b.F_B_N[2][lane]};
  const double M_B[3] = {b.M_B_N_m[0][lane], b.M_B_N_m[1][lane], b.M_B_N_m[2][lane]};
  if (!finite3(F_B, M_B)) {
    fail_non_finite(rank, Wrench{lane_vector(b.F_B_N, lane), lane_vector(b.M_B_N_m, lane)});
    return;
  }
  if (!status_.ok) return;  // as apply()
  apply_finite(*hot_[rank].body, R_UB, F_B, M_B);
}

void AeroWorld::fail_threw(size_t rank, const std::exception* e) {
  const int id = hot_[rank].id;
  if (e) {
    fail_at(rank, "aircraft " + std::to_string(id) + ": wrench provider threw: " + e->what(), id);
  } else {
    fail_at(rank, "aircraft " + std::to_string(id) + ": wrench provider threw a non-std exception", id);
  }
}

// Evaluates a full or last batch and applies its wrenches, lane by lane in
// aircraft order, up to the first failure (lanes are in aircraft order).
// A batch of one aircraft is left to the scalar path (every lane marked):
// one kernel call, of either width, costs more than one scalar evaluation
// (tests/bench/aero_bench.cpp: BM_SixDofWrenchBatch/1 63 ns,
// BM_SixDofWrenchScalarX8 42 ns per aircraft).
void AeroWorld::finish_batch(PendingBatch& p) {
  const int n = p.batch.n;
  if (n == 0 || !still_counts(p.slots[0].rank)) {
    p.batch.n = 0;
    return;
  }
  try {
    if (n == 1) {
      p.batch.vector_ok[0] = false;
    } else {
      p.slots[0].hot->provider->evaluate_batch(p.batch);
    }
  } catch (const std::exception& e) {
    p.batch.n = 0;
    fail_threw(p.slots[0].rank, &e);
    return;
  } catch (...) {
    p.batch.n = 0;
    fail_threw(p.slots[0].rank, nullptr);
    return;
  }
  for (int i = 0; i < n; ++i) {
    const PendingBatch::Slot& s = p.slots[static_cast<size_t>(i)];
    if (!still_counts(s.rank)) break;
    if (p.batch.vector_ok[i]) {  // promised finite (WrenchProvider::evaluate_batch); apply checks it all the same
      apply_lane(s.rank, s.R_UB, p.batch, i);
      continue;
    }
    try {
      apply(s.rank, s.R_UB, s.hot->provider->finish_batched(p.batch, i, s.x));
    } catch (const std::exception& e) {
      fail_threw(s.rank, &e);
    } catch (...) {
      fail_threw(s.rank, nullptr);
    }
  }
  p.batch.n = 0;
}

void AeroWorld::on_pre_tick(btScalar dt) noexcept {
  in_step_ = true;
  try {
    refresh_tables();
  } catch (...) {  // std::bad_alloc: stop the run; stale tables may name removed bodies, so drop them
    hot_.clear();
    by_body_.clear();
    fail("AeroWorld: out of memory rebuilding the aircraft tables", -1);
  }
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
  for (PendingBatch& p : batches_) p.batch.n = 0;
  for (size_t rank = 0; rank < hot_.size(); ++rank) {
    Hot& a = hot_[rank];
    btRigidBody& b = *a.body;
    // Two stages: the provider object eight aircraft ahead, so that four
    // ahead its prefetch() (a virtual call) finds it in cache.
    if (rank + 2 * kPrefetchAhead < hot_.size()) __builtin_prefetch(hot_[rank + 2 * kPrefetchAhead].provider);
    if (rank + kPrefetchAhead < hot_.size()) {
      const Hot& ahead = hot_[rank + kPrefetchAhead];
      prefetch_body(*ahead.body);
      ahead.provider->prefetch();
    }
    if (!b.isInWorld()) continue;
    b.clearForces();
    b.applyGravity();
    if (!status_.ok) continue;
    PendingBatch* p = a.group >= 0 ? &batches_[static_cast<size_t>(a.group)] : nullptr;
    PendingBatch::Slot* slot = p ? &p->slots[static_cast<size_t>(p->batch.n)] : nullptr;
    BodyState& x = slot ? slot->x : single_x_;  // a batched aircraft's state is read into its slot
    Eigen::Matrix3d& R_UB = slot ? slot->R_UB : single_R_UB_;
    try {
      const Eigen::Matrix3d* R_BP = a.principal < 0 ? nullptr : &R_BP_[static_cast<size_t>(a.principal)];
      if (!detail::read_state(frame_, b, R_BP, x, R_UB)) {
        fail_at(rank,
                "aircraft " + std::to_string(a.id) + ": non-finite state from Bullet: p_N = " + vec(x.p_N_m) +
                    " m, v_B = " + vec(x.v_B_m_s) + " m/s, w_B = " + vec(x.w_B_rad_s) + " rad/s",
                a.id);
        continue;
      }
      if (!p) {
        apply(rank, R_UB, a.provider->wrench_B(t_s_, dt, x));
        continue;
      }
      a.provider->begin_batched(t_s_, dt, x, p->batch, p->batch.n);
      slot->hot = &a;
      slot->rank = rank;
      if (++p->batch.n == aero::WrenchBatch::kLanes) finish_batch(*p);
    } catch (const std::exception& e) {
      fail_threw(rank, &e);
    } catch (...) {
      fail_threw(rank, nullptr);
    }
  }
  for (PendingBatch& p : batches_) finish_batch(p);  // also after a failure: an earlier aircraft's may come first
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
