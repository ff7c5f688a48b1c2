// AeroWorld's work in every Bullet substep (the pre-tick callback): the
// contact scan, then for every aircraft its state, its provider's wrench and
// the net force gravity + wrench (plugin/aero_world.h). Providers with a batch
// key (plugin/wrench_provider.h) are evaluated up to WrenchBatch::kLanes at a time.
#include <string>

#include "plugin/aero_world.h"
#include "plugin/aero_world_registry.h"
#include "plugin/body_state_reader.h"

namespace plugin {

using detail::finite;
using detail::vec;

void AeroWorld::pre_tick(btDynamicsWorld* world, btScalar dt) {
  AeroWorld* self = detail::find_aero_world(world);
  if (!self) return;
  self->on_pre_tick(dt);
  if (self->chained_) self->chained_(world, dt);
}

void AeroWorld::apply(const Hot& a, const Eigen::Matrix3d& R_UB, const Wrench& w) {
  if (!finite(w)) {
    fail("aircraft " + std::to_string(a.id) + ": wrench provider returned a non-finite wrench F_B = " +
             vec(w.F_B_N) + " N, M_B = " + vec(w.M_B_N_m) + " N m",
         a.id);
    return;
  }
  const Eigen::Vector3d F_U = R_UB * w.F_B_N, M_U = R_UB * w.M_B_N_m;
  a.body->applyCentralForce(btVector3(F_U.x(), F_U.y(), F_U.z()));
  a.body->applyTorque(btVector3(M_U.x(), M_U.y(), M_U.z()));
}

void AeroWorld::fail_threw(int id, const std::exception* e) {
  if (e) {
    fail("aircraft " + std::to_string(id) + ": wrench provider threw: " + e->what(), id);
  } else {
    fail("aircraft " + std::to_string(id) + ": wrench provider threw a non-std exception", id);
  }
}

// Evaluates a full or last batch and applies its wrenches, lane by lane in
// aircraft order, stopping at the first failure (as the unbatched loop does).
// A batch of one aircraft is left to the scalar path (every lane marked):
// the eight-lane kernel costs about two scalar evaluations
// (tests/bench/aero_bench.cpp BM_SixDofWrenchBatch8 vs BM_SixDofWrenchScalarX8).
void AeroWorld::finish_batch(PendingBatch& p) {
  const int n = p.batch.n;
  p.batch.n = 0;  // the batch is free again, whatever happens below
  if (n == 0 || !status_.ok) return;
  p.batch.n = n;
  try {
    if (n == 1) {
      p.batch.vector_ok[0] = false;
    } else {
      p.slots[0].hot->provider->evaluate_batch(p.batch);
    }
  } catch (const std::exception& e) {
    p.batch.n = 0;
    fail_threw(p.slots[0].hot->id, &e);
    return;
  } catch (...) {
    p.batch.n = 0;
    fail_threw(p.slots[0].hot->id, nullptr);
    return;
  }
  for (int i = 0; i < n && status_.ok; ++i) {
    const PendingBatch::Slot& s = p.slots[static_cast<size_t>(i)];
    try {
      apply(*s.hot, s.R_UB, s.hot->provider->finish_batched(p.batch, i, s.x));
    } catch (const std::exception& e) {
      fail_threw(s.hot->id, &e);
    } catch (...) {
      fail_threw(s.hot->id, nullptr);
    }
  }
  p.batch.n = 0;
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
  for (PendingBatch& p : batches_) p.batch.n = 0;
  BodyState x_single;
  Eigen::Matrix3d R_UB_single;
  for (Hot& a : hot_) {
    btRigidBody& b = *a.body;
    if (!b.isInWorld()) continue;
    b.clearForces();
    b.applyGravity();
    if (!status_.ok) continue;
    PendingBatch* p = a.group >= 0 ? &batches_[static_cast<size_t>(a.group)] : nullptr;
    PendingBatch::Slot* slot = p ? &p->slots[static_cast<size_t>(p->batch.n)] : nullptr;
    BodyState& x = slot ? slot->x : x_single;  // a batched aircraft's state is read into its slot
    Eigen::Matrix3d& R_UB = slot ? slot->R_UB : R_UB_single;
    try {
      detail::read_state(frame_, b, a.principal_is_body ? nullptr : &a.R_BP, x, R_UB);
      if (!finite(x)) {
        fail("aircraft " + std::to_string(a.id) + ": non-finite state from Bullet: p_N = " + vec(x.p_N_m) +
                 " m, v_B = " + vec(x.v_B_m_s) + " m/s, w_B = " + vec(x.w_B_rad_s) + " rad/s",
             a.id);
        continue;
      }
      if (!p) {
        apply(a, R_UB, a.provider->wrench_B(t_s_, dt, x));
        continue;
      }
      a.provider->begin_batched(t_s_, dt, x, p->batch, p->batch.n);
      slot->hot = &a;
      if (++p->batch.n == aero::WrenchBatch::kLanes) finish_batch(*p);
    } catch (const std::exception& e) {
      fail_threw(a.id, &e);
    } catch (...) {
      fail_threw(a.id, nullptr);
    }
  }
  for (PendingBatch& p : batches_) finish_batch(p);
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
