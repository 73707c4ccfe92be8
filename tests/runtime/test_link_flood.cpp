// The receive path under a flood: one poll of the command link handles at most its bound of
// datagrams however many are queued, and an unbound peer's stream of authentic frames draws at
// most one challenge per challenge timeout. The receive work of a period is counted, not timed.
#include <arpa/inet.h>
#include <gtest/gtest.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cstdint>
#include <random>
#include <vector>

#include "link_endpoints.hpp"
#include "wheeltwin/runtime/command_link.hpp"
#include "wheeltwin/runtime/payloads.hpp"

namespace wheeltwin::runtime {
namespace {

using testing::open_endpoint;

LinkKey key() {
  LinkKey k{};
  for (std::size_t i = 0; i < k.size(); ++i) k[i] = static_cast<std::uint8_t>(7 * i + 5);
  return k;
}

// n random datagrams of random length from a plain socket to port
void flood(std::uint16_t port, int n) {
  const int fd = ::socket(AF_INET, SOCK_DGRAM, 0);
  sockaddr_in to{};
  to.sin_family = AF_INET;
  to.sin_port = htons(port);
  inet_pton(AF_INET, "127.0.0.1", &to.sin_addr);
  std::mt19937_64 rng(3);
  std::vector<std::uint8_t> d(kMaxFrameBytes + 8);
  for (int i = 0; i < n; ++i) {
    for (auto& b : d) b = static_cast<std::uint8_t>(rng());
    d[0] = kFrameVersion;
    ::sendto(fd, d.data(), 1 + rng() % d.size(), 0, reinterpret_cast<const sockaddr*>(&to),
             sizeof to);
  }
  ::close(fd);
}

TEST(LinkFlood, OnePollReceivesAtMostItsBoundWhateverIsQueued) {
  const std::uint16_t chair = static_cast<std::uint16_t>(38000 + (::getpid() % 1000) * 2);
  const std::uint16_t host = static_cast<std::uint16_t>(chair + 1);
  auto ep = open_endpoint(chair, host, key());
  ASSERT_TRUE(ep);
  constexpr int kBound = 32;
  CommandLink link(std::move(ep), kBound);
  flood(chair, 2000);
  // the first poll meets a full queue: exactly its bound, then the queue drains poll by poll
  link.poll(0.0);
  EXPECT_EQ(link.last_poll_datagrams(), kBound);
  int polls = 1, received = kBound;
  while (link.last_poll_datagrams() > 0 && polls < 1000) {
    link.poll(0.005 * polls++);
    EXPECT_LE(link.last_poll_datagrams(), kBound);
    received += link.last_poll_datagrams();
  }
  EXPECT_GT(received, kBound);
  EXPECT_EQ(link.commands_accepted(), 0u);
}

TEST(LinkFlood, UnboundAuthenticFramesDrawOneChallengePerTimeout) {
  const std::uint16_t chair = static_cast<std::uint16_t>(39000 + (::getpid() % 1000) * 2);
  const std::uint16_t host = static_cast<std::uint16_t>(chair + 1);
  auto ep = open_endpoint(chair, host, key());
  auto peer = open_endpoint(host, chair, key());
  ASSERT_TRUE(ep && peer);
  CommandLink link(std::move(ep), 64);
  // 200 commands from a session the chair never bound, all within one poll
  for (int i = 0; i < 200; ++i) peer->send(CommandPayload{0.5, 0.0});
  for (int k = 0; k < 10; ++k) link.poll(0.001 * k);
  const SessionCounters& c = link.endpoint().session().counters();
  EXPECT_EQ(link.commands_accepted(), 0u);
  EXPECT_GE(c.rejected_unbound, 64u);
  // the polls span 9 ms, under one challenge timeout (0.1 s): one challenge, not one per frame
  EXPECT_EQ(c.challenges_sent, 1u);
}

}  // namespace
}  // namespace wheeltwin::runtime
