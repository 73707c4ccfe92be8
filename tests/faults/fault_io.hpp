// A synthetic control period for the fault tests: a sensor sample whose values are known
// functions of time, a host command, and the PeriodIo that points at them.
#pragma once

#include <cmath>

#include "wheeltwin/deploy/fault_hook.hpp"
#include "wheeltwin/scenario/fault_spec.hpp"

namespace wheeltwin::faults::test {

/// Control period of the synthetic loop [s] (200 Hz).
inline constexpr double kPeriod_s = 0.005;

/// The true encoder angle of wheel w at t_s: distinct, smooth, never zero.
inline double true_angle(int w, double t_s) {
  return 1.0 + 2.0 * t_s + 0.5 * w;
}

/// One period's inputs, filled with the true values at t_s.
struct SyntheticPeriod {
  runtime::SensorSample sample{};
  bool sample_ok = true;
  runtime::MotionCommand command{};
  bool command_sent = true;
  double thermal_gain_scale = 1.0;
  deploy::PeriodIo io{};

  explicit SyntheticPeriod(long k) {
    const double t = static_cast<double>(k) * kPeriod_s;
    sample.meas.t_s = t;
    for (int w = 0; w < 2; ++w) {
      sample.meas.wheel_angle_rad[w] = true_angle(w, t);
      sample.meas.wheel_speed_radps[w] = 2.0 + w;
      sample.safety.motor_temp_C[w] = 30.0 + w;
    }
    sample.meas.rpy_rad = {0.01, 0.02, 0.1 * t};
    sample.meas.gyro_body_radps = {0.0, 0.0, 0.1};
    sample.meas.accel_body_mps2 = {0.2, 0.0, 9.81};
    for (int i = 0; i < 4; ++i) sample.safety.range_m[i] = 3.0 + 0.1 * i;
    sample.meas.range_m = sample.safety.range_m;
    command.received_t_s = t;
    command.v_mps = 0.5 + t;
    command.w_radps = 0.1;
    command.id = static_cast<std::uint64_t>(k) + 1;
    io = {t, &sample, &sample_ok, &command, &command_sent, &thermal_gain_scale};
  }
  SyntheticPeriod(const SyntheticPeriod&) = delete;
  SyntheticPeriod& operator=(const SyntheticPeriod&) = delete;
};

/// A fault spec with the given target, kind, window and parameters.
inline scenario::FaultSpec spec(const char* target, const char* kind, double start_s,
                                double duration_s, std::map<std::string, double> params = {},
                                const char* channel = "all") {
  scenario::FaultSpec f;
  f.target = target;
  f.kind = kind;
  f.channel = channel;
  f.start_s = start_s;
  f.duration_s = duration_s;
  f.params = std::move(params);
  return f;
}

}  // namespace wheeltwin::faults::test
