#pragma once
// A scenario (worlds/*.yaml) as plain data: what flies, how it starts, what it
// is commanded, the air it flies in, how the run is integrated and logged
// (design.md "One step, as the data flows": worlds/*.yaml -> Scenario).
// SI units and radians inside; the loader (aero/scenario_loader.h) converts
// and validates, the engines (bullet, native, linear) consume. The file format
// is in scenario_loader.h and worlds/README.md.
#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <vector>

#include "aero/aero_model_factory.h"
#include "aero/aircraft.h"
#include "aero/camera_spec.h"
#include "aero/controller_spec.h"
#include "aero/controls.h"
#include "aero/input_signal.h"
#include "aero/six_dof.h"
#include "aero/trim.h"

namespace aero {

// ---- bodies -------------------------------------------------------------------------------------

/// How an aircraft starts.
enum class InitialKind {
  Trim,   ///< trim for `trim` (aero/trim.h), then place the trimmed state at (north_m, east_m)
  State,  ///< start exactly at `state` with `controls` held
};

struct AircraftInitial {
  InitialKind kind = InitialKind::Trim;
  /// Trim: the request. Starts as reference_trim_request(aircraft) (the file's
  /// reference condition); the scenario's trim fields override it.
  TrimRequest trim;
  double north_m = 0.0;  ///< Trim: position of the trimmed aircraft (altitude from trim.altitude_m)
  double east_m = 0.0;
  RigidBodyState state;  ///< State: position, attitude, v_B, w_B
  /// State: the controls at t = 0, which the inputs are added to. Default: zero
  /// deflections and the aircraft's reference thrust (ThrustModel::reference_N).
  Controls controls;
  /// Trim only: an upset added to the trimmed state at t = 0 (the trim stays the
  /// operating point controllers hold). Euler-angle offsets rotate the body with
  /// its velocity (v_B, hence alpha and beta, unchanged); rates add to w_B.
  struct Perturbation {
    double phi_rad = 0.0, theta_rad = 0.0, psi_rad = 0.0;
    Eigen::Vector3d w_B_rad_s = Eigen::Vector3d::Zero();
    bool any() const { return phi_rad != 0.0 || theta_rad != 0.0 || psi_rad != 0.0 || !w_B_rad_s.isZero(0.0); }
  } perturbation;
};

/// The trimmed state with the perturbation applied (aero/linearize.h Euler
/// state: angles added, then the quaternion rebuilt).
RigidBodyState perturbed(const RigidBodyState& trimmed, const AircraftInitial::Perturbation& p);

/// First-order actuator lags (time constants, 0 = none) and whether the
/// aircraft file's rate limits apply. Deflection limits always apply.
struct ActuatorSettings {
  double lag_delta_e_s = 0.0;
  double lag_delta_a_s = 0.0;
  double lag_delta_r_s = 0.0;
  double lag_thrust_s = 0.0;
  bool use_rate_limits = true;

