#include "wheeltwin/deploy/sil_runtime.hpp"

#include <cstdio>

namespace wheeltwin::deploy {

bool running_automatic(const runtime::SafetyOutput& safety) noexcept {
  return safety.mode == runtime::Mode::kAutomatic && safety.drive_enable &&
         (safety.faults & (runtime::kFaultStartup | runtime::kFaultWatchdog)) == 0;
}

bool SilRuntime::configure(const runtime::RuntimeConfig& config, std::string* error) {
  config_ = config;
  const control::Status s = controller_.configure(config_);
  if (s != control::Status::kOk) {
    *error = std::string("SIL: the controller library rejected the runtime configuration: ") +
             control::to_string(s);
    return false;
  }
  return true;
}

bool SilRuntime::start(const runtime::SensorSample& at_rest, std::string* error) {
  // the start-up sequence at rest, just before t = 0, the host commanding rest
  host_ = runtime::HostInputs{};
  const double period_s = controller_.period_s();
  for (int k = kPrerollPeriods; k >= 1; --k) {
    const double t = -k * period_s;
    runtime::SensorSample s = at_rest;
    s.meas.t_s = t;
    s.safety.t_s = t;
    const runtime::MotionCommand rest{t, 0.0, 0.0, 0};
    runtime::Actuation a;
    const char* abort = nullptr;
    exchange(t, s, true, rest, {}, true, &a, &abort);
  }
  if (!running_automatic(last_.safety)) {
    char buf[160];
    std::snprintf(buf, sizeof buf,
                  "SIL: the runtime is not running in automatic mode after start-up (faults "
                  "0x%x, drive %s)",
                  last_.safety.faults, last_.safety.drive_enable ? "on" : "off");
    *error = buf;
    return false;
  }
  return true;
}

control::Status SilRuntime::exchange(double t_s, const runtime::SensorSample& sample,
                                     bool sample_ok, const runtime::MotionCommand& command,
                                     std::span<const runtime::ReferencePayload> reference,
                                     bool command_sent, runtime::Actuation* out,
                                     const char**) noexcept {
  // what arrived, as the runtime's command link takes it: the newest command stays the
  // runtime's command until another arrives; reference frames fill the horizon buffer
  if (command_sent && reference.empty()) {
    host_.on_command(command.v_mps, command.w_radps, command.received_t_s);
  } else if (command_sent) {
    for (const runtime::ReferencePayload& p : reference) host_.on_reference(p, t_s);
  }
  last_ = controller_.step(sample, sample_ok, host_.command(), t_s, host_.reference());
  *out = last_.actuation;
  return last_.command.status;
}

}  // namespace wheeltwin::deploy
