// The chair runtime as the twin's deployed loop talks to it: brought up with the chair at
// rest, then one exchange per control period (this period's inputs in, the actuation out).
// In process (SIL, sil_runtime.hpp) or a wheeltwin-controller process over the link (HIL,
// hil_runtime.hpp).
#pragma once

#include <cstdint>
#include <span>
#include <string>

#include "wheeltwin/control/types.hpp"
#include "wheeltwin/runtime/hardware.hpp"
#include "wheeltwin/runtime/payloads.hpp"

namespace wheeltwin::deploy {

/// One end of the deployed loop: the chair runtime.
class RuntimePort {
 public:
  virtual ~RuntimePort() = default;

  /// Brings the runtime to running in automatic mode while the chair stands still reading
  /// at_rest (its start-up sequence, the link handshake), with the host commanding rest.
  /// Returns false and sets *error when it cannot. Set-up only: may allocate and block.
  virtual bool start(const runtime::SensorSample& at_rest, std::string* error) = 0;

  /// One control period at twin time t_s [s]: sample reaches the runtime when sample_ok;
  /// when command_sent, the host's message: the reference frames when reference is not
  /// empty (trajectory mode), else command (velocity mode). Writes the actuation to hold
  /// over the period into *out and returns the runtime's control status. Setting
  /// *abort_cause (static text) ends the run. Never allocates, never throws.
  virtual control::Status exchange(double t_s, const runtime::SensorSample& sample, bool sample_ok,
                                   const runtime::MotionCommand& command,
                                   std::span<const runtime::ReferencePayload> reference,
                                   bool command_sent, runtime::Actuation* out,
                                   const char** abort_cause) noexcept = 0;

  /// The safety supervisor's SafetyFault bits after the last exchange (HIL: of the newest
  /// telemetry frame; 0 before any).
  virtual std::uint32_t faults() const noexcept = 0;

  /// "sil" or "hil".
  virtual const char* name() const noexcept = 0;
};

}  // namespace wheeltwin::deploy
