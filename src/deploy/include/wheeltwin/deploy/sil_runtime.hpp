// SIL: the chair runtime's own per-period code (runtime::HostInputs: the host's command or
// reference frames as the command link takes them; runtime::ChairController: safety
// supervisor, reference, the library's ControlLoop, torque to PWM) in the twin's process,
// stepped in twin time.
#pragma once

#include "wheeltwin/deploy/runtime_port.hpp"
#include "wheeltwin/runtime/chair_controller.hpp"
#include "wheeltwin/runtime/host_inputs.hpp"

namespace wheeltwin::deploy {

/// The runtime in process. configure() allocates; exchange() does not.
class SilRuntime final : public RuntimePort {
 public:
  /// Periods run at rest before t = 0 (start-up sequence: PWM stop with power off, PWM stop
  /// with power on, then running).
  static constexpr int kPrerollPeriods = 3;

  /// Configures the ChairController. False and *error when the library rejects config.
  bool configure(const runtime::RuntimeConfig& config, std::string* error);

  bool start(const runtime::SensorSample& at_rest, std::string* error) override;
  control::Status exchange(double t_s, const runtime::SensorSample& sample, bool sample_ok,
                           const runtime::MotionCommand& command,
                           std::span<const runtime::ReferencePayload> reference, bool command_sent,
                           runtime::Actuation* out, const char** abort_cause) noexcept override;
  std::uint32_t faults() const noexcept override { return last_.safety.faults; }
  const char* name() const noexcept override { return "sil"; }

  const runtime::ChairController& controller() const noexcept { return controller_; }
  const runtime::StepReport& last_report() const noexcept { return last_; }

 private:
  runtime::RuntimeConfig config_{};
  runtime::ChairController controller_;
  runtime::HostInputs host_;  // what arrived from the host: the newest command, the reference
  runtime::StepReport last_{};
};

/// True when a step report shows the runtime running in automatic mode: past start-up,
/// drive power on, host commands accepted by the watchdog.
bool running_automatic(const runtime::SafetyOutput& safety) noexcept;

}  // namespace wheeltwin::deploy
