#include "wheeltwin/runtime/link_session.hpp"

#include <sodium.h>

#include <cstdint>

#include "wheeltwin/runtime/payloads.hpp"

namespace wheeltwin::runtime {
namespace {

std::int64_t to_ns(double s) noexcept {
  return static_cast<std::int64_t>(s * 1e9);
}

// a - b, saturated: authenticated peers may still send extreme times
std::int64_t sat_sub(std::int64_t a, std::int64_t b) noexcept {
  std::int64_t d = 0;
  if (!__builtin_sub_overflow(a, b, &d)) return d;
  return b < 0 ? INT64_MAX : INT64_MIN;
}

}  // namespace

std::uint64_t random_session_id() noexcept {
  ensure_sodium();
  std::uint64_t id = 0;
  while (id == 0) randombytes_buf(&id, sizeof id);
  return id;
}

LinkSession::LinkSession(const LinkKey& key, const SessionConfig& config,
                         std::uint64_t session_id) noexcept
    : key_(key), config_(config), session_id_(session_id) {
  ensure_sodium();
}

std::size_t LinkSession::seal(FrameType type, std::span<const std::uint8_t> payload,
                              std::int64_t now_ns, std::span<std::uint8_t> out) noexcept {
  FrameHeader h;
  h.type = type;
  h.key_id = config_.key_id;
  h.session_id = session_id_;
  h.seq = next_seq_;
  h.send_time_ns = now_ns;
  const std::size_t n = encode_frame(key_, h, payload, out);
  if (n > 0) ++next_seq_;
  return n;
}

std::size_t LinkSession::challenge(std::int64_t now_ns, std::span<std::uint8_t> out) noexcept {
  // a fresh nonce replaces any open challenge
  HelloPayload hello;
  randombytes_buf(&hello.nonce, sizeof hello.nonce);
  hello.sender_session = session_id_;
  std::array<std::uint8_t, HelloPayload::kBytes> buf{};
  encode_payload(hello, buf);
  const std::size_t n = seal(FrameType::kHello, buf, now_ns, out);
  if (n == 0) return 0;
  challenge_open_ = true;
  challenge_nonce_ = hello.nonce;
  challenge_sent_ns_ = now_ns;
  ++counters_.challenges_sent;
  return n;
}

OpenResult LinkSession::open(std::span<const std::uint8_t> datagram, std::int64_t now_ns,
                             Frame* frame, std::span<std::uint8_t> reply,
                             std::size_t* reply_bytes) noexcept {
  *reply_bytes = 0;

  // tag and format first
  if (verify_and_parse(key_, config_.key_id, datagram, frame) != ParseStatus::kOk) {
    ++counters_.rejected_parse;
    return OpenResult::kRejectedParse;
  }
  const FrameHeader& h = frame->header;

  // a challenge from the peer: answer it in this session, rate-limited
  if (h.type == FrameType::kHello) {
    HelloPayload hello;
    if (!decode_payload(*frame, &hello)) {
      ++counters_.rejected_parse;
      return OpenResult::kRejectedParse;
    }
    if (answered_ && sat_sub(now_ns, last_answer_ns_) < to_ns(config_.min_answer_interval_s)) {
      return OpenResult::kHandshake;
    }
    HelloPayload ack{hello.nonce, session_id_};
    std::array<std::uint8_t, HelloPayload::kBytes> buf{};
    encode_payload(ack, buf);
    *reply_bytes = seal(FrameType::kHelloAck, buf, now_ns, reply);
    answered_ = true;
    last_answer_ns_ = now_ns;
    ++counters_.answers_sent;
    return OpenResult::kHandshake;
  }

  // an answer: binds its session only with the open, unexpired nonce
  if (h.type == FrameType::kHelloAck) {
    HelloPayload ack;
    const bool valid = decode_payload(*frame, &ack) && challenge_open_ &&
                       ack.nonce == challenge_nonce_ &&
                       sat_sub(now_ns, challenge_sent_ns_) <= to_ns(config_.challenge_timeout_s);
    if (!valid) {
      ++counters_.rejected_challenge;
      return OpenResult::kRejectedChallenge;
    }
    challenge_open_ = false;
    if (!bound_ || h.session_id != peer_session_ || h.seq > last_seq_) {
      bound_ = true;
      peer_session_ = h.session_id;
      last_seq_ = h.seq;
      offset_ns_ = sat_sub(now_ns, h.send_time_ns);
      ++counters_.binds;
    }
    return OpenResult::kHandshake;
  }

  // data: only from the bound session; otherwise challenge, one open challenge at a time
  if (!bound_ || h.session_id != peer_session_) {
    ++counters_.rejected_unbound;
    const bool expired = !challenge_open_ ||
                         sat_sub(now_ns, challenge_sent_ns_) > to_ns(config_.challenge_timeout_s);
    if (expired) *reply_bytes = challenge(now_ns, reply);
    return OpenResult::kRejectedUnbound;
  }
  if (h.seq <= last_seq_) {
    ++counters_.rejected_replay;
    return OpenResult::kRejectedReplay;
  }
  const std::int64_t transit_ns = sat_sub(now_ns, h.send_time_ns);
  if (sat_sub(transit_ns, offset_ns_) > to_ns(config_.max_age_s)) {
    ++counters_.rejected_stale;
    return OpenResult::kRejectedStale;
  }

  // accepted: the window moves, and a faster transit tightens the offset estimate
  last_seq_ = h.seq;
  if (transit_ns < offset_ns_) offset_ns_ = transit_ns;
  ++counters_.accepted;
  return OpenResult::kData;
}

}  // namespace wheeltwin::runtime
