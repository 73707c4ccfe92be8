#include <gtest/gtest.h>
#include <sys/stat.h>

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <random>

#include "link_pair.hpp"
#include "runtime_rig.hpp"
#include "wheeltwin/runtime/link_key.hpp"
#include "wheeltwin/runtime/link_session.hpp"

namespace wheeltwin::runtime {
namespace {

using testing::Bytes;
using testing::deliver;
using testing::test_key;

constexpr std::int64_t kMs = 1'000'000;

// a session of frames sent 1 ms apart, the first at t0
std::vector<Bytes> record(LinkSession* s, int n, std::int64_t t0) {
  std::vector<Bytes> out;
  for (int i = 0; i < n; ++i) out.push_back(testing::command_frame(s, 0.1, t0 + i * kMs / 10));
  return out;
}

TEST(LinkSession, DataFromAnUnboundSessionOnlyTriggersAChallenge) {
  LinkSession a(test_key(1), {}, 1), b(test_key(1), {}, 2);
  Frame f;
  std::array<std::uint8_t, kMaxFrameBytes> reply{};
  std::size_t n = 0;
  EXPECT_EQ(b.open(testing::command_frame(&a, 0.1, 0), 0, &f, reply, &n),
            OpenResult::kRejectedUnbound);
  EXPECT_GT(n, 0u);
  EXPECT_FALSE(b.bound());
  // while that challenge is open (unanswered here) no other is issued; after it expired the
  // handshake binds and the next frame is accepted
  EXPECT_EQ(b.open(testing::command_frame(&a, 0.1, kMs), kMs, &f, reply, &n),
            OpenResult::kRejectedUnbound);
  EXPECT_EQ(n, 0u);
  testing::bind(&a, &b, 200 * kMs);
  EXPECT_EQ(deliver(&a, &b, testing::command_frame(&a, 0.1, 201 * kMs), 201 * kMs),
            OpenResult::kData);
}

TEST(LinkSession, AnswerToAnExpiredOrForeignChallengeDoesNotBind) {
  const SessionConfig cfg{};
  LinkSession a(test_key(1), cfg, 1), b(test_key(1), cfg, 2);
  Frame f;
  std::array<std::uint8_t, kMaxFrameBytes> hello{}, ack{};
  std::size_t nh = 0, na = 0;
  b.open(testing::command_frame(&a, 0.1, 0), 0, &f, hello, &nh);
  ASSERT_GT(nh, 0u);
  a.open({hello.data(), nh}, 0, &f, ack, &na);
  ASSERT_GT(na, 0u);
  // late answer: beyond challenge_timeout_s
  const std::int64_t late = static_cast<std::int64_t>(cfg.challenge_timeout_s * 1e9) + kMs;
  std::size_t dummy = 0;
  EXPECT_EQ(b.open({ack.data(), na}, late, &f, hello, &dummy), OpenResult::kRejectedChallenge);
  EXPECT_FALSE(b.bound());
}

TEST(LinkSession, FramesOlderThanMaxAgeAreDropped) {
  LinkSession a(test_key(1), {}, 1), b(test_key(1), {}, 2);
  testing::bind(&a, &b, 0);
  const Bytes old = testing::command_frame(&a, 0.1, kMs);
  EXPECT_EQ(deliver(&a, &b, old, kMs + 150 * kMs), OpenResult::kRejectedStale);
  EXPECT_EQ(deliver(&a, &b, testing::command_frame(&a, 0.1, 200 * kMs), 250 * kMs),
            OpenResult::kData);
}

TEST(LinkSession, ClockOffsetBetweenTheEndsDoesNotMatter) {
  // the sender's clock is 1000 s ahead; ages are measured against the handshake's offset
  LinkSession a(test_key(1), {}, 1), b(test_key(1), {}, 2);
  const std::int64_t skew = 1000'000 * kMs;
  Frame f;
  std::array<std::uint8_t, kMaxFrameBytes> m1{}, m2{};
  std::size_t n1 = 0, n2 = 0;
  b.open(testing::command_frame(&a, 0.1, skew), 0, &f, m1, &n1);
  a.open({m1.data(), n1}, skew + kMs, &f, m2, &n2);
  b.open({m2.data(), n2}, 2 * kMs, &f, m1, &n1);
  ASSERT_TRUE(b.bound());
  EXPECT_EQ(b.open(testing::command_frame(&a, 0.1, skew + 10 * kMs), 11 * kMs, &f, m1, &n1),
            OpenResult::kData);
  EXPECT_EQ(b.open(testing::command_frame(&a, 0.1, skew + 20 * kMs), 200 * kMs, &f, m1, &n1),
            OpenResult::kRejectedStale);
}

// 1e4 replayed and 1e4 reordered frames within a session, and 1e4 old frames after a restart
// of the receiver and of the sender: none accepted
TEST(LinkSession, ReplayedAndReorderedFramesAreNeverAcceptedWithinOrAcrossRestarts) {
  const int n = testing::scaled(10000);
  const LinkKey key = test_key(5);
  std::mt19937_64 rng(7);
  auto sender = std::make_unique<LinkSession>(key, SessionConfig{}, random_session_id());
  auto receiver = std::make_unique<LinkSession>(key, SessionConfig{}, random_session_id());
  std::int64_t now = 0;
  testing::bind(sender.get(), receiver.get(), now);

  // genuine traffic, in order: all accepted (the control)
  const std::vector<Bytes> sent = record(sender.get(), n, now);
  int genuine = 0;
  for (const Bytes& b : sent)
    genuine += deliver(sender.get(), receiver.get(), b, now) == OpenResult::kData;
  ASSERT_EQ(genuine, n);

  // replays in random order within the session
  std::vector<Bytes> replay = sent;
  std::shuffle(replay.begin(), replay.end(), rng);
  int accepted_replay = 0;
  for (const Bytes& b : replay) {
    accepted_replay += deliver(sender.get(), receiver.get(), b, now) == OpenResult::kData;
  }

  // reordering: pairs delivered newer first; the older one of each pair must be refused
  const std::vector<Bytes> pairs = record(sender.get(), 2 * n, now);
  int accepted_reordered = 0;
  for (int i = 0; i < n; ++i) {
    deliver(sender.get(), receiver.get(), pairs[2 * i + 1], now);
    accepted_reordered +=
        deliver(sender.get(), receiver.get(), pairs[2 * i], now) == OpenResult::kData;
  }

  // receiver restart: a new boot replays the old traffic, with the live sender answering
  // the challenges it triggers
  receiver = std::make_unique<LinkSession>(key, SessionConfig{}, random_session_id());
  now += 10 * kMs;
  int accepted_after_receiver_restart = 0;
  for (const Bytes& b : replay) {
    now += kMs / 10;
    accepted_after_receiver_restart +=
        deliver(sender.get(), receiver.get(), b, now) == OpenResult::kData;
  }
  EXPECT_TRUE(receiver->bound());

  // sender restart: a new sender session; the old session's frames are replayed
  sender = std::make_unique<LinkSession>(key, SessionConfig{}, random_session_id());
  testing::bind(sender.get(), receiver.get(), now);
  int accepted_after_sender_restart = 0;
  for (const Bytes& b : replay) {
    now += kMs / 10;
    accepted_after_sender_restart +=
        deliver(sender.get(), receiver.get(), b, now) == OpenResult::kData;
  }
  std::printf(
      "[figures] %d replayed: %d accepted; %d reordered: %d accepted; after receiver restart: "
      "%d accepted; after sender restart: %d accepted\n",
      n, accepted_replay, n, accepted_reordered, accepted_after_receiver_restart,
      accepted_after_sender_restart);
  EXPECT_EQ(accepted_replay, 0);
  EXPECT_EQ(accepted_reordered, 0);
  EXPECT_EQ(accepted_after_receiver_restart, 0);
  EXPECT_EQ(accepted_after_sender_restart, 0);

  // and the new sender's fresh traffic is accepted
  EXPECT_EQ(
      deliver(sender.get(), receiver.get(), testing::command_frame(sender.get(), 0.1, now), now),
      OpenResult::kData);
}

TEST(LinkKeyFile, OnlyMode0600WithSixtyFourHexCharactersIsAccepted) {
  const std::string path = ::testing::TempDir() + "wheeltwin_link_key";
  std::remove(path.c_str());
  {
    std::ofstream f(path);
    for (int i = 0; i < 32; ++i) f << "a" << static_cast<char>('0' + i % 10);
    f << "\n";
  }
  LinkKey key{};
  std::string err;
  ::chmod(path.c_str(), 0644);
  EXPECT_FALSE(load_key_file(path, &key, &err));
  EXPECT_NE(err.find("must be 0600"), std::string::npos) << err;
  ::chmod(path.c_str(), 0600);
  ASSERT_TRUE(load_key_file(path, &key, &err)) << err;
  EXPECT_EQ(key[0], 0xa0);
  EXPECT_EQ(key[1], 0xa1);
  {
    std::ofstream f(path, std::ios::trunc);
    f << "abcd\n";
  }
  ::chmod(path.c_str(), 0600);
  EXPECT_FALSE(load_key_file(path, &key, &err));
  std::remove(path.c_str());
}

}  // namespace
}  // namespace wheeltwin::runtime
