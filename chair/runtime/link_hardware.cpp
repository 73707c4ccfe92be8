#include "wheeltwin/runtime/link_hardware.hpp"

namespace wheeltwin::runtime {
namespace {

template <int N>
Eigen::Matrix<double, N, 1> vec(const std::array<double, N>& a) noexcept {
  return Eigen::Map<const Eigen::Matrix<double, N, 1>>(a.data());
}

template <int N>
std::array<double, N> arr(const Eigen::Matrix<double, N, 1>& v) noexcept {
  std::array<double, N> a{};
  for (int i = 0; i < N; ++i) a[i] = v[i];
  return a;
}

}  // namespace

void to_sample(const SensorPayload& p, double t_s, SensorSample* out) noexcept {
  control::Measurements& m = out->meas;
  m.t_s = t_s;
  m.wheel_angle_rad = vec<2>(p.wheel_angle_rad);
  m.wheel_speed_radps = vec<2>(p.wheel_speed_radps);
  m.accel_body_mps2 = vec<3>(p.accel_mps2);
  m.gyro_body_radps = vec<3>(p.gyro_radps);
  m.rpy_rad = vec<3>(p.rpy_rad);
  m.range_m = vec<4>(p.range_m);
  out->safety.t_s = t_s;
  out->safety.range_m = m.range_m;
  out->safety.motor_temp_C = vec<2>(p.motor_temp_C);
  out->safety.joystick = vec<2>(p.joystick);
  out->safety.estop = p.estop;
  out->safety.automatic = p.automatic;
  out->safety.local_reset = false;
}

SensorPayload to_payload(const SensorSample& s) noexcept {
  SensorPayload p;
  p.wheel_angle_rad = arr<2>(s.meas.wheel_angle_rad);
  p.wheel_speed_radps = arr<2>(s.meas.wheel_speed_radps);
  p.accel_mps2 = arr<3>(s.meas.accel_body_mps2);
  p.gyro_radps = arr<3>(s.meas.gyro_body_radps);
  p.rpy_rad = arr<3>(s.meas.rpy_rad);
  p.range_m = arr<4>(s.safety.range_m);
  p.motor_temp_C = arr<2>(s.safety.motor_temp_C);
  p.joystick = arr<2>(s.safety.joystick);
  p.estop = s.safety.estop;
  p.automatic = s.safety.automatic;
  return p;
}

LinkHardware::LinkHardware(std::unique_ptr<LinkEndpoint> endpoint, double max_sample_age_s,
                           int max_datagrams_per_read) noexcept
    : endpoint_(std::move(endpoint)),
      max_sample_age_s_(max_sample_age_s),
      max_datagrams_(max_datagrams_per_read) {}

bool LinkHardware::read(double t_s, SensorSample* out) noexcept {
  // newest authentic sensor frame wins; everything else is counted by the session
  Frame f;
  OpenResult r{};
  for (int i = 0; i < max_datagrams_ && endpoint_->receive(&f, &r); ++i) {
    SensorPayload p;
    if (r == OpenResult::kData && decode_payload(f, &p)) {
      last_ = p;
      last_rx_t_s_ = t_s;
    }
  }
  to_sample(last_, t_s, out);
  out->safety.local_reset = reset_pressed_.exchange(false);
  return t_s - last_rx_t_s_ <= max_sample_age_s_;
}

void LinkHardware::write(const Actuation& out) noexcept {
  ActuationPayload p;
  p.pwm = {out.pwm.x(), out.pwm.y()};
  p.drive_enable = out.drive_enable;
  endpoint_->send(p);
}

}  // namespace wheeltwin::runtime
