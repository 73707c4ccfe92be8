#include "wheeltwin/runtime/link_endpoint.hpp"

#include <arpa/inet.h>
#include <fcntl.h>
#include <sys/socket.h>
#include <time.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

namespace wheeltwin::runtime {

std::int64_t monotonic_ns() noexcept {
  timespec ts{};
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return static_cast<std::int64_t>(ts.tv_sec) * 1000000000LL + ts.tv_nsec;
}

std::unique_ptr<LinkEndpoint> LinkEndpoint::open(const EndpointConfig& config, const LinkKey& key,
                                                 std::string* error) {
  // addresses
  sockaddr_in local{};
  local.sin_family = AF_INET;
  local.sin_port = htons(config.bind_port);
  sockaddr_in peer{};
  peer.sin_family = AF_INET;
  peer.sin_port = htons(config.peer_port);
  if (inet_pton(AF_INET, config.bind_host.c_str(), &local.sin_addr) != 1 ||
      inet_pton(AF_INET, config.peer_host.c_str(), &peer.sin_addr) != 1) {
    *error = "link: bad IPv4 address '" + config.bind_host + "' or '" + config.peer_host + "'";
    return nullptr;
  }

  // non-blocking datagram socket, bound
  const int fd = ::socket(AF_INET, SOCK_DGRAM | SOCK_NONBLOCK | SOCK_CLOEXEC, 0);
  if (fd < 0) {
    *error = std::string("link: socket: ") + std::strerror(errno);
    return nullptr;
  }
  // room for a flood's worth of datagrams, so that genuine ones are not crowded out
  const int rcvbuf = 1 << 20;
  ::setsockopt(fd, SOL_SOCKET, SO_RCVBUF, &rcvbuf, sizeof rcvbuf);
  if (::bind(fd, reinterpret_cast<const sockaddr*>(&local), sizeof local) != 0) {
    *error = "link: bind " + config.bind_host + ":" + std::to_string(config.bind_port) + ": " +
             std::strerror(errno);
    ::close(fd);
    return nullptr;
  }
  socklen_t len = sizeof local;
  ::getsockname(fd, reinterpret_cast<sockaddr*>(&local), &len);
  return std::unique_ptr<LinkEndpoint>(
      new LinkEndpoint(fd, peer, ntohs(local.sin_port), key, config.session));
}

LinkEndpoint::LinkEndpoint(int fd, const sockaddr_in& peer, std::uint16_t bound_port,
                           const LinkKey& key, const SessionConfig& session)
    : fd_(fd), peer_(peer), bound_port_(bound_port), session_(key, session, random_session_id()) {}

LinkEndpoint::~LinkEndpoint() {
  if (fd_ >= 0) ::close(fd_);
}

bool LinkEndpoint::send_raw(std::span<const std::uint8_t> bytes) noexcept {
  const ssize_t n = ::sendto(fd_, bytes.data(), bytes.size(), 0,
                             reinterpret_cast<const sockaddr*>(&peer_), sizeof peer_);
  if (n != static_cast<ssize_t>(bytes.size())) {
    ++send_failures_;
    return false;
  }
  return true;
}

bool LinkEndpoint::send(FrameType type, std::span<const std::uint8_t> payload) noexcept {
  std::array<std::uint8_t, kMaxFrameBytes> buf{};
  const std::size_t n = session_.seal(type, payload, monotonic_ns(), buf);
  return n > 0 && send_raw({buf.data(), n});
}

bool LinkEndpoint::challenge() noexcept {
  std::array<std::uint8_t, kMaxFrameBytes> buf{};
  const std::size_t n = session_.challenge(monotonic_ns(), buf);
  return n > 0 && send_raw({buf.data(), n});
}

bool LinkEndpoint::receive(Frame* frame, OpenResult* result) noexcept {
  // one byte more than the largest frame, so that oversize datagrams are seen as such
  std::array<std::uint8_t, kMaxFrameBytes + 1> in{};
  const ssize_t n = ::recv(fd_, in.data(), in.size(), MSG_TRUNC);
  if (n < 0) return false;
  const std::size_t len =
      static_cast<std::size_t>(n) > in.size() ? in.size() : static_cast<std::size_t>(n);
  std::array<std::uint8_t, kMaxFrameBytes> reply{};
  std::size_t reply_bytes = 0;
  *result = session_.open({in.data(), len}, monotonic_ns(), frame, reply, &reply_bytes);
  if (reply_bytes > 0) send_raw({reply.data(), reply_bytes});
  return true;
}

}  // namespace wheeltwin::runtime
