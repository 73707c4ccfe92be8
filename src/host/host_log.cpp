#include "wheeltwin/host/host_log.hpp"

#include <algorithm>
#include <cmath>
#include <iterator>

namespace wheeltwin::host {

namespace fl = runtime::flightlog;
using fl::ChannelType;

std::vector<fl::ChannelSpec> HostLog::channels() {
  const ChannelType f64 = ChannelType::kF64, u8 = ChannelType::kU8, u32 = ChannelType::kU32,
                    u64 = ChannelType::kU64, i32 = ChannelType::kI32;
  return {{"t_s", "s", f64},
          {"wake_late_us", "us", f64},
          {"deadline_misses", "-", u64},
          {"drive_t_s", "s", f64},
          {"phase", "-", u8},
          {"sent", "-", u8},
          {"frames", "-", u8},
          {"cmd_v_mps", "m/s", f64},
          {"cmd_w_radps", "rad/s", f64},
          {"ref_t_s", "s", f64},
          {"ref_x_m", "m", f64},
          {"ref_y_m", "m", f64},
          {"ref_th_rad", "rad", f64},
          {"ref_v_mps", "m/s", f64},
          {"ref_w_radps", "rad/s", f64},
          {"ref_final", "-", u8},
          {"tel_fresh", "-", u8},
          {"tel_t_s", "s", f64},
          {"tel_pwm_r", "%", f64},
          {"tel_pwm_l", "%", f64},
          {"tel_v_mps", "m/s", f64},
          {"tel_w_radps", "rad/s", f64},
          {"faults", "-", u32},
          {"faults_raised", "-", u32},
          {"faults_cleared", "-", u32},
          {"mode_automatic", "-", u8},
          {"ctrl_status", "-", i32},
          {"drive_enable", "-", u8},
          {"setpoint_v_mps", "m/s", f64},
          {"tel_age_s", "s", f64},
          {"link_bound", "-", u8},
          {"rx_accepted", "-", u64},
          {"rx_rejected", "-", u64}};
}

bool HostLog::open(const std::string& target, std::vector<fl::LogMeta> meta, std::string* error) {
  channels_ = channels();
  payload_.assign(fl::payload_bytes(channels_), 0);
  return writer_.open(target, std::move(meta), channels_, fl::WriterOptions{}, error);
}

void HostLog::observe(const HostPeriod& p) noexcept {
  if (!writer_.is_open()) return;
  const double nan = NAN;
  const HostMessage* m = p.message;
  const bool ref = m != nullptr && m->send && !m->frames.empty();
  const bool cmd = m != nullptr && m->send && m->frames.empty();
  runtime::ReferenceSample s{nan, nan, nan, nan, nan, nan, nan, nan};
  bool final = false;
  if (ref) {
    const runtime::ReferencePayload& last = m->frames.back();
    s = last.samples[last.count - 1];
    final = (last.flags & runtime::ReferencePayload::kFlagFinal) != 0;
  }
  const runtime::TelemetryPayload* t = p.telemetry;
  const runtime::SessionCounters* c = p.counters;
  const double rejected =
      c == nullptr
          ? 0.0
          : static_cast<double>(c->rejected_parse + c->rejected_unbound + c->rejected_replay +
                                c->rejected_stale + c->rejected_challenge);
  // the supervisor's events: fault bits set or cleared since the previous period
  const std::uint32_t faults = t ? t->faults : 0u;
  const std::uint32_t raised = faults & ~last_faults_, cleared = last_faults_ & ~faults;
  last_faults_ = faults;
  const double v[] = {p.t_s,
                      p.wake_late_us,
                      static_cast<double>(p.deadline_misses),
                      p.drive_t_s,
                      static_cast<double>(p.phase),
                      ref   ? 2.0
                      : cmd ? 1.0
                            : 0.0,
                      ref   ? static_cast<double>(m->frames.size())
                      : cmd ? 1.0
                            : 0.0,
                      cmd ? m->command.v_mps : nan,
                      cmd ? m->command.w_radps : nan,
                      s.t_s,
                      s.x_m,
                      s.y_m,
                      s.th_rad,
                      s.v_mps,
                      s.w_radps,
                      final ? 1.0 : 0.0,
                      p.telemetry_fresh ? 1.0 : 0.0,
                      t ? t->t_s : nan,
                      t ? t->pwm[0] : nan,
                      t ? t->pwm[1] : nan,
                      t ? t->v_mps : nan,
                      t ? t->w_radps : nan,
                      static_cast<double>(faults),
                      static_cast<double>(raised),
                      static_cast<double>(cleared),
                      t ? static_cast<double>(t->mode) : 0.0,
                      t ? static_cast<double>(t->control_status) : 0.0,
                      t ? static_cast<double>(t->drive_enabled) : 0.0,
                      t ? t->setpoint_v_mps : nan,
                      p.telemetry_age_s,
                      p.peer_bound ? 1.0 : 0.0,
                      c ? static_cast<double>(c->accepted) : 0.0,
                      rejected};
  std::size_t off = 0;
  for (std::size_t i = 0; i < std::min(std::size(v), channels_.size()); ++i) {
    fl::put_value(channels_[i].type, v[i], payload_.data() + off);
    off += fl::type_size(channels_[i].type);
  }
  writer_.push(payload_.data());
}

std::string HostLog::close() {
  if (!writer_.is_open()) return {};
  const auto files = writer_.files();
  writer_.close();
  std::string s = "host log: " + std::to_string(writer_.records_written()) + " records written, " +
                  std::to_string(writer_.records_lost()) + " lost";
  if (!files.empty()) s += " (" + files.front() + ")";
  const std::string err = writer_.write_error();
  if (!err.empty()) s += "; " + err;
  return s;
}

}  // namespace wheeltwin::host
