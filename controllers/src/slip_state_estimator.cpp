#include "wheeltwin/control/slip_state_estimator.hpp"

#include <cmath>

#include "wheeltwin/control/models/slip_model.hpp"

namespace wheeltwin::control {

Status SlipStateEstimator::configure(const PlatformParams& platform, const lugre::Params& tyre,
                                     const SlipEstimatorConfig& config, double rate_hz) noexcept {
  const bool loads_given = (config.normal_load_N.array() > 0.0).all();
  const bool ok = std::isfinite(config.assumed_theta) && config.assumed_theta > 0.0 &&
                  std::isfinite(rate_hz) && rate_hz > 0.0 &&
                  (loads_given ? config.normal_load_N.allFinite()
                               : std::isfinite(config.caster_wheelbase_m) &&
                                     config.caster_wheelbase_m > platform.d_m);
  if (!ok) return Status::kInvalidParameter;

  // the filters run at the loop's rate
  VelocityEstimatorConfig v = config.velocity;
  v.rate_hz = rate_hz;
  v.accel_filter.sample_rate_hz = rate_hz;
  v.gyro_filter.sample_rate_hz = rate_hz;
  if (const Status s = velocity_.configure(v); s != Status::kOk) return s;
  FrictionObserverConfig o;
  o.platform = platform;
  o.tyre = tyre;
  o.bandwidth_radps = config.observer_bandwidth_radps;
  o.damping = config.observer_damping;
  if (const Status s = observer_.configure(o); s != Status::kOk) return s;

  platform_ = platform;
  loads_N_ = loads_given ? config.normal_load_N
                         : models::static_normal_loads(platform, config.caster_wheelbase_m);
  theta_ = Eigen::Vector2d::Constant(config.assumed_theta);
  return Status::kOk;
}

void SlipStateEstimator::reset(const Eigen::Vector2d& wheel_speed_radps) noexcept {
  velocity_.reset();
  observer_.reset(wheel_speed_radps);
}

void SlipStateEstimator::update(const Measurements& meas, const Eigen::Vector2d& applied_torque_Nm,
                                double dt_s, PlantState* state) noexcept {
  const VelocityEstimate& e = velocity_.update(meas, platform_.r_m);
  state->eta = {e.v_mps, e.w_radps};
  observer_.update(applied_torque_Nm, meas.wheel_speed_radps, state->eta, loads_N_, theta_, dt_s);
  state->bristle_m = observer_.bristle_m();
  state->normal_load_N = loads_N_;
  state->theta = theta_;
}

}  // namespace wheeltwin::control
