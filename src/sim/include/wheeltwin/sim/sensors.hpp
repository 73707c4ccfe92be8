// The ideal sensor chain (`sensors: {model: ideal}`): encoders, IMU/AHRS and ultrasound read
// from MuJoCo's sensordata as they are. The chair's models are in sensor_chain.hpp.
#pragma once

#include <mujoco/mujoco.h>

#include "wheeltwin/control/types.hpp"
#include "wheeltwin/model/chair_model.hpp"

namespace wheeltwin::sim {

/// Ultrasound range limits of the chair's sensors [m] (the dissertation, ch. 8: 20-600 cm).
inline constexpr double kRangeMin_m = 0.2;
inline constexpr double kRangeMax_m = 6.0;

/// Reads the measurements at time t_s. Yaw is reported relative to start_yaw_rad, as the
/// chair's AHRS does; ranges are clamped to [0.2, 6] m (no echo reads as 6 m).
control::Measurements read_measurements(const mjModel* m, const mjData* d,
                                        const model::ChairIds& ids, double t_s,
                                        double start_yaw_rad) noexcept;

}  // namespace wheeltwin::sim
