// Tests of the Bullet engine (plugin/bullet_engine.h) and of the scenario runner
// that feeds it (plugin/scenario_runner.h), always against an independent truth:
//   - an equilibrium of the ODE (a trim) is an equilibrium of every consistent
//     integrator, Bullet's semi-implicit Euler included;
//   - a second method: the native engine (Dormand-Prince, rtol = atol = 1e-10
//     inside every step, or RK4 at a far smaller step) with the same chain, so
//     the difference is Bullet's integration error only and must shrink at
//     Bullet's order (1; design.md "Known traps");
//   - conservation laws: a torque-free body keeps its rotational energy
//     T = 1/2 w_B' I_B w_B and its angular momentum H_N = R_NB I_B w_B;
//   - invariances: the same substeps grouped differently, several aircraft in
//     one world against one aircraft per world;
//   - the linear engine (exact ZOH of the Jacobian model) against the
//     nonlinear one (thesis figs. 16-17).
// Each measured value is written next to its assertion; tolerances are set a
// little above it.
#include "plugin/bullet_engine.h"
#include "tests/test_constants.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "aero/air_data.h"
#include "aero/rotation.h"
#include "aero/scenario_loader.h"
#include "plugin/scenario_runner.h"

namespace {


aero::Scenario from_yaml(const std::string& text) {
  return aero::load_scenario_from_string(text, "bullet_engine_test.yaml", kWorlds);
}

// The F-4C of thesis example 5.4 (perturbation model) trimmed at its reference
// condition, with `inputs` (a YAML flow list) and ideal actuators unless told.
std::string f4c_yaml(const std::string& inputs, const std::string& actuators = "{use_rate_limits: false}",
                     const std::string& name = "f4c", double east_m = 0.0) {
  return "aircraft:\n"
         "  - name: " + name + "\n"
         "    file: aircraft/f4c.yaml\n"
         "    model: perturbation\n"
         "    initial: {trim: {mode: level, east_m: " + std::to_string(east_m) + "}}\n"
         "    inputs: " + inputs + "\n"
         "    actuators: " + actuators + "\n";
}

std::string simulation_yaml(const std::string& engine = "bullet", double duration_s = 10, double dt_s = 0.01) {
  return "simulation: {duration_s: " + std::to_string(duration_s) + ", dt_s: " + std::to_string(dt_s) +
         ", engine: " + engine + "}\n";
}

const std::string kElevatorStep = "[{channel: delta_e, type: step, amplitude_rad: 0.005555555555555556, t_start_s: 1}]";
const std::string kRudderStep = "[{channel: delta_r, type: step, amplitude_rad: 0.005555555555555556, t_start_s: 1}]";

struct RunSpec {
  aero::EngineKind engine = aero::EngineKind::Bullet;
  aero::IntegratorKind integrator = aero::IntegratorKind::Rk4;
  double dt_s = 1.0 / 240;
  double duration_s = 10;
  int substeps = 1;
  int log_every = 1;
};

std::vector<control::FlightLog> run(aero::Scenario sc, const RunSpec& r) {
  sc.output.log_every = r.log_every;
  plugin::RunOverrides o;
  o.engine = r.engine;
  o.integrator = r.integrator;
  o.dt_s = r.dt_s;
  o.duration_s = r.duration_s;
  o.substeps = r.substeps;
  return plugin::run_scenario(sc, o);
}

control::FlightLog run1(const aero::Scenario& sc, const RunSpec& r) {
  std::vector<control::FlightLog> logs = run(sc, r);
  EXPECT_EQ(logs.size(), 1u);
  EXPECT_TRUE(logs.front().status.ok) << logs.front().status.reason;
  return logs.front();
}

RunSpec bullet(double dt, double duration) { return {aero::EngineKind::Bullet, aero::IntegratorKind::Rk4, dt, duration}; }
RunSpec dormand_prince(double dt, double duration) {
  return {aero::EngineKind::Native, aero::IntegratorKind::DormandPrince, dt, duration};
}

// Quantities compared, named as the CSV columns.
using Quantity = std::function<double(const control::FlightSample&)>;
const std::map<std::string, Quantity>& quantities() {
  static const std::map<std::string, Quantity> q = {
      {"u_m_s", [](const control::FlightSample& s) { return s.state.v_B_m_s.x(); }},
      {"v_m_s", [](const control::FlightSample& s) { return s.state.v_B_m_s.y(); }},
      {"w_m_s", [](const control::FlightSample& s) { return s.state.v_B_m_s.z(); }},
      {"p_rad_s", [](const control::FlightSample& s) { return s.state.w_B_rad_s.x(); }},
      {"q_rad_s", [](const control::FlightSample& s) { return s.state.w_B_rad_s.y(); }},
      {"r_rad_s", [](const control::FlightSample& s) { return s.state.w_B_rad_s.z(); }},
      {"phi_rad", [](const control::FlightSample& s) { return aero::euler_from_quaternion(s.state.q_NB).phi_rad; }},
      {"theta_rad",
       [](const control::FlightSample& s) { return aero::euler_from_quaternion(s.state.q_NB).theta_rad; }},
      {"psi_rad", [](const control::FlightSample& s) { return aero::euler_from_quaternion(s.state.q_NB).psi_rad; }},
      {"alt_m", [](const control::FlightSample& s) { return s.state.altitude_m(); }},
      {"north_m", [](const control::FlightSample& s) { return s.state.p_N_m.x(); }},
      {"east_m", [](const control::FlightSample& s) { return s.state.p_N_m.y(); }},
  };
  return q;
}

// max |a - b| of one quantity over the samples both logs have at the same
// time (a: every stride_a-th sample, b: every stride_b-th).
double max_error(const control::FlightLog& a, const control::FlightLog& b, const std::string& quantity,
                 size_t stride_a = 1, size_t stride_b = 1) {
  const Quantity& f = quantities().at(quantity);
  double worst = 0;
  size_t n = 0;
  for (size_t i = 0; i * stride_a < a.samples.size() && i * stride_b < b.samples.size(); ++i, ++n) {
    const control::FlightSample& x = a.samples[i * stride_a];
    const control::FlightSample& y = b.samples[i * stride_b];
    EXPECT_NEAR(x.t_s, y.t_s, 1e-9);
    worst = std::max(worst, std::abs(f(x) - f(y)));
  }
  EXPECT_GT(n, 1u);
  return worst;
}

// ---------------------------------------------------------------------------
// 1. Equilibrium. Truth: the trim is a fixed point of the 6-DOF ODE (trim
// residual ~1e-10); a consistent one-step integrator maps a fixed point to
// itself, Bullet's semi-implicit Euler as much as RK4, so any drift is the trim
// residual times t (plus rounding), not integration error.
// ---------------------------------------------------------------------------
struct Drift {
  double u = 0, w = 0, q = 0, theta = 0, alt = 0;
};

Drift drift_of(const control::FlightLog& log) {
  Drift d;
  const control::FlightSample& s0 = log.samples.front();
  const auto& q = quantities();
  for (const control::FlightSample& s : log.samples) {
    d.u = std::max(d.u, std::abs(q.at("u_m_s")(s) - q.at("u_m_s")(s0)));
    d.w = std::max(d.w, std::abs(q.at("w_m_s")(s) - q.at("w_m_s")(s0)));
    d.q = std::max(d.q, std::abs(q.at("q_rad_s")(s) - q.at("q_rad_s")(s0)));
    d.theta = std::max(d.theta, std::abs(q.at("theta_rad")(s) - q.at("theta_rad")(s0)));
    d.alt = std::max(d.alt, std::abs(q.at("alt_m")(s) - q.at("alt_m")(s0)));
  }
  return d;
}

TEST(BulletEngine, TrimIsHeldFor60SecondsAt240Hz) {
  // GIVEN the trimmed F-4C, no input
  const aero::Scenario sc = from_yaml(f4c_yaml("[]") + simulation_yaml());
  // WHEN flown 60 s at 240 Hz on Bullet and on the native engine (RK4)
  const control::FlightLog b = run1(sc, bullet(1.0 / 240, 60));
  const control::FlightLog n = run1(sc, {aero::EngineKind::Native, aero::IntegratorKind::Rk4, 1.0 / 240, 60});
  ASSERT_EQ(b.samples.size(), 14401u);
  ASSERT_EQ(n.samples.size(), 14401u);
  const Drift db = drift_of(b), dn = drift_of(n);
  std::printf("  [trim 60 s, 240 Hz] bullet: du %.2e m/s, dw %.2e m/s, dq %.2e rad/s, dtheta %.2e rad, dalt %.2e m\n",
              db.u, db.w, db.q, db.theta, db.alt);
  std::printf("  [trim 60 s, 240 Hz] native: du %.2e m/s, dw %.2e m/s, dq %.2e rad/s, dtheta %.2e rad, dalt %.2e m\n",
              dn.u, dn.w, dn.q, dn.theta, dn.alt);
  // THEN both stay at the trim
  // (measured: bullet du 0, dw 1.1e-14 m/s, dq 1.2e-16 rad/s, dtheta 0, dalt 0;
  //  native du 0, dw 0, dq 1.4e-17 rad/s, dtheta 0, dalt 0: the trim is exact to rounding)
  for (const Drift& d : {db, dn}) {
    EXPECT_LT(d.u, 1e-12);
    EXPECT_LT(d.w, 1e-12);
    EXPECT_LT(d.q, 1e-14);
    EXPECT_LT(d.theta, 1e-13);
    EXPECT_LT(d.alt, 1e-9);
  }
  // AND the aircraft flies 60 s at 178 m/s along the trim's flight path (gamma = 0)
  const double north = b.samples.back().state.p_N_m.x() - b.samples.front().state.p_N_m.x();
  EXPECT_NEAR(north, 60 * 178.0, 1e-3 * 60 * 178);
  EXPECT_NEAR(north, n.samples.back().state.p_N_m.x() - n.samples.front().state.p_N_m.x(), 1e-6);
}

// A steady wind is a Galilean shift: the trim is the air mass's (aero/trim.h),
// so a trimmed aircraft in a 20 m/s crosswind with an updraft flies on at its
// trim airspeed, alpha and beta = 0, wings level, on every engine; its ground
// track crabs with the wind. Before the trim took the wind, the F-4C started
// at beta -6.4 deg and banked 17 deg within 2 s (an external review).
TEST(BulletEngine, TrimInASteadyWindIsHeldOnEveryEngine) {
  const aero::Scenario sc =
      from_yaml(f4c_yaml("[]") + "wind: {steady_N_m_s: [0, 20, -2]}\n" + simulation_yaml("bullet", 20, 0.01));
  const auto& q = quantities();
  const Eigen::Vector3d wind_N(0, 20, -2);
  for (const RunSpec& spec : {bullet(1.0 / 240, 20), RunSpec{aero::EngineKind::Native, aero::IntegratorKind::Rk4, 0.01, 20},
                              RunSpec{aero::EngineKind::Linear, aero::IntegratorKind::Rk4, 0.01, 20}}) {
    const control::FlightLog log = run1(sc, spec);
    double dV = 0, beta = 0, phi = 0, dalpha = 0;
    const control::FlightSample& s0 = log.samples.front();
    // air data computed here from the state and the wind (not the log's own)
    const auto air = [&wind_N](const control::FlightSample& s) {
      return aero::air_data_from_velocity(s.state.v_B_m_s - s.state.q_NB.conjugate() * wind_N);
    };
    for (const control::FlightSample& s : log.samples) {
      dV = std::max(dV, std::abs(air(s).V_m_s - 178.0));
      beta = std::max(beta, std::abs(air(s).beta_rad));
      phi = std::max(phi, std::abs(q.at("phi_rad")(s)));
      dalpha = std::max(dalpha, std::abs(air(s).alpha_rad - air(s0).alpha_rad));
    }
    SCOPED_TRACE(log.engine);
    EXPECT_LT(dV, 1e-9);
    EXPECT_LT(beta, 1e-10);
    EXPECT_LT(phi, 1e-10);
    EXPECT_LT(dalpha, 1e-10);
    // the ground track: 20 s of the air velocity (north) plus the wind
    const Eigen::Vector3d moved = log.samples.back().state.p_N_m - s0.state.p_N_m;
    EXPECT_NEAR(moved.y(), 20 * 20.0, 1e-6);
    EXPECT_NEAR(moved.x(), 20 * 178.0, 1e-3 * 20 * 178);
  }
}

// MIL-F-8785C's turbulence scales are functions of the height above ground
// (aero/turbulence.h): the Navion 100 m above a ground plane at 900 m draws the
// same first gust as 100 m above a ground plane at 0 (same seed, same airspeed,
// same height), and not the gust of 1000 m (where sigma_w is 2.2x and L_w 5x,
// figure 7 and the low-altitude model). It took the altitude above sea level.
TEST(ScenarioRunner, TurbulenceScalesWithTheHeightAboveTheGround) {
  const auto first_gust = [](double altitude_m, double ground_m) {
    const std::string text =
        "aircraft:\n"
        "  - name: navion\n"
        "    file: aircraft/navion.yaml\n"
        "    initial: {trim: {mode: level, speed_m_s: 55, altitude_m: " + std::to_string(altitude_m) + "}}\n"
        "wind: {turbulence: {model: dryden, intensity: moderate, seed: 7}}\n"
        "simulation: {duration_s: 0.1, dt_s: 0.01, engine: native, world: {ground: {enabled: true, altitude_m: " +
        std::to_string(ground_m) + "}}}\n";
    return run1(from_yaml(text), {aero::EngineKind::Native, aero::IntegratorKind::Rk4, 0.01, 0.1})
        .samples.front()
        .gust_B_m_s;
  };
  const Eigen::Vector3d at_100_over_0 = first_gust(100, 0), at_100_over_900 = first_gust(1000, 900);
  const Eigen::Vector3d at_1000_over_0 = first_gust(1000, 0);
  ASSERT_GT(at_100_over_0.norm(), 0.0);
  EXPECT_LT((at_100_over_900 - at_100_over_0).norm(), 1e-9 * at_100_over_0.norm());
  EXPECT_GT((at_1000_over_0 - at_100_over_0).norm(), 1e-3 * at_100_over_0.norm());
}

// ---------------------------------------------------------------------------
// 2. Elevator step, Bullet against the native engine. Truth: the native
// engine with Dormand-Prince at rtol = atol = 1e-10 inside each step, with the
// same dt and the same chain (ideal actuators, so both see the same
// piecewise-constant elevator); the difference is Bullet's integration error,
// first order: e(dt) ~ C dt, so log2(e(dt) / e(dt/2)) ~ 1.
// ---------------------------------------------------------------------------
double order(double e_coarse, double e_fine) { return std::log2(e_coarse / e_fine); }

TEST(BulletEngine, ElevatorStepConvergesToNativeAtFirstOrder) {
  // GIVEN the trimmed F-4C and a 1/180 rad elevator step at t = 1 s (thesis fig. 14)
  const aero::Scenario sc = from_yaml(f4c_yaml(kElevatorStep) + simulation_yaml());
  const std::vector<double> dts = {1.0 / 60, 1.0 / 120, 1.0 / 240, 1.0 / 480};
  const std::vector<std::string> names = {"u_m_s", "w_m_s", "q_rad_s", "theta_rad", "alt_m"};
  std::map<std::string, std::vector<double>> e;
  // WHEN flown 20 s on Bullet and on the native reference at each dt
  for (double dt : dts) {
    const control::FlightLog b = run1(sc, bullet(dt, 20)), n = run1(sc, dormand_prince(dt, 20));
    for (const std::string& q : names) e[q].push_back(max_error(b, n, q));
  }
  std::printf("  [elevator step, 20 s] max |bullet - native DP|, same dt\n  %-10s", "quantity");
  for (double dt : dts) std::printf("  dt=1/%-5.0f", 1 / dt);
  std::printf("  orders\n");
  for (const std::string& q : names) {
    std::printf("  %-10s", q.c_str());
    for (double v : e[q]) std::printf("  %.3e ", v);
    for (size_t i = 0; i + 1 < dts.size(); ++i) std::printf("  %.3f", order(e[q][i], e[q][i + 1]));
    std::printf("\n");
  }
  // THEN the error falls as dt. Measured (max |bullet - native|, dt = 1/60, 1/120, 1/240, 1/480):
  //   u      4.466e-3  2.232e-3  1.116e-3  5.579e-4 m/s    orders 1.000 1.000 1.000
  //   w      2.721e-2  1.358e-2  6.783e-3  3.390e-3 m/s    orders 1.003 1.001 1.001
  //   q      8.033e-5  3.994e-5  1.992e-5  9.945e-6 rad/s  orders 1.008 1.004 1.002
  //   theta  1.604e-4  8.012e-5  4.004e-5  2.001e-5 rad    orders 1.002 1.001 1.000
  //   alt    1.093e-1  5.464e-2  2.732e-2  1.366e-2 m      orders 1.000 1.000 1.000
  EXPECT_LT(e["u_m_s"][2], 1.3e-3);
  EXPECT_LT(e["q_rad_s"][2], 2.3e-5);
  EXPECT_LT(e["theta_rad"][2], 4.6e-5);
  for (const char* q : {"u_m_s", "q_rad_s", "theta_rad"}) {
    for (size_t i = 0; i + 1 < dts.size(); ++i) {
      EXPECT_GE(order(e[q][i], e[q][i + 1]), 0.8) << q << " dt 1/" << 1 / dts[i];
      EXPECT_LE(order(e[q][i], e[q][i + 1]), 1.2) << q << " dt 1/" << 1 / dts[i];
    }
  }
}

// ---------------------------------------------------------------------------
// 3. Torque-free asymmetric rigid body (worlds/rigid_body_tumble.yaml: F-4C
// inertia with Ixz = 2952 kg m^2, w0 = (0.5, 0.2, -0.3) rad/s, g = 0).
// Truths: T = 1/2 w_B' I_B w_B and H_N = R_NB I_B w_B are constant; the motion
// itself from the native RK4 engine at dt = 1/6000 s (RK4 error ~ (|w| dt)^4 ~
// 1e-16: the reference), compared on the 0.05 s grid that every dt shares.
// ---------------------------------------------------------------------------
struct TumbleErrors {
  double w_abs = 0;   ///< max |w_B - w_B,ref|, rad/s
  double T_rel = 0;   ///< max |T - T0| / T0
  double H_rel = 0;   ///< max ||H_N| - |H_N0|| / |H_N0|
  double Hv_rel = 0;  ///< max |H_N - H_N0| / |H_N0| (the vector)
};

TumbleErrors tumble_errors(const control::FlightLog& log, const control::FlightLog& ref, const Eigen::Matrix3d& I) {
  TumbleErrors e;
  auto H_N = [&](const aero::RigidBodyState& x) { return Eigen::Vector3d(x.q_NB.normalized() * (I * x.w_B_rad_s)); };
  auto T = [&](const aero::RigidBodyState& x) { return 0.5 * x.w_B_rad_s.dot(I * x.w_B_rad_s); };
  const aero::RigidBodyState& x0 = log.samples.front().state;
  const Eigen::Vector3d H0 = H_N(x0);
  const double T0 = T(x0);
  EXPECT_EQ(log.samples.size(), ref.samples.size());
  for (size_t i = 0; i < std::min(log.samples.size(), ref.samples.size()); ++i) {
    const aero::RigidBodyState& x = log.samples[i].state;
    EXPECT_NEAR(log.samples[i].t_s, ref.samples[i].t_s, 1e-9);
    e.w_abs = std::max(e.w_abs, (x.w_B_rad_s - ref.samples[i].state.w_B_rad_s).norm());
    e.T_rel = std::max(e.T_rel, std::abs(T(x) - T0) / T0);
    e.H_rel = std::max(e.H_rel, std::abs(H_N(x).norm() - H0.norm()) / H0.norm());
    e.Hv_rel = std::max(e.Hv_rel, (H_N(x) - H0).norm() / H0.norm());
  }
  return e;
}

RunSpec on_grid(RunSpec r, double grid_s) {
  r.log_every = static_cast<int>(std::lround(grid_s / r.dt_s));
  return r;
}

TEST(BulletEngine, TorqueFreeTumbleConvergesFirstOrderNativeRk4Conserves) {
  // GIVEN the shipped tumbling body
  const aero::Scenario sc = aero::load_scenario(kWorlds + "/rigid_body_tumble.yaml");
  ASSERT_EQ(sc.rigid_bodies.size(), 1u);
  const Eigen::Matrix3d I = sc.rigid_bodies[0].mass.inertia_B();
  ASSERT_EQ(sc.rigid_bodies[0].mass.Ixz_kg_m2, 2952.0);
  const double T_end = 20, grid = 0.05;
  const control::FlightLog ref =
      run1(sc, on_grid({aero::EngineKind::Native, aero::IntegratorKind::Rk4, 1.0 / 6000, T_end}, grid));
  ASSERT_EQ(ref.samples.size(), 401u);
  // WHEN run on Bullet and on the native RK4 engine at each dt
  const std::vector<double> dts = {1.0 / 60, 1.0 / 120, 1.0 / 240, 1.0 / 1000};
  std::vector<TumbleErrors> eb, en;
  for (double dt : dts) {
    eb.push_back(tumble_errors(run1(sc, on_grid(bullet(dt, T_end), grid)), ref, I));
    en.push_back(tumble_errors(
        run1(sc, on_grid({aero::EngineKind::Native, aero::IntegratorKind::Rk4, dt, T_end}, grid)), ref, I));
  }
  std::printf("  [torque-free tumble, 20 s, w0 = (0.5, 0.2, -0.3) rad/s, Ixz = 2952 kg m^2; reference native RK4 "
              "dt = 1/6000 s]\n");
  std::printf("  | engine      | dt [s] | max abs w error [rad/s] | max energy drift dT/T | max abs-H drift "
              "d|H_N|/|H_N| | max dH_N/|H_N| (vector) |\n");
  std::printf("  |---|---|---|---|---|---|\n");
  for (size_t i = 0; i < dts.size(); ++i) {
    for (const auto& [engine, e] : {std::pair{"bullet", eb[i]}, std::pair{"native RK4", en[i]}}) {
      std::printf("  | %-11s | 1/%-4.0f | %.3e | %.3e | %.3e | %.3e |\n", engine, 1 / dts[i], e.w_abs, e.T_rel,
                  e.H_rel, e.Hv_rel);
    }
  }
  // THEN Bullet converges at first order: error ratio = dt ratio (2, 2, 4.17). Measured:
  //   bullet 1/60:   |dw| 9.343e-3 rad/s, dT/T 3.653e-2, d|H|/|H| 2.188e-2, |dH_N|/|H| 2.251e-2
  //   bullet 1/120:  4.703e-3, 1.850e-2, 1.102e-2, 1.134e-2
  //   bullet 1/240:  2.359e-3, 9.311e-3, 5.530e-3, 5.695e-3   (AeroWorld's own test, another
  //   bullet 1/1000: 5.677e-4, 2.246e-3, 1.331e-3, 1.371e-3    attitude: 2.4e-3, 9.3e-3, 5.7e-3)
  //   orders (w, T, H_N): 0.990 0.982 0.988 | 0.995 0.991 0.994 | 0.998 0.997 0.998
  EXPECT_LT(eb[2].w_abs, 2.6e-3);
  EXPECT_LT(eb[2].T_rel, 1.0e-2);
  EXPECT_LT(eb[2].H_rel, 6.1e-3);
  for (size_t i = 0; i + 1 < dts.size(); ++i) {
    const double o = std::log(eb[i].w_abs / eb[i + 1].w_abs) / std::log(dts[i] / dts[i + 1]);
    const double oT = std::log(eb[i].T_rel / eb[i + 1].T_rel) / std::log(dts[i] / dts[i + 1]);
    const double oH = std::log(eb[i].Hv_rel / eb[i + 1].Hv_rel) / std::log(dts[i] / dts[i + 1]);
    std::printf("  bullet observed order 1/%.0f -> 1/%.0f: w %.3f, T %.3f, H_N %.3f\n", 1 / dts[i], 1 / dts[i + 1], o,
                oT, oH);
    EXPECT_GE(o, 0.9);
    EXPECT_LE(o, 1.1);
    EXPECT_GE(oT, 0.9);
    EXPECT_LE(oT, 1.1);
    EXPECT_GE(oH, 0.9);
    EXPECT_LE(oH, 1.1);
  }
  // AND the native RK4 engine conserves T and |H_N| to 1e-9 (measured at 1/60: dT/T 2.8e-12,
  // d|H|/|H| 1.0e-12, |dH_N|/|H| 1.0e-10, |dw| 6.2e-11 rad/s; falling as dt^4 to rounding, 1e-14)
  for (size_t i = 0; i < dts.size(); ++i) {
    EXPECT_LT(en[i].T_rel, 1e-9) << "dt 1/" << 1 / dts[i];
    EXPECT_LT(en[i].H_rel, 1e-9) << "dt 1/" << 1 / dts[i];
    EXPECT_LT(en[i].Hv_rel, 1e-9) << "dt 1/" << 1 / dts[i];
    EXPECT_LT(en[i].w_abs, 1e-9) << "dt 1/" << 1 / dts[i];
  }
  // RK4 is fourth order: 1/60 -> 1/120 divides the w error by ~16 (measured 16.1)
  EXPECT_GT(en[0].w_abs / en[1].w_abs, 12.0);
}

// ---------------------------------------------------------------------------
// 4. Ixz != 0 under aerodynamic moments. The native engine integrates in B
// with the full inertia tensor; Bullet in the principal axes P (the plugin
// turns the wrench B -> P and the state P -> B every substep). Test 3 checks
// the state conversion with zero torque; a rudder step (thesis fig. 15)
// drives roll and yaw moments, which I_B couples through Ixz, so a wrong B <->
// P turn of the moment would leave an error that does not shrink with dt.
// Truth: native Dormand-Prince (as test 2). Size of what is tested: the same
// run with Ixz = 0.
// ---------------------------------------------------------------------------
TEST(BulletEngine, IxzAircraftInPrincipalAxesConvergesToNativeFullTensor) {
  // GIVEN the F-4C (Ixz = 2952 kg m^2) and a 1/180 rad rudder step at 1 s
  const aero::Scenario sc = from_yaml(f4c_yaml(kRudderStep) + simulation_yaml());
  ASSERT_EQ(sc.aircraft[0].aircraft.mass.Ixz_kg_m2, 2952.0);
  const double T_end = 10;
  const std::vector<double> dts = {1.0 / 120, 1.0 / 240, 1.0 / 480};
  const std::vector<std::string> names = {"p_rad_s", "r_rad_s", "v_m_s", "phi_rad", "psi_rad"};
  std::map<std::string, std::vector<double>> e;
  // WHEN flown on Bullet and on the native reference at each dt
  for (double dt : dts) {
    const control::FlightLog b = run1(sc, bullet(dt, T_end)), n = run1(sc, dormand_prince(dt, T_end));
    for (const std::string& q : names) e[q].push_back(max_error(b, n, q));
  }
  // AND on the native engine without the product of inertia
  aero::Scenario no_ixz = sc;
  no_ixz.aircraft[0].aircraft.mass.Ixz_kg_m2 = 0;
  const control::FlightLog n0 = run1(no_ixz, dormand_prince(dts.back(), T_end));
  const control::FlightLog n1 = run1(sc, dormand_prince(dts.back(), T_end));
  std::printf("  [rudder step, 10 s] max |bullet - native DP|, same dt; last column: |native(Ixz) - native(Ixz=0)|\n");
  for (const std::string& q : names) {
    std::printf("  %-8s", q.c_str());
    for (double v : e[q]) std::printf("  %.3e", v);
    std::printf("  orders");
    for (size_t i = 0; i + 1 < dts.size(); ++i) std::printf(" %.3f", order(e[q][i], e[q][i + 1]));
    std::printf("  Ixz effect %.3e\n", max_error(n1, n0, q));
  }
  // THEN the error falls as dt (first order) ...
  for (const char* q : {"p_rad_s", "r_rad_s", "phi_rad"}) {
    for (size_t i = 0; i + 1 < dts.size(); ++i) {
      EXPECT_GE(order(e[q][i], e[q][i + 1]), 0.8) << q;
      EXPECT_LE(order(e[q][i], e[q][i + 1]), 1.2) << q;
    }
    // ... and at 480 Hz it is far below what Ixz changes (a B <-> P mix-up would be of that size).
    // Measured (1/120, 1/240, 1/480; Ixz effect): p 6.953e-5 3.462e-5 1.728e-5 rad/s (1.669e-3),
    // r 6.766e-6 3.362e-6 1.676e-6 rad/s (4.328e-4), phi 3.048e-4 1.523e-4 7.613e-5 rad (3.700e-3);
    // orders 1.000 to 1.009; error / Ixz effect at 480 Hz: 0.010, 0.004, 0.021.
    EXPECT_LT(e[q].back(), 0.05 * max_error(n1, n0, q)) << q;
  }
}

// ---------------------------------------------------------------------------
// 5. Substep invariance. Truth: one run of substeps of h = 1/240 s is the same
// sequence of Bullet substeps however stepSimulation groups them; the chain
// (commands, actuators with lag and rate limit) runs per substep with the
// substep's start time and length, so it sees the same calls too. Compared:
// the state (p_N, q_NB, v_B, w_B) at the common times k/60 s, and the logged
// deflections: a Bullet sample holds the deflections of the FIRST substep of
// its step (bullet_engine.cpp), i.e. those of substep 4k of the fine run.
// ---------------------------------------------------------------------------
double max_state_diff(const aero::RigidBodyState& a, const aero::RigidBodyState& b) {
  Eigen::Quaterniond qb = b.q_NB;
  if (a.q_NB.dot(qb) < 0) qb.coeffs() = -qb.coeffs();
  return std::max({(a.p_N_m - b.p_N_m).cwiseAbs().maxCoeff(), (a.q_NB.coeffs() - qb.coeffs()).cwiseAbs().maxCoeff(),
                   (a.v_B_m_s - b.v_B_m_s).cwiseAbs().maxCoeff(), (a.w_B_rad_s - b.w_B_rad_s).cwiseAbs().maxCoeff()});
}

TEST(BulletEngine, SubstepsGiveTheSameRunAsTheSmallStep) {
  // GIVEN the F-4C with lagged, rate-limited actuators and a 1 deg elevator step at 1 s
  const aero::Scenario sc = from_yaml(
      f4c_yaml("[{channel: delta_e, type: step, amplitude_deg: 1, t_start_s: 1}]",
               "{lag_s: {delta_e: 0.05, delta_a: 0.05, delta_r: 0.05, thrust: 0.5}, use_rate_limits: true}") +
      simulation_yaml());
  // WHEN run at dt = 1/60 with 4 substeps and at dt = 1/240 with 1
  RunSpec coarse = bullet(1.0 / 60, 10);
  coarse.substeps = 4;
  const control::FlightLog a = run1(sc, coarse), b = run1(sc, bullet(1.0 / 240, 10));
  ASSERT_EQ(a.samples.size(), 601u);
  ASSERT_EQ(b.samples.size(), 2401u);
  double worst_state = 0, worst_deflection = 0;
  for (size_t k = 0; k < a.samples.size(); ++k) {
    ASSERT_NEAR(a.samples[k].t_s, b.samples[4 * k].t_s, 1e-12);
    worst_state = std::max(worst_state, max_state_diff(a.samples[k].state, b.samples[4 * k].state));
    worst_deflection = std::max(worst_deflection, (a.samples[k].deflections.as_vector() -
                                                   b.samples[4 * k].deflections.as_vector()).cwiseAbs().maxCoeff());
  }
  std::printf("  [substeps] max state difference %.3e, deflections (substep 4k) %.3e\n", worst_state,
              worst_deflection);
  // THEN the states agree at every common time (measured: 0, bit for bit) ...
  EXPECT_LE(worst_state, 1e-9);
  EXPECT_LE(worst_deflection, 1e-12);
  // ... and the elevator did move (the comparison is not of two trims)
  EXPECT_GT(std::abs(a.samples.back().state.w_B_rad_s.y()) + std::abs(a.samples[90].state.w_B_rad_s.y()), 1e-3);
}

// Truth: the trim flies at V = 178 m/s on gamma = 0, so north(t) = 178 t
// exactly (test 1), at any dt and any number of substeps. Bullet's
// stepSimulation(dt, n, dt / n) counts its substeps as int(localTime / (dt / n)),
// which is n - 1 when dt / (dt / n) rounds below n (e.g. dt = 0.1, n = 11):
// that call runs one substep less and the run stays one substep behind its
// clock for good (the logged state at t is the state at t - dt / n; the
// chain's commands are sampled at AeroWorld's substep clock, also behind).
// Measured: north error 1.618 m = 178 m/s * 0.1 / 11 s at every sample after
// the first. Fixed: plugin/bullet_engine.cpp calls stepSimulation(h, 1, h)
// n times, so Bullet runs exactly n substeps.
TEST(BulletEngine, EverySubstepRunsForAnySubstepCount) {
  // GIVEN the trimmed F-4C
  const aero::Scenario sc = from_yaml(f4c_yaml("[]") + simulation_yaml());
  for (const auto& [dt, n] : {std::pair{0.1, 11}, std::pair{0.01, 3}, std::pair{1.0 / 60, 7}}) {
    // WHEN run for 2 s at dt with n substeps
    RunSpec r = bullet(dt, 2);
    r.substeps = n;
    const control::FlightLog log = run1(sc, r);
    // THEN north = 178 m/s * t at every sample
    double worst = 0;
    for (const auto& s : log.samples) {
      worst = std::max(worst, std::abs(s.state.p_N_m.x() - log.samples.front().state.p_N_m.x() - 178.0 * s.t_s));
    }
    std::printf("  [dt %.4f, %d substeps] max |north - 178 t| = %.3e m\n", dt, n, worst);
    EXPECT_LT(worst, 1e-6) << "dt " << dt << ", substeps " << n;
  }
}

// ---------------------------------------------------------------------------
// 6. Several aircraft in one world. Truth: each aircraft alone in its own
// world. Nothing couples them (no contact at 300 m; the chain and the body are
// per aircraft; the atmosphere depends on altitude only), so each must equal
// its single run, east offset aside.
// ---------------------------------------------------------------------------
TEST(BulletEngine, TwoAircraftInOneWorldFlyIndependently) {
  // GIVEN two F-4Cs 300 m apart, one with an elevator step, one with a rudder step
  const std::string sim = simulation_yaml("bullet", 10, 1.0 / 120);
  const std::string both = f4c_yaml(kElevatorStep, "{use_rate_limits: false}", "lead", 0.0) +
                           f4c_yaml(kRudderStep, "{use_rate_limits: false}", "wing", 300.0).substr(10);
  const aero::Scenario together = from_yaml(both + sim);
  ASSERT_EQ(together.aircraft.size(), 2u);
  const aero::Scenario lead = from_yaml(f4c_yaml(kElevatorStep, "{use_rate_limits: false}", "lead", 0.0) + sim);
  const aero::Scenario wing = from_yaml(f4c_yaml(kRudderStep, "{use_rate_limits: false}", "wing", 300.0) + sim);
  // WHEN flown together and each alone
  const std::vector<control::FlightLog> logs = run(together, bullet(1.0 / 120, 10));
  ASSERT_EQ(logs.size(), 2u);
  const control::FlightLog alone[2] = {run1(lead, bullet(1.0 / 120, 10)), run1(wing, bullet(1.0 / 120, 10))};
  // THEN each equals its single run
  for (int i = 0; i < 2; ++i) {
    ASSERT_TRUE(logs[i].status.ok) << logs[i].status.reason;
    EXPECT_EQ(logs[i].name, alone[i].name);
    ASSERT_EQ(logs[i].samples.size(), alone[i].samples.size());
    double worst = 0;
    for (size_t k = 0; k < logs[i].samples.size(); ++k) {
      worst = std::max(worst, max_state_diff(logs[i].samples[k].state, alone[i].samples[k].state));
    }
    std::printf("  [%s] max |together - alone| = %.3e\n", logs[i].name.c_str(), worst);
    EXPECT_LE(worst, 1e-9) << logs[i].name;  // measured: 0 for both (bit for bit)
  }
  // AND they did different things (the elevator aircraft does not roll)
  EXPECT_GT(std::abs(logs[1].samples.back().state.w_B_rad_s.x()) + std::abs(logs[1].samples.back().state.v_B_m_s.y()),
            1e-3);
  EXPECT_LT(std::abs(logs[0].samples.back().state.v_B_m_s.y()), 1e-9);
}

// ---------------------------------------------------------------------------
// 7. Linear engine against Bullet (thesis figs. 16-17). Truth: the linear
// model is the first-order Taylor expansion of the nonlinear one at the trim,
// so the difference relative to the response grows with the input (quadratic
// terms: relative error ~ input) while Bullet's own integration error is a
// fixed fraction of the response (~ dt).
// ---------------------------------------------------------------------------
std::string elevator_step(double amplitude_rad) {
  char buf[160];
  std::snprintf(buf, sizeof buf, "[{channel: delta_e, type: step, amplitude_rad: %.17g, t_start_s: 1}]", amplitude_rad);
  return buf;
}

TEST(BulletEngine, LinearModelDepartsFromBulletAsTheInputGrows) {
  const double dt = 1.0 / 240, T_end = 100;
  std::vector<double> rel;
  for (double a : {0.1 / 180, 1.0 / 180, 10.0 / 180}) {
    // GIVEN an elevator step of a rad at 1 s
    const aero::Scenario sc = from_yaml(f4c_yaml(elevator_step(a)) + simulation_yaml());
    // WHEN flown 100 s on Bullet and on the linear engine at the same dt
    const control::FlightLog b = run1(sc, on_grid(bullet(dt, T_end), 0.1));
    const control::FlightLog l = run1(sc, on_grid({aero::EngineKind::Linear, aero::IntegratorKind::Rk4, dt, T_end}, 0.1));
    double du_max = 0;
    for (const auto& s : b.samples) du_max = std::max(du_max, std::abs(s.state.v_B_m_s.x() - b.samples[0].state.v_B_m_s.x()));
    rel.push_back(max_error(l, b, "u_m_s") / du_max);
    std::printf("  [linear vs bullet, step %.4f rad] max |du| %.3e m/s, max |u_lin - u_bullet| / max |du| = %.4f\n", a,
                du_max, rel.back());
  }
  // THEN close for a small input (measured 0.40 % at 0.1/180 rad; native engine: 0.39 %,
  // tests/control/engines_test.cpp: Bullet's own error at 240 Hz is ~1e-4 of the response) ...
  EXPECT_LT(rel[0], 0.005);
  // ... and the relative difference grows with the input: quadratic terms, so x10 input ->
  // ~x10 relative difference (measured 3.95 % at 1/180 rad, 40.1 % at 10/180 rad; ratios 9.9, 10.1)
  EXPECT_LT(rel[1], 0.045);
  EXPECT_GT(rel[2], 0.35);
  for (size_t i = 0; i + 1 < rel.size(); ++i) {
    EXPECT_GT(rel[i + 1] / rel[i], 8.0);
    EXPECT_LT(rel[i + 1] / rel[i], 12.0);
  }
}

// ---------------------------------------------------------------------------
// 8. Every shipped scenario runs on its own engine (shortened to 2 s), and
// the ground stops a run.
// ---------------------------------------------------------------------------
TEST(ScenarioRunner, EveryShippedScenarioRunsOnItsOwnEngine) {
  std::vector<std::filesystem::path> files;
  for (const auto& entry : std::filesystem::directory_iterator(kWorlds)) {
    if (entry.path().extension() == ".yaml") files.push_back(entry.path());
  }
  std::sort(files.begin(), files.end());
  ASSERT_GE(files.size(), 6u);
  for (const auto& f : files) {
    // GIVEN a shipped scenario WHEN run for 2 s on the engine the file names
    const aero::Scenario sc = aero::load_scenario(f.string());
    plugin::RunOverrides o;
    o.duration_s = 2.0;
    const std::vector<control::FlightLog> logs = plugin::run_scenario(sc, o);
    // THEN one log per body, status ok, samples up to t = 2 s
    ASSERT_EQ(logs.size(), sc.aircraft.size() + sc.rigid_bodies.size()) << f;
    for (const auto& log : logs) {
      EXPECT_TRUE(log.status.ok) << f << ": " << log.status.reason;
      EXPECT_EQ(log.engine, aero::to_string(sc.simulation.engine)) << f;
      ASSERT_FALSE(log.samples.empty()) << f;
      EXPECT_NEAR(log.samples.back().t_s, 2.0, sc.simulation.dt_s * sc.output.log_every) << f;
      EXPECT_TRUE(log.samples.back().state.pack().allFinite()) << f;
    }
    std::printf("  [%s] %s engine, %zu bodies, %zu samples each\n", f.filename().c_str(),
                aero::to_string(sc.simulation.engine), logs.size(), logs.front().samples.size());
  }
}

// GIVEN the F-4C at 150 m, 30 deg nose down at 178 m/s (descending at ~89 m/s)
// over a ground plane at 0 m; truth for the time: the descent itself.
std::string dive_yaml(const std::string& engine) {
  return "aircraft:\n"
         "  - name: diver\n"
         "    file: aircraft/f4c.yaml\n"
         "    model: perturbation\n"
         "    initial: {state: {altitude_m: 150, u_m_s: 178, theta_deg: -30}}\n"
         "simulation:\n"
         "  duration_s: 10\n"
         "  dt_s: 0.01\n"
         "  engine: " + engine + "\n"
         "  world: {ground: {enabled: true, altitude_m: 0}, on_ground_contact: stop}\n";
}

TEST(ScenarioRunner, GroundContactStopsTheRunAndKeepsTheLog) {
  for (const std::string engine : {"bullet", "native"}) {
    // WHEN run
    const std::vector<control::FlightLog> logs = plugin::run_scenario(from_yaml(dive_yaml(engine)));
    ASSERT_EQ(logs.size(), 1u);
    const control::FlightLog& log = logs[0];
    std::printf("  [%s dive] status: %s; t = %.4f s; %zu samples, last at t = %.2f s, altitude %.2f m\n",
                engine.c_str(), log.status.reason.c_str(), log.status.t_s, log.samples.size(),
                log.samples.back().t_s, log.samples.back().state.altitude_m());
    // THEN the run stops on contact, long before 10 s, at about 150 m / 89 m/s ~ 1.7 s
    ASSERT_FALSE(log.status.ok) << engine;
    EXPECT_GT(log.status.t_s, 1.0) << engine;
    EXPECT_LT(log.status.t_s, 3.0) << engine;
    // AND the log is kept up to then: a sample every dt from 0 to the stop
    ASSERT_FALSE(log.samples.empty());
    EXPECT_EQ(log.samples.front().t_s, 0.0);
    EXPECT_LE(log.samples.back().t_s, log.status.t_s + 1e-12) << engine;
    EXPECT_GE(log.samples.back().t_s, log.status.t_s - 0.01 - 1e-12) << engine;
    EXPECT_NEAR(static_cast<double>(log.samples.size()), log.status.t_s / 0.01 + 1, 1.0) << engine;
    EXPECT_LT(log.samples.back().state.altitude_m(), 10.0) << engine;
  }
}

// The status names what stopped the run (the ground) and when. Measured on
// Bullet: the F-4C's box touches the plane at t = 1.58 s, CG altitude 1.74 m,
// before the CG crosses the ground altitude, and the status is AeroWorld's
// "aircraft 0 touched body 0 (static) at t = 1.58 s, altitude 1.74446 m":
// neither "ground" nor the aircraft's name ("diver"). The native engine says
// "ground contact: altitude -0.326542 m below the ground at 0 m" (t in
// status.t_s, 1.60 s). Fixed: plugin/bullet_engine.cpp reports a touch of its own
// ground plane as "diver: ground contact: ...", and the native engine names the body.
TEST(ScenarioRunner, GroundContactStatusNamesTheGroundOnEveryEngine) {
  for (const std::string engine : {"bullet", "native"}) {
    const control::FlightLog log = plugin::run_scenario(from_yaml(dive_yaml(engine))).front();
    ASSERT_FALSE(log.status.ok);
    EXPECT_NE(log.status.reason.find("ground"), std::string::npos) << engine << ": " << log.status.reason;
  }
}

}  // namespace
