// Benchmark of one upset-study case (tools/upset_study.h): the F-4C base
// scenario (worlds/f4c_upset_study.yaml) released at 45 deg bank, 15 deg nose up,
// flown 30 s by one candidate (trim, controller design, run, judgement), on
// Bullet (the scenario's engine: dt 0.01 s, 2 substeps) and on the native RK4
// engine. One iteration = one case. Run: build/tests/bench/aerobullet_bench
// --benchmark_filter=UpsetStudy
#include <benchmark/benchmark.h>

#include <cmath>

#include "aero/scenario_loader.h"
#include "tools/upset_study.h"

namespace {

void run(benchmark::State& st, const char* candidate_file, aero::EngineKind engine) {
  const aero::Scenario base = aero::load_scenario(AEROBULLET_SOURCE_DIR "/worlds/f4c_upset_study.yaml");
  const tools::Candidate c{"c", aero::load_scenario(candidate_file).aircraft.at(0).controllers};
  aero::AircraftInitial::Perturbation p;
  p.phi_rad = 45.0 * M_PI / 180.0;
  p.theta_rad = 15.0 * M_PI / 180.0;
  plugin::RunOverrides o;
  o.engine = engine;
  for (auto _ : st) benchmark::DoNotOptimize(tools::run_upset_case(base, p, c, o, {}));
}

#define WORLD(f) AEROBULLET_SOURCE_DIR "/worlds/" f
void BM_UpsetStudyCase_LqrBullet(benchmark::State& st) { run(st, WORLD("f4c_lqr_upset.yaml"), aero::EngineKind::Bullet); }
void BM_UpsetStudyCase_LocalizationBullet(benchmark::State& st) {
  run(st, WORLD("f4c_localization_upset.yaml"), aero::EngineKind::Bullet);
}
void BM_UpsetStudyCase_LqrNative(benchmark::State& st) { run(st, WORLD("f4c_lqr_upset.yaml"), aero::EngineKind::Native); }
BENCHMARK(BM_UpsetStudyCase_LqrBullet)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_UpsetStudyCase_LocalizationBullet)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_UpsetStudyCase_LqrNative)->Unit(benchmark::kMillisecond);
#undef WORLD

}  // namespace
