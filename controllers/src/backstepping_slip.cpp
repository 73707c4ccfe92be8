#include "wheeltwin/control/backstepping_slip.hpp"

#include <Eigen/LU>
#include <algorithm>

#include "wheeltwin/control/wheel_kinematics.hpp"

namespace wheeltwin::control {

lugre::Params tyre_from_gains(std::span<const double> v, std::size_t first) noexcept {
  lugre::Params t;
  t.sigma0_per_m = v[first];
  t.sigma1_s_per_m = v[first + 1];
  t.sigma2_s_per_m = v[first + 2];
  t.mu_c = v[first + 3];
  t.mu_s = v[first + 4];
  t.v_s_mps = v[first + 5];
  return t;
}

void SlipBodyStep::configure(const PlatformParams& platform, const lugre::Params& tyre,
                             const KinematicGains& kin, const Eigen::Vector2d& k_body,
                             double wd_filter_s, double slip_limit_mps) noexcept {
  slip_limit_mps_ = slip_limit_mps;
  model_ = models::SlipModel(platform, tyre, Eigen::Vector2d::Ones());
  kin_ = kin;
  k_body_ = k_body;
  wd_filter_s_ = wd_filter_s;
  reset();
}

void SlipBodyStep::reset() noexcept {
  kin_step_ = KinematicStep{};
  w_d_.setZero();
  w_d_prev_.setZero();
  w_d_dot_.setZero();
  z2_.setZero();
  coupling_.setZero();
  have_prev_ = false;
  xi1_.setZero();
  xi2_.setZero();
}

void SlipBodyStep::on_applied(const Eigen::Vector2d& shortfall_radps2,
                              const Eigen::Vector2d& k_wheel) noexcept {
  if (!compensate_) return;
  xi2_ += dt_s_ * (shortfall_radps2 - k_wheel.cwiseProduct(xi2_));
}

Status SlipBodyStep::update(const PlantState& state, const Reference& ref, double dt_s,
                            const RobustBoundGains* robust) noexcept {
  if (!(state.normal_load_N.minCoeff() > 0.0) || !(state.theta.minCoeff() > 0.0)) {
    return Status::kNumericalFailure;
  }
  model_.set_normal_load_N(state.normal_load_N);
  theta_ = state.theta;
  using S = models::SlipModel;
  x_[S::kWheelR] = state.wheel_speed_radps.x();
  x_[S::kWheelL] = state.wheel_speed_radps.y();
  x_[S::kYawRate] = state.eta.y();
  x_[S::kSpeed] = state.eta.x();
  x_[S::kBristleR] = state.bristle_m.x();
  x_[S::kBristleL] = state.bristle_m.y();

  // step 1: kinematics
  kin_step_ = kinematic_step(kin_, state.pose_P, state.eta, ref);
  Eigen::Vector2d a_d = kin_step_.alpha_dot + kin_step_.cross - k_body_.cwiseProduct(kin_step_.z);

  // robust variants: dominate the body mass and inertia mismatch
  if (robust) {
    const PlatformParams& p = model_.platform();
    const Eigen::Vector2d M(p.m_kg, model_.yaw_inertia_kgm2());
    const double md = (p.m_kg - 2.0 * p.m_w_kg) * p.d_m;
    a_d += robust_term(kin_step_.z, robust_bound(*robust, a_d, state.eta, M, md), robust->phi);
  }

  // step 2: desired wheel speeds through the friction coupling M3
  const Eigen::Matrix2d& M3 = model_.M3();
  w_d_ = M3.inverse() * (a_d - model_.body_rest(x_, theta_));
  const Eigen::Vector2d w_d_unclamped = w_d_;

  // traction limit: desired slip within +- slip_limit of the rim's body speed
  const PlatformParams& p = model_.platform();
  const Eigen::Vector2d rim = rim_speeds_mps(p, state.eta);
  traction_limited_ = false;
  for (int i = 0; i < 2; ++i) {
    const double lo = (rim[i] - slip_limit_mps_) / p.r_m, hi = (rim[i] + slip_limit_mps_) / p.r_m;
    if (w_d_[i] < lo || w_d_[i] > hi) traction_limited_ = true;
    w_d_[i] = std::clamp(w_d_[i], lo, hi);
  }
  z2_ = x_.head<2>() - w_d_;
  coupling_ = M3.transpose() * kin_step_.z;
  dt_s_ = dt_s;
  // saturation compensation: the error the clamp and the limits cause leaves the cross term
  if (compensate_) {
    xi1_ += dt_s * (M3 * (w_d_ - w_d_unclamped + xi2_) - k_body_.cwiseProduct(xi1_));
    coupling_ = M3.transpose() * (kin_step_.z - xi1_);
  }

  // command filter for w_d'
  if (have_prev_ && dt_s > 0.0) {
    const Eigen::Vector2d raw = (w_d_ - w_d_prev_) / dt_s;
    w_d_dot_ += (raw - w_d_dot_) * (dt_s / (wd_filter_s_ + dt_s));
  }
  w_d_prev_ = w_d_;
  have_prev_ = true;
  return Status::kOk;
}

double SlipBodyStep::lyapunov() const noexcept {
  return kin_step_.V1 + 0.5 * kin_step_.z.squaredNorm() + 0.5 * z2_.squaredNorm();
}

Status BacksteppingSlipLaw::configure(const PlatformParams& platform, const GainSet& gains) {
  std::array<double, kGains.size()> v{};
  if (!read_gains(kGains, gains, v)) return Status::kInvalidParameter;
  body_.configure(platform, tyre_from_gains(v, 8), {v[0], v[1], v[2]}, {v[3], v[4]}, v[6], v[7]);
  k_wheel_ = Eigen::Vector2d::Constant(v[5]);
  return Status::kOk;
}

Status BacksteppingSlipLaw::compute(const PlantState& state, const Reference& ref, double dt_s,
                                    Eigen::Vector2d* torque_Nm) noexcept {
  const Status s = body_.update(state, ref, dt_s, nullptr);
  if (s != Status::kOk) return s;

  // step 3: wheels, gamma = -M3' z1 - K2 z2
  const Eigen::Vector2d gamma = -body_.coupling() - k_wheel_.cwiseProduct(body_.z2());
  const models::SlipModel& m = body_.model();
  const Eigen::Vector2d wheel_acc =
      -m.wheel_rest(body_.x(), body_.theta()) + body_.w_d_dot() + gamma;
  *torque_Nm = m.platform().I_w_kgm2 * wheel_acc;
  torque_Nm_ = *torque_Nm;
  return Status::kOk;
}

void BacksteppingSlipLaw::on_applied(const Eigen::Vector2d& applied_Nm) noexcept {
  body_.on_applied((applied_Nm - torque_Nm_) / body_.model().platform().I_w_kgm2, k_wheel_);
}

}  // namespace wheeltwin::control
