// Command faults, the e-stop and the blocked fan on synthetic periods; the composed hook:
// nullptr for no faults, bit-identical per seed, no heap allocation in apply().
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

#include "fault_io.hpp"
#include "wheeltwin/faults/fault_injector.hpp"
#include "wheeltwin/testing/alloc_counter.hpp"
#include "wheeltwin/testing/tolerance.hpp"

namespace wheeltwin::faults::test {
namespace {

bool open(long k) {
  return k >= 100 && k < 300;  // 0.5 s to 1.5 s at 200 Hz
}

TEST(CommandFaults, OffLosesEveryCommandWhileOpen) {
  auto hook = make_fault_hook({spec("command", "off", 0.5, 1.0)}, 1);
  for (long k = 0; k < 400; ++k) {
    SyntheticPeriod p(k);
    hook->apply(p.io);
    EXPECT_EQ(p.command_sent, !open(k)) << k;
  }
}

TEST(CommandFaults, DelayedDeliversWhatWasSentDelayEarlier) {
  // 0.2 s = 40 periods: the command arriving at period k is the one sent at k - 40; the
  // first 40 periods after the onset nothing arrives (what was sent before went through)
  auto hook = make_fault_hook({spec("command", "delayed", 0.5, 1.0, {{"delay_s", 0.2}})}, 1);
  for (long k = 0; k < 400; ++k) {
    SyntheticPeriod p(k);
    hook->apply(p.io);
    if (!open(k)) {
      EXPECT_TRUE(p.command_sent);
      EXPECT_EQ(p.command.id, static_cast<std::uint64_t>(k) + 1);
      continue;
    }
    if (k < 140) {
      EXPECT_FALSE(p.command_sent) << k;
      continue;
    }
    ASSERT_TRUE(p.command_sent) << k;
    EXPECT_EQ(p.command.id, static_cast<std::uint64_t>(k - 40) + 1) << k;
    EXPECT_WITHIN(p.command.v_mps, 0.5 + (k - 40) * kPeriod_s, wheeltwin::testing::absolute(1e-12));
    EXPECT_EQ(p.command.received_t_s, p.io.t_s);  // it arrives now
  }
}

TEST(CommandFaults, DelayedLossesStayLost) {
  // the host's own losses travel through the delay line too
  auto hook = make_fault_hook({spec("command", "delayed", 0.0, 10.0, {{"delay_s", 0.05}})}, 1);
  for (long k = 0; k < 100; ++k) {
    SyntheticPeriod p(k);
    p.command_sent = k % 2 == 0;
    hook->apply(p.io);
    EXPECT_EQ(p.command_sent, k >= 10 && (k - 10) % 2 == 0) << k;
  }
}

TEST(CommandFaults, GarbageStaysWithinItsBoundsAndNonFiniteIsNan) {
  auto garbage = make_fault_hook(
      {spec("command", "garbage", 0.5, 1.0, {{"max_v_mps", 2.0}, {"max_w_radps", 1.0}})}, 3);
  auto nonfinite = make_fault_hook({spec("command", "non_finite", 0.5, 1.0)}, 3);
  double min_v = 0.0, max_v = 0.0;
  for (long k = 0; k < 400; ++k) {
    SyntheticPeriod p(k), q(k);
    garbage->apply(p.io);
    nonfinite->apply(q.io);
    EXPECT_TRUE(p.command_sent);
    EXPECT_EQ(std::isnan(q.command.v_mps), open(k));
    if (!open(k)) {
      EXPECT_EQ(p.command.v_mps, 0.5 + k * kPeriod_s);
      continue;
    }
    EXPECT_LE(std::abs(p.command.v_mps), 2.0);
    EXPECT_LE(std::abs(p.command.w_radps), 1.0);
    min_v = std::min(min_v, p.command.v_mps);
    max_v = std::max(max_v, p.command.v_mps);
  }
  // 200 uniform draws on [-2, 2] reach beyond +-1.5 with probability 1 - 0.875^200
  EXPECT_LT(min_v, -1.5);
  EXPECT_GT(max_v, 1.5);
}

TEST(LocalInputFaults, EstopPressedWhileOpen) {
  auto hook = make_fault_hook({spec("estop", "pressed", 0.5, 1.0)}, 1);
  for (long k = 0; k < 400; ++k) {
    SyntheticPeriod p(k);
    hook->apply(p.io);
    EXPECT_EQ(p.sample.safety.estop, open(k)) << k;
  }
}

TEST(LocalInputFaults, BlockedFansMultiplyTheThermalGainEachPeriod) {
  auto hook = make_fault_hook({spec("motor", "fan_blocked", 0.5, 1.0, {{"gain_scale", 4.0}}),
                               spec("motor", "fan_blocked", 1.0, 10.0, {{"gain_scale", 2.5}})},
                              1);
  for (long k = 0; k < 400; ++k) {
    SyntheticPeriod p(k);
    p.thermal_gain_scale = 123.0;  // whatever the loop left: the hook sets the period's factor
    hook->apply(p.io);
    const double want = (open(k) ? 4.0 : 1.0) * (k >= 200 ? 2.5 : 1.0);
    EXPECT_EQ(p.thermal_gain_scale, want) << k;
  }
}

TEST(FaultInjector, NoFaultsMeansNoHook) {
  EXPECT_EQ(make_fault_hook({}, 1), nullptr);
}

// every kind of every target at once
std::vector<scenario::FaultSpec> every_kind() {
  std::vector<scenario::FaultSpec> all;
  for (const char* t : {"encoder", "ahrs", "range", "temperature"}) {
    for (const char* k : {"off", "stuck", "wrong", "slow", "delayed", "intermittent", "garbage"}) {
      all.push_back(spec(t, k, 0.2, 0.5,
                         {{"scale", 2.0},
                          {"offset", 0.1},
                          {"rate_hz", 20.0},
                          {"delay_s", 0.05},
                          {"off_probability", 0.5}}));
    }
  }
  for (const char* k : {"off", "delayed", "garbage", "non_finite"})
    all.push_back(
        spec("command", k, 0.3, 0.5, {{"delay_s", 0.1}, {"max_v_mps", 3.0}, {"max_w_radps", 3.0}}));
  all.push_back(spec("estop", "pressed", 0.6, 0.1));
  all.push_back(spec("motor", "fan_blocked", 0.1, 1.0, {{"gain_scale", 5.0}}));
  return all;
}

TEST(FaultInjector, ApplyAllocatesNothing) {
  auto hook = make_fault_hook(every_kind(), 42);
  std::vector<std::unique_ptr<SyntheticPeriod>> periods;
  for (long k = 0; k < 300; ++k) periods.push_back(std::make_unique<SyntheticPeriod>(k));
  wheeltwin::testing::AllocationCounter counter;
  for (auto& p : periods) hook->apply(p->io);
  EXPECT_EQ(counter.count(), 0u);
}

TEST(FaultInjector, SameSeedSameFaultsBitForBit) {
  auto trace = [](std::uint64_t seed) {
    auto hook = make_fault_hook(every_kind(), seed);
    std::vector<double> out;
    for (long k = 0; k < 300; ++k) {
      SyntheticPeriod p(k);
      hook->apply(p.io);
      const auto& m = p.sample.meas;
      for (double v : {m.wheel_angle_rad[0], m.wheel_speed_radps[1], m.gyro_body_radps[2],
                       m.rpy_rad[0], p.sample.safety.range_m[3], p.sample.safety.motor_temp_C[0],
                       p.command.v_mps, p.command.w_radps, p.thermal_gain_scale})
        out.push_back(v);
    }
    return out;
  };
  const auto a = trace(42), b = trace(42), c = trace(43);
  ASSERT_EQ(a.size(), b.size());
  EXPECT_EQ(0, std::memcmp(a.data(), b.data(), a.size() * sizeof(double)));
  EXPECT_NE(0, std::memcmp(a.data(), c.data(), a.size() * sizeof(double)));
}

}  // namespace
}  // namespace wheeltwin::faults::test
