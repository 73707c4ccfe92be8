// The chair's sensor chain in the twin: either `ideal` (MuJoCo's sensordata as it is, see
// sensors.hpp) or `chair` (the encoder, AHRS, ultrasound and temperature models of the
// dissertation's parts). The Simulation owns one and feeds it after each physics step;
// the twin's library loop, SIL and HIL all read their Measurements from it, and fault
// injection acts on what it gives. Draws come from the scenario seed through a
// counter-based generator, so runs are bit-identical.
#pragma once

#include <mujoco/mujoco.h>

#include <cstdint>

#include "wheeltwin/control/types.hpp"
#include "wheeltwin/model/chair_model.hpp"
#include "wheeltwin/scenario/sensor_spec.hpp"
#include "wheeltwin/sim/encoder_model.hpp"
#include "wheeltwin/sim/imu_model.hpp"
#include "wheeltwin/sim/temperature_model.hpp"
#include "wheeltwin/sim/ultrasound_model.hpp"

namespace wheeltwin::sim {

/// The random key of a run's sensor draws, from the scenario seed (apart from the faults').
constexpr std::uint64_t sensor_stream_seed(std::uint64_t scenario_seed) noexcept {
  return scenario_seed ^ 0x3C6EF372FE94F82Bull;
}

/// Encoders, AHRS, rangers and temperatures. Never allocates after configure().
class SensorChain {
 public:
  /// Set-up: the model and parameters of spec, the run's seed (the scenario's). Throws
  /// std::runtime_error when the model lacks a ranger's site.
  void configure(const scenario::SensorSpec& spec, const mjModel* m, const model::ChairIds& ids,
                 std::uint64_t seed);
  bool ideal() const noexcept { return ideal_; }

  /// After settling, at t = 0: draws the run's constants and takes the first samples from
  /// d (its sensordata as of the last settling step).
  void reset(const mjModel* m, const mjData* d, const model::ChairIds& ids) noexcept;
  /// True when physics step `step` (0-based from reset) must run MuJoCo's sensor stage.
  bool needs_sensor_stage(long step) const noexcept;
  /// After physics step `step`: samples what is due (d's sensordata and kinematics are those
  /// of the step's start, its qpos that of its end).
  void after_step(const mjModel* m, const mjData* d, const model::ChairIds& ids,
                  long step) noexcept;

  /// The controller's sample at t_s [s]; start_yaw_rad is the ideal chain's yaw reference.
  control::Measurements read(const mjModel* m, const mjData* d, const model::ChairIds& ids,
                             double t_s, double start_yaw_rad) const noexcept;
  /// Motor temperature sensor i [deg C] at t_s [s] of a motor at true_C [deg C].
  double motor_temperature_C(int i, double true_C, double t_s) const noexcept;

  const EncoderModel& encoders() const noexcept { return encoders_; }
  const ImuModel& imu() const noexcept { return imu_; }
  const UltrasoundModel& ultrasound() const noexcept { return ultrasound_; }

 private:
  bool ideal_ = true;
  double dt_s_ = 0.001;
  EncoderModel encoders_;
  ImuModel imu_;
  UltrasoundModel ultrasound_;
  TemperatureModel temperature_;
};

}  // namespace wheeltwin::sim
