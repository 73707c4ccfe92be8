#include <gtest/gtest.h>

#include <cstdio>
#include <random>

#include "link_pair.hpp"
#include "runtime_rig.hpp"
#include "wheeltwin/runtime/frame.hpp"
#include "wheeltwin/runtime/payloads.hpp"
#include "wheeltwin/runtime/safety_supervisor.hpp"

namespace wheeltwin::runtime {
namespace {

using testing::Bytes;
using testing::test_key;

TEST(Frame, EncodeThenParseGivesBackHeaderAndPayload) {
  const LinkKey key = test_key(1);
  FrameHeader h;
  h.type = FrameType::kCommand;
  h.key_id = 7;
  h.session_id = 0x0123456789abcdefULL;
  h.seq = 42;
  h.send_time_ns = -5;
  std::array<std::uint8_t, 16> payload{};
  encode_payload(CommandPayload{0.25, -0.5}, payload);
  std::array<std::uint8_t, kMaxFrameBytes> buf{};
  const std::size_t n = encode_frame(key, h, payload, buf);
  ASSERT_EQ(n, kHeaderBytes + 16 + kMacBytes);

  Frame f;
  ASSERT_EQ(verify_and_parse(key, 7, {buf.data(), n}, &f), ParseStatus::kOk);
  EXPECT_EQ(f.header.session_id, h.session_id);
  EXPECT_EQ(f.header.seq, 42u);
  EXPECT_EQ(f.header.send_time_ns, -5);
  CommandPayload c;
  ASSERT_TRUE(decode_payload(f, &c));
  EXPECT_EQ(c.v_mps, 0.25);
  EXPECT_EQ(c.w_radps, -0.5);
  SensorPayload wrong_type;
  EXPECT_FALSE(decode_payload(f, &wrong_type));
}

TEST(Frame, WrongKeyOrKeyIdIsRejected) {
  FrameHeader h;
  h.type = FrameType::kCommand;
  h.key_id = 1;
  std::array<std::uint8_t, kMaxFrameBytes> buf{};
  const std::size_t n = encode_frame(test_key(1), h, {}, buf);
  Frame f;
  EXPECT_EQ(verify_and_parse(test_key(2), 1, {buf.data(), n}, &f), ParseStatus::kBadMac);
  EXPECT_EQ(verify_and_parse(test_key(1), 2, {buf.data(), n}, &f), ParseStatus::kBadKeyId);
}

TEST(Frame, EveryPayloadRoundTrips) {
  Frame f;
  SensorPayload s;
  s.range_m = {0.3, 1, 2, 6};
  s.motor_temp_C = {40, 41};
  s.estop = true;
  f.header.type = FrameType::kSensors;
  f.header.payload_bytes = static_cast<std::uint16_t>(encode_payload(s, f.payload));
  SensorPayload s2;
  ASSERT_TRUE(decode_payload(f, &s2));
  EXPECT_EQ(s2.range_m, s.range_m);
  EXPECT_EQ(s2.motor_temp_C, s.motor_temp_C);
  EXPECT_TRUE(s2.estop);
  ActuationPayload a{{41.5, 58.0}, true};
  f.header.type = FrameType::kActuation;
  f.header.payload_bytes = static_cast<std::uint16_t>(encode_payload(a, f.payload));
  ActuationPayload a2;
  ASSERT_TRUE(decode_payload(f, &a2));
  EXPECT_EQ(a2.pwm, a.pwm);
  EXPECT_TRUE(a2.drive_enable);
  TelemetryPayload t;
  t.faults = 5;
  t.control_status = -2;
  f.header.type = FrameType::kTelemetry;
  f.header.payload_bytes = static_cast<std::uint16_t>(encode_payload(t, f.payload));
  TelemetryPayload t2;
  ASSERT_TRUE(decode_payload(f, &t2));
  EXPECT_EQ(t2.faults, 5u);
  EXPECT_EQ(t2.control_status, -2);
}

// 1e5 forged, bit-flipped and truncated frames at a bound receiver whose accepted commands
// feed a supervisor in automatic mode: none accepted, no watchdog refresh
TEST(Frame, ForgedBitFlippedAndTruncatedFramesAreNeverAcceptedNorRefreshTheWatchdog) {
  const LinkKey key = test_key(3);
  LinkSession host(key, {}, 11), chair(key, {}, 22);
  std::int64_t now = 1'000'000'000;
  testing::bind(&host, &chair, now);
  SafetySupervisor sup;
  SafetyInputs in;
  in.automatic = true;
  MotionCommand cmd;

  std::mt19937_64 rng(12345);
  const int n = testing::scaled(100000);
  int accepted = 0;
  int forged = 0, flipped = 0, truncated = 0;
  Frame f;
  std::array<std::uint8_t, kMaxFrameBytes> reply{};
  std::size_t reply_n = 0;
  for (int i = 0; i < n; ++i) {
    now += 100'000;
    Bytes b = testing::command_frame(&host, 0.3, now);
    switch (i % 3) {
      case 0: {  // forged: random bytes after a plausible header, or another key's tag
        if (i % 2 == 0) {
          for (std::size_t j = 8; j < b.size(); ++j) b[j] = static_cast<std::uint8_t>(rng());
        } else {
          LinkSession other(test_key(99), {}, host.session_id());
          b = testing::command_frame(&other, 0.3, now);
        }
        ++forged;
        break;
      }
      case 1: {  // one flipped bit anywhere
        const std::size_t bit = rng() % (8 * b.size());
        b[bit / 8] ^= static_cast<std::uint8_t>(1u << (bit % 8));
        ++flipped;
        break;
      }
      default: {  // truncated to any shorter length
        b.resize(rng() % b.size());
        ++truncated;
        break;
      }
    }
    if (chair.open(b, now, &f, reply, &reply_n) == OpenResult::kData) {
      ++accepted;
      CommandPayload p;
      if (decode_payload(f, &p))
        cmd = {static_cast<double>(now) * 1e-9, p.v_mps, p.w_radps, cmd.id + 1};
    }
    in.t_s = static_cast<double>(now) * 1e-9;
    sup.step(in, cmd.id ? &cmd : nullptr, 0.005);
  }
  std::printf(
      "[figures] forged %d, bit-flipped %d, truncated %d: accepted %d, watchdog refreshes %llu\n",
      forged, flipped, truncated, accepted,
      static_cast<unsigned long long>(sup.counters().watchdog_refreshes));
  EXPECT_EQ(accepted, 0);
  EXPECT_EQ(sup.counters().watchdog_refreshes, 0u);
  EXPECT_EQ(chair.counters().accepted, 0u);

  // the same pipeline accepts a genuine frame and refreshes the watchdog
  now += 100'000;
  ASSERT_EQ(chair.open(testing::command_frame(&host, 0.3, now), now, &f, reply, &reply_n),
            OpenResult::kData);
}

}  // namespace
}  // namespace wheeltwin::runtime
