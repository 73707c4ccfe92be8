#include "wheeltwin/runtime/flight_recorder.hpp"

#include <sodium.h>

#include <cmath>
#include <cstdio>

#ifndef WHEELTWIN_BUILD_ID
#define WHEELTWIN_BUILD_ID "unknown"
#endif

namespace wheeltwin::runtime {
namespace {

using flightlog::ChannelType;

// one channel: name, unit, type and the expression that reads it from r
#define WT_CH(name, unit, type, expr)                                                     \
  RecordChannel {                                                                         \
    name, unit, ChannelType::type, [](const PeriodRecord& r) -> double { return (expr); } \
  }

constexpr RecordChannel kChannels[] = {
    // timing
    WT_CH("t_s", "s", kF64, r.timing.t_s),
    WT_CH("cycle", "-", kU64, static_cast<double>(r.timing.cycle)),
    WT_CH("wake_late_us", "us", kF32, r.timing.wake_late_s * 1e6),
    WT_CH("step_us", "us", kF32, r.timing.step_s * 1e6),
    WT_CH("deadline_misses", "-", kU64, static_cast<double>(r.timing.deadline_misses)),
    // sensor sample
    WT_CH("sample_ok", "-", kU8, r.sample_ok),
    WT_CH("meas_t_s", "s", kF64, r.sample.meas.t_s),
    WT_CH("enc_angle_r_rad", "rad", kF64, r.sample.meas.wheel_angle_rad[0]),
    WT_CH("enc_angle_l_rad", "rad", kF64, r.sample.meas.wheel_angle_rad[1]),
    WT_CH("enc_speed_r_radps", "rad/s", kF64, r.sample.meas.wheel_speed_radps[0]),
    WT_CH("enc_speed_l_radps", "rad/s", kF64, r.sample.meas.wheel_speed_radps[1]),
    WT_CH("accel_x_mps2", "m/s^2", kF32, r.sample.meas.accel_body_mps2[0]),
    WT_CH("accel_y_mps2", "m/s^2", kF32, r.sample.meas.accel_body_mps2[1]),
    WT_CH("accel_z_mps2", "m/s^2", kF32, r.sample.meas.accel_body_mps2[2]),
    WT_CH("gyro_x_radps", "rad/s", kF32, r.sample.meas.gyro_body_radps[0]),
    WT_CH("gyro_y_radps", "rad/s", kF32, r.sample.meas.gyro_body_radps[1]),
    WT_CH("gyro_z_radps", "rad/s", kF32, r.sample.meas.gyro_body_radps[2]),
    WT_CH("roll_rad", "rad", kF32, r.sample.meas.rpy_rad[0]),
    WT_CH("pitch_rad", "rad", kF32, r.sample.meas.rpy_rad[1]),
    WT_CH("yaw_rad", "rad", kF64, r.sample.meas.rpy_rad[2]),
    WT_CH("range_0_m", "m", kF32, r.sample.meas.range_m[0]),
    WT_CH("range_1_m", "m", kF32, r.sample.meas.range_m[1]),
    WT_CH("range_2_m", "m", kF32, r.sample.meas.range_m[2]),
    WT_CH("range_3_m", "m", kF32, r.sample.meas.range_m[3]),
    WT_CH("motor_temp_r_C", "degC", kF32, r.sample.safety.motor_temp_C[0]),
    WT_CH("motor_temp_l_C", "degC", kF32, r.sample.safety.motor_temp_C[1]),
    WT_CH("joystick_x", "-", kF32, r.sample.safety.joystick[0]),
    WT_CH("joystick_y", "-", kF32, r.sample.safety.joystick[1]),
    WT_CH("estop", "-", kU8, r.sample.safety.estop),
    WT_CH("mode_switch_automatic", "-", kU8, r.sample.safety.automatic),
    WT_CH("local_reset", "-", kU8, r.sample.safety.local_reset),
    // host command
    WT_CH("cmd_present", "-", kU8, r.have_command),
    WT_CH("cmd_id", "-", kU64, static_cast<double>(r.command.id)),
    WT_CH("cmd_received_t_s", "s", kF64, r.command.received_t_s),
    WT_CH("cmd_v_mps", "m/s", kF64, r.command.v_mps),
    WT_CH("cmd_w_radps", "rad/s", kF64, r.command.w_radps),
    // reference the law tracks
    WT_CH("ref_x_m", "m", kF64, r.ref.pose[0]),
    WT_CH("ref_y_m", "m", kF64, r.ref.pose[1]),
    WT_CH("ref_th_rad", "rad", kF64, r.ref.pose[2]),
    WT_CH("ref_v_mps", "m/s", kF64, r.ref.eta[0]),
    WT_CH("ref_w_radps", "rad/s", kF64, r.ref.eta[1]),
    WT_CH("ref_v_dot_mps2", "m/s^2", kF64, r.ref.eta_dot[0]),
    WT_CH("ref_w_dot_radps2", "rad/s^2", kF64, r.ref.eta_dot[1]),
    // estimator state
    WT_CH("est_x_m", "m", kF64, r.state.pose_P[0]),
    WT_CH("est_y_m", "m", kF64, r.state.pose_P[1]),
    WT_CH("est_th_rad", "rad", kF64, r.state.pose_P[2]),
    WT_CH("est_v_mps", "m/s", kF64, r.state.eta[0]),
    WT_CH("est_w_radps", "rad/s", kF64, r.state.eta[1]),
    WT_CH("est_wheel_speed_r_radps", "rad/s", kF64, r.state.wheel_speed_radps[0]),
    WT_CH("est_wheel_speed_l_radps", "rad/s", kF64, r.state.wheel_speed_radps[1]),
    WT_CH("est_slip", "-", kU8, r.estimates_slip),
    WT_CH("est_bristle_r_m", "m", kF64, r.state.bristle_m[0]),
    WT_CH("est_bristle_l_m", "m", kF64, r.state.bristle_m[1]),
    WT_CH("est_normal_load_r_N", "N", kF32, r.state.normal_load_N[0]),
    WT_CH("est_normal_load_l_N", "N", kF32, r.state.normal_load_N[1]),
    WT_CH("est_theta_r", "-", kF32, r.state.theta[0]),
    WT_CH("est_theta_l", "-", kF32, r.state.theta[1]),
    // law output, limits, actuation
    WT_CH("law_torque_r_Nm", "N m", kF64, r.law_torque_Nm[0]),
    WT_CH("law_torque_l_Nm", "N m", kF64, r.law_torque_Nm[1]),
    WT_CH("torque_r_Nm", "N m", kF64, r.torque_Nm[0]),
    WT_CH("torque_l_Nm", "N m", kF64, r.torque_Nm[1]),
    WT_CH("ctrl_status", "-", kI32, r.status),
    WT_CH("pwm_r", "%", kF32, r.have_actuation ? r.actuation.pwm[0] : NAN),
    WT_CH("pwm_l", "%", kF32, r.have_actuation ? r.actuation.pwm[1] : NAN),
    WT_CH("drive_enable", "-", kU8, r.actuation.drive_enable),
    // supervisor state and events
    WT_CH("safety_present", "-", kU8, r.have_safety),
    WT_CH("mode_automatic", "-", kU8, r.safety.mode == Mode::kAutomatic),
    WT_CH("force_stop", "-", kU8, r.safety.force_stop),
    WT_CH("faults", "bits", kU32, r.safety.faults),
    WT_CH("faults_raised", "bits", kU32, r.faults_raised),
    WT_CH("faults_cleared", "bits", kU32, r.faults_cleared),
    WT_CH("setpoint_v_mps", "m/s", kF64, r.safety.setpoint[0]),
    WT_CH("setpoint_w_radps", "rad/s", kF64, r.safety.setpoint[1]),
    WT_CH("sensor_checks", "bits", kU32, r.sensor_checks),
    WT_CH("sensor_latched", "bits", kU32, r.latched_sensor_bits),
    WT_CH("over_temperature_latched", "-", kU8, r.over_temperature_latched),
    // the twin's ground truth and plant side (twin logs only)
    WT_CH("true_x_m", "m", kF64, r.truth.pose_P[0]),
    WT_CH("true_y_m", "m", kF64, r.truth.pose_P[1]),
    WT_CH("true_th_rad", "rad", kF64, r.truth.pose_P[2]),
    WT_CH("true_v_mps", "m/s", kF64, r.truth.eta[0]),
    WT_CH("true_w_radps", "rad/s", kF64, r.truth.eta[1]),
    WT_CH("true_bristle_r_m", "m", kF64, r.truth.bristle_m[0]),
    WT_CH("true_bristle_l_m", "m", kF64, r.truth.bristle_m[1]),
    WT_CH("true_normal_load_r_N", "N", kF32, r.truth.normal_load_N[0]),
    WT_CH("true_normal_load_l_N", "N", kF32, r.truth.normal_load_N[1]),
    WT_CH("true_theta_r", "-", kF32, r.truth.theta[0]),
    WT_CH("true_theta_l", "-", kF32, r.truth.theta[1]),
    WT_CH("plant_torque_r_Nm", "N m", kF64, r.plant_torque_Nm[0]),
    WT_CH("plant_torque_l_Nm", "N m", kF64, r.plant_torque_Nm[1]),
    WT_CH("motor_current_r_A", "A", kF32, r.motor_current_A[0]),
    WT_CH("motor_current_l_A", "A", kF32, r.motor_current_A[1]),
};
#undef WT_CH

// the twin's channels begin at the first "true_" channel
constexpr std::size_t kRuntimeChannelCount = [] {
  std::size_t i = 0;
  while (std::string_view(kChannels[i].name) != "true_x_m") ++i;
  return i;
}();

std::string gains_text(const std::string& law, const control::GainSet& gains) {
  std::string s;
  const auto made = control::make_law(law);
  if (!made) return s;
  // every gain of the law in its spec order, defaults where the set has none
  for (const control::GainSpec& g : made->gain_specs()) {
    char buf[96];
    std::snprintf(buf, sizeof buf, "%s: %.17g\n", g.name, gains.get(g.name, g.default_value));
    s += buf;
  }
  return s;
}

}  // namespace

PeriodTiming period_timing(double t_s, double deadline_s, const LoopStats& stats) noexcept {
  timespec now{};
  clock_gettime(CLOCK_MONOTONIC, &now);
  const double now_s = static_cast<double>(now.tv_sec) + static_cast<double>(now.tv_nsec) * 1e-9;
  PeriodTiming p;
  p.t_s = t_s;
  p.cycle = stats.cycles;
  p.wake_late_s = static_cast<double>(stats.last_late_ns) * 1e-9;
  p.step_s = now_s - deadline_s - p.wake_late_s;
  p.deadline_misses = stats.deadline_misses;
  return p;
}

std::span<const RecordChannel> runtime_channels() noexcept {
  return std::span<const RecordChannel>(kChannels, kRuntimeChannelCount);
}

std::span<const RecordChannel> twin_channels() noexcept {
  return kChannels;
}

void fill_period(const ChairController& controller, const StepReport& report,
                 const SensorSample& sample, bool sample_ok, const MotionCommand* command,
                 PeriodRecord* r) noexcept {
  r->sample_ok = sample_ok;
  r->sample = sample;
  r->have_command = command != nullptr;
  r->command = command != nullptr ? *command : MotionCommand{};
  r->ref = controller.reference();
  const control::ControlLoop& loop = controller.loop();
  r->state = loop.state();
  r->estimates_slip = loop.estimates_slip();
  // a period the supervisor stopped never reached the library: its report keeps kNotReady
  const bool ran = report.command.status != control::Status::kNotReady;
  r->law_torque_Nm = ran ? loop.law_torque_Nm() : Eigen::Vector2d::Zero();
  r->torque_Nm = report.command.torque_Nm;
  r->status = static_cast<int>(report.command.status);
  r->have_actuation = true;
  r->actuation = report.actuation;
  r->have_safety = true;
  r->safety = report.safety;
  r->sensor_checks = report.sensor_checks;
  r->latched_sensor_bits = controller.supervisor().sensor_fault_bits();
  r->over_temperature_latched = controller.supervisor().over_temperature_latched();
}

std::string blake2b256_hex(const std::string& text) {
  unsigned char h[crypto_generichash_BYTES];
  crypto_generichash(h, sizeof h, reinterpret_cast<const unsigned char*>(text.data()), text.size(),
                     nullptr, 0);
  static const char* digits = "0123456789abcdef";
  std::string s;
  for (unsigned char c : h) {
    s += digits[c >> 4];
    s += digits[c & 15];
  }
  return s;
}

const char* build_id() noexcept {
  return WHEELTWIN_BUILD_ID;
}

std::vector<flightlog::LogMeta> header_meta(const LogIdentity& id) {
  const std::string gains = gains_text(id.law, id.gains);
  char rate[32];
  std::snprintf(rate, sizeof rate, "%.17g", id.rate_hz);
  std::vector<flightlog::LogMeta> m = {
      {"build_id", build_id()},
      {"source", id.source},
      {"created_utc", flightlog::utc_time("%Y-%m-%dT%H:%M:%SZ")},
      {"law", id.law},
      {"rate_hz", rate},
      {"config_name", id.config_name},
      {"config", id.config_text},
      {"config_blake2b256", blake2b256_hex(id.config_text)},
      {"gains", gains},
      {"gains_blake2b256", blake2b256_hex(gains)},
  };
  if (!id.gains_file_text.empty()) m.push_back({"gains_file", id.gains_file_text});
  m.insert(m.end(), id.extra.begin(), id.extra.end());
  return m;
}

LogIdentity runtime_identity(const RuntimeConfig& config) {
  LogIdentity id;
  id.source = "runtime";
  id.config_name = config.config_name;
  id.config_text = config.config_text;
  id.law = config.law;
  id.gains = config.gains;
  id.gains_file_text = config.gains_file_text;
  id.rate_hz = config.loop.rate_hz;
  id.extra.push_back({"backend", config.backend == Backend::kSim ? "sim" : "link"});
  return id;
}

bool FlightRecorder::open(const std::string& target, const LogIdentity& id,
                          std::span<const RecordChannel> channels,
                          const flightlog::WriterOptions& options, std::string* error) {
  if (sodium_init() < 0) {
    *error = "flight log: libsodium failed to initialise";
    return false;
  }
  std::vector<flightlog::ChannelSpec> specs;
  for (const RecordChannel& c : channels) specs.push_back({c.name, c.unit, c.type});
  channels_ = channels;
  payload_.assign(flightlog::payload_bytes(specs), 0);
  last_faults_ = 0;
  return writer_.open(target, header_meta(id), std::move(specs), options, error);
}

void FlightRecorder::record(PeriodRecord r) noexcept {
  if (!writer_.is_open()) return;
  r.faults_raised = r.safety.faults & ~last_faults_;
  r.faults_cleared = last_faults_ & ~r.safety.faults;
  last_faults_ = r.safety.faults;
  std::uint8_t* p = payload_.data();
  for (const RecordChannel& c : channels_) {
    flightlog::put_value(c.type, c.get(r), p);
    p += flightlog::type_size(c.type);
  }
  writer_.push(payload_.data());
}

}  // namespace wheeltwin::runtime
