#include "wheeltwin/runtime/payloads.hpp"

#include "wheeltwin/runtime/byte_io.hpp"

namespace wheeltwin::runtime {
namespace {

// sequential writer and reader over a fixed buffer
struct Writer {
  std::uint8_t* p;
  void f64(double v) noexcept {
    put_f64(p, v);
    p += 8;
  }
  void u64(std::uint64_t v) noexcept {
    put_u64(p, v);
    p += 8;
  }
  void u32(std::uint32_t v) noexcept {
    for (int i = 0; i < 4; ++i) p[i] = static_cast<std::uint8_t>(v >> (8 * i));
    p += 4;
  }
  void u8(std::uint8_t v) noexcept { *p++ = v; }
  template <std::size_t N>
  void f64s(const std::array<double, N>& a) noexcept {
    for (double v : a) f64(v);
  }
};

struct Reader {
  const std::uint8_t* p;
  double f64() noexcept {
    const double v = get_f64(p);
    p += 8;
    return v;
  }
  std::uint64_t u64() noexcept {
    const std::uint64_t v = get_u64(p);
    p += 8;
    return v;
  }
  std::uint32_t u32() noexcept {
    std::uint32_t v = 0;
    for (int i = 0; i < 4; ++i) v |= static_cast<std::uint32_t>(p[i]) << (8 * i);
    p += 4;
    return v;
  }
  std::uint8_t u8() noexcept { return *p++; }
  template <std::size_t N>
  void f64s(std::array<double, N>* a) noexcept {
    for (double& v : *a) v = f64();
  }
};

template <typename P>
bool fits(std::span<std::uint8_t> out) noexcept {
  return out.size() >= P::kBytes;
}

template <typename P>
bool matches(const Frame& f) noexcept {
  return f.header.type == P::kType && f.header.payload_bytes == P::kBytes;
}

}  // namespace

std::size_t encode_payload(const HelloPayload& p, std::span<std::uint8_t> out) noexcept {
  if (!fits<HelloPayload>(out)) return 0;
  Writer w{out.data()};
  w.u64(p.nonce);
  w.u64(p.sender_session);
  return HelloPayload::kBytes;
}

std::size_t encode_payload(const CommandPayload& p, std::span<std::uint8_t> out) noexcept {
  if (!fits<CommandPayload>(out)) return 0;
  Writer w{out.data()};
  w.f64(p.v_mps);
  w.f64(p.w_radps);
  return CommandPayload::kBytes;
}

std::size_t encode_payload(const TelemetryPayload& p, std::span<std::uint8_t> out) noexcept {
  if (!fits<TelemetryPayload>(out)) return 0;
  Writer w{out.data()};
  w.f64(p.t_s);
  w.f64s(p.pwm);
  w.f64(p.v_mps);
  w.f64(p.w_radps);
  w.u32(p.faults);
  w.u32(p.mode);
  w.u32(static_cast<std::uint32_t>(p.control_status));
  w.u32(p.drive_enabled);
  w.f64(p.setpoint_v_mps);
  return TelemetryPayload::kBytes;
}

std::size_t encode_payload(const SensorPayload& p, std::span<std::uint8_t> out) noexcept {
  if (!fits<SensorPayload>(out)) return 0;
  Writer w{out.data()};
  w.f64s(p.wheel_angle_rad);
  w.f64s(p.wheel_speed_radps);
  w.f64s(p.accel_mps2);
  w.f64s(p.gyro_radps);
  w.f64s(p.rpy_rad);
  w.f64s(p.range_m);
  w.f64s(p.motor_temp_C);
  w.f64s(p.joystick);
  w.u8(p.estop ? 1 : 0);
  w.u8(p.automatic ? 1 : 0);
  return SensorPayload::kBytes;
}

std::size_t encode_payload(const ActuationPayload& p, std::span<std::uint8_t> out) noexcept {
  if (!fits<ActuationPayload>(out)) return 0;
  Writer w{out.data()};
  w.f64s(p.pwm);
  w.u8(p.drive_enable ? 1 : 0);
  return ActuationPayload::kBytes;
}

std::size_t encode_payload(const ReferencePayload& p, std::span<std::uint8_t> out) noexcept {
  if (!fits<ReferencePayload>(out)) return 0;
  Writer w{out.data()};
  w.u8(p.version);
  w.u8(p.count);
  w.u8(p.flags);
  w.u8(0);
  w.u32(p.trajectory_id);
  w.f64(p.host_t_s);
  w.f64s(p.anchor);
  for (const ReferenceSample& s : p.samples) {
    for (double v : {s.t_s, s.x_m, s.y_m, s.th_rad, s.v_mps, s.w_radps, s.a_mps2, s.w_dot_radps2})
      w.f64(v);
  }
  return ReferencePayload::kBytes;
}

bool decode_payload(const Frame& f, HelloPayload* p) noexcept {
  if (!matches<HelloPayload>(f) &&
      !(f.header.type == FrameType::kHelloAck && f.header.payload_bytes == HelloPayload::kBytes)) {
    return false;
  }
  Reader r{f.payload.data()};
  p->nonce = r.u64();
  p->sender_session = r.u64();
  return true;
}

bool decode_payload(const Frame& f, CommandPayload* p) noexcept {
  if (!matches<CommandPayload>(f)) return false;
  Reader r{f.payload.data()};
  p->v_mps = r.f64();
  p->w_radps = r.f64();
  return true;
}

bool decode_payload(const Frame& f, TelemetryPayload* p) noexcept {
  if (!matches<TelemetryPayload>(f)) return false;
  Reader r{f.payload.data()};
  p->t_s = r.f64();
  r.f64s(&p->pwm);
  p->v_mps = r.f64();
  p->w_radps = r.f64();
  p->faults = r.u32();
  p->mode = r.u32();
  p->control_status = static_cast<std::int32_t>(r.u32());
  p->drive_enabled = r.u32();
  p->setpoint_v_mps = r.f64();
  return true;
}

bool decode_payload(const Frame& f, SensorPayload* p) noexcept {
  if (!matches<SensorPayload>(f)) return false;
  Reader r{f.payload.data()};
  r.f64s(&p->wheel_angle_rad);
  r.f64s(&p->wheel_speed_radps);
  r.f64s(&p->accel_mps2);
  r.f64s(&p->gyro_radps);
  r.f64s(&p->rpy_rad);
  r.f64s(&p->range_m);
  r.f64s(&p->motor_temp_C);
  r.f64s(&p->joystick);
  p->estop = r.u8() != 0;
  p->automatic = r.u8() != 0;
  return true;
}

bool decode_payload(const Frame& f, ActuationPayload* p) noexcept {
  if (!matches<ActuationPayload>(f)) return false;
  Reader r{f.payload.data()};
  r.f64s(&p->pwm);
  p->drive_enable = r.u8() != 0;
  return true;
}

bool decode_payload(const Frame& f, ReferencePayload* p) noexcept {
  if (!matches<ReferencePayload>(f)) return false;
  Reader r{f.payload.data()};
  const std::uint8_t version = r.u8(), count = r.u8(), flags = r.u8(), reserved = r.u8();
  if (version != ReferencePayload::kVersion || count < 1 || count > ReferencePayload::kMaxSamples ||
      reserved != 0) {
    return false;
  }
  p->version = version;
  p->count = count;
  p->flags = flags;
  p->trajectory_id = r.u32();
  p->host_t_s = r.f64();
  r.f64s(&p->anchor);
  for (ReferenceSample& s : p->samples) {
    for (double* v :
         {&s.t_s, &s.x_m, &s.y_m, &s.th_rad, &s.v_mps, &s.w_radps, &s.a_mps2, &s.w_dot_radps2})
      *v = r.f64();
  }
  return true;
}

}  // namespace wheeltwin::runtime
