#include "wheeltwin/runtime/sensor_monitor.hpp"

#include <cmath>

#include "wheeltwin/control/tracking_error.hpp"

namespace wheeltwin::runtime {
namespace {

bool same_readings(const control::Measurements& a, const control::Measurements& b) noexcept {
  return a.wheel_angle_rad == b.wheel_angle_rad && a.wheel_speed_radps == b.wheel_speed_radps &&
         a.accel_body_mps2 == b.accel_body_mps2 && a.gyro_body_radps == b.gyro_body_radps &&
         a.rpy_rad == b.rpy_rad;
}

}  // namespace

const char* validate(const SensorLimits& l) noexcept {
  if (!control::positive_finite(l.max_wheel_speed_radps) ||
      !control::positive_finite(l.max_wheel_accel_radps2) ||
      !control::positive_finite(l.angle_tolerance_rad) ||
      !control::positive_finite(l.max_tilt_rad) ||
      !control::positive_finite(l.max_body_rate_radps) ||
      !control::positive_finite(l.max_specific_force_mps2) ||
      !control::positive_finite(l.impact_mps2) || !control::positive_finite(l.window_s) ||
      !control::positive_finite(l.yaw_tolerance_rad) ||
      !control::positive_finite(l.max_sample_gap_s) ||
      !(std::isfinite(l.timestamp_jitter_s) && l.timestamp_jitter_s >= 0.0)) {
    return "every sensor limit must be > 0 (timestamp_jitter_s >= 0)";
  }
  if (l.max_tilt_rad >= 1.5) return "max_tilt_rad must be < 1.5 (roll and pitch near 90 deg)";
  if (l.window_s < l.max_sample_gap_s) return "window_s must be >= max_sample_gap_s";
  return nullptr;
}

void SensorMonitor::open_window(const control::Measurements& m) noexcept {
  window_t0_s_ = m.t_s;
  window_yaw0_rad_ = m.rpy_rad.z();
  window_gyro_rad_ = 0.0;
  window_angle0_rad_ = m.wheel_angle_rad;
  window_speed_int_rad_.setZero();
  window_speed_max_radps_ = m.wheel_speed_radps.cwiseAbs().maxCoeff();
}

std::uint32_t SensorMonitor::check(const control::Measurements& m) noexcept {
  if (!control::all_finite(m)) {
    have_prev_ = false;
    return kSensorOk;
  }
  const SensorLimits& l = limits_;
  std::uint32_t bits = kSensorOk;

  // ranges of single readings
  if (m.wheel_speed_radps.cwiseAbs().maxCoeff() > l.max_wheel_speed_radps) {
    bits |= kSensorWheelSpeed;
  }
  if (std::abs(m.rpy_rad.x()) > l.max_tilt_rad || std::abs(m.rpy_rad.y()) > l.max_tilt_rad) {
    bits |= kSensorTilt;
  }
  if (m.gyro_body_radps.cwiseAbs().maxCoeff() > l.max_body_rate_radps) bits |= kSensorBodyRate;
  if (m.accel_body_mps2.cwiseAbs().maxCoeff() > l.max_specific_force_mps2) bits |= kSensorAccel;

  // consistency with the previous sample, when it is recent. A bit-identical repeat (the link
  // backend hands the last frame on until a new one arrives) is skipped while it is recent; a
  // reading frozen for longer is compared, and a frozen angle with a speed then breaks it.
  const double dt = have_prev_ ? m.t_s - prev_.t_s : 0.0;
  if (have_prev_ && dt < 0.0) bits |= kSensorTimeReversed;
  const bool repeat = have_prev_ && same_readings(m, prev_);
  if (repeat && dt <= l.max_sample_gap_s) return bits;
  const bool consecutive = have_prev_ && dt > 0.0 && (dt <= l.max_sample_gap_s || repeat);
  // an impact: an accelerometer axis changing by more than impact_mps2 since the last sample
  const bool impact =
      consecutive &&
      (m.accel_body_mps2 - prev_.accel_body_mps2).cwiseAbs().maxCoeff() > l.impact_mps2;
  // the last sample's step beyond the drive's reach, with no impact around it
  if (step_pending_ && !impact) bits |= kSensorWheelAccel;
  step_pending_ = false;
  if (consecutive) {
    // encoders: speed steps beyond the drive's reach need an impact (in this sample, the one
    // before, or judged at the next), angle steps are bounded by the mean speed
    // (trapezoid rule, exact for constant acceleration; its error is within a dt^2 / 4;
    // the time stamp is known to timestamp_jitter_s)
    const double a_dt = l.max_wheel_accel_radps2 * dt;
    for (int i = 0; i < 2; ++i) {
      const double w0 = prev_.wheel_speed_radps[i], w1 = m.wheel_speed_radps[i];
      if (std::abs(w1 - w0) > a_dt && !impact && !impact_prev_) step_pending_ = true;
      const double dq = m.wheel_angle_rad[i] - prev_.wheel_angle_rad[i];
      const double angle_tol = l.angle_tolerance_rad + 0.25 * a_dt * dt +
                               l.timestamp_jitter_s * std::fmax(std::abs(w0), std::abs(w1));
      if (std::abs(dq - 0.5 * (w0 + w1) * dt) > angle_tol) bits |= kSensorWheelAngle;
    }
    // over a window: AHRS yaw against the gyro's integral (the AHRS may update slower), and
    // encoder angles against the speeds' integral (a frozen angle shows here)
    window_gyro_rad_ += 0.5 * (prev_.gyro_body_radps.z() + m.gyro_body_radps.z()) * dt;
    window_speed_int_rad_ += 0.5 * (prev_.wheel_speed_radps + m.wheel_speed_radps) * dt;
    window_speed_max_radps_ =
        std::fmax(window_speed_max_radps_, m.wheel_speed_radps.cwiseAbs().maxCoeff());
    if (m.t_s - window_t0_s_ >= l.window_s) {
      const double dyaw = control::wrap_angle(m.rpy_rad.z() - window_yaw0_rad_);
      if (std::abs(control::wrap_angle(dyaw - window_gyro_rad_)) > l.yaw_tolerance_rad) {
        bits |= kSensorYawVsGyro;
      }
      const double angle_tol =
          l.angle_tolerance_rad + 2.0 * l.timestamp_jitter_s * window_speed_max_radps_;
      const Eigen::Vector2d dq = m.wheel_angle_rad - window_angle0_rad_;
      if ((dq - window_speed_int_rad_).cwiseAbs().maxCoeff() > angle_tol) {
        bits |= kSensorWheelAngle;
      }
      open_window(m);
    }
  } else {
    open_window(m);
  }
  impact_prev_ = impact;
  prev_ = m;
  have_prev_ = true;
  return bits;
}

}  // namespace wheeltwin::runtime
