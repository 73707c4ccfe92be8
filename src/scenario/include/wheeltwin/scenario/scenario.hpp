// A resolved scenario: every value a run needs, with its default filled in and validated.
// Loaded from YAML by load_scenario(); consumed by the simulation and the run outputs.
#pragma once

#include <cstdint>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "wheeltwin/control/control_loop.hpp"
#include "wheeltwin/control/traction_stage.hpp"
#include "wheeltwin/input/enum_names.hpp"
#include "wheeltwin/scenario/deploy_spec.hpp"
#include "wheeltwin/scenario/fault_spec.hpp"
#include "wheeltwin/scenario/reference_spec.hpp"
#include "wheeltwin/scenario/road_spec.hpp"
#include "wheeltwin/scenario/sensor_spec.hpp"

namespace wheeltwin::scenario {

/// MuJoCo's integrator: `physics.integrator` (RK4 is not usable with mj_step1/2).
enum class Integrator {
  kEuler,     ///< "Euler": semi-implicit Euler.
  kImplicit,  ///< "implicit": implicit in the velocity-dependent forces.
};

/// Physics settings.
struct PhysicsSpec {
  double timestep_s = 0.001;                   ///< MuJoCo timestep [s].
  Integrator integrator = Integrator::kEuler;  ///< MuJoCo's integrator.
};

/// The controller and its limits.
struct ControllerSpec {
  std::string type = "kanayama";        ///< Law name (wheeltwin::control::law_names()).
  double rate_hz = 200.0;               ///< Control rate [Hz].
  std::map<std::string, double> gains;  ///< Gains by GainSpec name; others take defaults.
  std::string gains_file;               ///< Absolute path when controller.gains names a gains file.
  double torque_limit_Nm = 60.0;        ///< Per-wheel torque limit [N m].
  double torque_rate_limit_Nmps = 4000.0;  ///< Per-wheel torque slew limit [N m/s].
  /// Estimated (encoders + AHRS) or oracle (the twin's ground truth) states.
  control::StateSource state_source = control::StateSource::kEstimated;
  double assumed_theta = 1.0;  ///< Road condition slip laws assume on estimated states [-].
  /// The dissertation's chain or the slip-model EKF; absent from the file: the EKF for the
  /// slip laws on state_source estimated, the chain otherwise.
  control::EstimatorKind estimator = control::EstimatorKind::kChain;
  control::TractionConfig traction;  ///< controller.traction: the traction and stability stage.
};

/// Differences between the simulated chair and the controller's nominal model.
struct PlantSpec {
  std::optional<double> occupant_kg;  ///< Occupant mass of the plant [kg] (default: the model's).
  double mass_scale = 1.0;            ///< Factor on every body mass and inertia of the plant [-].
  /// Factor on the rotational inertia (about each body's own centre of mass) of the rigid
  /// chassis bodies (chassis, frame, seat, occupant: every body without a joint of its own
  /// below the root), masses unchanged: the yaw inertia's distributed part [-].
  double inertia_scale = 1.0;
  /// Factor on the chair motors' torque constant and back-EMF constant in the twin's motor
  /// model (deployed runs and open-loop PWM replays); the runtime keeps its configured ones [-].
  double motor_constant_scale = 1.0;
  /// Viscous drivetrain friction on each drive-wheel hinge (default: the model's) [N m s/rad].
  std::optional<double> wheel_damping_Nms;
};

/// What to check a run against (the dissertation's reported behaviour).
struct ExpectSpec {
  double from_s = 0.0;                            ///< Checks apply from this time on [s].
  std::optional<double> position_error_below_m;   ///< Bound on |C - C_r| [m].
  std::optional<double> heading_error_below_rad;  ///< Bound on |e_th| [rad].
  std::optional<double> speed_error_below_mps;    ///< Bound on |v - v_r| [m/s].
  /// The run is meant to hit an obstacle or ramp side: a collision is then no failure
  /// (true), or its absence is one (true and no collision happened: a failed check).
  bool collision = false;
};

/// Logging.
struct LogSpec {
  double rate_hz = 100.0;  ///< Rows per second of simulated time in timeseries.csv [Hz].
};

/// A whole scenario.
struct Scenario {
  std::string name;
  std::string description;
  std::string reported;         ///< What the dissertation reported for this case.
  std::filesystem::path file;   ///< The YAML file it came from (may be empty).
  std::string source_sha256;    ///< Hash of the file's bytes (hex).
  std::filesystem::path model;  ///< Absolute path of the MJCF.
  double duration_s = 10.0;
  PhysicsSpec physics;
  Pose2 initial_pose;
  ReferenceSpec reference;
  ControllerSpec controller;
  RoadSpec road;
  PlantSpec plant;
  SensorSpec sensors;  ///< The chair's sensor chain (models and parameters).
  ExpectSpec expect;
  DeploySpec deploy;              ///< Library only, SIL or HIL.
  std::vector<FaultSpec> faults;  ///< Injected faults (need deploy mode sil or hil).
  std::uint64_t seed = 0;
  LogSpec log;
};

}  // namespace wheeltwin::scenario

namespace wheeltwin::input {

template <>
struct EnumNames<scenario::Integrator> {
  static constexpr std::array<EnumName<scenario::Integrator>, 2> table{{
      {scenario::Integrator::kEuler, "Euler"},
      {scenario::Integrator::kImplicit, "implicit"},
  }};
};

/// `controller.state_source`.
template <>
struct EnumNames<control::StateSource> {
  static constexpr std::array<EnumName<control::StateSource>, 2> table{{
      {control::StateSource::kEstimated, "estimated"},
      {control::StateSource::kOracle, "oracle"},
  }};
};

/// `controller.estimator`.
template <>
struct EnumNames<control::EstimatorKind> {
  static constexpr std::array<EnumName<control::EstimatorKind>, 2> table{{
      {control::EstimatorKind::kChain, "chain"},
      {control::EstimatorKind::kEkf, "ekf"},
  }};
};

}  // namespace wheeltwin::input
