// Timing tests of the runtime: they need a quiet machine (CTest label realtime, left out of
// the default suite; run them with `ctest -L realtime`).
#include <arpa/inet.h>
#include <gtest/gtest.h>
#include <pthread.h>
#include <sched.h>
#include <sys/socket.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <random>
#include <thread>
#include <vector>

#include "../link_endpoints.hpp"
#include "../runtime_rig.hpp"
#include "wheeltwin/runtime/command_link.hpp"
#include "wheeltwin/runtime/realtime_loop.hpp"
#include "wheeltwin/testing/alloc_counter.hpp"

namespace wheeltwin::runtime {
namespace {

using testing::open_endpoint;
using testing::Rig;

LinkKey flood_key() {
  LinkKey k{};
  for (std::size_t i = 0; i < k.size(); ++i) k[i] = static_cast<std::uint8_t>(3 * i + 1);
  return k;
}

// a shorter real-time run at 200 Hz on CLOCK_MONOTONIC absolute deadlines
TEST(Realtime, ControlLoopRunReportsJitterWithoutDeadlineMisses) {
  LoopStats stats;
  std::uint64_t allocations = 0;
  std::string rt_report;
  std::thread worker([&] {
    rt_report = setup_realtime(80).report;
    Rig rig;
    rig.sim.inputs().joystick.setZero();
    const std::atomic<bool> stop{false};
    double t0 = -1.0;
    rig.step_at(0.0);
    wheeltwin::testing::AllocationCounter counter;
    run_fixed_rate(
        rig.controller.period_s(), static_cast<std::uint64_t>(testing::scaled(400)), stop,
        [&](double t) {
          if (t0 < 0.0) t0 = t - rig.controller.period_s();
          rig.sim.inputs().joystick.y() = 0.5;
          rig.step_at(t - t0);
        },
        &stats);
    allocations = counter.count();
  });
  worker.join();
  std::printf(
      "%s[figures] real-time %llu cycles at 200 Hz: wake-up jitter p99 %.1f us, p99.9 "
      "%.1f us, max %.1f us, %llu deadline misses, %llu heap allocations\n",
      rt_report.c_str(), static_cast<unsigned long long>(stats.cycles),
      stats.jitter.quantile_s(0.99) * 1e6, stats.jitter.quantile_s(0.999) * 1e6,
      stats.jitter.max_s() * 1e6, static_cast<unsigned long long>(stats.deadline_misses),
      static_cast<unsigned long long>(allocations));
  EXPECT_EQ(stats.cycles, static_cast<std::uint64_t>(testing::scaled(400)));
  EXPECT_EQ(stats.deadline_misses, 0u);
  EXPECT_EQ(allocations, 0u);
}

// a flood of 1e5 garbage datagrams per second at the host port while the 200 Hz loop runs
// for 1.5 s: no deadline miss, no garbage accepted, and the genuine host still gets through
TEST(Realtime, GarbageFloodCausesNoDeadlineMiss) {
  const LinkKey key = flood_key();
  const std::uint16_t chair_port = static_cast<std::uint16_t>(36000 + (::getpid() % 1000) * 2),
                      host_port = static_cast<std::uint16_t>(36001 + (::getpid() % 1000) * 2);
  auto chair_ep = open_endpoint(chair_port, host_port, key);
  auto host = open_endpoint(host_port, chair_port, key);
  ASSERT_TRUE(chair_ep && host);
  CommandLink link(std::move(chair_ep));
  std::atomic<bool> done{false};

  // the flooder: random datagrams of random length, 100 per millisecond
  std::uint64_t flooded = 0;
  std::thread flooder([&] {
    // above the ordinary load of the machine (where permitted), below the control loop
    sched_param sp{};
    sp.sched_priority = 10;
    pthread_setschedparam(pthread_self(), SCHED_FIFO, &sp);
    const int fd = ::socket(AF_INET, SOCK_DGRAM, 0);
    sockaddr_in to{};
    to.sin_family = AF_INET;
    to.sin_port = htons(chair_port);
    inet_pton(AF_INET, "127.0.0.1", &to.sin_addr);
    // a pool of random datagrams of random length, sent round-robin with a changing byte
    std::mt19937_64 rng(1);
    std::vector<std::vector<std::uint8_t>> pool(512);
    for (auto& d : pool) {
      d.resize(rng() % (kMaxFrameBytes + 8));
      for (auto& b : d) b = static_cast<std::uint8_t>(rng());
      if (!d.empty()) d[0] = kFrameVersion;
    }
    // 100 datagrams per elapsed millisecond, catching up after any delay
    const auto start = std::chrono::steady_clock::now();
    std::size_t k = 0;
    while (!done.load()) {
      const auto elapsed = std::chrono::steady_clock::now() - start;
      const auto due = static_cast<std::size_t>(
          100 * std::chrono::duration_cast<std::chrono::microseconds>(elapsed).count() / 1000);
      for (; k < due && !done.load(); ++k) {
        std::vector<std::uint8_t>& d = pool[k % pool.size()];
        if (d.size() > 8) d[8] = static_cast<std::uint8_t>(k >> 9);
        ::sendto(fd, d.data(), d.size(), 0, reinterpret_cast<const sockaddr*>(&to), sizeof to);
        ++flooded;
      }
      std::this_thread::sleep_for(std::chrono::microseconds(500));
    }
    ::close(fd);
  });

  // the genuine host: a command every 20 ms, answering the chair's challenges
  std::atomic<std::uint64_t> host_sent{0};
  std::thread host_thread([&] {
    Frame f;
    OpenResult r{};
    while (!done.load()) {
      host_sent += host->send(CommandPayload{0.3, 0.0}) ? 1 : 0;
      for (int i = 0; i < 64 && host->receive(&f, &r); ++i) {
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
  });

  // the loop, in its own SCHED_FIFO thread where permitted
  LoopStats stats;
  std::uint64_t applied = 0;
  std::thread loop([&] {
    setup_realtime(80);
    Rig rig;
    rig.sim.inputs().automatic = true;
    const std::atomic<bool> stop{false};
    double t0 = -1.0;
    run_fixed_rate(
        rig.controller.period_s(), 300, stop,
        [&](double t) {
          if (t0 < 0.0) t0 = t - rig.controller.period_s();
          const MotionCommand* cmd = link.poll(t - t0);
          rig.step_at(t - t0, cmd);
        },
        &stats);
    applied = rig.controller.supervisor().counters().automatic_commands_applied;
  });
  loop.join();
  done.store(true);
  flooder.join();
  host_thread.join();

  const SessionCounters& c = link.endpoint().session().counters();
  std::printf(
      "[figures] flood: %llu garbage datagrams in %.2f s (%.0f /s); %llu cycles, %llu deadline "
      "misses, wake-up jitter p99 %.1f us, max %.1f us; rejected by the session %llu, dropped by "
      "the kernel %llu, accepted %llu (all from the genuine host), %llu "
      "periods driven by them\n",
      static_cast<unsigned long long>(flooded), stats.cycles * 0.005,
      static_cast<double>(flooded) / (stats.cycles * 0.005),
      static_cast<unsigned long long>(stats.cycles),
      static_cast<unsigned long long>(stats.deadline_misses), stats.jitter.quantile_s(0.99) * 1e6,
      stats.jitter.max_s() * 1e6, static_cast<unsigned long long>(c.rejected_parse),
      static_cast<unsigned long long>(flooded > c.rejected_parse ? flooded - c.rejected_parse : 0),
      static_cast<unsigned long long>(c.accepted), static_cast<unsigned long long>(applied));
  EXPECT_EQ(stats.deadline_misses, 0u);
  EXPECT_GT(flooded, 100000u);
  EXPECT_GT(c.rejected_parse, 10000u);
  EXPECT_LE(c.accepted, host_sent.load());
  EXPECT_GT(applied, 0u);
}

}  // namespace
}  // namespace wheeltwin::runtime
