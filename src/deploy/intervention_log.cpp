#include "wheeltwin/deploy/intervention_log.hpp"

#include <bit>
#include <cmath>

namespace wheeltwin::deploy {

InterventionLog::InterventionLog(const runtime::SafetyLimits& limits, std::size_t capacity)
    : limits_(limits) {
  intervals_.reserve(capacity);
}

void InterventionLog::observe(double t_s, std::uint32_t faults,
                              const runtime::MotionCommand& command, bool command_sent) noexcept {
  const std::uint32_t now = faults & kInterventionBits;
  // bits that fell close their intervals
  for (std::uint32_t fell = active_ & ~now; fell != 0; fell &= fell - 1) {
    const int b = std::countr_zero(fell);
    if (open_[b] != 0) intervals_[open_[b] - 1].end_s = t_s;
    open_[b] = 0;
  }
  // bits that rose open one each
  for (std::uint32_t rose = now & ~active_; rose != 0; rose &= rose - 1) {
    const int b = std::countr_zero(rose);
    if (intervals_.size() == intervals_.capacity()) {
      ++dropped_;
      continue;
    }
    Intervention iv;
    iv.bit = 1u << b;
    iv.start_s = t_s;
    if (iv.bit == runtime::kFaultCommandRange && command_sent) {
      iv.yaw = !(std::abs(command.v_mps) > limits_.speed_limit_mps);
      iv.value = iv.yaw ? command.w_radps : command.v_mps;
      iv.limit = iv.yaw ? limits_.yaw_rate_limit_radps : limits_.speed_limit_mps;
    }
    intervals_.push_back(iv);
    open_[b] = intervals_.size();
  }
  active_ = now;
}

}  // namespace wheeltwin::deploy