  double lag_s(InputChannel channel) const {
    switch (channel) {
      case InputChannel::DeltaE: return lag_delta_e_s;
      case InputChannel::DeltaA: return lag_delta_a_s;
      case InputChannel::DeltaR: return lag_delta_r_s;
      case InputChannel::Thrust: return lag_thrust_s;
    }
    return 0.0;
  }
};

struct ScenarioAircraft {
  std::string name;            ///< unique id among all bodies ([A-Za-z0-9_.-]+; prefixes log columns)
  std::string file;            ///< the aircraft file as written in the scenario
  std::string resolved_file;   ///< the path it was loaded from (relative to the scenario's directory)
  Aircraft aircraft;           ///< the loaded aircraft
  AeroModelKind model = AeroModelKind::Auto;
  AircraftInitial initial;
  InputSchedule inputs;
  ActuatorSettings actuators;
  std::vector<ControllerSpec> controllers;  ///< in the order applied (controller_spec.h)
  CameraSpec camera;  ///< the synthetic camera on this aircraft (camera.present = false: none)
  VisionSpec vision;  ///< attitude from the camera fed to the controllers (vision.present = false: truth)
};

/// A plain rigid body, no aerodynamics: gravity only (the simplest check of an
/// integrator: torque-free rotation conserves H_N and the rotational energy).
struct ScenarioRigidBody {
  std::string name;
  MassProperties mass;
  RigidBodyState initial;  ///< default: at the origin, at rest, level
};

// ---- air -------------------------------------------------------------------------------------------

enum class TurbulenceModel { None, Dryden };
/// How the turbulence strength was given.
enum class TurbulenceSpec {
  Intensity,  ///< light | moderate | severe (W20_m_s is then filled, see below)
  W20,        ///< the wind speed at 20 ft, W20_m_s (MIL-F-8785C low-altitude model)
  Sigma,      ///< sigma_m_s and length_m directly
};
enum class TurbulenceIntensity { Light, Moderate, Severe };

/// Plain data for the turbulence model (written elsewhere).
struct TurbulenceSettings {
  TurbulenceModel model = TurbulenceModel::None;
  TurbulenceSpec spec = TurbulenceSpec::Intensity;
  TurbulenceIntensity intensity = TurbulenceIntensity::Light;
  /// Spec Intensity: MIL-F-8785C / MIL-HDBK-1797 W20 of the intensity, light
  /// 15 kt (7.72 m/s), moderate 30 kt (15.43 m/s), severe 45 kt (23.15 m/s).
  double W20_m_s = 0.0;
  double sigma_m_s = 0.0;  ///< Spec Sigma: RMS gust speed (> 0)
  double length_m = 0.0;   ///< Spec Sigma: scale length (> 0)
  std::uint64_t seed = 0;  ///< random seed (a run is reproducible)
};

struct WindSettings {
  /// Steady wind: velocity of the air over the ground, N axes (NED). A wind
  /// "from" heading chi at speed V is V (-cos chi, -sin chi, 0).
  Eigen::Vector3d steady_N_m_s = Eigen::Vector3d::Zero();
  TurbulenceSettings turbulence;
};

// ---- run -------------------------------------------------------------------------------------------

enum class EngineKind { Bullet, Native, Linear };
enum class IntegratorKind { Rk4, DormandPrince, AdamsBashforthMoulton };
enum class WorldUpAxis { Y, Z };  ///< the Bullet world's up axis (plugin/world_frame.h)
enum class GroundContact { Stop, Physical };

struct GroundSettings {
  bool enabled = false;
  double altitude_m = 0.0;  ///< ground plane altitude
};

struct WorldSettings {
  WorldUpAxis up_axis = WorldUpAxis::Z;
  GroundSettings ground;
  GroundContact on_ground_contact = GroundContact::Stop;  ///< stop the run, or let Bullet collide
};

/// What a crossing of the aero model's stated validity (alpha, beta) does.
enum class ValidityAction { Stop, Warn };

/// Runtime guards of the run (control/run_guards.h), for every aircraft.
struct GuardSettings {
  double min_airspeed_m_s = 1.0;  ///< the run stops below this airspeed (0: no floor)
  ValidityAction on_validity = ValidityAction::Stop;
  double max_saturation_s = 0.0;  ///< a command outside its limits for longer stops the run; 0: no limit
};

struct SimulationSettings {
  double duration_s = 0.0;  ///< > 0
  double dt_s = 0.0;        ///< > 0, the logged / control step
  int substeps = 1;         ///< engine bullet: fixed substeps per step (Bullet step dt_s / substeps)
  EngineKind engine = EngineKind::Bullet;
  IntegratorKind integrator = IntegratorKind::Rk4;  ///< engine native
  double gravity_m_s2 = 9.80665;
  WorldSettings world;
  GuardSettings guards;
  /// Number of steps: duration/dt rounded to the nearest integer when within
  /// 1e-9 of it, else rounded up (the run ends at the first step time >= duration).
  long long steps = 0;
};

struct OutputSettings {
  int log_every = 1;                 ///< log every N-th step (and step 0)
  std::vector<std::string> columns;  ///< extra log columns, by name
};

struct Scenario {
  std::string name;         ///< file's name field, else the file's stem
  std::string description;  ///< optional
  std::string source_file;  ///< the scenario file
  std::vector<ScenarioAircraft> aircraft;
  std::vector<ScenarioRigidBody> rigid_bodies;
  WindSettings wind;
  SimulationSettings simulation;
  OutputSettings output;
  SceneSpec scene;  ///< what the cameras see (defaults when the file has no `scene:`)
};

// ---- names ----------------------------------------------------------------------------------------

const char* to_string(EngineKind kind);          ///< "bullet", "native", "linear"
/// The engine named "bullet", "native" or "linear"; throws std::invalid_argument naming any other.
EngineKind engine_kind_from(const std::string& name);
const char* to_string(IntegratorKind kind);      ///< "rk4", "dormand_prince", "abm"
const char* to_string(WorldUpAxis axis);         ///< "y", "z"
const char* to_string(GroundContact contact);    ///< "stop", "physical"
const char* to_string(TurbulenceModel model);    ///< "none", "dryden"
const char* to_string(TurbulenceIntensity level);///< "light", "moderate", "severe"
const char* to_string(InitialKind kind);         ///< "trim", "state"

/// W20 (m/s) of a MIL-F-8785C intensity: 15, 30, 45 kt.
double w20_of_intensity_m_s(TurbulenceIntensity level);

}  // namespace aero
