// Two LinkSessions wired back to back without sockets, in simulated time, for the link tests.
#pragma once

#include <gtest/gtest.h>

#include <vector>

#include "wheeltwin/runtime/link_session.hpp"
#include "wheeltwin/runtime/payloads.hpp"

namespace wheeltwin::runtime::testing {

using Bytes = std::vector<std::uint8_t>;

inline LinkKey test_key(std::uint8_t seed) {
  LinkKey k{};
  for (std::size_t i = 0; i < k.size(); ++i) k[i] = static_cast<std::uint8_t>(seed + 7 * i);
  return k;
}

/// Seals a command frame from s at now_ns.
inline Bytes command_frame(LinkSession* s, double v, std::int64_t now_ns) {
  std::array<std::uint8_t, kMaxPayloadBytes> p{};
  const std::size_t n = encode_payload(CommandPayload{v, 0.0}, p);
  Bytes out(kMaxFrameBytes);
  out.resize(s->seal(FrameType::kCommand, {p.data(), n}, now_ns, out));
  return out;
}

/// Delivers bytes to `to`; routes the handshake replies back and forth until quiet.
/// Returns what `to` made of the original datagram.
inline OpenResult deliver(LinkSession* from, LinkSession* to, const Bytes& bytes,
                          std::int64_t now_ns) {
  Frame f;
  std::array<std::uint8_t, kMaxFrameBytes> reply{};
  std::size_t n = 0;
  const OpenResult r = to->open(bytes, now_ns, &f, reply, &n);
  LinkSession* a = to;
  LinkSession* b = from;
  for (int hop = 0; hop < 4 && n > 0; ++hop) {
    const Bytes msg(reply.begin(), reply.begin() + static_cast<std::ptrdiff_t>(n));
    b->open(msg, now_ns, &f, reply, &n);
    std::swap(a, b);
  }
  return r;
}

/// Binds `to` to the current session of `from` through the challenge handshake.
inline void bind(LinkSession* from, LinkSession* to, std::int64_t now_ns) {
  deliver(from, to, command_frame(from, 0.0, now_ns), now_ns);
  ASSERT_TRUE(to->bound());
  ASSERT_EQ(to->peer_session_id(), from->session_id());
}

}  // namespace wheeltwin::runtime::testing
