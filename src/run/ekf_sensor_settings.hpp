// The EKF's sensor settings from the scenario's sensor chain: what the filter assumes about
// the encoders, the gyro, the accelerometer and the AHRS follows from the same datasheet
// parameters that the twin's sensor models use (models/README.md), not from a scenario's
// tuning.
#pragma once

#include "wheeltwin/control/slip_ekf.hpp"
#include "wheeltwin/scenario/sensor_spec.hpp"

namespace wheeltwin::run {

/// Sets the measurement noise, the IMU latency and the AHRS yaw
/// error of *ekf from sensors. The `ideal` chain keeps the filter's defaults for noise and
/// gets instantaneous, current readings; `chair`: one sample's standard deviation from the
/// noise density at the AHRS's rate and each output's LSB, the encoder's count quantisation
/// over its period, the AHRS's latency plus half its sample period, and the magnetometer's
/// residual and pull for the AHRS yaw's slow error.
void apply_sensor_settings(const scenario::SensorSpec& sensors, control::SlipEkfConfig* ekf);

}  // namespace wheeltwin::run
