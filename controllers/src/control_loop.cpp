#include "wheeltwin/control/control_loop.hpp"

#include <algorithm>
#include <cmath>

namespace wheeltwin::control {
namespace {

template <typename Derived>
bool finite(const Eigen::MatrixBase<Derived>& v) noexcept {
  return v.allFinite();
}

bool finite(const Reference& r) noexcept {
  return finite(r.pose) && finite(r.eta) && finite(r.eta_dot) && finite(r.eta_ddot);
}

bool finite(const Oracle& o) noexcept {
  return finite(o.pose_P) && finite(o.eta) && finite(o.bristle_m) && finite(o.normal_load_N) &&
         finite(o.theta);
}

}  // namespace

Status ControlLoop::configure(const LoopConfig& config, std::string_view law_name,
                              const GainSet& gains) {
  ready_ = false;
  const PlatformParams& p = config.platform;
  if (!positive_finite(p.m_kg) || !positive_finite(p.m_w_kg) || !positive_finite(p.I_kgm2) ||
      !positive_finite(p.I_w_kgm2) || !positive_finite(p.R_m) || !positive_finite(p.r_m) ||
      !std::isfinite(p.d_m) || !positive_finite(config.rate_hz) ||
      !positive_finite(config.torque_limit_Nm) || !positive_finite(config.torque_rate_limit_Nmps) ||
      !positive_finite(config.max_input_age_s)) {
    return Status::kInvalidParameter;
  }
  law_ = make_law(law_name);
  if (!law_) return Status::kUnknownLaw;
  config_ = config;
  odometry_.configure(p);
  const Status s = law_->configure(p, gains);
  if (s != Status::kOk) return s;

  // the EKF, with the slip law's tyre when it has one
  use_ekf_ = config.estimator == EstimatorKind::kEkf;
  const lugre::Params& tyre = law_->tyre_model() ? *law_->tyre_model() : config.ekf.tyre;
  // slip laws on the chair's own sensors need the friction state estimated
  estimate_slip_ =
      !use_ekf_ && config.state_source == StateSource::kEstimated && law_->needs_friction_state();
  if (estimate_slip_ && !law_->tyre_model()) return Status::kInvalidParameter;
  const Status e = use_ekf_ ? ekf_.configure(p, tyre, config.ekf)
                   : estimate_slip_
                       ? slip_estimator_.configure(p, tyre, config.slip_estimator, config.rate_hz)
                       : Status::kOk;
  if (e != Status::kOk) return e;

  // the traction stage: loads from the EKF, else from the measured specific force
  const bool oracle = config.state_source == StateSource::kOracle;
  TractionSources sources;
  sources.loads_from_state = use_ekf_;
  sources.theta_from_state = use_ekf_ || oracle || law_->needs_friction_state();
  sources.assumed_theta = use_ekf_ ? config.ekf.theta_prior : config.slip_estimator.assumed_theta;
  sources.eta_sees_slip = use_ekf_ || oracle || estimate_slip_;
  const Status t = traction_.configure(p, tyre, config.traction, sources, config.rate_hz);
  law_->set_saturation_compensation(traction_.enabled());
  return t;
}

Status ControlLoop::reset(const Eigen::Vector3d& start_pose_P, double t_s) noexcept {
  if (!law_ || !finite(start_pose_P) || !std::isfinite(t_s)) return Status::kInvalidParameter;
  odometry_.reset(start_pose_P, t_s);
  state_ = odometry_.state();
  clear(t_s);
  return Status::kOk;
}

Status ControlLoop::restart(double t_s) noexcept {
  if (!ready_) return Status::kNotReady;
  if (!std::isfinite(t_s)) return Status::kInvalidParameter;
  odometry_.restart(t_s);
  clear(t_s);
  return Status::kOk;
}

void ControlLoop::clear(double t_s) noexcept {
  law_->reset();
  if (estimate_slip_) slip_estimator_.reset(Eigen::Vector2d::Zero());
  if (use_ekf_) ekf_.reset();
  traction_.reset();
  last_torque_Nm_.setZero();
  last_t_s_ = t_s;
  have_last_ = false;
  ready_ = true;
}

Command ControlLoop::stop(Status why) noexcept {
  last_torque_Nm_.setZero();
  law_torque_Nm_.setZero();
  return Command{Eigen::Vector2d::Zero(), why};
}

Command ControlLoop::step(const Measurements& meas, const Oracle* oracle,
                          const Reference& ref) noexcept {
  if (!ready_) return stop(Status::kNotReady);

  // input checks: finite, oracle present when asked for, time advancing and fresh
  const bool use_oracle = config_.state_source == StateSource::kOracle;
  if (!all_finite(meas) || !finite(ref) || (use_oracle && oracle && !finite(*oracle))) {
    return stop(Status::kNonFiniteInput);
  }
  if (use_oracle && !oracle) return stop(Status::kMissingOracle);
  const double age = meas.t_s - last_t_s_;
  if ((have_last_ && age <= 0.0) || age < 0.0 || age > config_.max_input_age_s) {
    return stop(Status::kStaleInput);
  }
  last_t_s_ = meas.t_s;
  have_last_ = true;

  // state: odometry (with the EKF's or the chain's slip-state estimate), or the ground truth
  if (use_ekf_) {
    PlantState est;
    if (ekf_.update(meas, last_torque_Nm_, age, &est) != Status::kOk) {
      return stop(Status::kNumericalFailure);
    }
    state_ = odometry_.update(meas, est.eta.x(), ekf_.estimate().ahrs_heading_rad);
    state_.eta = est.eta;
    state_.bristle_m = est.bristle_m;
    state_.normal_load_N = est.normal_load_N;
    state_.theta = est.theta;
  } else if (estimate_slip_) {
    PlantState est;
    slip_estimator_.update(meas, last_torque_Nm_, age, &est);
    state_ = odometry_.update(meas, est.eta.x());
    state_.eta = est.eta;
    state_.bristle_m = est.bristle_m;
    state_.normal_load_N = est.normal_load_N;
    state_.theta = est.theta;
  } else {
    state_ = odometry_.update(meas);
  }
  if (use_oracle) {
    state_.pose_P = oracle->pose_P;
    state_.eta = oracle->eta;
    state_.bristle_m = oracle->bristle_m;
    state_.normal_load_N = oracle->normal_load_N;
    state_.theta = oracle->theta;
  }

  // law on the governed reference, then the traction stage
  const double dt = 1.0 / config_.rate_hz;
  Eigen::Vector2d tau = Eigen::Vector2d::Zero();
  const Status law_status = law_->compute(state_, traction_.govern(ref, state_, meas), dt, &tau);
  law_torque_Nm_ = tau;
  if (!is_usable(law_status)) return stop(law_status);
  if (!tau.allFinite()) return stop(Status::kNumericalFailure);
  tau = traction_.limit(tau, state_, meas);

  // limits: slew rate, then magnitude
  const double max_step = config_.torque_rate_limit_Nmps * dt;
  const double lim = config_.torque_limit_Nm;
  Eigen::Vector2d applied;
  for (int i = 0; i < 2; ++i) {
    const double slewed =
        std::clamp(tau[i], last_torque_Nm_[i] - max_step, last_torque_Nm_[i] + max_step);
    applied[i] = std::clamp(slewed, -lim, lim);
  }
  law_->on_applied(applied);
  last_torque_Nm_ = applied;
  const bool clipped = (applied - law_torque_Nm_).cwiseAbs().maxCoeff() > 1e-12;
  return Command{applied, clipped ? Status::kSaturated : law_status};
}

}  // namespace wheeltwin::control
