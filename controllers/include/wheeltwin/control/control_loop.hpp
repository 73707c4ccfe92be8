// The deployable control unit: input checks, state estimation, a tracking law, torque and
// rate limits, and a status. The twin and the chair's runtime both call exactly this.
#pragma once

#include <memory>
#include <string_view>

#include "wheeltwin/control/gains.hpp"
#include "wheeltwin/control/odometry.hpp"
#include "wheeltwin/control/slip_ekf.hpp"
#include "wheeltwin/control/slip_state_estimator.hpp"
#include "wheeltwin/control/tracking_law.hpp"
#include "wheeltwin/control/traction_stage.hpp"
#include "wheeltwin/control/types.hpp"

namespace wheeltwin::control {

/// Where the law takes its plant state from.
enum class StateSource {
  kEstimated,  ///< Encoders + AHRS odometry (what the chair has); for slip laws also the
               ///< IMU speed estimate, the bristle observer, static loads, assumed theta.
  kOracle,     ///< The twin's ground truth (studies and tests only).
};

/// Which estimator gives the plant state.
enum class EstimatorKind {
  kChain,  ///< The dissertation's chain: odometry, and for slip laws on estimated states the
           ///< filtered IMU speed, the bristle observer, static loads and the assumed theta.
  kEkf,    ///< The slip-model EKF (slip_ekf.hpp) for every law: body speeds, bristles, loads
           ///< and theta with covariances; odometry integrates its speed. On oracle states it
           ///< runs alongside, for comparison.
};

/// Constant configuration of a ControlLoop.
struct LoopConfig {
  PlatformParams platform{};
  double rate_hz = 200.0;                  ///< Control rate [Hz]; sets the law's dt.
  double torque_limit_Nm = 60.0;           ///< Symmetric per-wheel torque limit [N m].
  double torque_rate_limit_Nmps = 4000.0;  ///< Per-wheel torque slew limit [N m/s].
  double max_input_age_s = 0.05;  ///< A measurement older than this (vs the last one) is stale [s].
  StateSource state_source = StateSource::kEstimated;
  /// Friction-state estimation for slip laws with estimated states.
  SlipEstimatorConfig slip_estimator{};
  EstimatorKind estimator = EstimatorKind::kChain;  ///< Which estimator runs.
  /// The EKF's noise and road-condition settings (estimator kEkf). Its tyre is the slip law's
  /// when the law has one; platform.h_cg_m and platform.wheelbase_m must be set.
  SlipEkfConfig ekf{};
  /// The traction and stability stage between the law and the limits (traction_stage.hpp);
  /// its tyre is the slip law's when the law has one, else ekf.tyre; it needs platform.h_cg_m
  /// and platform.wheelbase_m.
  TractionConfig traction{};
};

/// One controller instance. configure() allocates; reset() and step() do not, and never throw.
class ControlLoop {
 public:
  /// Validates config, creates the law called law_name and configures it with gains.
  /// Returns kUnknownLaw, kInvalidParameter or kOk.
  Status configure(const LoopConfig& config, std::string_view law_name, const GainSet& gains);
  /// Resets the estimator to start pose_P (x, y, th of P) at t_s and clears the law's state.
  Status reset(const Eigen::Vector3d& start_pose_P, double t_s) noexcept;
  /// After a stop: goes on from the current estimate at t_s (the odometry keeps its pose and
  /// the start heading the AHRS yaw is relative to) and clears the law's state. kNotReady
  /// before the first reset().
  Status restart(double t_s) noexcept;
  /// One control period. oracle may be null unless the state source is kOracle. A non-finite
  /// or stale input gives zero torque and an error status; the torque is always finite.
  Command step(const Measurements& meas, const Oracle* oracle, const Reference& ref) noexcept;

  const PlantState& state() const noexcept { return state_; }
  /// The law's torque [right, left] [N m] of the last step, before the slew and magnitude
  /// limits (zero when the step returned an error status).
  const Eigen::Vector2d& law_torque_Nm() const noexcept { return law_torque_Nm_; }
  const TrackingLaw* law() const noexcept { return law_.get(); }
  const LoopConfig& config() const noexcept { return config_; }
  /// True when the slip-state estimator feeds the law (estimated states, slip law).
  bool estimates_slip() const noexcept { return estimate_slip_; }
  const SlipStateEstimator& slip_estimator() const noexcept { return slip_estimator_; }
  /// The traction stage (its report() holds the loads, caps and the governor's delay).
  const TractionStage& traction() const noexcept { return traction_; }
  /// The EKF when the configuration selects it (EstimatorKind::kEkf), else nullptr.
  const SlipEkf* ekf() const noexcept { return use_ekf_ ? &ekf_ : nullptr; }

 private:
  Command stop(Status why) noexcept;
  // clears the law, the slip estimator and the input history for a start at t_s
  void clear(double t_s) noexcept;

  LoopConfig config_{};
  std::unique_ptr<TrackingLaw> law_;
  Odometry odometry_;
  SlipStateEstimator slip_estimator_;
  SlipEkf ekf_;
  TractionStage traction_;
  bool estimate_slip_ = false;
  bool use_ekf_ = false;
  PlantState state_{};
  Eigen::Vector2d last_torque_Nm_ = Eigen::Vector2d::Zero();
  Eigen::Vector2d law_torque_Nm_ = Eigen::Vector2d::Zero();
  double last_t_s_ = 0.0;
  bool ready_ = false;
  bool have_last_ = false;
};

}  // namespace wheeltwin::control
