// docs/link-protocol.md against the runtime's encoder and decoder: every example frame of the
// page (a hex dump after an <!-- example-frame: NAME --> marker) must be exactly what
// encode_frame writes for the values the page states, must verify and decode to those
// values, and must fail its tag when any byte changes.
#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <map>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "wheeltwin/runtime/frame.hpp"
#include "wheeltwin/runtime/payloads.hpp"

namespace wheeltwin::runtime {
namespace {

using Bytes = std::vector<std::uint8_t>;

// the page's example key: bytes 0x00, 0x01, ..., 0x1f
LinkKey page_key() {
  LinkKey k{};
  for (std::size_t i = 0; i < k.size(); ++i) k[i] = static_cast<std::uint8_t>(i);
  return k;
}

// the page's session ids (each end of each link draws its own at boot)
constexpr std::uint64_t kMainSession = 0x0123456789abcdefULL;      // main controller, chair link
constexpr std::uint64_t kSubSession = 0xfedcba9876543210ULL;       // sub-controller
constexpr std::uint64_t kHostSession = 0x1122334455667788ULL;      // host
constexpr std::uint64_t kMainHostSession = 0x8877665544332211ULL;  // main controller, host link
constexpr std::uint64_t kNonce = 0x0f1e2d3c4b5a6978ULL;

// every hex dump of the page, by example name
std::map<std::string, Bytes> page_frames() {
  std::ifstream f(WHEELTWIN_DOCS_DIR "/link-protocol.md");
  EXPECT_TRUE(f) << WHEELTWIN_DOCS_DIR "/link-protocol.md cannot be read";
  const std::regex marker(R"(<!-- example-frame: ([a-z_]+) -->)");
  const std::regex dump_line(R"(^[0-9a-f]{4}:((?: [0-9a-f]{2})+)\s*$)");
  std::map<std::string, Bytes> out;
  std::string line, name;
  bool in_block = false;
  while (std::getline(f, line)) {
    std::smatch m;
    if (!in_block && std::regex_search(line, m, marker)) {
      name = m[1];
      EXPECT_EQ(out.count(name), 0u) << "example-frame " << name << " appears twice";
      out[name];
    } else if (!name.empty() && line.rfind("```", 0) == 0) {
      in_block = !in_block;
      if (!in_block) name.clear();
    } else if (in_block && std::regex_match(line, m, dump_line)) {
      std::istringstream hex(m[1].str());
      for (std::string b; hex >> b;)
        out[name].push_back(static_cast<std::uint8_t>(std::stoul(b, nullptr, 16)));
    }
  }
  return out;
}

// a frame as the page prints it: offset, 16 bytes a line
std::string dump(const Bytes& b) {
  std::string out;
  char buf[24];
  for (std::size_t i = 0; i < b.size(); ++i) {
    if (i % 16 == 0) {
      std::snprintf(buf, sizeof buf, "%s%04zx:", i ? "\n" : "", i);
      out += buf;
    }
    std::snprintf(buf, sizeof buf, " %02x", b[i]);
    out += buf;
  }
  return out + "\n";
}

template <typename P>
Bytes seal(FrameType type, std::uint64_t session, std::uint64_t seq, std::int64_t t_ns,
           const P& payload) {
  std::array<std::uint8_t, kMaxPayloadBytes> body{};
  const std::size_t n = encode_payload(payload, body);
  FrameHeader h;
  h.type = type;
  h.key_id = 1;
  h.session_id = session;
  h.seq = seq;
  h.send_time_ns = t_ns;
  Bytes out(kMaxFrameBytes);
  out.resize(encode_frame(page_key(), h, {body.data(), n}, out));
  return out;
}

// the page's values of each example
SensorPayload page_sensors() {
  SensorPayload s;
  s.wheel_angle_rad = {1.25, -0.5};
  s.wheel_speed_radps = {2.0, 2.0};
  s.accel_mps2 = {0.1, 0.0, 9.81};
  s.gyro_radps = {0.0, 0.0, 0.0};
  s.rpy_rad = {0.0, 0.0, 0.5};
  s.range_m = {6.0, 6.0, 1.5, 6.0};
  s.motor_temp_C = {31.5, 30.0};
  s.joystick = {0.0, 0.0};
  s.estop = false;
  s.automatic = true;
  return s;
}

TelemetryPayload page_telemetry() {
  TelemetryPayload t;
  t.t_s = 12.5;
  t.pwm = {47.5, 47.5};
  t.v_mps = 0.25;
  t.w_radps = 0.0;
  t.faults = 0;
  t.mode = 1;
  t.control_status = 0;
  t.drive_enabled = 1;
  t.setpoint_v_mps = 0.25;
  return t;
}

ReferencePayload page_reference() {
  ReferencePayload r;
  r.count = 2;
  r.flags = 0;
  r.trajectory_id = 3;
  r.host_t_s = 1.0;
  r.anchor = {0.0, 0.0, 0.0};
  r.samples[0] = {1.25, 0.5, 0.0, 0.0, 0.5, 0.25, 0.0, 0.5};
  r.samples[1] = {1.255, 0.5025, 0.0, 0.00125, 0.5, 0.2525, 0.0, 0.5};
  return r;
}

struct Example {
  Bytes bytes;  // what the encoder writes for the page's values
  FrameType type;
  std::uint64_t session, seq;
  std::int64_t t_ns;
};

std::map<std::string, Example> encoder_frames() {
  std::map<std::string, Example> e;
  auto add = [&e](const std::string& name, FrameType type, std::uint64_t session, std::uint64_t seq,
                  std::int64_t t_ns, const auto& payload) {
    e[name] = {seal(type, session, seq, t_ns, payload), type, session, seq, t_ns};
  };
  add("sensors_unbound", FrameType::kSensors, kSubSession, 1, 1000000000, page_sensors());
  add("hello", FrameType::kHello, kMainSession, 1, 5000000000, HelloPayload{kNonce, kMainSession});
  add("hello_ack", FrameType::kHelloAck, kSubSession, 2, 1000400000,
      HelloPayload{kNonce, kSubSession});
  add("sensors", FrameType::kSensors, kSubSession, 3, 1005000000, page_sensors());
  add("actuation", FrameType::kActuation, kMainSession, 2, 5005000000,
      ActuationPayload{{47.5, 47.5}, true});
  add("command", FrameType::kCommand, kHostSession, 7, 2000000000, CommandPayload{0.25, 0.1});
  add("telemetry", FrameType::kTelemetry, kMainHostSession, 9, 5010000000, page_telemetry());
  add("reference", FrameType::kReference, kHostSession, 8, 2005000000, page_reference());
  return e;
}

TEST(LinkProtocolPage, EveryExampleFrameIsWhatTheEncoderWritesForThePagesValues) {
  const auto page = page_frames();
  const auto expected = encoder_frames();
  for (const auto& [name, e] : expected) {
    ASSERT_EQ(page.count(name), 1u)
        << "docs/link-protocol.md lacks example-frame " << name << "; it is:\n"
        << dump(e.bytes);
    EXPECT_EQ(page.at(name), e.bytes) << "example-frame " << name << " differs; the encoder "
                                      << "writes:\n"
                                      << dump(e.bytes);
  }
  for (const auto& [name, bytes] : page) {
    EXPECT_EQ(expected.count(name), 1u) << "example-frame " << name << " is not checked";
  }
}

TEST(LinkProtocolPage, ExampleFramesVerifyAndDecodeToThePagesValues) {
  const auto page = page_frames();
  for (const auto& [name, e] : encoder_frames()) {
    if (page.count(name) == 0) continue;
    Frame f;
    ASSERT_EQ(verify_and_parse(page_key(), 1, page.at(name), &f), ParseStatus::kOk) << name;
    EXPECT_EQ(f.header.type, e.type) << name;
    EXPECT_EQ(f.header.session_id, e.session) << name;
    EXPECT_EQ(f.header.seq, e.seq) << name;
    EXPECT_EQ(f.header.send_time_ns, e.t_ns) << name;
    if (e.type == FrameType::kSensors) {
      SensorPayload s;
      ASSERT_TRUE(decode_payload(f, &s)) << name;
      const SensorPayload want = page_sensors();
      EXPECT_EQ(s.wheel_angle_rad, want.wheel_angle_rad);
      EXPECT_EQ(s.accel_mps2, want.accel_mps2);
      EXPECT_EQ(s.range_m, want.range_m);
      EXPECT_EQ(s.motor_temp_C, want.motor_temp_C);
      EXPECT_EQ(s.automatic, want.automatic);
    } else if (e.type == FrameType::kActuation) {
      ActuationPayload a;
      ASSERT_TRUE(decode_payload(f, &a));
      EXPECT_EQ(a.pwm[0], 47.5);
      EXPECT_TRUE(a.drive_enable);
    } else if (e.type == FrameType::kCommand) {
      CommandPayload c;
      ASSERT_TRUE(decode_payload(f, &c));
      EXPECT_EQ(c.v_mps, 0.25);
      EXPECT_EQ(c.w_radps, 0.1);
    } else if (e.type == FrameType::kReference) {
      ReferencePayload r;
      ASSERT_TRUE(decode_payload(f, &r));
      EXPECT_EQ(r.version, 1);
      EXPECT_EQ(r.count, 2);
      EXPECT_EQ(r.trajectory_id, 3u);
      EXPECT_EQ(r.host_t_s, 1.0);
      EXPECT_EQ(r.samples[1].t_s, 1.255);
      EXPECT_EQ(r.samples[1].w_radps, 0.2525);
      EXPECT_EQ(r.samples[1].w_dot_radps2, 0.5);
    } else if (e.type == FrameType::kTelemetry) {
      TelemetryPayload t;
      ASSERT_TRUE(decode_payload(f, &t));
      EXPECT_EQ(t.t_s, 12.5);
      EXPECT_EQ(t.mode, 1u);
      EXPECT_EQ(t.drive_enabled, 1u);
    } else {
      HelloPayload h;
      ASSERT_TRUE(decode_payload(f, &h)) << name;
      EXPECT_EQ(h.nonce, kNonce) << name;
      EXPECT_EQ(h.sender_session, e.session) << name;
    }
  }
}

TEST(LinkProtocolPage, ChangingAnyByteOfAnExampleFrameFailsItsTag) {
  for (const auto& [name, bytes] : page_frames()) {
    ASSERT_GE(bytes.size(), kHeaderBytes + kMacBytes) << "example-frame " << name;
    for (std::size_t i = 0; i < bytes.size(); ++i) {
      Bytes b = bytes;
      b[i] ^= 0x01;
      Frame f;
      ASSERT_EQ(verify_and_parse(page_key(), 1, b, &f), ParseStatus::kBadMac)
          << name << " byte " << i;
    }
  }
}

}  // namespace
}  // namespace wheeltwin::runtime
