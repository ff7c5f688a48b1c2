// Benchmark of one localization controller step (seed 001, section 3: three
// differentiating filters (37) + the law (13)/(44) with K0 of (16) evaluated at
// the current attitude). Target: < 1 us. Run: build/tests/bench/aerobullet_bench
// --benchmark_filter=Localization
#include <benchmark/benchmark.h>

#include <cmath>

#include "aero/aircraft_loader.h"
#include "aero/coefficient_model.h"
#include "aero/six_dof.h"
#include "control/localization/control_moments.h"
#include "control/localization/localization_law.h"

namespace {

control::localization::LocalizationController make_controller(control::localization::MomentAxes axes) {
  const aero::Aircraft ac = aero::load_aircraft(AEROBULLET_SOURCE_DIR "/worlds/aircraft/navion.yaml");
  const double qbar = 0.5 * 1.225 * ac.reference.V_m_s * ac.reference.V_m_s;
  control::localization::LocalizationLawConfig c;
  c.SLB1 = control::localization::control_moment_derivatives(*ac.coefficients, ac.geometry, qbar) / qbar;
  c.moment_axes = axes;
  c.J_B = ac.mass.inertia_B();
  c.limits = ac.limits;
  return control::localization::LocalizationController(c, Eigen::Vector3d::Constant(0.5),
                                                       Eigen::Vector3d(1.4, 3.3, 3.0), 0.01);
}

void run(benchmark::State& st, control::localization::MomentAxes axes) {
  auto ctl = make_controller(axes);
  control::localization::LocalizationController::StepInputs in;
  in.setpoints_rad = Eigen::Vector3d(0.05, 0.1, 0.2);
  in.u_m_s = 53;
  in.alpha_rad = 0.02;
  in.beta_rad = 0.01;
  double t = 0;
  for (auto _ : st) {
    t += 0.01;
    in.angles_rad = Eigen::Vector3d(0.02 * std::sin(t), 0.1 * std::cos(t), 0.05 * t);
    benchmark::DoNotOptimize(ctl.step(0.01, in));
  }
}

void BM_LocalizationControllerStep(benchmark::State& st) { run(st, control::localization::MomentAxes::Body); }
BENCHMARK(BM_LocalizationControllerStep);

void BM_LocalizationControllerStepWindAxes(benchmark::State& st) { run(st, control::localization::MomentAxes::Wind); }
BENCHMARK(BM_LocalizationControllerStepWindAxes);

}  // namespace
