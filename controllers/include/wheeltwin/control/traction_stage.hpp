// The traction and stability stage of the ControlLoop: between the tracking law and the
// torque limits it bounds each wheel's torque by what its tyre can carry (with slip-speed
// regulation in drive and braking, TCS / ABS), keeps each drive wheel's normal load above a
// margin by bounding the longitudinal and lateral acceleration the law may command, and slows
// an infeasible reference down along its path (time scaling, the reference governor).
// docs/traction.md describes the design and its parameters.
#pragma once

#include <Eigen/Core>
#include <span>
#include <vector>

#include "wheeltwin/control/load_transfer.hpp"
#include "wheeltwin/control/lugre.hpp"
#include "wheeltwin/control/types.hpp"

namespace wheeltwin::control {

/// Constant parameters of the traction stage. Ranges are checked by TractionStage::configure
/// (and by the scenario and runtime-configuration readers, with the same numbers).
struct TractionConfig {
  bool enabled = true;  ///< false: the stage passes the law's torque and reference unchanged.
  /// Share of the tyre's peak friction mu_s / theta the torque may use, (0, 1] [-].
  double friction_use = 0.9;
  /// Peak friction coefficient on theta = 1 [-]; 0: the tyre model's mu_s.
  double mu_peak = 0.0;
  double slip_onset_mps =
      0.1;  ///< Slip speed in the torque's direction where TCS/ABS starts [m/s].
  double slip_band_mps = 0.15;  ///< Further slip over which the torque cap falls to zero [m/s].
  double load_margin = 0.3;     ///< Share of each static wheel load the guard keeps, [0, 0.9) [-].
  double guard_time_s =
      0.15;  ///< Time constant the guard lets the yaw rate approach its bound [s].
  double load_filter_hz = 5.0;  ///< Low-pass of the IMU specific force for the load transfer [Hz].
  bool governor = true;         ///< Time-scale an infeasible reference along its path.
  double max_delay_s = 10.0;    ///< Longest delay the governor may build up [s].
  double catch_up = 0.2;        ///< While behind, the path rate may reach 1 + catch_up [-].
  double rate_change_per_s = 0.3;  ///< Largest change of the path rate per second [1/s].
  /// Mass of the chair with its occupant that the stage's loads, slope pull and the governor's
  /// torque need use [kg]; 0: the platform's m_kg (its nominal occupant). A heavier occupant
  /// adds weight on the slope and load transfer that the nominal mass does not see.
  double mass_kg = 0.0;
};

/// One numeric parameter of TractionConfig with its range [min, max] (min_open: min itself
/// excluded), for the readers of scenarios and runtime configurations.
struct TractionParameter {
  const char* key;
  double min, max;
  bool min_open;
  double TractionConfig::*field;
  const char* unit;
};

/// Every numeric parameter of TractionConfig, in declaration order.
std::span<const TractionParameter> traction_parameters() noexcept;

/// What the stage did at the last step.
struct TractionReport {
  Eigen::Vector2d law_Nm = Eigen::Vector2d::Zero();  ///< The law's torque it was given [N m].
  Eigen::Vector2d out_Nm = Eigen::Vector2d::Zero();  ///< The torque it passed on [N m].
  Eigen::Vector2d normal_load_N = Eigen::Vector2d::Zero();  ///< Loads it used [right, left] [N].
  Eigen::Vector2d wheel_cap_Nm = Eigen::Vector2d::Zero();   ///< Torque caps [right, left] [N m].
  Eigen::Vector2d slip_mps = Eigen::Vector2d::Zero();       ///< Slip speeds it saw [m/s].
  double path_rate = 1.0;                                   ///< Governor's path rate ds/dt [-].
  double reference_delay_s = 0.0;  ///< How far the governed reference is behind the clock [s].
  bool limited = false;            ///< The stage changed the law's torque.
  bool governing = false;          ///< The governor slowed the reference (path rate < 1).
};

/// Where the stage takes a wheel's load, road condition and slip from.
struct TractionSources {
  /// The state's normal loads come from an estimator that tracks them (the EKF); otherwise the
  /// stage computes them from the measured specific force and attitude (load_transfer.hpp).
  bool loads_from_state = false;
  /// The state's theta is estimated or true (EKF, slip laws, oracle); otherwise assumed_theta.
  bool theta_from_state = false;
  double assumed_theta = 1.0;  ///< Road condition when theta_from_state is false [-].
  /// The state's body speeds see wheel slip (IMU-based estimate or truth); otherwise the yaw
  /// rate comes from the gyro and the common-mode slip is not observed.
  bool eta_sees_slip = false;
};

/// The stage. configure() allocates the governor's reference buffer; reset(), govern() and
/// limit() never allocate and never throw.
class TractionStage {
 public:
  /// Validates config for platform (h_cg_m and wheelbase_m: when either is 0, unknown, the
  /// stage stays off and enabled() is false), tyre
  /// (its mu_s unless config.mu_peak is set) and the control rate_hz [Hz]. Returns
  /// kInvalidParameter for a value out of range.
  Status configure(const PlatformParams& platform, const lugre::Params& tyre,
                   const TractionConfig& config, const TractionSources& sources, double rate_hz);
  /// Forgets the reference history, the filters and the delay.
  void reset() noexcept;
  /// True when the stage acts (configured enabled, on a platform with its load geometry).
  bool enabled() const noexcept { return config_.enabled; }

