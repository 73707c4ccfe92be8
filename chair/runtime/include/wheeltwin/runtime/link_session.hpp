// Session logic of one end of the link, without sockets: sealing outgoing frames, and
// deciding for each incoming datagram whether it is fresh, in order and from the live
// session of the peer.
//
// Design (replays across restarts). Each end draws a random 64-bit session id per boot and
// numbers its frames 1, 2, ... within it. A receiver accepts data frames only from a peer
// session it has bound, and binds a session only through a challenge: on a frame from an
// unbound session it sends Hello{fresh random nonce}; the peer answers HelloAck{nonce} in
// its current session; the receiver binds that session only when the nonce is the one it
// issued less than challenge_timeout_s ago, starts the sequence window at the ack's
// sequence number and takes the ack's arrival minus its send time as the clock offset.
// Old frames cannot complete a new challenge, so:
//  * after the receiver restarts, nothing is bound: replayed frames only trigger
//    challenges, and the live peer's ack moves the window past every frame it sent before;
//  * after the sender restarts, its old session is never bound again (its frames would need
//    an ack carrying a nonce issued after the restart).
// Within a bound session the sequence number must strictly increase, and a frame whose
// age (arrival - send time - offset) exceeds max_age_s is dropped.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>

#include "wheeltwin/runtime/frame.hpp"

namespace wheeltwin::runtime {

/// Constant settings of a session.
struct SessionConfig {
  std::uint16_t key_id = 1;              ///< Key id written into and expected in frames.
  double max_age_s = 0.1;                ///< Frames older than this are dropped [s].
  double challenge_timeout_s = 0.1;      ///< A challenge must be answered within this; a new one
                                         ///< is issued only after the open one expired [s].
  double min_answer_interval_s = 0.002;  ///< At most one answer to a challenge per interval [s].
};

/// What open() made of a datagram.
enum class OpenResult : int {
  kData = 0,           ///< An authentic, fresh, in-order data frame of the bound peer session.
  kHandshake,          ///< A Hello or a valid HelloAck, consumed by the session.
  kRejectedParse,      ///< Tag or format invalid (see the ParseStatus counters).
  kRejectedUnbound,    ///< Authentic, but from a session not (yet) bound: a challenge may follow.
  kRejectedReplay,     ///< Sequence number not above the last accepted one.
  kRejectedStale,      ///< Older than max_age_s.
  kRejectedChallenge,  ///< A HelloAck with an unknown or expired nonce.
};

/// Counters of a session since construction.
struct SessionCounters {
  std::uint64_t accepted = 0;
  std::uint64_t rejected_parse = 0;
  std::uint64_t rejected_unbound = 0;
  std::uint64_t rejected_replay = 0;
  std::uint64_t rejected_stale = 0;
  std::uint64_t rejected_challenge = 0;
  std::uint64_t challenges_sent = 0;
  std::uint64_t answers_sent = 0;
  std::uint64_t binds = 0;
};

/// One end of the link. Never allocates after construction and never throws.
class LinkSession {
 public:
  /// key: the shared key; session_id: this boot's random id (see random_session_id()).
  LinkSession(const LinkKey& key, const SessionConfig& config, std::uint64_t session_id) noexcept;

  /// Seals a frame of type with payload at local monotonic time now_ns into out. Returns its
  /// length, or 0 when the payload or out do not fit.
  std::size_t seal(FrameType type, std::span<const std::uint8_t> payload, std::int64_t now_ns,
                   std::span<std::uint8_t> out) noexcept;

  /// Opens a received datagram at local monotonic time now_ns. On kData, *frame holds it.
  /// When the session must answer (a HelloAck) or challenge (a Hello), the frame to send is
  /// written into reply and its length into *reply_bytes (0 when nothing is to be sent).
  OpenResult open(std::span<const std::uint8_t> datagram, std::int64_t now_ns, Frame* frame,
                  std::span<std::uint8_t> reply, std::size_t* reply_bytes) noexcept;

  /// Builds a challenge now (for an end that wants to bind before any data arrives).
  std::size_t challenge(std::int64_t now_ns, std::span<std::uint8_t> out) noexcept;

  bool bound() const noexcept { return bound_; }
  std::uint64_t session_id() const noexcept { return session_id_; }
  std::uint64_t peer_session_id() const noexcept { return peer_session_; }
  const SessionCounters& counters() const noexcept { return counters_; }

 private:
  LinkKey key_{};
  SessionConfig config_{};
  std::uint64_t session_id_ = 0;
  std::uint64_t next_seq_ = 1;
  bool bound_ = false;
  std::uint64_t peer_session_ = 0;
  std::uint64_t last_seq_ = 0;
  std::int64_t offset_ns_ = 0;
  bool challenge_open_ = false;
  std::uint64_t challenge_nonce_ = 0;
  std::int64_t challenge_sent_ns_ = 0;
  std::int64_t last_answer_ns_ = 0;
  bool answered_ = false;
  SessionCounters counters_{};
};

/// A random 64-bit id from libsodium's generator (never zero).
std::uint64_t random_session_id() noexcept;

}  // namespace wheeltwin::runtime
