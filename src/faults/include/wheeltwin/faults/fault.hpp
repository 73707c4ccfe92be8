// One injected fault: the common base of the sensor, command, e-stop and motor faults that
// the injector composes. Each acts on the period's inputs only while its window is open.
#pragma once

#include <cstdint>

#include "wheeltwin/deploy/fault_hook.hpp"
#include "wheeltwin/scenario/fault_spec.hpp"

namespace wheeltwin::faults {

/// A fault with its time window. Construction may allocate; apply() never allocates and
/// never throws.
class Fault {
 public:
  explicit Fault(const scenario::FaultSpec& spec) noexcept
      : start_s_(spec.start_s), duration_s_(spec.duration_s) {}
  virtual ~Fault() = default;
  Fault(const Fault&) = delete;
  Fault& operator=(const Fault&) = delete;

  /// Alters io for this period (a fault that keeps history records it even when inactive).
  virtual void apply(deploy::PeriodIo& io) noexcept = 0;

 protected:
  /// True while the window [start_s, start_s + duration_s) holds t_s [s].
  bool active(double t_s) const noexcept {
    return scenario::in_fault_window(t_s, start_s_, duration_s_);
  }

 private:
  double start_s_;
  double duration_s_;
};

/// The random stream key of the fault at position index of a scenario's list.
constexpr std::uint64_t fault_stream_seed(std::uint64_t scenario_seed,
                                          std::uint64_t index) noexcept {
  return scenario_seed ^ (0xA0761D6478BD642Full * (index + 1));
}

}  // namespace wheeltwin::faults
