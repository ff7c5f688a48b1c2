// Benchmarks of the aero core (issue targets: RK4 step with aero < 0.5 us,
// trim < 100 us, linearization < 50 us). Run: build/tests/bench/aerobullet_bench
#include <benchmark/benchmark.h>

#include "aero/aircraft_loader.h"
#include "aero/coefficient_model.h"
#include "aero/linearize.h"
#include "aero/perturbation_model.h"
#include "aero/rk4.h"
#include "aero/rotation.h"
#include "aero/six_dof_wrench.h"
#include "aero/six_dof_wrench_batch.h"
#include "aero/trim.h"

namespace {

struct Setup {
  aero::Aircraft ac = aero::load_aircraft(AEROBULLET_SOURCE_DIR "/worlds/aircraft/navion.yaml");
  aero::CoefficientModel model{ac};
  aero::SixDofParams params = [this] {
    aero::SixDofParams p;
    p.mass = ac.mass;
    return p;
  }();
  aero::RigidBodyConstants k{params};
  aero::TrimResult trim = aero::trim(ac, model, params, aero::reference_trim_request(ac));
};

const Setup& setup() {
  static const Setup s;
  return s;
}

void BM_AeroWrench(benchmark::State& st) {
  const Setup& s = setup();
  aero::AeroInputs in = aero::make_aero_inputs(s.trim.point.state, s.trim.controls, s.params);
  for (auto _ : st) {
    in.w_B_rad_s.x() += 1e-12;
    benchmark::DoNotOptimize(s.model.evaluate(in));
  }
}
BENCHMARK(BM_AeroWrench);

// The Bullet plugin's wrench of eight aircraft at the trim (rates nudged each
// iteration): aero::six_dof_wrench eight times (scalar) against one
// aero::coefficient_wrench_batch of eight lanes. Counter per_aircraft = time / 8.
void BM_SixDofWrenchScalarX8(benchmark::State& st) {
  const Setup& s = setup();
  const aero::RigidBodyState& x = s.trim.point.state;
  const Eigen::Matrix3d R_NB = x.q_NB.toRotationMatrix();
  Eigen::Vector3d w = x.w_B_rad_s;
  for (auto _ : st) {
    for (int i = 0; i < aero::WrenchBatch::kLanes; ++i) {
      w.x() += 1e-12;
      benchmark::DoNotOptimize(aero::six_dof_wrench(x.v_B_m_s, w, x.altitude_m(), R_NB, s.trim.controls, s.model, s.k));
    }
  }
  st.counters["per_aircraft"] = benchmark::Counter(8.0 * static_cast<double>(st.iterations()),
                                                   benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_SixDofWrenchScalarX8);

// One batch of n lanes (the argument) through aero::coefficient_wrench_batch
// (Best: the AVX-512 kernel where the CPU runs it, else AVX2), and each
// kernel forced (BM_WrenchKernelAvx2 / Avx512, skipped where the CPU lacks
// it). Counter per_aircraft = time / n.
void run_batch(benchmark::State& st, aero::WrenchKernel kernel) {
  if (!aero::wrench_kernel_available(kernel)) {
    st.SkipWithError("this CPU (or build) lacks the kernel: the batch takes the scalar path");
    return;
  }
  const Setup& s = setup();
  const aero::RigidBodyState& x = s.trim.point.state;
  const Eigen::Matrix3d R_NB = x.q_NB.toRotationMatrix();
  aero::WrenchBatch b;
  b.n = static_cast<int>(st.range(0));
  for (int i = 0; i < b.n; ++i) aero::set_lane(b, i, x.v_B_m_s, x.w_B_rad_s, x.altitude_m(), R_NB, s.trim.controls, s.k);
  for (auto _ : st) {
    for (int i = 0; i < b.n; ++i) b.w_B_rad_s[0][i] += 1e-12;
    aero::coefficient_wrench_batch(s.model, b, kernel);
    benchmark::DoNotOptimize(b.F_B_N[0][0]);
  }
  if (!b.vector_ok[0]) st.SkipWithError("the kernel left lane 0 to the scalar path");
  st.counters["per_aircraft"] = benchmark::Counter(static_cast<double>(b.n) * static_cast<double>(st.iterations()),
                                                   benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}

void BM_SixDofWrenchBatch(benchmark::State& st) { run_batch(st, aero::WrenchKernel::Best); }
BENCHMARK(BM_SixDofWrenchBatch)->Arg(1)->Arg(2)->Arg(4)->Arg(8);
void BM_WrenchKernelAvx2(benchmark::State& st) { run_batch(st, aero::WrenchKernel::Avx2); }
BENCHMARK(BM_WrenchKernelAvx2)->Arg(1)->Arg(4)->Arg(8);
void BM_WrenchKernelAvx512(benchmark::State& st) { run_batch(st, aero::WrenchKernel::Avx512); }
BENCHMARK(BM_WrenchKernelAvx512)->Arg(1)->Arg(4)->Arg(8);

void BM_SixDofDerivative(benchmark::State& st) {
  const Setup& s = setup();
  aero::StateVector x = s.trim.point.state.pack();
  for (auto _ : st) {
    x(10) += 1e-12;
    benchmark::DoNotOptimize(aero::six_dof_derivative(x, s.trim.controls, s.model, s.k));
  }
}
BENCHMARK(BM_SixDofDerivative);

void BM_Rk4StepWithAero(benchmark::State& st) {
  const Setup& s = setup();
  aero::StateVector x = s.trim.point.state.pack();
  auto f = [&](double, const aero::StateVector& y) { return aero::six_dof_derivative(y, s.trim.controls, s.model, s.k); };
  double t = 0;
  for (auto _ : st) {
    x = aero::rk4_step(f, t, x, 0.01);
    aero::normalize_quaternion(x);
    t += 0.01;
    if (t > 10) {  // stay near the trim
      x = s.trim.point.state.pack();
      t = 0;
    }
  }
}
BENCHMARK(BM_Rk4StepWithAero);

void BM_Trim(benchmark::State& st) {
  const Setup& s = setup();
  const aero::TrimRequest r = aero::reference_trim_request(s.ac);
  for (auto _ : st) benchmark::DoNotOptimize(aero::trim(s.ac, s.model, s.params, r));
}
BENCHMARK(BM_Trim)->Unit(benchmark::kMicrosecond);

void BM_Linearize(benchmark::State& st) {
  const Setup& s = setup();
  for (auto _ : st) benchmark::DoNotOptimize(aero::linearize(s.model, s.k, s.trim.point));
}
BENCHMARK(BM_Linearize)->Unit(benchmark::kMicrosecond);

}  // namespace

namespace {

// The same RK4 step with the thesis's perturbation model (F-4C): linear wrench, no trigonometry.
void BM_Rk4StepWithAeroPerturbationF4c(benchmark::State& st) {
  static const aero::Aircraft ac = aero::load_aircraft(AEROBULLET_SOURCE_DIR "/worlds/aircraft/f4c.yaml");
  static const aero::PerturbationModel model(ac, 9.80665);
  aero::SixDofParams p;
  p.mass = ac.mass;
  const aero::RigidBodyConstants k(p);
  static const aero::TrimResult trim = aero::trim(ac, model, p, aero::reference_trim_request(ac));
  aero::StateVector x = trim.point.state.pack();
  auto f = [&](double, const aero::StateVector& y) { return aero::six_dof_derivative(y, trim.controls, model, k); };
  double t = 0;
  for (auto _ : st) {
    x = aero::rk4_step(f, t, x, 0.01);
    aero::normalize_quaternion(x);
    t += 0.01;
    if (t > 10) {
      x = trim.point.state.pack();
      t = 0;
    }
  }
}
BENCHMARK(BM_Rk4StepWithAeroPerturbationF4c);

}  // namespace
