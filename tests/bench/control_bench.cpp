// Benchmarks of control/ (issue targets: CARE for 12 states < 200 us; root
// locus of 1000 gains; one controller step). The F-4C of worlds/aircraft/f4c.yaml
// linearized at its trim: 4 states (longitudinal), 5 (lateral), 12 (all, four
// inputs). Run: build/tests/bench/aerobullet_bench --benchmark_filter='Care|Dare|RootLocus|Controller'
#include <benchmark/benchmark.h>

#include <vector>

#include "aero/aircraft_loader.h"
#include "aero/linearize.h"
#include "aero/perturbation_model.h"
#include "aero/trim.h"
#include "control/controller_factory.h"
#include "control/discretize.h"
#include "control/riccati.h"
#include "control/root_locus.h"
#include "control/state_space.h"

namespace {

struct F4c {
  aero::Aircraft ac = aero::load_aircraft(AEROBULLET_SOURCE_DIR "/worlds/aircraft/f4c.yaml");
  aero::PerturbationModel model{ac, 9.80665};
  aero::SixDofParams params = [this] {
    aero::SixDofParams p;
    p.mass = ac.mass;
    return p;
  }();
  aero::TrimResult trim = aero::trim(ac, model, params, aero::reference_trim_request(ac));
  aero::LinearModel full = aero::linearize(model, aero::RigidBodyConstants(params), trim.point);
};

const F4c& f4c() {
  static const F4c f;
  return f;
}

aero::LinearModel model_of_size(int n) {
  if (n == 4) return aero::longitudinal(f4c().full);
  if (n == 5) return aero::lateral(f4c().full);
  return f4c().full;
}

/// Q = I; R = I except the thrust weight 1e-8 N^-2 (thrust in kN-sized units: with
/// 1 N^-2 the 12-state problem is so badly scaled, |X| ~ 1e7, that the solver
/// rightly reports an inaccurate solution).
Eigen::MatrixXd input_weight(const aero::LinearModel& m) {
  Eigen::MatrixXd R = Eigen::MatrixXd::Identity(m.B.cols(), m.B.cols());
  for (std::size_t j = 0; j < m.inputs.size(); ++j) {
    if (m.inputs[j] == "thrust") R(static_cast<Eigen::Index>(j), static_cast<Eigen::Index>(j)) = 1e-8;
  }
  return R;
}

void BM_Care(benchmark::State& st) {
  const aero::LinearModel m = model_of_size(static_cast<int>(st.range(0)));
  const Eigen::MatrixXd Q = Eigen::MatrixXd::Identity(m.A.rows(), m.A.rows());
  const Eigen::MatrixXd R = input_weight(m);
  for (auto _ : st) benchmark::DoNotOptimize(control::solve_care(m.A, m.B, Q, R).X.data());
}
BENCHMARK(BM_Care)->Arg(4)->Arg(5)->Arg(12)->Unit(benchmark::kMicrosecond);

void BM_Dare(benchmark::State& st) {
  const aero::LinearModel m = model_of_size(static_cast<int>(st.range(0)));
  const control::ZohMatrices d = control::zoh_matrices(m.A, m.B, 0.02);
  const Eigen::MatrixXd Q = Eigen::MatrixXd::Identity(m.A.rows(), m.A.rows());
  const Eigen::MatrixXd R = input_weight(m);
  for (auto _ : st) benchmark::DoNotOptimize(control::solve_dare(d.Ad, d.Bd, Q, R).X.data());
}
BENCHMARK(BM_Dare)->Arg(4)->Arg(5)->Arg(12)->Unit(benchmark::kMicrosecond);

// The thesis's theta -> delta_e locus at 1000 given gains (no refinement).
void BM_RootLocus1000Gains(benchmark::State& st) {
  const aero::LinearModel m = aero::longitudinal(f4c().full);
  const control::StateSpace sys = control::make_state_space(m.A, m.B, m.states, m.inputs);
  std::vector<double> gains;
  for (int i = 0; i < 1000; ++i) gains.push_back(-0.5 + 0.001 * i);
  control::RootLocusOptions o;
  o.max_points = 1000;
  for (auto _ : st) benchmark::DoNotOptimize(control::root_locus(sys, "theta", "delta_e", gains, o).poles.data());
}
BENCHMARK(BM_RootLocus1000Gains)->Unit(benchmark::kMillisecond);

// One controller step as the chain runs it: read the signals from the state,
// the sampled controller's update. SAS: pitch attitude + yaw damper; LQR: lateral.
void run_controller(benchmark::State& st, const aero::ControllerSpec& spec) {
  control::ControllerContext cc;
  cc.model = &f4c().model;
  cc.params = f4c().params;
  cc.trim = f4c().trim.point;
  cc.engine_dt_s = 0.01;
  const control::CommandSource cmd = control::make_command_source(
      [u0 = f4c().trim.controls](double) { return u0; }, control::make_controllers({spec}, cc), {0, 0, 0});
  aero::RigidBodyState s = f4c().trim.point.state;
  double t = 0;
  for (auto _ : st) {
    s.w_B_rad_s.x() = 1e-3 * std::sin(t);
    benchmark::DoNotOptimize(cmd(t, s));
    t += 0.01;
  }
}
void BM_ControllerStepSas(benchmark::State& st) {
  aero::ControllerSpec s;
  s.loops = {{"theta", aero::InputChannel::DeltaE, -0.1, 0.0, 0.0}, {"r", aero::InputChannel::DeltaR, -1.0, 1.0, 0.0}};
  run_controller(st, s);
}
BENCHMARK(BM_ControllerStepSas);
void BM_ControllerStepLqrLateral(benchmark::State& st) {
  aero::ControllerSpec s;
  s.kind = aero::ControllerKind::Lqr;
  s.states = {"v", "p", "r", "phi", "psi"};
  s.inputs = {"delta_a", "delta_r"};
  s.Q_diag = {{"phi", 1.0}, {"psi", 1.0}};
  s.R_diag = {{"delta_a", 1.0}, {"delta_r", 1.0}};
  run_controller(st, s);
}
BENCHMARK(BM_ControllerStepLqrLateral);

}  // namespace
