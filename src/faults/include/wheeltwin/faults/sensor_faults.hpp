// Faults of the chair's sensors, with the kinds of PX4's failure injection. A sensor fault
// acts on one channel, a fixed set of values of the period's SensorSample:
//   encoder     all | right | left            wheel angle [rad] and speed [rad/s] per wheel
//   ahrs        all | attitude | gyro | accel  rpy [rad], body rates [rad/s], specific force
//                                              [m/s^2]
//   range       all | 0 | 1 | 2 | 3            ultrasound ranges [m] (safety and measurement
//                                              copies alike)
//   temperature all | right | left            motor temperatures [deg C]
// Kinds, while the fault's window is open:
//   off           every value reads NaN (no reading: the runtime's input checks see it)
//   stuck         every value holds what it read in the last period before the onset
//   garbage       every value is uniform random in [min, max] each period, drawn from the
//                 scenario seed (defaults: the channel's plausible range, see kGarbage*)
//   wrong         every value becomes scale * value + offset (default scale 1.2, offset 0)
//   slow          the values update at rate_hz only, holding in between (first update at
//                 the onset)
//   delayed       every value is the one read delay_s earlier (the newest sample at least
//                 delay_s old, from a ring buffer preallocated for the 2000 Hz control rate
//                 limit; before enough history, the oldest sample); time stamps stay current
//   intermittent  each period, with probability off_probability drawn from the scenario
//                 seed, the channel is off (NaN) for that period, else it reads true values
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "wheeltwin/faults/fault.hpp"

namespace wheeltwin::faults {

/// Most values one sensor channel has (ahrs all: 3 + 3 + 3).
inline constexpr int kMaxChannelValues = 9;
/// Highest control rate the delayed ring buffer is sized for [Hz] (controller.rate_hz's limit).
inline constexpr double kMaxControlRate_hz = 2000.0;

/// Default garbage ranges per quantity: [-kGarbage*, +kGarbage*] (ranges and temperatures:
/// the sensor's own span).
inline constexpr double kGarbageWheelAngle_rad = 100.0;
inline constexpr double kGarbageWheelSpeed_radps = 30.0;
inline constexpr double kGarbageAttitude_rad = 3.14159265358979323846;
inline constexpr double kGarbageGyro_radps = 10.0;
inline constexpr double kGarbageAccel_mps2 = 40.0;
inline constexpr double kGarbageRangeMin_m = 0.2, kGarbageRangeMax_m = 6.0;
inline constexpr double kGarbageTempMin_C = -40.0, kGarbageTempMax_C = 150.0;

/// A fault of one sensor channel (see the kinds above).
class SensorFault final : public Fault {
 public:
  /// spec: a validated sensor fault; seed: its random stream (fault_stream_seed()).
  SensorFault(const scenario::FaultSpec& spec, std::uint64_t seed);
  void apply(deploy::PeriodIo& io) noexcept override;

  enum class Kind { kOff, kStuck, kGarbage, kWrong, kSlow, kDelayed, kIntermittent };

 private:
  // the channel's values in a sample, with their default garbage range
  struct Slot {
    double* value = nullptr;
    double lo = 0.0, hi = 0.0;
  };
  struct Snapshot {
    double t_s = 0.0;
    std::array<double, kMaxChannelValues> v{};
  };
  int gather(runtime::SensorSample& s, std::array<Slot, kMaxChannelValues>& slots) const noexcept;
  void record(double t_s, const std::array<Slot, kMaxChannelValues>& slots, int n) noexcept;
  const Snapshot& delayed(double t_s) noexcept;

  Kind kind_;
  int target_ = 0;              // 0 encoder, 1 ahrs, 2 range, 3 temperature
  int channel_ = 0;             // index into the target's channel list
  double p1_ = 0.0, p2_ = 0.0;  // kind parameters (see the constructor)
  bool own_range_ = false;      // garbage min/max given
  std::uint64_t seed_;
  std::uint64_t period_ = 0;  // periods seen, the counter of the random stream
  bool was_active_ = false;
  double next_update_s_ = 0.0;  // slow: time of the next update
  bool have_last_ = false;
  Snapshot last_{};             // the previous period's true values
  Snapshot held_{};             // stuck / slow: the values reported
  std::vector<Snapshot> ring_;  // delayed: true values of past periods
  std::uint64_t written_ = 0;   // snapshots written to ring_
  std::uint64_t read_ = 0;      // logical index of the delayed snapshot reported
};

}  // namespace wheeltwin::faults
