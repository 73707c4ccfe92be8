// What the host last told the chair in automatic mode: a velocity command (joystick-like
// teleoperation, `Command` frames) or a reference trajectory (`Reference` frames, followed by
// the runtime's law). The kind of frame that arrived last is the mode in force.
#pragma once

#include "wheeltwin/runtime/payloads.hpp"
#include "wheeltwin/runtime/reference_buffer.hpp"
#include "wheeltwin/runtime/safety_supervisor.hpp"

namespace wheeltwin::runtime {

/// The host's side of one control period: the latest command and the reference buffer.
/// Never allocates, never throws.
class HostInputs {
 public:
  /// A velocity command arrived at runtime time received_t_s (command.received_t_s): it
  /// becomes the command in force (its id counts arrivals) and velocity mode is on.
  void on_command(double v_mps, double w_radps, double received_t_s) noexcept;
  /// A reference frame arrived at runtime time t_s: its samples go to the buffer and, when
  /// it was usable, trajectory mode is on.
  void on_reference(const ReferencePayload& p, double t_s) noexcept;

  /// The latest velocity command, nullptr when none ever arrived.
  const MotionCommand* command() const noexcept { return command_.id > 0 ? &command_ : nullptr; }
  /// The reference buffer while trajectory mode is on, else nullptr.
  const ReferenceBuffer* reference() const noexcept { return trajectory_ ? &buffer_ : nullptr; }
  const ReferenceBuffer& buffer() const noexcept { return buffer_; }
  std::uint64_t commands_accepted() const noexcept { return command_.id; }
  std::uint64_t references_accepted() const noexcept { return references_; }

 private:
  MotionCommand command_{};
  ReferenceBuffer buffer_;
  std::uint64_t references_ = 0;
  bool trajectory_ = false;
};

}  // namespace wheeltwin::runtime
