#include "wheeltwin/runtime/command_link.hpp"

namespace wheeltwin::runtime {

CommandLink::CommandLink(std::unique_ptr<LinkEndpoint> endpoint,
                         int max_datagrams_per_poll) noexcept
    : endpoint_(std::move(endpoint)), max_datagrams_(max_datagrams_per_poll) {}

const MotionCommand* CommandLink::poll(double t_s) noexcept {
  Frame f;
  OpenResult r{};
  last_poll_datagrams_ = 0;
  for (; last_poll_datagrams_ < max_datagrams_ && endpoint_->receive(&f, &r);
       ++last_poll_datagrams_) {
    if (r != OpenResult::kData) continue;
    CommandPayload c;
    ReferencePayload ref;
    if (decode_payload(f, &c)) {
      inputs_.on_command(c.v_mps, c.w_radps, t_s);
    } else if (decode_payload(f, &ref)) {
      inputs_.on_reference(ref, t_s);
    }
  }
  return inputs_.command();
}

void CommandLink::send_telemetry(double t_s, const StepReport& report,
                                 const ChairController& c) noexcept {
  TelemetryPayload p;
  p.t_s = t_s;
  p.pwm = {report.actuation.pwm.x(), report.actuation.pwm.y()};
  p.v_mps = c.loop().state().eta.x();
  p.w_radps = c.loop().state().eta.y();
  p.faults = report.safety.faults;
  p.mode = static_cast<std::uint32_t>(report.safety.mode);
  p.control_status = static_cast<std::int32_t>(report.command.status);
  p.drive_enabled = report.actuation.drive_enable ? 1 : 0;
  p.setpoint_v_mps = report.safety.setpoint.x();
  endpoint_->send(p);
}

}  // namespace wheeltwin::runtime
