// The plant state a slip controller needs, estimated from what the chair measures: body
// speeds from the IMU fused with the encoders (VelocityEstimator), bristle deflections from
// the wheel speeds and the applied torques (FrictionObserver), normal loads from the static
// weight split and the road condition the controller is told to assume.
#pragma once

#include "wheeltwin/control/friction_observer.hpp"
#include "wheeltwin/control/lugre.hpp"
#include "wheeltwin/control/types.hpp"
#include "wheeltwin/control/velocity_estimator.hpp"

namespace wheeltwin::control {

/// Configuration of a SlipStateEstimator.
struct SlipEstimatorConfig {
  /// Body-speed estimator. One offset sample by default: the loop starts at rest and slip
  /// scenarios move at once; the dissertation's 200 samples need 1 s at rest first.
  VelocityEstimatorConfig velocity{.offset_samples = 1};
  double observer_bandwidth_radps = 20.0;  ///< FrictionObserver omega_o [rad/s].
  double observer_damping = 0.8;           ///< FrictionObserver zeta [-].
  double assumed_theta = 1.0;              ///< Road condition the controller assumes [-] (> 0).
  double caster_wheelbase_m = 0.47;        ///< Caster-to-axle distance for the static split [m]
                                           ///< (models/README.md: 0.47 m).
  /// Drive-wheel loads [right, left] [N]; zero means the static split of the weight.
  Eigen::Vector2d normal_load_N = Eigen::Vector2d::Zero();
};

/// Fills the velocity, bristle, load and road fields of a PlantState from measurements.
/// configure() may fail; reset() and update() never allocate and never throw.
class SlipStateEstimator {
 public:
  /// Designs the filters for rate_hz [Hz] and sets up the observer with the law's tyre.
  /// Returns kInvalidParameter for a bad configuration.
  Status configure(const PlatformParams& platform, const lugre::Params& tyre,
                   const SlipEstimatorConfig& config, double rate_hz) noexcept;
  /// Restarts the offset averaging and the observer at the measured wheel speeds.
  void reset(const Eigen::Vector2d& wheel_speed_radps) noexcept;
  /// One period: meas is the new sample, applied_torque_Nm the torque held over the period
  /// that ends now, dt_s [s] its length. Writes eta, bristle_m, normal_load_N and theta of
  /// *state (pose and wheel speeds are the caller's).
  void update(const Measurements& meas, const Eigen::Vector2d& applied_torque_Nm, double dt_s,
              PlantState* state) noexcept;

  const VelocityEstimator& velocity() const noexcept { return velocity_; }
  const FrictionObserver& observer() const noexcept { return observer_; }

 private:
  PlatformParams platform_{};
  VelocityEstimator velocity_;
  FrictionObserver observer_;
  Eigen::Vector2d loads_N_ = Eigen::Vector2d::Zero();
  Eigen::Vector2d theta_ = Eigen::Vector2d::Ones();
};

}  // namespace wheeltwin::control
