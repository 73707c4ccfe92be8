// Faults of the host's motion command on its way to the chair runtime (target "command"),
// while the fault's window is open:
//   off         the command never arrives (command_sent = false): command loss
//   delayed     each command sent from the onset on arrives delay_s late (id and values as
//               sent, arrival time then): none arrives in the first delay_s of the window,
//               and those still under way when the window closes are lost
//   garbage     v and w of each command sent are uniform random in [-max_v_mps, max_v_mps]
//               and [-max_w_radps, max_w_radps], drawn from the scenario seed
//   non_finite  v of each command sent is NaN
#pragma once

#include <cstdint>
#include <vector>

#include "wheeltwin/faults/fault.hpp"

namespace wheeltwin::faults {

/// A fault of the host's command (see the kinds above).
class CommandFault final : public Fault {
 public:
  /// spec: a validated command fault; seed: its random stream (fault_stream_seed()).
  CommandFault(const scenario::FaultSpec& spec, std::uint64_t seed);
  void apply(deploy::PeriodIo& io) noexcept override;

  enum class Kind { kOff, kDelayed, kGarbage, kNonFinite };

 private:
  struct Sent {
    double t_s = 0.0;
    runtime::MotionCommand command{};
    bool sent = false;
  };

  Kind kind_;
  double p1_ = 0.0, p2_ = 0.0;  // delay_s | max_v_mps, max_w_radps
  std::uint64_t seed_;
  std::uint64_t period_ = 0;
  std::vector<Sent> ring_;     // delayed: what the host sent in past periods
  std::uint64_t written_ = 0;  // entries written to ring_
  std::uint64_t read_ = 0;     // logical index of the next entry to deliver
};

}  // namespace wheeltwin::faults
