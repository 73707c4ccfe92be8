// A UDP endpoint of the authenticated link: sends and receives typed frames through a
// LinkSession. The chair's runtime uses it towards the host and towards the sub-controller;
// another process (the twin in HIL mode, a test harness) links the same class to play the
// sub-controller or the host. No MuJoCo, no other layer: only libsodium and POSIX sockets.
#pragma once

#include <netinet/in.h>

#include <cstdint>
#include <memory>
#include <string>

#include "wheeltwin/runtime/link_session.hpp"
#include "wheeltwin/runtime/payloads.hpp"

namespace wheeltwin::runtime {

/// Where an endpoint listens and where it sends.
struct EndpointConfig {
  std::string bind_host = "127.0.0.1";  ///< Local IPv4 address; loopback by default.
  std::uint16_t bind_port = 0;          ///< Local UDP port; 0 picks a free one.
  std::string peer_host = "127.0.0.1";  ///< Peer IPv4 address.
  std::uint16_t peer_port = 0;          ///< Peer UDP port.
  SessionConfig session{};
};

/// Monotonic clock [ns] (CLOCK_MONOTONIC), the time base of frames.
std::int64_t monotonic_ns() noexcept;

/// One non-blocking UDP socket plus its session. send() and receive() never allocate.
class LinkEndpoint {
 public:
  /// Opens and binds the socket. Returns nullptr and sets *error on failure. Set-up only.
  static std::unique_ptr<LinkEndpoint> open(const EndpointConfig& config, const LinkKey& key,
                                            std::string* error);
  ~LinkEndpoint();
  LinkEndpoint(const LinkEndpoint&) = delete;
  LinkEndpoint& operator=(const LinkEndpoint&) = delete;

  /// Seals and sends one frame to the peer. False when the payload does not fit or the
  /// kernel refused the datagram.
  bool send(FrameType type, std::span<const std::uint8_t> payload) noexcept;
  /// Encodes and sends a typed payload (HelloPayload excluded: the session does that).
  template <typename P>
  bool send(const P& payload) noexcept {
    std::array<std::uint8_t, kMaxPayloadBytes> buf{};
    const std::size_t n = encode_payload(payload, buf);
    return send(P::kType, std::span<const std::uint8_t>(buf.data(), n));
  }
  /// Reads at most one datagram. Returns false when none was waiting; otherwise *result says
  /// what it was, and *frame holds it when *result is kData. Handshake answers and
  /// challenges are sent to the peer here.
  bool receive(Frame* frame, OpenResult* result) noexcept;
  /// Sends a challenge so that the peer's session is bound before its data arrives.
  bool challenge() noexcept;

  std::uint16_t bound_port() const noexcept { return bound_port_; }
  const LinkSession& session() const noexcept { return session_; }
  std::uint64_t send_failures() const noexcept { return send_failures_; }

 private:
  LinkEndpoint(int fd, const sockaddr_in& peer, std::uint16_t bound_port, const LinkKey& key,
               const SessionConfig& session);
  bool send_raw(std::span<const std::uint8_t> bytes) noexcept;

  int fd_ = -1;
  sockaddr_in peer_{};
  std::uint16_t bound_port_ = 0;
  LinkSession session_;
  std::uint64_t send_failures_ = 0;
};

}  // namespace wheeltwin::runtime
