#include "wheeltwin/control/backstepping_slip.hpp"

#include <Eigen/LU>
#include <algorithm>
#include <cmath>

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
  d_hat_Nm_.setZero();
  wheel_rest_radps2_.setZero();
  w_prev_radps_.setZero();
  rest_prev_Nm_.setZero();
  applied_prev_Nm_.setZero();
  have_applied_ = false;
}

void SlipBodyStep::on_applied(const Eigen::Vector2d& applied_Nm, const Eigen::Vector2d& law_Nm,
                              const Eigen::Vector2d& k_wheel) noexcept {
  if (!compensate_) return;
  const double I_w = model_.platform().I_w_kgm2;
  xi2_ += dt_s_ * ((applied_Nm - law_Nm) / I_w - k_wheel.cwiseProduct(xi2_));
  applied_prev_Nm_ = applied_Nm;
  have_applied_ = true;
}

// lexicographic: braking, row v of M w is matched as far as the box allows and row w then
// along that line; otherwise row w first, then row v
Eigen::Vector2d SlipBodyStep::allocate(const Eigen::Matrix2d& M, const Eigen::Vector2d& b,
                                       const Eigen::Vector2d& lo, const Eigen::Vector2d& hi,
                                       bool braking) noexcept {
  const int p = braking ? 0 : 1, q = 1 - p;
  // the primary row's reach over the box, and its target within it
  double a_min = 0.0, a_max = 0.0;
  for (int i = 0; i < 2; ++i) {
    a_min += M(p, i) * (M(p, i) > 0.0 ? lo[i] : hi[i]);
    a_max += M(p, i) * (M(p, i) > 0.0 ? hi[i] : lo[i]);
  }
  const double t = std::clamp(b[p], a_min, a_max);
  if (!(std::abs(M(p, 1)) > 1e-12)) return b.cwiseMax(lo).cwiseMin(hi);  // degenerate row
  // on the line M(p,0) w0 + M(p,1) w1 = t: w1 = (t - M(p,0) w0) / M(p,1), w0 where w1 fits
  const double k = -M(p, 0) / M(p, 1), c = t / M(p, 1);
  double w0_lo = lo[0], w0_hi = hi[0];
  if (std::abs(k) > 1e-12) {
    double e0 = (lo[1] - c) / k, e1 = (hi[1] - c) / k;
    if (e0 > e1) std::swap(e0, e1);
    w0_lo = std::max(w0_lo, e0);
    w0_hi = std::min(w0_hi, e1);
  }
  if (w0_lo > w0_hi) w0_lo = w0_hi = 0.5 * (w0_lo + w0_hi);  // rounding at a corner
  // the secondary row along the line: M(q,0) w0 + M(q,1) (c + k w0) = b_q
  const double slope = M(q, 0) + M(q, 1) * k;
  const double w0 = std::abs(slope) > 1e-12 ? (b[q] - M(q, 1) * c) / slope : 0.5 * (w0_lo + w0_hi);
  Eigen::Vector2d w;
  w[0] = std::clamp(w0, w0_lo, w0_hi);
  w[1] = std::clamp(c + k * w[0], lo[1], hi[1]);
  return w;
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

  // the model's wheel acceleration at zero torque, shared by the wheel step and the observer
  wheel_rest_radps2_ = model_.wheel_rest(x_, theta_);

  // wheel observer: the torque the model missed over the last period, low-passed
  if (compensate_) {
    const double I_w = model_.platform().I_w_kgm2;
    const Eigen::Vector2d w = x_.head<2>();
    if (have_applied_ && dt_s > 0.0) {
      const Eigen::Vector2d raw =
          I_w * (w - w_prev_radps_) / dt_s - rest_prev_Nm_ - applied_prev_Nm_;
      d_hat_Nm_ += (1.0 - std::exp(-2.0 * M_PI * kWheelObserverHz * dt_s)) * (raw - d_hat_Nm_);
    }
    w_prev_radps_ = w;
    rest_prev_Nm_ = I_w * wheel_rest_radps2_;
  }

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
  Eigen::Vector2d lo, hi;
  for (int i = 0; i < 2; ++i) {
    lo[i] = (rim[i] - slip_limit_mps_) / p.r_m;
    hi[i] = (rim[i] + slip_limit_mps_) / p.r_m;
    if (w_d_[i] < lo[i] || w_d_[i] > hi[i]) traction_limited_ = true;
  }
  if (traction_limited_ && compensate_) {
    const bool braking = a_d.x() * state.eta.x() < 0.0;
    w_d_ = allocate(M3, a_d - model_.body_rest(x_, theta_), lo, hi, braking);
  } else {
    w_d_ = w_d_.cwiseMax(lo).cwiseMin(hi);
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
  const Eigen::Vector2d wheel_acc = -body_.wheel_rest_radps2() + body_.w_d_dot() + gamma;
  *torque_Nm = m.platform().I_w_kgm2 * wheel_acc - body_.wheel_disturbance_Nm();
  torque_Nm_ = *torque_Nm;
  return Status::kOk;
}

void BacksteppingSlipLaw::on_applied(const Eigen::Vector2d& applied_Nm) noexcept {
  body_.on_applied(applied_Nm, torque_Nm_, k_wheel_);
}

}  // namespace wheeltwin::control
