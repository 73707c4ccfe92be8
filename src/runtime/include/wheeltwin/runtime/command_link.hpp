// The host side of the runtime: automatic-mode commands in, telemetry out, over one
// LinkEndpoint. Only frames the session accepted reach the command (and so the watchdog).
#pragma once

#include <memory>

#include "wheeltwin/runtime/chair_controller.hpp"
#include "wheeltwin/runtime/link_endpoint.hpp"

namespace wheeltwin::runtime {

/// Receives CommandPayload frames into the latest MotionCommand and sends telemetry.
class CommandLink {
 public:
  CommandLink(std::unique_ptr<LinkEndpoint> endpoint, int max_datagrams_per_poll = 512) noexcept;

  /// Drains at most max_datagrams_per_poll datagrams at runtime time t_s [s]. Returns the
  /// latest command, or nullptr when none was ever accepted.
  const MotionCommand* poll(double t_s) noexcept;
  /// Sends one telemetry frame describing report at t_s.
  void send_telemetry(double t_s, const StepReport& report, const ChairController& c) noexcept;

  std::uint64_t commands_accepted() const noexcept { return command_.id; }
  /// Datagrams the last poll() received: the receive work of one period, at most
  /// max_datagrams_per_poll whatever arrives.
  int last_poll_datagrams() const noexcept { return last_poll_datagrams_; }
  const LinkEndpoint& endpoint() const noexcept { return *endpoint_; }

 private:
  std::unique_ptr<LinkEndpoint> endpoint_;
  int max_datagrams_;
  int last_poll_datagrams_ = 0;
  MotionCommand command_{};
};

}  // namespace wheeltwin::runtime
