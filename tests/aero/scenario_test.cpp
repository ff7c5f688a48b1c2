// Tests for aero/scenario_loader.h: every shipped scenario (worlds/*.yaml)
// loads into the values its comments promise, units are converted at load
// time (deg -> rad, kt -> m/s, ft -> m, lb -> N), and bad scenarios, written
// to temporary files, fail with messages that name the file, the line, the
// field and the reason.
#include "aero/scenario_loader.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "aero/atmosphere.h"
#include "aero/rotation.h"
#include "test_paths.h"
#include "scenario_test_support.h"

namespace aero {
namespace {

using namespace scenario_test;

// ---- shipped scenarios ------------------------------------------------------------------------------

TEST(ScenarioFiles, EveryShippedScenarioLoads) {
  int n = 0;
  for (const auto& e : fs::directory_iterator(source_path("worlds"))) {
    if (e.path().extension() != ".yaml") continue;
    SCOPED_TRACE(e.path().string());
    EXPECT_NO_THROW({
      const Scenario s = load_scenario(e.path().string());
      EXPECT_FALSE(s.aircraft.empty() && s.rigid_bodies.empty());
      EXPECT_GT(s.simulation.steps, 0);
      EXPECT_EQ(s.name, e.path().stem().string());  // each file names itself after its file
    });
    ++n;
  }
  EXPECT_GE(n, 6);
}

TEST(ScenarioFiles, ElevatorStepIsTheThesisFigure14Input) {
  const Scenario s = load_scenario(source_path("worlds/f4c_elevator_step.yaml"));
  ASSERT_EQ(s.aircraft.size(), 1u);
  const ScenarioAircraft& a = s.aircraft[0];
  EXPECT_EQ(a.name, "f4c");
  EXPECT_EQ(a.file, "aircraft/f4c.yaml");
  EXPECT_EQ(fs::path(a.resolved_file), fs::path(f4c_path()).lexically_normal());
  EXPECT_NE(a.aircraft.name.find("F-4C"), std::string::npos);
  EXPECT_EQ(a.model, AeroModelKind::Perturbation);
  // Default initial: trim at the aircraft file's reference.
  EXPECT_EQ(a.initial.kind, InitialKind::Trim);
  EXPECT_EQ(a.initial.trim.mode, TrimMode::Level);
  EXPECT_DOUBLE_EQ(a.initial.trim.V_m_s, 178.0);
  EXPECT_DOUBLE_EQ(a.initial.trim.altitude_m, 10668.0);
  ASSERT_EQ(a.inputs.signals.size(), 1u);
  const InputSignal& sig = a.inputs.signals[0];
  EXPECT_EQ(sig.channel, InputChannel::DeltaE);
  EXPECT_EQ(sig.type, SignalType::Step);
  EXPECT_DOUBLE_EQ(sig.amplitude, 1.0 / 180.0);
  EXPECT_EQ(sig.t_start_s, 0.0);
  EXPECT_FALSE(a.actuators.use_rate_limits);
  EXPECT_EQ(s.simulation.engine, EngineKind::Linear);
  EXPECT_DOUBLE_EQ(s.simulation.duration_s, 600.0);
  EXPECT_DOUBLE_EQ(s.simulation.dt_s, 0.01);
  EXPECT_EQ(s.simulation.steps, 60000);
  EXPECT_EQ(s.simulation.substeps, 1);
  EXPECT_DOUBLE_EQ(s.simulation.gravity_m_s2, 9.80665);
  EXPECT_EQ(s.output.log_every, 1);
}

TEST(ScenarioFiles, RudderStepAndTriangle) {
  const Scenario r = load_scenario(source_path("worlds/f4c_rudder_step.yaml"));
  ASSERT_EQ(r.aircraft.at(0).inputs.signals.size(), 1u);
  EXPECT_EQ(r.aircraft[0].inputs.signals[0].channel, InputChannel::DeltaR);
  EXPECT_DOUBLE_EQ(r.aircraft[0].inputs.signals[0].amplitude, 1.0 / 180.0);

  const Scenario t = load_scenario(source_path("worlds/f4c_triangle_elevator.yaml"));
  const InputSchedule& in = t.aircraft.at(0).inputs;
  ASSERT_EQ(in.signals.size(), 1u);
  EXPECT_EQ(in.signals[0].type, SignalType::Triangle);
  EXPECT_DOUBLE_EQ(in.offset(InputChannel::DeltaE, 2.0), 1.0 / 180.0);  // peak at t0 + rise = 2 s
  EXPECT_DOUBLE_EQ(in.offset(InputChannel::DeltaE, 1.5), 0.5 / 180.0);
  EXPECT_EQ(in.offset(InputChannel::DeltaE, 3.0), 0.0);
}

TEST(ScenarioFiles, LinearVsNonlinearHasGrowingStepsOnSeparateAircraft) {
  const Scenario s = load_scenario(source_path("worlds/f4c_linear_vs_nonlinear.yaml"));
  ASSERT_EQ(s.aircraft.size(), 4u);
  const double k[] = {1, 2, 5, 10};
  for (std::size_t i = 0; i < 4; ++i) {
    SCOPED_TRACE(s.aircraft[i].name);
    ASSERT_EQ(s.aircraft[i].inputs.signals.size(), 1u);
    EXPECT_NEAR(s.aircraft[i].inputs.signals[0].amplitude, k[i] / 180.0, 1e-17);
    EXPECT_DOUBLE_EQ(s.aircraft[i].initial.east_m, 200.0 * static_cast<double>(i));
    EXPECT_EQ(s.aircraft[i].initial.trim.mode, TrimMode::Level);
  }
  EXPECT_EQ(s.simulation.engine, EngineKind::Native);
  EXPECT_EQ(s.simulation.integrator, IntegratorKind::Rk4);
}

TEST(ScenarioFiles, StepAndRecoveryReturnsToTrim) {
  const Scenario s = load_scenario(source_path("worlds/f4c_step_and_recovery.yaml"));
  const ScenarioAircraft& a = s.aircraft.at(0);
  const Controls trim{0.01, 0.0, 0.0, 0.0};
  EXPECT_DOUBLE_EQ(a.inputs.command(1.0, trim).delta_e_rad, 0.01);
  EXPECT_DOUBLE_EQ(a.inputs.command(3.0, trim).delta_e_rad, 0.01 - kDeg);  // amplitude_deg: -1 converted
  EXPECT_NEAR(a.inputs.command(5.0, trim).delta_e_rad, 0.01, 1e-17);
  EXPECT_DOUBLE_EQ(a.actuators.lag_delta_e_s, 0.05);
  EXPECT_DOUBLE_EQ(a.actuators.lag_s(InputChannel::Thrust), 0.5);
  EXPECT_TRUE(a.actuators.use_rate_limits);
  EXPECT_EQ(s.simulation.engine, EngineKind::Bullet);
  EXPECT_EQ(s.simulation.substeps, 2);
  EXPECT_EQ(s.simulation.steps, 6000);
  EXPECT_EQ(s.simulation.world.up_axis, WorldUpAxis::Z);
  EXPECT_TRUE(s.simulation.world.ground.enabled);
  EXPECT_EQ(s.simulation.world.on_ground_contact, GroundContact::Stop);
  EXPECT_EQ(s.output.log_every, 2);
}

TEST(ScenarioFiles, RigidBodyTumble) {
  const Scenario s = load_scenario(source_path("worlds/rigid_body_tumble.yaml"));
  EXPECT_TRUE(s.aircraft.empty());
  ASSERT_EQ(s.rigid_bodies.size(), 1u);
  const ScenarioRigidBody& b = s.rigid_bodies[0];
  EXPECT_EQ(b.name, "tumbler");
  EXPECT_DOUBLE_EQ(b.mass.mass_kg, 17642);
  EXPECT_DOUBLE_EQ(b.mass.Ixx_kg_m2, 33898);
  EXPECT_DOUBLE_EQ(b.mass.Iyy_kg_m2, 165669);
  EXPECT_DOUBLE_EQ(b.mass.Izz_kg_m2, 189496);
  EXPECT_DOUBLE_EQ(b.mass.Ixz_kg_m2, 2952);
  EXPECT_EQ(b.initial.w_B_rad_s, Eigen::Vector3d(0.5, 0.2, -0.3));
  EXPECT_EQ(b.initial.v_B_m_s, Eigen::Vector3d::Zero());
  EXPECT_DOUBLE_EQ(b.initial.altitude_m(), 1000.0);
  EXPECT_TRUE(b.initial.q_NB.isApprox(Eigen::Quaterniond::Identity()));
  EXPECT_EQ(s.simulation.gravity_m_s2, 0.0);
  EXPECT_DOUBLE_EQ(s.simulation.duration_s, 100.0);
}

// ---- conversions and defaults ------------------------------------------------------------------------

TEST(ScenarioLoader, ConvertsUnitsAtLoadTime) {
  const Scenario s = load_text(R"(
aircraft:
  - name: a1
    file: @AC
    initial:
      trim: {mode: turn, speed_kt: 346, altitude_ft: 35000, bank_deg: 30, heading_deg: 90, north_ft: 1000, east_m: 50}
    inputs:
      - {channel: delta_a, type: doublet, amplitude_deg: 2, t_start_s: 1, width_s: 0.5}
      - {channel: thrust, type: step, amplitude_lb: 1000}
      - {channel: delta_r, type: table, points_deg: [[0, 0], [2, 1.5]]}
  - name: a2
    file: @AC
    initial:
      state:
        north_m: 10
        east_ft: 100
        altitude_ft: 30000
        u_kt: 300
        w_ft_s: 10
        q_deg_s: 2
        phi_deg: 10
        theta_deg: 5
        psi_deg: -30
        controls: {delta_e_deg: -2, thrust_lb: 500}
    actuators: {lag_s: 0.1, use_rate_limits: off}
wind:
  speed_kt: 20
  from_deg: 270
  turbulence: {model: dryden, intensity: moderate, seed: 42}
simulation: {duration_s: 10, dt_s: 0.02, engine: native, integrator: dormand_prince, world: {up_axis: y}}
output: {log_every: 5, columns: [alpha_deg, beta_deg]}
)");
  ASSERT_EQ(s.aircraft.size(), 2u);
  const TrimRequest& t = s.aircraft[0].initial.trim;
  EXPECT_EQ(t.mode, TrimMode::Turn);
  EXPECT_NEAR(t.V_m_s, 346 * kKt, 1e-12);
  EXPECT_NEAR(t.altitude_m, 35000 * kFt, 1e-9);
  EXPECT_TRUE(t.turn_by_bank);
  EXPECT_NEAR(t.bank_rad, 30 * kDeg, 1e-15);
  EXPECT_NEAR(t.heading_rad, M_PI / 2, 1e-15);
  EXPECT_EQ(t.gamma_rad, 0.0);
  EXPECT_NEAR(s.aircraft[0].initial.north_m, 304.8, 1e-12);
  EXPECT_EQ(s.aircraft[0].initial.east_m, 50.0);
  const auto& sig = s.aircraft[0].inputs.signals;
  ASSERT_EQ(sig.size(), 3u);
  EXPECT_NEAR(sig[0].amplitude, 2 * kDeg, 1e-15);
  EXPECT_EQ(sig[0].width_s, 0.5);
  EXPECT_NEAR(sig[1].amplitude, 1000 * kLbf, 1e-9);
  EXPECT_EQ(sig[1].channel, InputChannel::Thrust);
  ASSERT_EQ(sig[2].points.size(), 2u);
  EXPECT_NEAR(sig[2].points[1].value, 1.5 * kDeg, 1e-15);
  EXPECT_EQ(sig[2].points[1].t_s, 2.0);

  const AircraftInitial& i2 = s.aircraft[1].initial;
  EXPECT_EQ(i2.kind, InitialKind::State);
  EXPECT_NEAR(i2.state.p_N_m.x(), 10, 1e-12);
  EXPECT_NEAR(i2.state.p_N_m.y(), 30.48, 1e-12);
  EXPECT_NEAR(i2.state.altitude_m(), 9144, 1e-9);
  EXPECT_NEAR(i2.state.v_B_m_s.x(), 300 * kKt, 1e-12);
  EXPECT_NEAR(i2.state.v_B_m_s.z(), 3.048, 1e-12);
  EXPECT_NEAR(i2.state.w_B_rad_s.y(), 2 * kDeg, 1e-15);
  const EulerAngles e = euler_from_quaternion(i2.state.q_NB);
  EXPECT_NEAR(e.phi_rad, 10 * kDeg, 1e-12);
  EXPECT_NEAR(e.theta_rad, 5 * kDeg, 1e-12);
  EXPECT_NEAR(e.psi_rad, -30 * kDeg, 1e-12);
  EXPECT_NEAR(i2.controls.delta_e_rad, -2 * kDeg, 1e-15);
  EXPECT_EQ(i2.controls.delta_a_rad, 0.0);
  EXPECT_NEAR(i2.controls.thrust_N, 500 * kLbf, 1e-9);
  EXPECT_EQ(s.aircraft[1].actuators.lag_delta_a_s, 0.1);
  EXPECT_EQ(s.aircraft[1].actuators.lag_thrust_s, 0.1);
  EXPECT_FALSE(s.aircraft[1].actuators.use_rate_limits);

  // Wind from the west (270 deg) blows toward the east: v_N = (0, +V, 0).
  EXPECT_NEAR(s.wind.steady_N_m_s.x(), 0.0, 1e-12);
  EXPECT_NEAR(s.wind.steady_N_m_s.y(), 20 * kKt, 1e-12);
  EXPECT_EQ(s.wind.steady_N_m_s.z(), 0.0);
  EXPECT_EQ(s.wind.turbulence.model, TurbulenceModel::Dryden);
  EXPECT_EQ(s.wind.turbulence.spec, TurbulenceSpec::Intensity);
  EXPECT_EQ(s.wind.turbulence.intensity, TurbulenceIntensity::Moderate);
  EXPECT_NEAR(s.wind.turbulence.W20_m_s, 30 * kKt, 1e-12);  // MIL-F-8785C moderate: W20 = 30 kt
  EXPECT_EQ(s.wind.turbulence.seed, 42u);
  EXPECT_EQ(s.simulation.steps, 500);
  EXPECT_EQ(s.simulation.engine, EngineKind::Native);
  EXPECT_EQ(s.simulation.integrator, IntegratorKind::DormandPrince);
  EXPECT_EQ(s.simulation.world.up_axis, WorldUpAxis::Y);
  EXPECT_FALSE(s.simulation.world.ground.enabled);
  EXPECT_EQ(s.output.log_every, 5);
  EXPECT_EQ(s.output.columns, (std::vector<std::string>{"alpha_deg", "beta_deg"}));
  EXPECT_EQ(s.name, "test");  // the file stem when the file has no name
}

TEST(ScenarioLoader, MachClimbTurnRateSigmaTurbulenceAndVectorWind) {
  const Scenario s = load_text(R"(
aircraft:
  - {name: c, file: @AC, initial: {trim: {mach: 0.5, altitude_m: 5000, gamma_deg: 3}}}
  - {name: t, file: @AC, initial: {trim: {speed_m_s: 170, turn_rate_deg_s: -2}}}
wind:
  steady_N_m_s: [1, -2, 0.5]
  turbulence: {model: dryden, sigma_ft_s: 10, length_ft: 1750}
simulation: {duration_s: 1, dt_s: 0.3}
)");
  const TrimRequest& c = s.aircraft.at(0).initial.trim;
  EXPECT_EQ(c.mode, TrimMode::Climb);  // inferred from gamma
  EXPECT_NEAR(c.V_m_s, 0.5 * isa1976(5000).a_m_s, 1e-9);
  EXPECT_NEAR(c.gamma_rad, 3 * kDeg, 1e-15);
  const TrimRequest& t = s.aircraft.at(1).initial.trim;
  EXPECT_EQ(t.mode, TrimMode::Turn);  // inferred from the turn rate
  EXPECT_FALSE(t.turn_by_bank);
  EXPECT_NEAR(t.turn_rate_rad_s, -2 * kDeg, 1e-15);
  EXPECT_DOUBLE_EQ(t.altitude_m, 10668);  // the reference altitude
  EXPECT_EQ(s.wind.steady_N_m_s, Eigen::Vector3d(1, -2, 0.5));
  EXPECT_EQ(s.wind.turbulence.spec, TurbulenceSpec::Sigma);
  EXPECT_NEAR(s.wind.turbulence.sigma_m_s, 3.048, 1e-12);
  EXPECT_NEAR(s.wind.turbulence.length_m, 533.4, 1e-9);
  // 1 / 0.3 = 3.33 steps: rounded up, the run ends at 1.2 s >= 1 s.
  EXPECT_EQ(s.simulation.steps, 4);
  EXPECT_EQ(s.simulation.engine, EngineKind::Bullet);  // the default engine
}

TEST(ScenarioLoader, StepCountToleratesRounding) {
  // 0.3 / 0.1 = 2.9999999999999996 in binary: three steps, not four.
  const Scenario s = load_text("aircraft: [{name: a, file: @AC}]\nsimulation: {duration_s: 0.3, dt_s: 0.1}\n");
  EXPECT_EQ(s.simulation.steps, 3);
}

TEST(ScenarioLoader, StateControlsDefaultToZeroAndTheReferenceThrust) {
  const Scenario s = load_text(R"(
aircraft:
  - name: a
    file: @AC
    initial: {state: {altitude_m: 10668, u_m_s: 178}}
simulation: {duration_s: 1, dt_s: 0.01}
)");
  const AircraftInitial& i = s.aircraft.at(0).initial;
  EXPECT_EQ(i.controls.delta_e_rad, 0.0);
  EXPECT_EQ(i.controls.thrust_N, s.aircraft[0].aircraft.thrust.reference_N);
  EXPECT_EQ(i.state.w_B_rad_s, Eigen::Vector3d::Zero());
}

TEST(ScenarioLoader, RelativeAircraftPathsStartAtTheScenarioDirectory) {
  const fs::path d = temp_dir();
  fs::create_directories(d / "sub" / "planes");
  fs::copy_file(f4c_path(), d / "sub" / "planes" / "jet.yaml");
  const std::string path = write_file(d / "sub" / "s.yaml",
                                      "aircraft: [{name: j, file: planes/jet.yaml}]\n"
                                      "simulation: {duration_s: 1, dt_s: 0.1}\n");
  const Scenario s = load_scenario(path);
  EXPECT_EQ(fs::path(s.aircraft.at(0).resolved_file), (d / "sub" / "planes" / "jet.yaml").lexically_normal());
  EXPECT_EQ(s.source_file, path);
}

// ---- bad scenarios ----------------------------------------------------------------------------------------

const char* const kSim = "simulation: {duration_s: 10, dt_s: 0.01}\n";

std::vector<BadCase> bad_cases() {
  const std::string ac = "aircraft:\n  - name: f4c\n    file: @AC\n";  // lines 1-3
  std::vector<BadCase> c;
  c.push_back({"unknown top-level section", ac + "simulaton: {duration_s: 10, dt_s: 0.01}  #<-\n", "simulaton",
               "unknown field", "did you mean 'simulation'?"});
  c.push_back({"missing simulation", "aircraft:  #<-\n  - {name: f4c, file: @AC}\n", "simulation",
               "missing (required section", "duration_s"});
  c.push_back({"dt zero", ac + "simulation:\n  duration_s: 10\n  dt_s: 0  #<-\n", "simulation.dt_s", "must be > 0"});
  c.push_back({"dt negative", ac + "simulation:\n  duration_s: 10\n  dt_s: -0.01  #<-\n", "simulation.dt_s",
               "must be > 0 (got -0.01)"});
  c.push_back({"duration zero", ac + "simulation:\n  duration_s: 0  #<-\n  dt_s: 0.01\n", "simulation.duration_s",
               "must be > 0"});
  c.push_back({"duration NaN", ac + "simulation:\n  duration_s: .nan  #<-\n  dt_s: 0.01\n", "simulation.duration_s",
               "must be a finite number"});
  c.push_back({"dt quoted", ac + "simulation:\n  duration_s: 10\n  dt_s: \"0.01\"  #<-\n", "simulation.dt_s",
               "quoted text", "remove the quotes"});
  c.push_back({"dt a list", ac + "simulation:\n  duration_s: 10\n  dt_s: [0.01]  #<-\n", "simulation.dt_s",
               "must be a number, got a list"});
  c.push_back({"dt longer than duration", ac + "simulation:\n  duration_s: 1\n  dt_s: 2  #<-\n", "simulation.dt_s",
               "longer than duration_s"});
  c.push_back({"too many steps", ac + "simulation:\n  duration_s: 1e7\n  dt_s: 0.01  #<-\n", "simulation.dt_s",
               "more than the limit 1e8"});
  c.push_back({"substeps zero", ac + "simulation:\n  duration_s: 10\n  dt_s: 0.01\n  substeps: 0  #<-\n",
               "simulation.substeps", "must lie between 1 and"});
  c.push_back({"substeps fractional", ac + "simulation:\n  duration_s: 10\n  dt_s: 0.01\n  substeps: 1.5  #<-\n",
               "simulation.substeps", "must be a whole number"});
  c.push_back({"engine misspelt", ac + "simulation:\n  duration_s: 10\n  dt_s: 0.01\n  engine: bulet  #<-\n",
               "simulation.engine", "unknown engine 'bulet'", "did you mean 'bullet'?"});
  c.push_back({"up axis", ac + "simulation:\n  duration_s: 10\n  dt_s: 0.01\n  world: {up_axis: x}  #<-\n",
               "simulation.world.up_axis", "unknown up axis 'x'", "use one of y, z"});
  c.push_back({"simulation not a mapping", ac + "simulation: 5  #<-\n", "simulation", "must be a mapping"});
  c.push_back({"aircraft file missing",
               "aircraft:\n  - name: f4c\n    file: no_such_plane.yaml  #<-\n" + std::string(kSim),
               "aircraft[0].file", "does not load: ", "a relative path starts at the scenario file's directory"});
  c.push_back({"duplicate names", ac + "  - name: f4c  #<-\n    file: @AC\n" + kSim, "aircraft[1].name",
               "'f4c' is used twice (first on line 2)"});
  c.push_back({"duplicate name across rigid bodies",
               ac + "rigid_bodies:\n  - {name: f4c, mass_kg: 1, Ixx_kg_m2: 1, Iyy_kg_m2: 1, Izz_kg_m2: 1}  #<-\n" +
                   kSim,
               "rigid_bodies[0].name", "used twice"});
  c.push_back({"name not an id", "aircraft:\n  - name: my jet  #<-\n    file: @AC\n" + std::string(kSim),
               "aircraft[0].name", "not a valid id"});
  c.push_back({"unknown channel", ac + "    inputs:\n      - {channel: elevator, type: step, amplitude_rad: 0.01}  #<-\n" + kSim,
               "aircraft[0].inputs[0].channel", "unknown control channel 'elevator'", "delta_e, delta_a, delta_r, thrust"});
  c.push_back({"unknown signal type", ac + "    inputs:\n      - {channel: delta_e, type: ramp, amplitude_rad: 0.01}  #<-\n" + kSim,
               "aircraft[0].inputs[0].type", "unknown signal type 'ramp'"});
  c.push_back({"radians on the thrust channel",
               ac + "    inputs:\n      - {channel: thrust, type: step, amplitude_rad: 0.01}  #<-\n" + kSim,
               "aircraft[0].inputs[0].amplitude_rad", "does not apply to type step on channel thrust",
               "did you mean 'amplitude_N'?"});
  c.push_back({"width on a step", ac + "    inputs:\n      - {channel: delta_e, type: step, amplitude_rad: 0.01, width_s: 1}  #<-\n" + kSim,
               "aircraft[0].inputs[0].width_s", "does not apply to type step"});
  c.push_back({"doublet without width", ac + "    inputs:\n      - {channel: delta_e, type: doublet, amplitude_deg: 1}  #<-\n" + kSim,
               "aircraft[0].inputs[0].width_s", "missing (required)"});
  c.push_back({"triangle negative rise",
               ac + "    inputs:\n      - {channel: delta_e, type: triangle, amplitude_deg: 1, rise_s: -1, fall_s: 1}  #<-\n" + kSim,
               "aircraft[0].inputs[0].rise_s", "must be >= 0"});
  c.push_back({"triangle of no duration",
               ac + "    inputs:\n      - {channel: delta_e, type: triangle, amplitude_deg: 1, rise_s: 0, fall_s: 0}  #<-\n" + kSim,
               "aircraft[0].inputs[0].fall_s", "rise_s + fall_s must be > 0"});
  c.push_back({"step without amplitude", ac + "    inputs:\n      - {channel: delta_e, type: step, t_start_s: 1}  #<-\n" + kSim,
               "aircraft[0].inputs[0].amplitude_rad", "missing (required)", "amplitude_deg"});
  c.push_back({"table times not increasing",
               ac + "    inputs:\n      - channel: delta_e\n        type: table\n        points_rad:\n"
                    "          - [0, 0]\n          - [1, 0.01]\n          - [1, 0.02]  #<-\n" + kSim,
               "aircraft[0].inputs[0].points_rad[2]", "time 1 s does not increase (previous point at 1 s)"});
  c.push_back({"table point not a pair",
               ac + "    inputs:\n      - {channel: delta_e, type: table, points_deg: [[0, 0], [1, 2, 3]]}  #<-\n" + kSim,
               "aircraft[0].inputs[0].points_deg[1]", "must be a pair [t_s, value]"});
  c.push_back({"plain points key", ac + "    inputs:\n      - {channel: delta_e, type: table, points: [[0, 0]]}  #<-\n" + kSim,
               "aircraft[0].inputs[0].points", "unknown field", "did you mean 'points_rad'?"});
  c.push_back({"inputs not a list", ac + "    inputs: {channel: delta_e}  #<-\n" + kSim, "aircraft[0].inputs",
               "must be a list of input signals"});
  c.push_back({"trim and state together",
               ac + "    initial:\n      trim: {mode: level}\n      state: {altitude_m: 1000, u_m_s: 100}  #<-\n" + kSim,
               "aircraft[0].initial.state", "cannot be given together with 'trim' (line 5)"});
  c.push_back({"initial empty", ac + "    initial: {}  #<-\n" + kSim, "aircraft[0].initial", "needs 'trim:' or 'state:'"});
  c.push_back({"level with gamma", ac + "    initial:\n      trim:\n        mode: level\n        gamma_deg: 3  #<-\n" + kSim,
               "aircraft[0].initial.trim.gamma_deg", "does not apply to mode level", "mode: climb"});
  c.push_back({"turn without bank", ac + "    initial:\n      trim:\n        mode: turn  #<-\n" + kSim,
               "aircraft[0].initial.trim.bank_deg", "missing (mode turn needs"});
  c.push_back({"turn by bank and rate",
               ac + "    initial:\n      trim:\n        bank_deg: 30\n        turn_rate_deg_s: 2  #<-\n" + kSim,
               "aircraft[0].initial.trim.turn_rate_deg_s", "not both"});
  c.push_back({"two spellings of the speed",
               ac + "    initial:\n      trim:\n        speed_m_s: 178\n        speed_kt: 346  #<-\n" + kSim,
               "aircraft[0].initial.trim.speed_kt", "gives the same quantity as 'aircraft[0].initial.trim.speed_m_s'"});
  c.push_back({"trim above the atmosphere", ac + "    initial: {trim: {altitude_ft: 400000}}  #<-\n" + kSim,
               "aircraft[0].initial.trim.altitude_ft", "outside the ISA 1976 atmosphere"});
  c.push_back({"trim mode misspelt", ac + "    initial: {trim: {mode: levle}}  #<-\n" + kSim,
               "aircraft[0].initial.trim.mode", "unknown trim mode 'levle'", "did you mean 'level'?"});
  c.push_back({"state without speed", ac + "    initial:\n      state:  #<-\n        altitude_m: 1000\n" + kSim,
               "aircraft[0].initial.state.u_m_s", "missing (required)"});
  c.push_back({"state pitch beyond 90 deg",
               ac + "    initial:\n      state:\n        altitude_m: 1000\n        u_m_s: 100\n        theta_deg: 100  #<-\n" + kSim,
               "aircraft[0].initial.state.theta_deg", "must lie between -90 deg and 90 deg"});
  c.push_back({"controls outside the limits",
               ac + "    initial:\n      state:\n        altitude_m: 1000\n        u_m_s: 100\n        controls:\n"
                    "          delta_e_deg: 40  #<-\n" + kSim,
               "aircraft[0].initial.state.controls.delta_e_deg", "outside the aircraft file's limits [-25, 25] deg"});
  c.push_back({"coefficient model for a Cook file", ac + "    model: coefficient  #<-\n" + kSim, "aircraft[0].model",
               "needs an aircraft file with 'form: coefficients'", "model: perturbation"});
  c.push_back({"unknown aircraft field", ac + "    inital: {trim: {mode: level}}  #<-\n" + kSim, "aircraft[0].inital",
               "unknown field", "did you mean 'initial'?"});
  c.push_back({"actuator lag negative", ac + "    actuators:\n      lag_s: {delta_e: -0.1}  #<-\n" + kSim,
               "aircraft[0].actuators.lag_s.delta_e", "must be >= 0"});
  c.push_back({"rate-limit flag not boolean", ac + "    actuators: {use_rate_limits: maybe}  #<-\n" + kSim,
               "aircraft[0].actuators.use_rate_limits", "must be true or false, got 'maybe'"});
  c.push_back({"no bodies", "aircraft: []  #<-\n" + std::string(kSim), "aircraft", "the scenario has no bodies"});
  c.push_back({"rigid body inertia impossible",
               "rigid_bodies:\n  - name: b\n    mass_kg: 1\n    Ixx_kg_m2: 1\n    Iyy_kg_m2: 1\n    Izz_kg_m2: 5  #<-\n" +
                   std::string(kSim),
               "rigid_bodies[0].Izz_kg_m2", "exceeds Ixx_kg_m2 + Iyy_kg_m2"});
  c.push_back({"rigid body with controls",
               "rigid_bodies:\n  - name: b\n    mass_kg: 1\n    Ixx_kg_m2: 1\n    Iyy_kg_m2: 1\n    Izz_kg_m2: 1\n"
               "    initial: {state: {controls: {delta_e_rad: 0}}}  #<-\n" + std::string(kSim),
               "rigid_bodies[0].initial.state.controls", "unknown field"});
  c.push_back({"wind vector of two", ac + kSim + "wind: {steady_N_m_s: [1, 2]}  #<-\n", "wind.steady_N_m_s",
               "must have 3 entries [north, east, down], got 2"});
  c.push_back({"wind given twice", ac + kSim + "wind:\n  steady_N_m_s: [1, 2, 0]\n  speed_m_s: 5  #<-\n  from_deg: 90\n",
               "wind.speed_m_s", "cannot be combined with steady_N_m_s (line"});
  c.push_back({"wind speed without direction", ac + kSim + "wind:  #<-\n  speed_kt: 10\n", "wind.from_rad",
               "missing (required)", "from_deg"});
  c.push_back({"turbulence strength twice",
               ac + kSim + "wind:\n  turbulence:\n    model: dryden\n    intensity: light\n    sigma_m_s: 1  #<-\n    length_m: 500\n",
               "wind.turbulence.sigma_m_s", "second time"});
  c.push_back({"turbulence intensity misspelt",
               ac + kSim + "wind: {turbulence: {model: dryden, intensity: moderat}}  #<-\n",
               "wind.turbulence.intensity", "unknown turbulence intensity 'moderat'", "did you mean 'moderate'?"});
  c.push_back({"turbulence without model", ac + kSim + "wind:\n  turbulence:  #<-\n    intensity: light\n",
               "wind.turbulence.model", "missing (required: turbulence model)"});
  c.push_back({"log_every zero", ac + kSim + "output: {log_every: 0}  #<-\n", "output.log_every", "must lie between 1"});
  c.push_back({"unknown column", ac + kSim + "output:\n  columns: [mach, alpha_degs]  #<-\n", "output.columns[1]",
               "unknown column 'alpha_degs'", "did you mean 'alpha_deg'?"});
  c.push_back({"column listed twice", ac + kSim + "output:\n  columns:\n    - alpha_deg\n    - alpha_deg  #<-\n",
               "output.columns[1]", "'alpha_deg' is listed twice"});
  // The default trim (the reference, 10668 m) has no line of its own: the error points at the entry.
  c.push_back({"aircraft below the ground",
               "aircraft:\n  - name: f4c  #<-\n    file: @AC\n"
               "simulation:\n  duration_s: 10\n  dt_s: 0.01\n  world: {ground: {altitude_m: 12000}}\n",
               "aircraft[0]", "below the ground"});
  c.push_back({"key twice", ac + "simulation:\n  duration_s: 10\n  dt_s: 0.01\n  dt_s: 0.02  #<-\n", "simulation.dt_s",
               "appears twice (first on line 6)"});
  c.push_back({"malformed YAML", ac + "simulation:\n  duration_s: 10\n  dt_s: 0.01: 3  #<-\n", "", "malformed YAML"});
  return c;
}

TEST(ScenarioLoaderErrors, BadScenariosNameFileLineFieldAndReason) {
  const auto cases = bad_cases();
  ASSERT_GE(cases.size(), 20u);
  expect_load_errors(cases);
}

TEST(ScenarioLoaderErrors, ABrokenAircraftFileIsReportedWithBothFiles) {
  const fs::path d = temp_dir();
  // The shipped F-4C with a negative mass; find the line it is on.
  std::ifstream in(f4c_path());
  std::ostringstream text;
  int mass_line = 0;
  std::string l;
  for (int n = 1; std::getline(in, l); ++n) {
    if (l.find("mass_kg:") != std::string::npos) {
      l = "  mass_kg: -3";
      mass_line = n;
    }
    text << l << "\n";
  }
  ASSERT_GT(mass_line, 0);
  const std::string plane = write_file(d / "broken_f4c.yaml", text.str());
  const std::string scen = write_file(d / "s.yaml", "aircraft:\n  - name: x\n    file: broken_f4c.yaml\n" + std::string(kSim));
  try {
    load_scenario(scen);
    FAIL() << "loaded";
  } catch (const LoadError& e) {
    const std::string what = e.what();
    EXPECT_EQ(e.file(), scen);
    EXPECT_EQ(e.line(), 3);
    EXPECT_EQ(e.field(), "aircraft[0].file");
    const std::string inner = fs::path(plane).lexically_normal().string() + ":" + std::to_string(mass_line) +
                              ": field 'mass.mass_kg': must be > 0 (got -3)";
    EXPECT_NE(what.find(inner), std::string::npos) << what;
    EXPECT_EQ(what.rfind(scen + ":3: field 'aircraft[0].file': the aircraft file does not load: ", 0), 0u) << what;
    EXPECT_NE(e.fix().find("mass_kg: 1247"), std::string::npos) << what;  // the aircraft loader's own fix
  }
}

TEST(ScenarioLoaderErrors, FileProblemsHaveNoLine) {
  const fs::path d = temp_dir();
  try {
    load_scenario((d / "missing.yaml").string());
    FAIL();
  } catch (const LoadError& e) {
    EXPECT_EQ(e.line(), 0);
    EXPECT_EQ(e.reason(), "file not found");
  }
  try {
    load_scenario(d.string());
    FAIL();
  } catch (const LoadError& e) {
    EXPECT_NE(e.reason().find("is a directory, not a scenario file"), std::string::npos);
  }
  const std::string empty = write_file(d / "empty.yaml", "# nothing\n");
  try {
    load_scenario(empty);
    FAIL();
  } catch (const LoadError& e) {
    EXPECT_EQ(e.reason(), "the file is empty");
  }
  const std::string list = write_file(d / "list.yaml", "- a\n- b\n");
  try {
    load_scenario(list);
    FAIL();
  } catch (const LoadError& e) {
    EXPECT_EQ(e.line(), 1);
    EXPECT_NE(e.reason().find("must be a mapping of scenario sections"), std::string::npos);
    EXPECT_NE(e.fix().find("worlds/README.md"), std::string::npos);
  }
}

// The engine names of the scenario files and the CLI: engine_kind_from inverts
// to_string (aero/scenario.h) and names what it cannot read.
TEST(ScenarioNames, EngineKindFromInvertsToStringAndRejectsOtherNames) {
  for (const EngineKind k : {EngineKind::Bullet, EngineKind::Native, EngineKind::Linear}) {
    EXPECT_EQ(engine_kind_from(to_string(k)), k) << to_string(k);
  }
  for (const std::string bad : {"", "Bullet", "rk4", "native "}) {
    try {
      engine_kind_from(bad);
      ADD_FAILURE() << "no error for \"" << bad << "\"";
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find("\"" + bad + "\""), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("bullet, native or linear"), std::string::npos) << e.what();
    }
  }
}

}  // namespace
}  // namespace aero
