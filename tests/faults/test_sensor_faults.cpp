// Each sensor fault kind does what its definition says, on synthetic periods at 200 Hz.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "fault_io.hpp"
#include "wheeltwin/faults/fault_injector.hpp"
#include "wheeltwin/faults/sensor_faults.hpp"
#include "wheeltwin/testing/tolerance.hpp"

namespace wheeltwin::faults::test {
namespace {

using wheeltwin::testing::absolute;

// runs one hook over periods [0, n) and calls check(k, period after the hook)
template <class F>
void run_periods(const std::vector<scenario::FaultSpec>& faults, long n, F check,
                 std::uint64_t seed = 1) {
  auto hook = make_fault_hook(faults, seed);
  ASSERT_NE(hook, nullptr);
  for (long k = 0; k < n; ++k) {
    SyntheticPeriod p(k);
    hook->apply(p.io);
    check(k, p);
  }
}

constexpr long kOnset = 100;  // periods: the faults below open at 0.5 s
constexpr long kEnd = 300;    // and close at 1.5 s

bool open(long k) {
  return k >= kOnset && k < kEnd;
}

TEST(SensorFaults, OffReadsNanOnlyWhileOpen) {
  run_periods({spec("encoder", "off", 0.5, 1.0)}, 400, [](long k, const SyntheticPeriod& p) {
    const double t = static_cast<double>(k) * kPeriod_s;
    for (int w = 0; w < 2; ++w) {
      EXPECT_EQ(std::isnan(p.sample.meas.wheel_angle_rad[w]), open(k)) << k;
      EXPECT_EQ(std::isnan(p.sample.meas.wheel_speed_radps[w]), open(k)) << k;
      if (!open(k)) {
        EXPECT_EQ(p.sample.meas.wheel_angle_rad[w], true_angle(w, t));
      }
    }
    EXPECT_FALSE(std::isnan(p.sample.meas.gyro_body_radps.z()));
  });
}

TEST(SensorFaults, StuckHoldsTheLastValueBeforeTheOnset) {
  const double held = true_angle(0, (kOnset - 1) * kPeriod_s);
  run_periods({spec("encoder", "stuck", 0.5, 1.0, {}, "right")}, 400,
              [held](long k, const SyntheticPeriod& p) {
                const double t = static_cast<double>(k) * kPeriod_s;
                EXPECT_EQ(p.sample.meas.wheel_angle_rad[0], open(k) ? held : true_angle(0, t)) << k;
                // the left wheel is another channel
                EXPECT_EQ(p.sample.meas.wheel_angle_rad[1], true_angle(1, t)) << k;
              });
}

TEST(SensorFaults, GarbageIsSeededUniformWithinTheChannelRange) {
  std::vector<double> first, again, other;
  auto collect = [](std::vector<double>& out) {
    return [&out](long k, const SyntheticPeriod& p) {
      if (!open(k)) return;
      for (int i = 0; i < 3; ++i) out.push_back(p.sample.meas.gyro_body_radps[i]);
      EXPECT_EQ(p.sample.meas.accel_body_mps2.z(), 9.81);  // not the gyro channel
    };
  };
  const auto f = spec("ahrs", "garbage", 0.5, 1.0, {}, "gyro");
  run_periods({f}, 400, collect(first), 7);
  run_periods({f}, 400, collect(again), 7);
  run_periods({f}, 400, collect(other), 8);
  ASSERT_EQ(first.size(), 600u);
  EXPECT_EQ(first, again);  // bit-identical per seed
  EXPECT_NE(first, other);
  double mean = 0.0;
  for (double v : first) {
    EXPECT_GE(v, -kGarbageGyro_radps);
    EXPECT_LT(v, kGarbageGyro_radps);
    mean += v / static_cast<double>(first.size());
  }
  // uniform on [-10, 10]: mean 0, standard error 10 / sqrt(3 * 600) = 0.24; 4 sigma
  EXPECT_WITHIN(mean, 0.0, absolute(4 * 0.24));
}

TEST(SensorFaults, GarbageHonoursAGivenRange) {
  run_periods({spec("range", "garbage", 0.5, 1.0, {{"min", 0.3}, {"max", 0.4}}, "2")}, 400,
              [](long k, const SyntheticPeriod& p) {
                const double r = p.sample.safety.range_m[2];
                if (open(k)) {
                  EXPECT_GE(r, 0.3);
                  EXPECT_LT(r, 0.4);
                } else {
                  EXPECT_EQ(r, 3.2);
                }
                EXPECT_EQ(p.sample.meas.range_m[2], r);  // both copies agree
                EXPECT_EQ(p.sample.safety.range_m[1], 3.1);
              });
}

TEST(SensorFaults, WrongScalesAndOffsets) {
  run_periods({spec("temperature", "wrong", 0.5, 1.0, {{"scale", 0.5}, {"offset", -3.0}})}, 400,
              [](long k, const SyntheticPeriod& p) {
                for (int w = 0; w < 2; ++w) {
                  const double truth = 30.0 + w;
                  EXPECT_EQ(p.sample.safety.motor_temp_C[w], open(k) ? 0.5 * truth - 3.0 : truth);
                }
              });
}

TEST(SensorFaults, SlowUpdatesAtItsRateAndHoldsBetween) {
  // 10 Hz at a 200 Hz loop: a new value every 20 periods, equal to the truth at that period
  run_periods({spec("ahrs", "slow", 0.5, 1.0, {{"rate_hz", 10.0}}, "attitude")}, 400,
              [](long k, const SyntheticPeriod& p) {
                const double yaw = p.sample.meas.rpy_rad.z();
                if (!open(k)) {
                  EXPECT_WITHIN(yaw, 0.1 * k * kPeriod_s, absolute(1e-15));
                  return;
                }
                const long updated = kOnset + (k - kOnset) / 20 * 20;
                EXPECT_WITHIN(yaw, 0.1 * updated * kPeriod_s, absolute(1e-15)) << k;
              });
}

TEST(SensorFaults, DelayedReportsTheValueOfDelayEarlier) {
  // delay 0.1 s = 20 periods; the time stamp stays current
  run_periods(
      {spec("encoder", "delayed", 0.5, 1.0, {{"delay_s", 0.1}})}, 400,
      [](long k, const SyntheticPeriod& p) {
        const double t = static_cast<double>(k) * kPeriod_s;
        const double seen = open(k) ? t - 0.1 : t;
        EXPECT_WITHIN(p.sample.meas.wheel_angle_rad[1], true_angle(1, seen), absolute(1e-12)) << k;
        EXPECT_EQ(p.sample.meas.t_s, t);
      });
}

TEST(SensorFaults, DelayedFromTheStartHoldsTheOldestSample) {
  run_periods(
      {spec("encoder", "delayed", 0.0, 1.0, {{"delay_s", 0.1}})}, 40,
      [](long k, const SyntheticPeriod& p) {
        const double seen = std::max(0.0, (static_cast<double>(k) - 20) * kPeriod_s);
        EXPECT_WITHIN(p.sample.meas.wheel_angle_rad[0], true_angle(0, seen), absolute(1e-12)) << k;
      });
}

TEST(SensorFaults, IntermittentDropsTheGivenFractionOfPeriodsSeeded) {
  constexpr long kN = 20000;
  const auto f = spec("encoder", "intermittent", 0.0, 1e9, {{"off_probability", 0.3}});
  std::vector<bool> dropped, again;
  for (auto* out : {&dropped, &again}) {
    run_periods({f}, kN, [out](long, const SyntheticPeriod& p) {
      const bool nan = std::isnan(p.sample.meas.wheel_angle_rad[0]);
      EXPECT_EQ(nan, std::isnan(p.sample.meas.wheel_speed_radps[1]));  // the whole channel
      out->push_back(nan);
    });
  }
  EXPECT_EQ(dropped, again);
  double fraction = 0.0;
  for (bool d : dropped) fraction += d ? 1.0 / kN : 0.0;
  // binomial: standard error sqrt(0.3 * 0.7 / 20000) = 0.0032; 4 sigma
  EXPECT_WITHIN(fraction, 0.3, absolute(4 * 0.0032));
}

TEST(SensorFaults, NoFreshSampleIsLeftAlone) {
  auto hook = make_fault_hook({spec("encoder", "off", 0.0, 1.0)}, 1);
  SyntheticPeriod p(3);
  p.sample_ok = false;
  hook->apply(p.io);
  EXPECT_FALSE(std::isnan(p.sample.meas.wheel_angle_rad[0]));
}

}  // namespace
}  // namespace wheeltwin::faults::test
