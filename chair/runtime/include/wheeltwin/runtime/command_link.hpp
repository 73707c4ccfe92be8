// The host side of the runtime: automatic-mode commands or reference trajectories in,
// telemetry out, over one LinkEndpoint. Only frames the session accepted reach the command
// (and so the watchdog) or the reference buffer.
#pragma once

#include <memory>

#include "wheeltwin/runtime/chair_controller.hpp"
#include "wheeltwin/runtime/host_inputs.hpp"
#include "wheeltwin/runtime/link_endpoint.hpp"

namespace wheeltwin::runtime {

/// Receives CommandPayload frames into the latest MotionCommand, ReferencePayload frames into
/// the reference buffer, and sends telemetry.
class CommandLink {
 public:
  CommandLink(std::unique_ptr<LinkEndpoint> endpoint, int max_datagrams_per_poll = 512) noexcept;

  /// Drains at most max_datagrams_per_poll datagrams at runtime time t_s [s]. Returns the
  /// latest command, or nullptr when none was ever accepted.
  const MotionCommand* poll(double t_s) noexcept;
  /// The reference buffer while the host's newest accepted frame was a reference (trajectory
  /// mode), else nullptr (velocity mode).
  const ReferenceBuffer* reference() const noexcept { return inputs_.reference(); }
  /// Sends one telemetry frame describing report at t_s.
  void send_telemetry(double t_s, const StepReport& report, const ChairController& c) noexcept;

  std::uint64_t commands_accepted() const noexcept { return inputs_.commands_accepted(); }
  std::uint64_t references_accepted() const noexcept { return inputs_.references_accepted(); }
  /// Datagrams the last poll() received: the receive work of one period, at most
  /// max_datagrams_per_poll whatever arrives.
  int last_poll_datagrams() const noexcept { return last_poll_datagrams_; }
  const LinkEndpoint& endpoint() const noexcept { return *endpoint_; }

 private:
  std::unique_ptr<LinkEndpoint> endpoint_;
  int max_datagrams_;
  int last_poll_datagrams_ = 0;
  HostInputs inputs_;
};

}  // namespace wheeltwin::runtime
