// What the chair runtime's safety supervisor did during a deployed run: every period the
// deployed loop hands the log the supervisor's fault bits and the host's command, and the
// log keeps one interval per intervention (a bit that rose, and when it fell again).
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "wheeltwin/runtime/safety_supervisor.hpp"

namespace wheeltwin::deploy {

/// One supervisor intervention: a SafetyFault bit set from start_s until end_s.
struct Intervention {
  std::uint32_t bit = 0;  ///< The SafetyFault bit (one bit).
  double start_s = 0.0;   ///< First period it was set, twin time [s].
  double end_s = -1.0;    ///< First period it was clear again [s]; negative: to the end.
  double value = 0.0;     ///< kFaultCommandRange: the command value beyond its limit.
  double limit = 0.0;     ///< kFaultCommandRange: that limit.
  bool yaw = false;       ///< kFaultCommandRange: the yaw rate (else the speed) broke it.
};

/// The SafetyFault bits that count as interventions (the start-up sequence and the manual
/// mode's neutral interlock do not).
inline constexpr std::uint32_t kInterventionBits =
    runtime::kFaultEstop | runtime::kFaultOverTemperature | runtime::kFaultObstacle |
    runtime::kFaultWatchdog | runtime::kFaultOverrun | runtime::kFaultSensor |
    runtime::kFaultAccelClipped | runtime::kFaultYawAccelClipped | runtime::kFaultCommandRange |
    runtime::kFaultReferenceDry;

/// Intervals of supervisor interventions, in the order they began. observe() never
/// allocates: intervals beyond the capacity are counted, not kept.
class InterventionLog {
 public:
  /// limits: the runtime's safety limits; capacity: intervals kept. Set-up only.
  explicit InterventionLog(const runtime::SafetyLimits& limits, std::size_t capacity = 512);

  /// One period at twin time t_s [s]: the supervisor's faults and the host's command of the
  /// period (command_sent false when it never arrived).
  void observe(double t_s, std::uint32_t faults, const runtime::MotionCommand& command,
               bool command_sent) noexcept;

  const std::vector<Intervention>& intervals() const noexcept { return intervals_; }
  /// Intervals that did not fit the capacity.
  std::size_t dropped() const noexcept { return dropped_; }

 private:
  runtime::SafetyLimits limits_{};
  std::vector<Intervention> intervals_;
  std::uint32_t active_ = 0;   // bits set in the previous period
  std::size_t open_[32] = {};  // index + 1 of each bit's open interval (0: none kept)
  std::size_t dropped_ = 0;
};

}  // namespace wheeltwin::deploy
