// Jerk-limited rest-to-rest profiles: limits, caps, consistency of the derivatives, errors.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "wheeltwin/control/trajectory/speed_profile.hpp"
#include "wheeltwin/testing/tolerance.hpp"

namespace wc = wheeltwin::control;
namespace wt = wheeltwin::testing;

namespace {

wc::SpeedProfile plan(double length, const std::vector<double>& caps, const wc::MotionLimits& l,
                      double quantum = 0.0) {
  auto p = wc::SpeedProfile::plan(length, caps, l, quantum);
  EXPECT_TRUE(p.ok()) << (p.ok() ? "" : p.error().message());
  return std::move(p).value();
}

// true when [t - h, t + h] contains a jerk knot
bool near_knot(const wc::SpeedProfile& p, double t, double h) {
  const auto& k = p.knot_times_s();
  const auto it = std::lower_bound(k.begin(), k.end(), t - h);
  return it != k.end() && *it <= t + h;
}

}  // namespace

TEST(SpeedProfile, LongRunReachesCruiseAndStopsExactlyAtTheEnd) {
  const wc::MotionLimits lim{1.0, 1.0, 2.0};
  const wc::SpeedProfile p = plan(10.0, {}, lim);
  // accelerating s-curve: 0.5 s jerk, 0.5 s constant, 0.5 s jerk; distance 0.75 m each way
  EXPECT_WITHIN(p.duration_s(), 1.5 + 8.5 + 1.5, wt::absolute(1e-9));
  EXPECT_WITHIN(p.at(5.0).v, 1.0, wt::absolute(1e-12));
  EXPECT_WITHIN(p.at(p.duration_s()).q, 10.0, wt::absolute(1e-9));
  EXPECT_WITHIN(p.at(p.duration_s() - 1e-9).v, 0.0, wt::absolute(1e-6));
  // 0.25 s into the constant-acceleration piece: j Tj^3 / 6 + v1 u + a u^2 / 2
  EXPECT_WITHIN(p.at(0.75).q, 2.0 * 0.125 / 6.0 + 0.25 * 0.25 + 0.5 * 0.25 * 0.25,
                wt::absolute(1e-12));
  EXPECT_WITHIN(p.at(0.75).v, 0.25 + 0.25, wt::absolute(1e-12));
}

TEST(SpeedProfile, ShortRunLowersThePeakToFitAndKeepsEveryLimit) {
  const wc::MotionLimits lim{1.0, 1.0, 2.0};
  for (double length : {0.05, 0.3, 1.0, 1.49}) {
    const wc::SpeedProfile p = plan(length, {}, lim);
    double vmax = 0.0;
    for (double t = 0.0; t <= p.duration_s(); t += 1e-3) {
      const wc::ProfileSample s = p.at(t);
      vmax = std::max(vmax, s.v);
      EXPECT_LE(s.v, lim.v_max + 1e-12);
      EXPECT_LE(std::abs(s.a), lim.a_max + 1e-12);
      EXPECT_LE(std::abs(s.jerk), lim.j_max + 1e-12);
      EXPECT_GE(s.v, -1e-12);
    }
    EXPECT_LT(vmax, lim.v_max) << "length " << length;
    EXPECT_WITHIN(p.at(p.duration_s()).q, length, wt::absolute(1e-9));
  }
}

TEST(SpeedProfile, RateStaysBelowEveryCellCap) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(0.2, 1.2);
  for (int n = 0; n < 10; ++n) {
    std::vector<double> caps(80);
    // slowly varying caps with some sharp dips
    for (std::size_t i = 0; i < caps.size(); ++i) caps[i] = u(rng);
    const double length = 8.0;
    const wc::MotionLimits lim{1.0, 0.8, 1.5};
    const wc::SpeedProfile p = plan(length, caps, lim, 0.05);
    for (double t = 0.0; t <= p.duration_s(); t += 2e-3) {
      const wc::ProfileSample s = p.at(t);
      const auto cell = std::min(caps.size() - 1, static_cast<std::size_t>(s.q / 0.1));
      EXPECT_LE(s.v, caps[cell] + 1e-9) << "t " << t << " q " << s.q;
      EXPECT_LE(std::abs(s.a), lim.a_max + 1e-12);
      EXPECT_LE(std::abs(s.jerk), lim.j_max + 1e-12);
    }
    EXPECT_WITHIN(p.at(p.duration_s()).q, length, wt::absolute(1e-9));
  }
}

TEST(SpeedProfile, DerivativesMatchCentralDifferences) {
  const wc::MotionLimits lim{1.0, 1.0, 2.0};
  const wc::SpeedProfile p = plan(6.0, {1.0, 0.4, 0.4, 1.0, 1.0, 0.6}, lim);
  const double h = 1e-5;
  int checked = 0;
  for (double t = 0.01; t < p.duration_s(); t += 0.013) {
    if (near_knot(p, t, 2 * h)) continue;
    const wc::ProfileSample m = p.at(t - h), c = p.at(t), q = p.at(t + h);
    EXPECT_WITHIN((q.q - m.q) / (2 * h), c.v, wt::absolute(1e-8));
    EXPECT_WITHIN((q.v - m.v) / (2 * h), c.a, wt::absolute(1e-7));
    EXPECT_WITHIN((q.a - m.a) / (2 * h), c.jerk, wt::absolute(1e-6));
    ++checked;
  }
  EXPECT_GT(checked, 100);
}

TEST(SpeedProfile, InfeasibleLimitsAreErrors) {
  const wc::MotionLimits ok{1.0, 1.0, 2.0};
  EXPECT_FALSE(wc::SpeedProfile::plan(0.0, {}, ok, 0.0).ok());
  EXPECT_FALSE(wc::SpeedProfile::plan(1.0, {}, {0.0, 1.0, 2.0}, 0.0).ok());
  EXPECT_FALSE(wc::SpeedProfile::plan(1.0, {}, {1.0, -1.0, 2.0}, 0.0).ok());
  EXPECT_FALSE(wc::SpeedProfile::plan(1.0, {}, {1.0, 1.0, NAN}, 0.0).ok());
  EXPECT_FALSE(wc::SpeedProfile::plan(1.0, {1.0, 0.0}, ok, 0.0).ok());
  const auto e = wc::SpeedProfile::plan(1.0, {}, {1.0, 0.0, 2.0}, 0.0);
  ASSERT_FALSE(e.ok());
  EXPECT_NE(e.error().rule.find("a_max"), std::string::npos) << e.error().rule;
}
