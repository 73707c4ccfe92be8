#include "wheeltwin/control/traction_stage.hpp"

#include <algorithm>
#include <cmath>

#include "wheeltwin/control/tracking_error.hpp"
#include "wheeltwin/control/wheel_kinematics.hpp"

namespace wheeltwin::control {
namespace {

using C = TractionConfig;
constexpr TractionParameter kParameters[] = {
    {"friction_use", 0.0, 1.0, true, &C::friction_use, "-"},
    {"mu_peak", 0.0, 5.0, false, &C::mu_peak, "-"},
    {"slip_onset_mps", 0.0, 5.0, true, &C::slip_onset_mps, "m/s"},
    {"slip_band_mps", 0.0, 5.0, true, &C::slip_band_mps, "m/s"},
    {"load_margin", 0.0, 0.9, false, &C::load_margin, "-"},
    {"guard_time_s", 0.005, 5.0, false, &C::guard_time_s, "s"},
    {"load_filter_hz", 0.0, 100.0, true, &C::load_filter_hz, "Hz"},
    {"max_delay_s", 0.05, 60.0, false, &C::max_delay_s, "s"},
    {"catch_up", 0.0, 1.0, false, &C::catch_up, "-"},
    {"rate_change_per_s", 0.0, 100.0, true, &C::rate_change_per_s, "1/s"},
    {"mass_kg", 0.0, 1e4, false, &C::mass_kg, "kg"},
};

bool in_range(const TractionParameter& p, double v) noexcept {
  return std::isfinite(v) && v <= p.max && (p.min_open ? v > p.min : v >= p.min);
}

// share of a wheel's friction cap the governor leaves the reference (the rest is the law's)
constexpr double kReferenceShare = 0.8;
// deceleration the guard asks for while it holds the yaw rate back [m/s^2]
constexpr double kTurnBrake_mps2 = 1.0;

double sign(double x) noexcept {
  return x > 0.0 ? 1.0 : (x < 0.0 ? -1.0 : 0.0);
}

}  // namespace

std::span<const TractionParameter> traction_parameters() noexcept {
  return kParameters;
}

Status TractionStage::configure(const PlatformParams& platform, const lugre::Params& tyre,
                                const TractionConfig& config, const TractionSources& sources,
                                double rate_hz) {
  config_ = config;
  config_.enabled = false;
  history_.clear();
  if (!config.enabled) return Status::kOk;
  // a platform without its centre-of-mass height and wheelbase (0: unknown) has no loads to
  // bound: the stage stays off
  if (platform.h_cg_m == 0.0 || platform.wheelbase_m == 0.0) return Status::kOk;
  for (const TractionParameter& p : kParameters) {
    if (!in_range(p, config.*p.field)) return Status::kInvalidParameter;
  }
  if (!positive_finite(rate_hz) || !positive_finite(sources.assumed_theta) ||
      config.load_filter_hz >= 0.5 * rate_hz) {
    return Status::kInvalidParameter;
  }
  // the chair as loaded: a configured mass replaces the nominal one; the body's yaw inertia
  // (the occupant's share of it) scales with the body mass, its centre of mass stays
  PlatformParams loaded = platform;
  if (config.mass_kg > 0.0) {
    const double body_kg = platform.m_kg - 2.0 * platform.m_w_kg;
    const double loaded_body_kg = config.mass_kg - 2.0 * platform.m_w_kg;
    if (!(loaded_body_kg > 0.0) || !(body_kg > 0.0)) return Status::kInvalidParameter;
    loaded.m_kg = config.mass_kg;
    loaded.I_kgm2 = platform.I_kgm2 * loaded_body_kg / body_kg;
  }
  if (make_load_geometry(loaded, 0.0, &geom_) != Status::kOk) return Status::kInvalidParameter;
  mu_peak_ = config.mu_peak > 0.0 ? config.mu_peak : tyre.mu_s;
  if (!positive_finite(mu_peak_)) return Status::kInvalidParameter;

  p_ = loaded;
  sources_ = sources;
  dt_s_ = 1.0 / rate_hz;
  filter_a_ = 1.0 - std::exp(-2.0 * M_PI * config.load_filter_hz * dt_s_);
  // no-slip inertias (the dissertation, eq. 3.13)
  const double wheels = 2.0 * p_.I_w_kgm2 / (p_.r_m * p_.r_m);
  mbar_v_kg_ = p_.m_kg + wheels;
  mbar_w_kgm2_ =
      p_.I_kgm2 + (p_.m_kg - 4.0 * p_.m_w_kg) * p_.d_m * p_.d_m + wheels * p_.R_m * p_.R_m;
  // static split of the weight between the drive wheels and the casters
  const double weight = p_.m_kg * p_.g_mps2;
  const double L = geom_.wheelbase_m;
  static_wheel_N_ = 0.5 * weight * (L - geom_.x_G_m) / L;
  static_caster_N_ = weight * geom_.x_G_m / L;
  history_.assign(static_cast<std::size_t>(std::ceil(config.max_delay_s * rate_hz)) + 2,
                  Reference{});
  config_.enabled = true;
  reset();
  return Status::kOk;
}

void TractionStage::reset() noexcept {
  head_ = 0;
  count_ = 0;
  path_rate_ = 1.0;
  path_accel_ = 0.0;
  delay_s_ = 0.0;
  have_force_ = false;
  force_mps2_.setZero();
  report_ = TractionReport{};
}

double TractionStage::friction_torque_Nm(double normal_load_N, double theta) const noexcept {
  return p_.r_m * mu_peak_ * config_.friction_use / theta * std::max(normal_load_N, 0.0);
}

double TractionStage::yaw_rate_radps(const PlantState& state,
                                     const Measurements& meas) const noexcept {
  return sources_.eta_sees_slip ? state.eta.y() : meas.gyro_body_radps.z();
}

void TractionStage::update_loads(const PlantState& state, const Measurements& meas) noexcept {
  // gravity at the measured attitude, and the specific force low-passed
  const double roll = meas.rpy_rad.x(), pitch = meas.rpy_rad.y(), g = p_.g_mps2;
  gravity_mps2_ = {-g * std::sin(pitch), g * std::cos(pitch) * std::sin(roll),
                   g * std::cos(pitch) * std::cos(roll)};
  // an accelerometer that reads less than half of gravity upwards is no specific force (no
  // IMU, or a failed one): the loads then follow the attitude alone
  const Eigen::Vector3d& f =
      meas.accel_body_mps2.z() > 0.5 * g ? meas.accel_body_mps2 : gravity_mps2_;
  if (!have_force_) {
    force_mps2_ = f;
    have_force_ = true;
  } else {
    force_mps2_ += filter_a_ * (f - force_mps2_);
  }
  const Eigen::Vector2d loads =
      sources_.loads_from_state ? state.normal_load_N : drive_wheel_loads(geom_, force_mps2_);
  report_.normal_load_N = loads.cwiseMax(0.0);
  theta_ =
      sources_.theta_from_state ? state.theta : Eigen::Vector2d::Constant(sources_.assumed_theta);
  theta_ = theta_.cwiseMax(1e-3);
}

double TractionStage::lateral_force_bound() const noexcept {
  const double axle_N = report_.normal_load_N.sum();
  const double per_mps2 = 0.5 * geom_.roll_share * geom_.m_kg * geom_.h_m / geom_.R_m;
  const double keep_N = config_.load_margin * static_wheel_N_;
  return std::max(0.0, (0.5 * axle_N - keep_N) / per_mps2);
}

Reference TractionStage::sample(double delay_s) const noexcept {
  const std::size_t n = history_.size();
  const double k = std::clamp(delay_s / dt_s_, 0.0, static_cast<double>(count_ - 1));
  const auto i0 = static_cast<std::size_t>(k);
  const std::size_t i1 = std::min(i0 + 1, count_ - 1);
  const double f = k - static_cast<double>(i0);
  const Reference& a = history_[(head_ + n - i0) % n];  // newer
  const Reference& b = history_[(head_ + n - i1) % n];  // older
  Reference r;
  r.pose.head<2>() = a.pose.head<2>() + f * (b.pose.head<2>() - a.pose.head<2>());
  r.pose.z() = a.pose.z() + f * wrap_angle(b.pose.z() - a.pose.z());
  r.eta = a.eta + f * (b.eta - a.eta);
  r.eta_dot = a.eta_dot + f * (b.eta_dot - a.eta_dot);
  r.eta_ddot = a.eta_ddot + f * (b.eta_ddot - a.eta_ddot);
  return r;
}

const Reference& TractionStage::govern(const Reference& clock_ref, const PlantState& state,
                                       const Measurements& meas) noexcept {
  if (!config_.enabled) {
    governed_ = clock_ref;
    return governed_;
  }
  update_loads(state, meas);
  head_ = (head_ + 1) % history_.size();
  history_[head_] = clock_ref;
  count_ = std::min(count_ + 1, history_.size());
  if (!config_.governor) {
    governed_ = clock_ref;
    return governed_;
  }

  // the path rate the bounds allow for the reference where the chair now is on it
  const Reference at = sample(delay_s_);
  const double mu = mu_peak_ * config_.friction_use / theta_.maxCoeff();
  const double f_z = std::max(force_mps2_.z(), 0.0);
  const double lateral_mps2 = at.eta.x() * at.eta.y();
  const double side = sign(lateral_mps2);
  const double lat_allow =
      std::max(0.05, std::min(lateral_force_bound(), mu * f_z) - side * gravity_mps2_.y());
  double target = 1.0;
  if (std::abs(lateral_mps2) > lat_allow) target = std::sqrt(lat_allow / std::abs(lateral_mps2));
  // the wheel torques the reference needs at path rate s', s'^2 A + G (no-slip inverse dynamics
  // and the slope's pull), within kReferenceShare of each wheel's friction cap
  const double md = (p_.m_kg - 2.0 * p_.m_w_kg) * p_.d_m;
  const double f_v = mbar_v_kg_ * at.eta_dot.x() - md * at.eta.y() * at.eta.y();
  const double f_w = mbar_w_kgm2_ * at.eta_dot.y() + md * at.eta.y() * at.eta.x();
  const Eigen::Vector2d A = wheel_torques_Nm(p_, f_v, f_w);
  const double G = 0.5 * p_.r_m * p_.m_kg * gravity_mps2_.x();
  for (int i = 0; i < 2; ++i) {
    const double cap = kReferenceShare * friction_torque_Nm(report_.normal_load_N[i], theta_[i]);
    if (std::abs(A[i]) * target * target + std::abs(G) <= cap) continue;
    const double allow = (cap - sign(A[i]) * G) / std::abs(A[i]);
    target = std::min(target, std::sqrt(std::max(allow, 0.0)));
  }
  // behind the clock and feasible: catch up, arriving on time with the rate back at 1
  if (target >= 1.0 && delay_s_ > 0.0) {
    const double excess = std::sqrt(2.0 * config_.rate_change_per_s * delay_s_);
    target = std::min(1.0 + std::min(config_.catch_up, excess), target);
  }
  if (delay_s_ >= config_.max_delay_s) target = std::max(target, 1.0);

  // the rate moves towards its target with a bounded change; the delay integrates the lag
  const double max_change = config_.rate_change_per_s * dt_s_;
  const double rate = path_rate_ + std::clamp(target - path_rate_, -max_change, max_change);
  path_accel_ = (rate - path_rate_) / dt_s_;
  path_rate_ = rate;
  delay_s_ = std::clamp(delay_s_ + (1.0 - path_rate_) * dt_s_, 0.0, config_.max_delay_s);
  if (delay_s_ == 0.0 && path_rate_ >= 1.0) {
    path_rate_ = 1.0;
    path_accel_ = 0.0;
  }
  report_.path_rate = path_rate_;
  report_.reference_delay_s = delay_s_;
  report_.governing = path_rate_ < 1.0;
  if (delay_s_ == 0.0 && path_rate_ == 1.0) {
    governed_ = clock_ref;
    return governed_;
  }

  // the reference delay_s behind the clock, its speeds scaled by the path rate
  governed_ = sample(delay_s_);
  const double s1 = path_rate_, s2 = path_accel_;
  governed_.eta_ddot = s1 * s1 * s1 * governed_.eta_ddot + 3.0 * s1 * s2 * governed_.eta_dot;
  governed_.eta_dot = s1 * s1 * governed_.eta_dot + s2 * governed_.eta;
  governed_.eta = s1 * governed_.eta;
  return governed_;
}

Eigen::Vector2d TractionStage::limit(const Eigen::Vector2d& law_Nm, const PlantState& state,
                                     const Measurements& meas) noexcept {
  if (!config_.enabled) return law_Nm;
  const double r = p_.r_m, R = p_.R_m, m = geom_.m_kg, h = geom_.h_m, L = geom_.wheelbase_m;
  const double v = state.eta.x(), w = yaw_rate_radps(state, meas);
  const double law_sum = law_Nm.x() + law_Nm.y(), law_diff = law_Nm.x() - law_Nm.y();
  double sum = law_sum, diff = law_diff;

  // load-margin guard, longitudinal: the drive axle and the casters keep their margins
  const double f_z = std::max(force_mps2_.z(), 0.0);
  const double keep_axle_N = 2.0 * config_.load_margin * static_wheel_N_;
  const double keep_caster_N = config_.load_margin * static_caster_N_;
  const double f_x_lo = (keep_axle_N * L / m - (L - geom_.x_G_m) * f_z) / h;
  const double f_x_hi = (geom_.x_G_m * f_z - keep_caster_N * L / m) / h;
  sum = std::clamp(sum, r * m * f_x_lo, std::max(r * m * f_x_hi, r * m * f_x_lo));

  // lateral: the lighter wheel keeps its margin; the yaw rate approaches its bound v w <= a_y
  if (std::abs(v) > 0.05) {
    const double f_y = lateral_force_bound();
    double w_lo = (-f_y - gravity_mps2_.y()) / v, w_hi = (f_y - gravity_mps2_.y()) / v;
    if (w_lo > w_hi) std::swap(w_lo, w_hi);
    const double per_radps = r * mbar_w_kgm2_ / (R * config_.guard_time_s);
    diff = std::clamp(diff, (w_lo - w) * per_radps,
                      std::max((w_hi - w) * per_radps, (w_lo - w) * per_radps));
  }

  // traction: each wheel's cap, cut by slip in the torque's direction (TCS / ABS)
  Eigen::Vector2d cap;
  const Eigen::Vector2d rim = rim_speeds_mps(p_, {v, w});
  const bool guarded = sum != law_sum || diff != law_diff;
  const Eigen::Vector2d wanted =
      guarded ? Eigen::Vector2d(0.5 * (sum + diff), 0.5 * (sum - diff)) : law_Nm;
  for (int i = 0; i < 2; ++i) {
    const double slip = r * state.wheel_speed_radps[i] - rim[i];
    report_.slip_mps[i] = slip;
    const double excess = slip * sign(wanted[i]) - config_.slip_onset_mps;
    const double k = std::clamp(1.0 - excess / config_.slip_band_mps, 0.0, 1.0);
    cap[i] = k * friction_torque_Nm(report_.normal_load_N[i], theta_[i]);
  }
  report_.wheel_cap_Nm = cap;

  // each wheel within its cap
  const Eigen::Vector2d out(std::clamp(wanted.x(), -cap.x(), cap.x()),
                            std::clamp(wanted.y(), -cap.y(), cap.y()));
  report_.limited = guarded || out != wanted;
  report_.law_Nm = law_Nm;
  report_.out_Nm = out;
  return out;
}

}  // namespace wheeltwin::control
