#include "deploy/sil_runtime.hpp"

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
  latest_ = runtime::MotionCommand{};
  const double period_s = controller_.period_s();
  for (int k = kPrerollPeriods; k >= 1; --k) {
    const double t = -k * period_s;
    runtime::SensorSample s = at_rest;
    s.meas.t_s = t;
    s.safety.t_s = t;
    const runtime::MotionCommand rest{t, 0.0, 0.0, 0};
    runtime::Actuation a;
    const char* abort = nullptr;
    exchange(t, s, true, rest, true, &a, &abort);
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
                                     bool command_sent, runtime::Actuation* out,
                                     const char**) noexcept {
  // the newest command that arrived stays the runtime's command until another arrives; its
  // id counts the arrivals, as the runtime's command link numbers them
  if (command_sent) {
    const std::uint64_t id = latest_.id + 1;
    latest_ = command;
    latest_.id = id;
  }
  last_ = controller_.step(sample, sample_ok, latest_.id > 0 ? &latest_ : nullptr, t_s);
  *out = last_.actuation;
  return last_.command.status;
}

}  // namespace wheeltwin::deploy
