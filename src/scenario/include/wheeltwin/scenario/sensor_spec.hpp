// The chair's sensor chain as a scenario configures it: which model (`chair`: the
// dissertation's parts with their noise, bias, quantisation, rates and latency; `ideal`:
// MuJoCo's sensordata as it is) and every parameter of the chair model. Defaults are the
// parts' datasheet values; models/README.md gives each with its unit and source and
// docs/sensors.md describes the models.
#pragma once

#include "wheeltwin/input/enum_names.hpp"

namespace wheeltwin::scenario {

/// The sensor model: `sensors.model`.
enum class SensorModel {
  kChair,  ///< "chair": the chair's parts with their noise, bias, quantisation and latency.
  kIdeal,  ///< "ideal": MuJoCo's sensordata as it is.
};

/// The sensor model a scenario gets when it names none: chair. The same file gives the
/// same run whatever the build, so the default is not a build option.
inline constexpr SensorModel kDefaultSensorModel = SensorModel::kChair;

/// The two Omron E6C2-CWZ6C incremental encoders on the motor shafts, read by quadrature
/// counting; the speed is the count difference over one sample period.
struct EncoderSpec {
  double ppr = 500.0;             ///< Pulses per motor-shaft revolution [-] (a whole number).
  double quadrature = 4.0;        ///< Counts per pulse: 1, 2 or 4 (x4: both edges of A and B).
  double gear_ratio = 32.0;       ///< Motor-shaft turns per wheel turn [-].
  double sample_rate_hz = 200.0;  ///< Rate the counts are latched and the speed computed [Hz].
};

/// The AHRS's three-axis MEMS rate gyro (chassis axes after mounting misalignment).
struct GyroSpec {
  double noise_density_radps_per_rthz = 6.63e-4;  ///< White rate noise N [rad/s/sqrt(Hz)].
  double bias_sigma_radps = 1.75e-3;              ///< Constant bias per run, 1 sigma [rad/s].
  double bias_walk_radps_per_rts = 1.0e-4;        ///< Bias random walk K [rad/s/sqrt(s)].
  double scale_sigma = 0.02;                      ///< Scale-factor error per axis, 1 sigma [-].
  double resolution_radps = 1.0653e-3;            ///< Output LSB [rad/s] (0 = none).
  double range_radps = 34.9;                      ///< Saturation, each axis [rad/s].
};

/// The AHRS's three-axis MEMS accelerometer (specific force).
struct AccelSpec {
  double noise_density_mps2_per_rthz = 3.9e-3;  ///< White noise [m/s^2/sqrt(Hz)].
  double bias_sigma_mps2 = 0.13;                ///< Constant bias per run, 1 sigma [m/s^2].
  double bias_walk_mps2_per_rts = 2.0e-4;       ///< Bias random walk [m/s^2/sqrt(s)].
  double scale_sigma = 0.01;                    ///< Scale-factor error per axis, 1 sigma [-].
  double resolution_mps2 = 1.7957e-3;           ///< Output LSB [m/s^2] (0 = none).
  double range_mps2 = 39.24;                    ///< Saturation, each axis [m/s^2].
};

/// The UM6-class AHRS: its sampling, the serial link's latency, its mounting, and the
/// attitude (roll, pitch, yaw relative to the start heading) it estimates.
struct AhrsSpec {
  double sample_rate_hz = 500.0;            ///< Internal update rate of rates and angles [Hz].
  double latency_s = 0.006;                 ///< Sample to availability at the controller [s].
  double misalignment_sigma_rad = 8.7e-3;   ///< Mounting misalignment per axis, 1 sigma [rad].
  double attitude_noise_rad = 8.7e-4;       ///< White noise on roll, pitch and yaw [rad].
  double attitude_bias_sigma_rad = 8.7e-3;  ///< Constant roll and pitch offset, 1 sigma [rad].
  double yaw_drift_sigma_radps = 3.5e-4;    ///< Constant yaw drift rate per run, 1 sigma [rad/s].
  double yaw_walk_rad_per_rts = 6.63e-4;    ///< Yaw angle random walk [rad/sqrt(s)].
  double mag_time_constant_s = 10.0;     ///< Magnetometer's pull on the yaw error (0: no mag) [s].
  double mag_heading_error_rad = 0.035;  ///< Heading-dependent magnetic residual amplitude [rad].
  double resolution_rad = 1.9175e-4;     ///< Output LSB of the angles [rad] (0 = none).
};

/// The four MaxBotix MB1340 ultrasound rangers, read through the sub-controller's ADC.
struct UltrasoundSpec {
  double period_s = 0.099;             ///< One ranging cycle [s].
  double cone_half_angle_rad = 0.175;  ///< Half-angle of the detection cone [rad] (0: one ray).
  double cone_rays = 8.0;              ///< Rays on each of two rings round the axis [-] (whole).
  double noise_m = 0.01;               ///< White range noise, 1 sigma [m].
  double dropout_probability = 0.01;   ///< Chance a reading has no echo (reads max) [-].
  double resolution_m = 0.0153;        ///< Reading LSB [m] (0 = none).
  double min_range_m = 0.2;            ///< Closer echoes read this [m].
  double max_range_m = 6.0;            ///< No echo, or farther, reads this [m].
};

/// The LM35DZ motor temperature sensors, read through the sub-controller's ADC.
struct TemperatureSpec {
  double sample_rate_hz = 200.0;  ///< ADC sample rate [Hz].
  double offset_sigma_C = 0.5;    ///< Constant offset per sensor, 1 sigma [deg C].
  double noise_C = 0.1;           ///< White noise, 1 sigma [deg C].
  double resolution_C = 0.488;    ///< Reading LSB [deg C] (0 = none).
};

/// A scenario's `sensors` block.
struct SensorSpec {
  SensorModel model = kDefaultSensorModel;  ///< Chair or ideal sensors.
  EncoderSpec encoder;
  GyroSpec gyro;
  AccelSpec accel;
  AhrsSpec ahrs;
  UltrasoundSpec ultrasound;
  TemperatureSpec temperature;

  bool ideal() const noexcept { return model == SensorModel::kIdeal; }
};

}  // namespace wheeltwin::scenario

namespace wheeltwin::input {

template <>
struct EnumNames<scenario::SensorModel> {
  static constexpr std::array<EnumName<scenario::SensorModel>, 2> table{{
      {scenario::SensorModel::kChair, "chair"},
      {scenario::SensorModel::kIdeal, "ideal"},
  }};
};

}  // namespace wheeltwin::input