  /// The governed reference for this step: clock_ref itself while the governor is idle and on
  /// time, else the reference reference_delay_s behind the clock with its speeds scaled by the
  /// path rate. Call once per step, before the law.
  /// Also updates the wheel loads from state and meas for limit().
  const Reference& govern(const Reference& clock_ref, const PlantState& state,
                          const Measurements& meas) noexcept;
  /// Bounds the law's torque law_Nm [right, left] [N m] for the state and measurements of this
  /// step; returns the torque to pass on to the loop's rate and magnitude limits.
  Eigen::Vector2d limit(const Eigen::Vector2d& law_Nm, const PlantState& state,
                        const Measurements& meas) noexcept;
  /// The yaw-rate the stage uses for state and meas [rad/s].
  double yaw_rate_radps(const PlantState& state, const Measurements& meas) const noexcept;

  const TractionReport& report() const noexcept { return report_; }
  const TractionConfig& config() const noexcept { return config_; }
  /// Static load of one drive wheel [N] and of one caster [N] of the configured chair.
  double static_wheel_load_N() const noexcept { return static_wheel_N_; }
  /// The largest torque one wheel may carry, r mu_peak friction_use / theta F_n [N m].
  double friction_torque_Nm(double normal_load_N, double theta) const noexcept;

 private:
  // the filtered specific force and the loads and margins it gives
  void update_loads(const PlantState& state, const Measurements& meas) noexcept;
  // the largest |lateral specific force| that keeps the lighter wheel above the margin
  double lateral_force_bound() const noexcept;
  // the clock reference delay_s behind the newest, linearly interpolated
  Reference sample(double delay_s) const noexcept;

  TractionConfig config_{};
  TractionSources sources_{};
  PlatformParams p_{};
  LoadGeometry geom_{};
  double mu_peak_ = 0.0;
  double mbar_v_kg_ = 0.0, mbar_w_kgm2_ = 0.0;  // no-slip inertias Mbar_11, Mbar_22
  double static_wheel_N_ = 0.0, static_caster_N_ = 0.0;
  double dt_s_ = 0.005, filter_a_ = 0.0;
  Eigen::Vector3d force_mps2_ = Eigen::Vector3d::Zero();    // filtered specific force
  Eigen::Vector3d gravity_mps2_ = Eigen::Vector3d::Zero();  // gravity's share of it
  bool have_force_ = false;
  Eigen::Vector2d theta_ = Eigen::Vector2d::Ones();
  // governor: the clock references of the last max_delay_s, newest at head_
  std::vector<Reference> history_;
  std::size_t head_ = 0, count_ = 0;
  double path_rate_ = 1.0, path_accel_ = 0.0, delay_s_ = 0.0;
  Reference governed_{};
  TractionReport report_{};
};

}  // namespace wheeltwin::control
