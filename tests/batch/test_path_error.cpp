// The cross-track accumulator against closed forms: a chair a fixed distance beside a straight
// or circular reference, behind its clock or not, with a ring large or small.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <utility>

#include "wheeltwin/run/path_error.hpp"
#include "wheeltwin/testing/tolerance.hpp"

namespace wheeltwin::run {
namespace {

using wheeltwin::testing::absolute;

TEST(PathError, AChairBesideAStraightPathIsItsOffsetAwayBehindItsClockOrOnIt) {
  // a ring that holds the whole window measures a chair 3 s behind; a ring of 50 rows (cut
  // window) still measures one on its clock
  for (const auto& [capacity, lag_s] :
       {std::pair{std::size_t{40000}, 3.0}, {std::size_t{50}, 0.0}}) {
    PathErrorAccumulator acc(30.0, 2.0);
    acc.reserve(capacity);
    // the reference along x at 1 m/s; the chair 0.2 m to its left
    for (int i = 0; i <= 6000; ++i) {
      const double t = 0.01 * i;
      acc.add(t, {t, 0.0}, {std::max(0.0, t - lag_s), 0.2});
    }
    EXPECT_WITHIN(acc.max_m(), 0.2, absolute(1e-12)) << capacity;
    EXPECT_WITHIN(acc.rms_m(), 0.2, absolute(1e-12)) << capacity;
    EXPECT_EQ(acc.counted(), 6001u);
  }
}

TEST(PathError, AChairLaggingOnACircleIsMeasuredRadiallyNotAlongTheClock) {
  // radius 2 m at 0.5 rad/s; the chair on radius 2.1 m, 4 s (2 rad) behind the reference
  PathErrorAccumulator acc(30.0, 2.0, 10.0);
  acc.reserve(40000);
  for (int i = 0; i <= 3000; ++i) {
    const double t = 0.01 * i, a = 0.5 * t, b = 0.5 * std::max(0.0, t - 4.0);
    acc.add(t, {2.0 * std::cos(a), 2.0 * std::sin(a)}, {2.1 * std::cos(b), 2.1 * std::sin(b)});
  }
  // the chord polyline of the 5 mrad steps lies within 2 (1 - cos 2.5e-3) = 6.25e-6 m of the arc
  EXPECT_WITHIN(acc.max_m(), 0.1, absolute(1e-5));
  EXPECT_WITHIN(acc.rms_m(), 0.1, absolute(1e-5));
  EXPECT_EQ(acc.counted(), 2001u);  // from 10 s on
}

}  // namespace
}  // namespace wheeltwin::run
