#include "wheeltwin/control/slip_ekf.hpp"

#include <algorithm>
#include <cmath>

#include "wheeltwin/control/tracking_error.hpp"

namespace wheeltwin::control {
namespace {

constexpr int kN = SlipEkf::kN;
// largest plausible wheel spin rate [rad/s], yaw rate [rad/s] and body speed [m/s]
constexpr double kMaxSpeed = 1e3;
// the slip block and its driving columns: 6 states, d_v, d_w, theta, the rate column
constexpr int kAugmented = 10;
using Augmented = Eigen::Matrix<double, kAugmented, kAugmented>;

double sq(double x) noexcept {
  return x * x;
}

double sign(double x) noexcept {
  return x > 0.0 ? 1.0 : (x < 0.0 ? -1.0 : 0.0);
}

// one tyre's friction force per unit load and bristle rate with their partial derivatives
struct TyrePartials {
  double dF_ds = 0.0, dF_dz = 0.0, dF_dth = 0.0;     // per unit load
  double dzd_ds = 0.0, dzd_dz = 0.0, dzd_dth = 0.0;  // bristle rate
};

TyrePartials tyre_partials(const lugre::Params& t, double theta, double z, double s) noexcept {
  // a = theta sigma0 |s| / h(s), z' = s - a z, F / F_n = sigma0 z + sigma1 z' + sigma2 s
  const double h = lugre::g(t, s);
  const double a = theta * t.sigma0_per_m * std::abs(s) / h;
  const double e = std::exp(-std::abs(s / t.v_s_mps));
  const bool floored = h <= lugre::kMinG;
  const double dh_ds = floored ? 0.0 : -(t.mu_s - t.mu_c) * e / t.v_s_mps * sign(s);
  const double da_ds = theta * t.sigma0_per_m * (sign(s) / h - std::abs(s) * dh_ds / (h * h));
  TyrePartials d;
  d.dzd_ds = 1.0 - z * da_ds;
  d.dzd_dz = -a;
  d.dzd_dth = -t.sigma0_per_m * std::abs(s) * z / h;
  d.dF_ds = t.sigma1_s_per_m * d.dzd_ds + t.sigma2_s_per_m;
  d.dF_dz = t.sigma0_per_m + t.sigma1_s_per_m * d.dzd_dz;
  d.dF_dth = t.sigma1_s_per_m * d.dzd_dth;
  return d;
}

}  // namespace

Status SlipEkf::configure(const PlatformParams& platform, const lugre::Params& tyre,
                          const SlipEkfConfig& c) noexcept {
  const bool noise_ok =
      positive_finite(c.encoder_noise_radps) && positive_finite(c.gyro_noise_radps) &&
      positive_finite(c.accel_noise_mps2) && positive_finite(c.yaw_noise_rad) &&
      positive_finite(c.wheel_accel_noise) && positive_finite(c.body_accel_noise) &&
      positive_finite(c.yaw_accel_noise) && positive_finite(c.bristle_rate_noise) &&
      positive_finite(c.heading_rate_noise) && positive_finite(c.gyro_bias_walk) &&
      positive_finite(c.accel_bias_walk) && positive_finite(c.disturbance_walk) &&
      positive_finite(c.theta_walk) && positive_finite(c.initial_speed_sigma_mps) &&
      positive_finite(c.initial_gyro_bias_sigma) && positive_finite(c.initial_accel_bias_sigma) &&
      positive_finite(c.initial_disturbance_sigma) && positive_finite(c.initial_gyro_scale_sigma) &&
      positive_finite(c.ahrs_yaw_error_sigma_rad) && positive_finite(c.ahrs_yaw_error_time_s) &&
      std::isfinite(c.encoder_window_s) && c.encoder_window_s >= 0.0 && c.encoder_window_s <= 1.0 &&
      std::isfinite(c.imu_latency_s) && c.imu_latency_s >= 0.0 && c.imu_latency_s <= 1.0;
  const bool theta_ok = positive_finite(c.theta_min) && std::isfinite(c.theta_max) &&
                        c.theta_max > c.theta_min && c.theta_prior >= c.theta_min &&
                        c.theta_prior <= c.theta_max && positive_finite(c.theta_prior_sigma) &&
                        std::isfinite(c.theta_gate) && c.theta_gate >= 0.0 && c.theta_gate <= 1.0 &&
                        positive_finite(c.slide_time_s) && std::isfinite(c.slide_slip_mps) &&
                        c.slide_slip_mps >= 0.0 && positive_finite(c.slide_theta_rel_sigma) &&
                        positive_finite(c.slide_force_time_s);
  const bool tyre_ok = positive_finite(tyre.sigma0_per_m) && std::isfinite(tyre.sigma1_s_per_m) &&
                       std::isfinite(tyre.sigma2_s_per_m) && positive_finite(tyre.mu_c) &&
                       positive_finite(tyre.mu_s) && positive_finite(tyre.v_s_mps);
  const bool platform_ok = positive_finite(platform.m_kg) && positive_finite(platform.I_kgm2) &&
                           positive_finite(platform.I_w_kgm2) && positive_finite(platform.R_m) &&
                           positive_finite(platform.r_m) && std::isfinite(platform.d_m) &&
                           positive_finite(platform.g_mps2);
  if (!noise_ok || !theta_ok || !tyre_ok || !platform_ok || !c.imu_position_m.allFinite()) {
    return Status::kInvalidParameter;
  }
  LoadGeometry geometry;
  if (make_load_geometry(platform, c.roll_share, &geometry) != Status::kOk) {
    return Status::kInvalidParameter;
  }
  p_ = platform;
  cfg_ = c;
  cfg_.tyre = tyre;
  geometry_ = geometry;
  model_ = models::SlipModel(platform, tyre, Eigen::Vector2d::Zero());

  // continuous process noise densities and measurement noise
  StateVector q = StateVector::Zero();
  q[kWheelR] = q[kWheelL] = sq(c.wheel_accel_noise);
  q[kYawRate] = sq(c.yaw_accel_noise);
  q[kSpeed] = sq(c.body_accel_noise);
  q[kBristleR] = q[kBristleL] = sq(c.bristle_rate_noise);
  q[kHeading] = sq(c.heading_rate_noise);
  q[kGyroBias] = sq(c.gyro_bias_walk);
  q[kAccelBiasX] = q[kAccelBiasY] = sq(c.accel_bias_walk);
  q[kDistV] = q[kDistW] = sq(c.disturbance_walk);
  q[kTheta] = sq(c.theta_walk);
  // Gauss-Markov: e' = -e / tau + n with stationary variance sigma^2
  q[kYawError] = 2.0 * sq(c.ahrs_yaw_error_sigma_rad) / c.ahrs_yaw_error_time_s;
  Qc_ = q.asDiagonal();
  R_.setZero();
  R_.diagonal() << sq(c.encoder_noise_radps), sq(c.encoder_noise_radps), sq(c.gyro_noise_radps),
      sq(c.accel_noise_mps2), sq(c.accel_noise_mps2), sq(c.yaw_noise_rad);
  reset();
  return Status::kOk;
}

void SlipEkf::reset() noexcept {
  initialised_ = false;
  est_ = SlipEkfEstimate{};
}

void SlipEkf::dynamics(const StateVector& x, const Eigen::Vector2d& tau_Nm,
                       const Eigen::Vector2d& normal_load_N, StateVector* f,
                       StateMatrix* A) noexcept {
  const lugre::Params& t = cfg_.tyre;
  const double r = p_.r_m, R = p_.R_m;
  const double m = p_.m_kg, J = model_.yaw_inertia_kgm2();
  const double md = (p_.m_kg - 2.0 * p_.m_w_kg) * p_.d_m;
  const double theta = x[kTheta];
  model_.set_normal_load_N(normal_load_N);

  // the slip model's ODE, then the added states
  const models::SlipModel::State x6 = x.head<6>();
  f->setZero();
  f->head<6>() = model_.xdot(x6, tau_Nm, Eigen::Vector2d::Constant(theta));
  (*f)[kSpeed] += x[kDistV];
  (*f)[kYawRate] += x[kDistW];
  (*f)[kHeading] = x[kYawRate];
  (*f)[kYawError] = -x[kYawError] / cfg_.ahrs_yaw_error_time_s;

  // Jacobian: each tyre's force and bristle rate through its slip speed, bristle and theta
  A->setZero();
  const Eigen::Vector2d vs = model_.slip_speed(x6);
  const double side[2] = {1.0, -1.0};
  Eigen::Matrix<double, 2, kN> dF = Eigen::Matrix<double, 2, kN>::Zero();  // [N] per state
  for (int i = 0; i < 2; ++i) {
    const int wi = i == 0 ? kWheelR : kWheelL, zi = i == 0 ? kBristleR : kBristleL;
    const TyrePartials d = tyre_partials(t, theta, x[zi], vs[i]);
    const double Fn = normal_load_N[i];
    // slip speed s_i = r w_i - v - side_i R w
    dF(i, wi) = Fn * d.dF_ds * r;
    dF(i, kSpeed) = -Fn * d.dF_ds;
    dF(i, kYawRate) = -side[i] * R * Fn * d.dF_ds;
    dF(i, zi) = Fn * d.dF_dz;
    dF(i, kTheta) = Fn * d.dF_dth;
    (*A)(zi, wi) = d.dzd_ds * r;
    (*A)(zi, kSpeed) = -d.dzd_ds;
    (*A)(zi, kYawRate) = -side[i] * R * d.dzd_ds;
    (*A)(zi, zi) = d.dzd_dz;
    (*A)(zi, kTheta) = d.dzd_dth;
    A->row(wi) = -r / p_.I_w_kgm2 * dF.row(i);
  }
  // body: m v' = md w^2 + F_r + F_l, J w' = -md w v + R (F_r - F_l)
  A->row(kSpeed) = (dF.row(0) + dF.row(1)) / m;
  (*A)(kSpeed, kYawRate) += 2.0 * md * x[kYawRate] / m;
  (*A)(kSpeed, kDistV) = 1.0;
  A->row(kYawRate) = R * (dF.row(0) - dF.row(1)) / J;
  (*A)(kYawRate, kYawRate) += -md * x[kSpeed] / J;
  (*A)(kYawRate, kSpeed) += -md * x[kYawRate] / J;
  (*A)(kYawRate, kDistW) = 1.0;
  (*A)(kHeading, kYawRate) = 1.0;
  (*A)(kYawError, kYawError) = -1.0 / cfg_.ahrs_yaw_error_time_s;
}

Eigen::Vector2d SlipEkf::loads_from(const StateVector& x, const StateVector& f, double roll_rad,
                                    double pitch_rad) const noexcept {
  const Eigen::Vector3d sf = com_specific_force(geometry_, x[kSpeed], x[kYawRate], f[kSpeed],
                                                f[kYawRate], roll_rad, pitch_rad, p_.g_mps2);
  return drive_wheel_loads(geometry_, sf);
}

Eigen::Vector3d SlipEkf::imu_model(const StateVector& x, const StateVector& f) const noexcept {
  const double lx = cfg_.imu_position_m.x(), ly = cfg_.imu_position_m.y();
  const double w = x[kYawRate], v = x[kSpeed];
  return {w, f[kSpeed] - ly * f[kYawRate] - lx * w * w, v * w + lx * f[kYawRate] - ly * w * w};
}

void SlipEkf::initialise(const Measurements& meas) noexcept {
  const Eigen::Vector2d& w = meas.wheel_speed_radps;
  StateVector x = StateVector::Zero();
  x[kWheelR] = w.x();
  x[kWheelL] = w.y();
  x[kSpeed] = 0.5 * p_.r_m * (w.x() + w.y());
  x[kYawRate] = 0.5 * p_.r_m * (w.x() - w.y()) / p_.R_m;
  x[kHeading] = meas.rpy_rad.z();
  x[kTheta] = cfg_.theta_prior;
  StateVector p0 = StateVector::Zero();
  p0[kWheelR] = p0[kWheelL] = sq(cfg_.encoder_noise_radps);
  p0[kSpeed] = sq(cfg_.initial_speed_sigma_mps);
  p0[kYawRate] = sq(cfg_.initial_speed_sigma_mps / p_.R_m);
  // bristles: at most the sliding deflection h / (theta sigma0)
  p0[kBristleR] = p0[kBristleL] = sq(cfg_.tyre.mu_s / (cfg_.theta_prior * cfg_.tyre.sigma0_per_m));
  p0[kHeading] = sq(cfg_.yaw_noise_rad);
  p0[kGyroBias] = sq(cfg_.initial_gyro_bias_sigma);
  p0[kAccelBiasX] = p0[kAccelBiasY] = sq(cfg_.initial_accel_bias_sigma);
  p0[kDistV] = p0[kDistW] = sq(cfg_.initial_disturbance_sigma);
  p0[kTheta] = sq(cfg_.theta_prior_sigma);
  // the AHRS yaw's zero is its first reading: its slow error starts at zero
  p0[kYawError] = sq(cfg_.yaw_noise_rad);
  p0[kGyroScale] = sq(cfg_.initial_gyro_scale_sigma);
  kf_.reset(x, p0.asDiagonal());
  // loads: the static split at the measured attitude
  f_.setZero();
  loads_N_ = loads_from(x, f_, meas.rpy_rad.x(), meas.rpy_rad.y());
  dynamics(x, Eigen::Vector2d::Zero(), loads_N_, &f_, &A_);
  imu_model_last_ = imu_model(x, f_);
  slide_slip_mps_ = 0.0;
  slide_accel_bias_mps2_ = 0.0;
  slide_time_s_ = 0.0;
  rim_speed_last_mps_ = 0.5 * p_.r_m * (w.x() + w.y());
  wheel_speed_last_radps_ = w;
  force_lp_N_.setZero();
  initialised_ = true;
}

bool SlipEkf::detect_slide(const Measurements& meas, const Eigen::Vector2d& applied_torque_Nm,
                           double dt_s) noexcept {
  // the measured slip speed: the rims' mean speed against the body speed the accelerometer
  // integrates (its bias, gravity and the lever arm taken out), high-passed
  StateVector& x = kf_.x();
  const double lx = cfg_.imu_position_m.x(), ly = cfg_.imu_position_m.y();
  const double w = x[kYawRate];
  // the high-pass leaks only between slides, so that it cannot eat a long slide's slip, and
  // the accelerometer's bias is the one of the last period without a slide
  const bool was_sliding =
      cfg_.slide_slip_mps > 0.0 && std::abs(slide_slip_mps_) > cfg_.slide_slip_mps;
  const double leak = was_sliding ? 1.0 : std::exp(-dt_s / cfg_.slide_time_s);
  if (!was_sliding) slide_accel_bias_mps2_ = x[kAccelBiasX];
  slide_time_s_ = was_sliding ? slide_time_s_ + dt_s : 0.0;
  // a slide ends when, a detector time constant after theta began to be measured, the
  // filter's own model (with that theta) sees the tyres grip again: what is left of the
  // measured slip is then the integration's error, not a slide
  const double model_slip = 0.5 * (p_.r_m * (x[kWheelR] + x[kWheelL])) - x[kSpeed];
  if (was_sliding && slide_time_s_ > cfg_.slide_time_s &&
      std::abs(model_slip) < 0.5 * cfg_.slide_slip_mps) {
    slide_slip_mps_ = 0.0;
    slide_time_s_ = 0.0;
  }
  const double body_accel = meas.accel_body_mps2.x() - slide_accel_bias_mps2_ +
                            p_.g_mps2 * std::sin(meas.rpy_rad.y()) + ly * f_[kYawRate] + lx * w * w;
  const double rim = 0.5 * p_.r_m * (meas.wheel_speed_radps.x() + meas.wheel_speed_radps.y());
  slide_slip_mps_ = leak * slide_slip_mps_ + (rim - rim_speed_last_mps_) - body_accel * dt_s;
  rim_speed_last_mps_ = rim;
  const Eigen::Vector2d wheel_force =
      (applied_torque_Nm -
       p_.I_w_kgm2 * (meas.wheel_speed_radps - wheel_speed_last_radps_) / dt_s) /
      p_.r_m;
  wheel_speed_last_radps_ = meas.wheel_speed_radps;
  const double keep = std::exp(-dt_s / cfg_.slide_force_time_s);
  force_lp_N_ = keep * force_lp_N_ + (1.0 - keep) * wheel_force;
  if (cfg_.slide_slip_mps <= 0.0 || std::abs(slide_slip_mps_) <= cfg_.slide_slip_mps) return false;

  // sliding: the tyres give all the road has, |F| = F_n h(v_s) / theta, with the force from
  // the wheels' own equation I_w w' = tau - r F (encoders and the applied torque, low-passed),
  // again without the tyre model; the force must lean the way of the slide
  const double force = force_lp_N_.sum(), load = loads_N_.sum();
  if (force * slide_slip_mps_ <= 0.0 || !(load > 0.0)) return false;
  const double theta_meas = lugre::g(cfg_.tyre, slide_slip_mps_) * load / std::abs(force);
  if (!(theta_meas >= cfg_.theta_min && theta_meas <= cfg_.theta_max)) return false;

  // a scalar update of theta alone (a Joseph update with the other gains zeroed keeps the
  // covariance consistent): its row and column scale by (1 - k)
  StateMatrix& P = kf_.P();
  const double r = sq(cfg_.slide_theta_rel_sigma * theta_meas);
  const double k = P(kTheta, kTheta) / (P(kTheta, kTheta) + r);
  x[kTheta] += k * (theta_meas - x[kTheta]);
  const double p_tt = P(kTheta, kTheta);
  P.row(kTheta) *= 1.0 - k;
  P.col(kTheta) *= 1.0 - k;
  P(kTheta, kTheta) = sq(1.0 - k) * p_tt + sq(k) * r;
  return true;
}

Status SlipEkf::update(const Measurements& meas, const Eigen::Vector2d& applied_torque_Nm,
                       double dt_s, PlantState* state) noexcept {
  if (!initialised_ || !(dt_s > 0.0) || !std::isfinite(dt_s)) {
    initialise(meas);
    est_.ahrs_heading_rad = meas.rpy_rad.z();
    publish(state);
    return Status::kOk;
  }
  const double roll = meas.rpy_rad.x(), pitch = meas.rpy_rad.y();

  // prediction with the loads of the last estimate: one exponential of the augmented Jacobian
  dynamics(kf_.x(), applied_torque_Nm, loads_N_, &f_, &A_);
  // the exponential covers the slip block, the columns it is driven by (disturbances, theta)
  // and the rate column; the heading integrates the yaw rate by the trapezoid rule; biases,
  // disturbances and theta stay (their rows of A are zero)
  Augmented aug = Augmented::Zero();
  aug.topLeftCorner<6, 6>() = A_.topLeftCorner<6, 6>() * dt_s;
  aug.block<6, 1>(0, 6) = A_.block<6, 1>(0, kDistV) * dt_s;
  aug.block<6, 1>(0, 7) = A_.block<6, 1>(0, kDistW) * dt_s;
  aug.block<6, 1>(0, 8) = A_.block<6, 1>(0, kTheta) * dt_s;
  aug.block<6, 1>(0, 9) = f_.head<6>() * dt_s;
  const Augmented E = matrix_exponential<kAugmented>(aug);
  StateMatrix Phi = StateMatrix::Identity();
  Phi.topLeftCorner<6, 6>() = E.topLeftCorner<6, 6>();
  Phi.block<6, 1>(0, kDistV) = E.block<6, 1>(0, 6);
  Phi.block<6, 1>(0, kDistW) = E.block<6, 1>(0, 7);
  Phi.block<6, 1>(0, kTheta) = E.block<6, 1>(0, 8);
  Phi.row(kHeading) += 0.5 * dt_s * (Phi.row(kYawRate) + StateMatrix::Identity().row(kYawRate));
  const double yaw_error_decay = std::exp(-dt_s / cfg_.ahrs_yaw_error_time_s);
  Phi(kYawError, kYawError) = yaw_error_decay;
  StateVector x_pred = kf_.x();
  x_pred.head<6>() += E.block<6, 1>(0, 9);
  x_pred[kHeading] += 0.5 * dt_s * (kf_.x()[kYawRate] + x_pred[kYawRate]);
  x_pred[kTheta] = std::clamp(x_pred[kTheta], cfg_.theta_min, cfg_.theta_max);
  x_pred[kYawError] *= yaw_error_decay;
  StateMatrix Qc = Qc_;
  // theta's variance grows back towards its prior, never above it
  if (kf_.P()(kTheta, kTheta) >= sq(cfg_.theta_prior_sigma)) Qc(kTheta, kTheta) = 0.0;
  StateMatrix Qd = 0.5 * dt_s * (Phi * Qc * Phi.transpose() + Qc);
  // the Gauss-Markov state's exact discrete variance
  Qd(kYawError, kYawError) = sq(cfg_.ahrs_yaw_error_sigma_rad) * (1.0 - sq(yaw_error_decay));
  kf_.predict(x_pred, Phi, Qd);

  // measurement model at the prediction
  const StateVector& x = kf_.x();
  dynamics(x, applied_torque_Nm, loads_N_, &f_, &A_);
  const double lx = cfg_.imu_position_m.x(), ly = cfg_.imu_position_m.y();
  const double w = x[kYawRate], v = x[kSpeed];
  const double cp = std::cos(pitch);
  Filter::MeasVector y, h;
  y << meas.wheel_speed_radps.x(), meas.wheel_speed_radps.y(),
      (meas.gyro_body_radps.y() * std::sin(roll) + meas.gyro_body_radps.z() * std::cos(roll)) / cp,
      meas.accel_body_mps2.x(), meas.accel_body_mps2.y(), meas.rpy_rad.z();
  // encoders: the mean speed over their window, w - (window / 2) w' to first order
  const double half_window = 0.5 * cfg_.encoder_window_s;
  // gyro and accelerometer: their samples are imu_latency_s old; the model's values are
  // interpolated between the last estimate and this prediction (the sample is at most one
  // period old in this model), the Jacobian is the current one
  const double age = std::min(cfg_.imu_latency_s / dt_s, 1.0);
  const Eigen::Vector3d imu_now = imu_model(x, f_);
  const Eigen::Vector3d imu = (1.0 - age) * imu_now + age * imu_model_last_;
  h << x[kWheelR] - half_window * f_[kWheelR], x[kWheelL] - half_window * f_[kWheelL],
      (1.0 + x[kGyroScale]) * imu[0] + x[kGyroBias],
      imu[1] - p_.g_mps2 * std::sin(pitch) + x[kAccelBiasX],
      imu[2] + p_.g_mps2 * cp * std::sin(roll) + x[kAccelBiasY], x[kHeading] + x[kYawError];
  Filter::MeasJacobian H = Filter::MeasJacobian::Zero();
  H.row(0) = -half_window * A_.row(kWheelR);
  H(0, kWheelR) += 1.0;
  H.row(1) = -half_window * A_.row(kWheelL);
  H(1, kWheelL) += 1.0;
  H(2, kYawRate) = 1.0 + x[kGyroScale];
  H(2, kGyroScale) = imu[0];
  H(2, kGyroBias) = 1.0;
  H.row(3) = A_.row(kSpeed) - ly * A_.row(kYawRate);
  H(3, kYawRate) += -2.0 * lx * w;
  H(3, kAccelBiasX) = 1.0;
  H.row(4) = lx * A_.row(kYawRate);
  H(4, kSpeed) += w;
  H(4, kYawRate) += v - 2.0 * ly * w;
  H(4, kAccelBiasY) = 1.0;
  H(5, kHeading) = 1.0;
  H(5, kYawError) = 1.0;
  MeasVector nu = y - h;
  nu[5] = wrap_angle(nu[5]);

  // theta moves only while a tyre is asked for a good part of the friction the road may
  // have: the available friction h / theta taken at the slippery end of the belief,
  // theta + 2 sigma, so that a wrong prior cannot keep the gate shut (the slide detector below
  // measures theta when the tyres slide)
  const Eigen::Vector2d vs = model_.slip_speed(x.head<6>());
  const double theta_high = x[kTheta] + 2.0 * std::sqrt(kf_.P()(kTheta, kTheta));
  double use = 0.0;
  for (int i = 0; i < 2; ++i) {
    const double z = x[i == 0 ? kBristleR : kBristleL];
    use = std::max(use,
                   cfg_.tyre.sigma0_per_m * std::abs(z) * theta_high / lugre::g(cfg_.tyre, vs[i]));
  }
  const bool excited = use > cfg_.theta_gate;
  StateVector mask = StateVector::Ones();
  // while the slide detector sees a slide, theta is its to measure
  const bool slide_seen =
      cfg_.slide_slip_mps > 0.0 && std::abs(slide_slip_mps_) > cfg_.slide_slip_mps;
  if (!excited || slide_seen) mask[kTheta] = 0.0;
  // and the slide, not an accelerometer bias or a body disturbance, explains the mismatch
  // between the wheels and the accelerometer: those hold while it lasts
  if (slide_seen) mask[kAccelBiasX] = mask[kDistV] = 0.0;
  const bool ok = kf_.update(nu, H, R_, mask);
  const bool sliding = ok && detect_slide(meas, applied_torque_Nm, dt_s);
  kf_.x()[kTheta] = std::clamp(kf_.x()[kTheta], cfg_.theta_min, cfg_.theta_max);
  // breakdown: a failed update, a non-finite or non-positive covariance, or speeds no chair has
  const bool plausible = kf_.x().head<4>().cwiseAbs().maxCoeff() < kMaxSpeed;
  if (!ok || !plausible || !kf_.x().allFinite() || !kf_.P().allFinite() ||
      (kf_.P().diagonal().array() <= 0.0).any()) {
    initialised_ = false;
    return Status::kNumericalFailure;
  }
  // loads and model rates at the new estimate (the next prediction starts from them)
  dynamics(kf_.x(), applied_torque_Nm, loads_N_, &f_, &A_);
  loads_N_ = loads_from(kf_.x(), f_, roll, pitch);
  imu_model_last_ = imu_model(kf_.x(), f_);
  est_.friction_use = use;
  est_.theta_updated = excited || sliding;
  est_.sliding = sliding;
  est_.slide_slip_mps = slide_slip_mps_;
  est_.nis = kf_.nis();
  est_.ahrs_heading_rad = wrap_angle(meas.rpy_rad.z() + cfg_.imu_latency_s * kf_.x()[kYawRate]);
  publish(state);
  return Status::kOk;
}

void SlipEkf::publish(PlantState* state) noexcept {
  const StateVector& x = kf_.x();
  const StateMatrix& P = kf_.P();
  SlipEkfEstimate& e = est_;
  e.v_mps = x[kSpeed];
  e.w_radps = x[kYawRate];
  e.heading_rad = x[kHeading];
  e.ahrs_yaw_error_rad = x[kYawError];
  e.heading_var = P(kHeading, kHeading);
  e.wheel_speed_radps = {x[kWheelR], x[kWheelL]};
  e.bristle_m = {x[kBristleR], x[kBristleL]};
  e.theta = x[kTheta];
  e.gyro_bias_radps = x[kGyroBias];
  e.accel_bias_mps2 = {x[kAccelBiasX], x[kAccelBiasY]};
  e.disturbance = {x[kDistV], x[kDistW]};
  e.v_var = P(kSpeed, kSpeed);
  e.w_var = P(kYawRate, kYawRate);
  e.bristle_var = {P(kBristleR, kBristleR), P(kBristleL, kBristleL)};
  e.theta_var = P(kTheta, kTheta);
  e.gyro_bias_var = P(kGyroBias, kGyroBias);
  e.accel_bias_var = {P(kAccelBiasX, kAccelBiasX), P(kAccelBiasY, kAccelBiasY)};

  // slip speeds: linear in the state
  const double side[2] = {1.0, -1.0};
  for (int i = 0; i < 2; ++i) {
    StateVector c = StateVector::Zero();
    c[i == 0 ? kWheelR : kWheelL] = p_.r_m;
    c[kSpeed] = -1.0;
    c[kYawRate] = -side[i] * p_.R_m;
    e.slip_speed_mps[i] = c.dot(x);
    e.slip_speed_var[i] = c.dot(P * c);
  }

  // loads at the estimate, their covariance through the specific-force sensitivities
  e.normal_load_N = loads_N_;
  Eigen::Matrix<double, 2, kN> G = Eigen::Matrix<double, 2, kN>::Zero();
  G.row(0) = A_.row(kSpeed);
  G(0, kYawRate) += -2.0 * geometry_.x_G_m * x[kYawRate];
  G.row(1) = geometry_.x_G_m * A_.row(kYawRate);
  G(1, kYawRate) += x[kSpeed];
  G(1, kSpeed) += x[kYawRate];
  const Eigen::Matrix<double, 2, kN> L = drive_wheel_load_jacobian(geometry_) * G;
  e.normal_load_var = (L * P * L.transpose()).diagonal();

  if (!state) return;
  state->eta = {e.v_mps, e.w_radps};
  state->wheel_speed_radps = e.wheel_speed_radps;
  state->bristle_m = e.bristle_m;
  state->normal_load_N = e.normal_load_N;
  state->theta = Eigen::Vector2d::Constant(e.theta);
}

}  // namespace wheeltwin::control
