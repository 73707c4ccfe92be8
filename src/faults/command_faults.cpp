#include "command_faults.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>

#include "wheeltwin/common/sampler.hpp"
#include "wheeltwin/faults/sensor_faults.hpp"

namespace wheeltwin::faults {
namespace {

CommandFault::Kind kind_of(const std::string& k) {
  using K = CommandFault::Kind;
  if (k == "off") return K::kOff;
  if (k == "delayed") return K::kDelayed;
  if (k == "garbage") return K::kGarbage;
  if (k == "non_finite") return K::kNonFinite;
  throw std::invalid_argument("command fault: unknown kind '" + k + "'");
}

}  // namespace

CommandFault::CommandFault(const scenario::FaultSpec& spec, std::uint64_t seed)
    : Fault(spec), kind_(kind_of(spec.kind)), seed_(seed) {
  if (kind_ == Kind::kDelayed) {
    p1_ = spec.param("delay_s", 0.2);
    ring_.resize(static_cast<std::size_t>(std::ceil(p1_ * kMaxControlRate_hz)) + 2);
  } else if (kind_ == Kind::kGarbage) {
    p1_ = spec.param("max_v_mps", 3.0);
    p2_ = spec.param("max_w_radps", 3.0);
  }
}

void CommandFault::apply(deploy::PeriodIo& io) noexcept {
  if (!io.command || !io.command_sent) return;
  const std::uint64_t period = period_++;
  const bool on = active(io.t_s);
  if (kind_ == Kind::kDelayed) {
    // record what the host sent this period, deliver what it sent delay_s ago
    const std::uint64_t cap = ring_.size();
    const bool sent_now = *io.command_sent;
    ring_[written_ % cap] = Sent{io.t_s, *io.command, *io.command_sent};
    ++written_;
    if (!on) {
      read_ = written_;
      return;
    }
    if (written_ > cap && read_ < written_ - cap) read_ = written_ - cap;
    // the newest entry at least delay_s old that was not delivered yet
    const double want_s = io.t_s - p1_ + scenario::kFaultTimeEps_s;
    bool deliver = false;
    Sent out{};
    while (read_ < written_ && ring_[read_ % cap].t_s <= want_s) {
      if (ring_[read_ % cap].sent) {
        out = ring_[read_ % cap];
        deliver = true;
      }
      ++read_;
    }
    *io.command_sent = deliver;
    if (deliver) {
      // it arrives now: the loop's arrival stamp of this period, else the period's time
      const double arrived_s = sent_now ? io.command->received_t_s : io.t_s;
      *io.command = out.command;
      io.command->received_t_s = arrived_s;
    }
    return;
  }
  if (!on) return;
  switch (kind_) {
    case Kind::kOff:
      *io.command_sent = false;
      break;
    case Kind::kGarbage:
      if (*io.command_sent) {
        common::Sampler rng(seed_, period);
        io.command->v_mps = p1_ * (2.0 * rng.uniform01() - 1.0);
        io.command->w_radps = p2_ * (2.0 * rng.uniform01() - 1.0);
      }
      break;
    case Kind::kNonFinite:
      if (*io.command_sent) io.command->v_mps = std::numeric_limits<double>::quiet_NaN();
      break;
    default:
      break;
  }
}

}  // namespace wheeltwin::faults
