// Bezier chains: joins, headings, arc length, derivatives, and the set-up rules.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include "test_trajectory_fixtures.hpp"
#include "wheeltwin/control/trajectory/bezier_path.hpp"
#include "wheeltwin/testing/tolerance.hpp"

namespace wc = wheeltwin::control;
namespace wt = wheeltwin::testing;

namespace {

wc::BezierPath build(const std::vector<wc::Waypoint>& w) {
  auto p = wc::BezierPath::from_waypoints(w);
  EXPECT_TRUE(p.ok()) << (p.ok() ? "" : p.error().message());
  return std::move(p).value();
}

// independent arc length: a fine polyline in k
double polyline_length(const wc::CubicBezier& b, double k0, double k1, int n = 20000) {
  double L = 0.0;
  Eigen::Vector2d prev = b.point(k0);
  for (int i = 1; i <= n; ++i) {
    const Eigen::Vector2d q = b.point(k0 + (k1 - k0) * i / n);
    L += (q - prev).norm();
    prev = q;
  }
  return L;
}

double std_dev(const std::vector<double>& v) {
  double m = 0.0;
  for (double x : v) m += x / static_cast<double>(v.size());
  double s = 0.0;
  for (double x : v) s += (x - m) * (x - m);
  return std::sqrt(s / static_cast<double>(v.size() - 1));
}

}  // namespace

TEST(BezierPath, WaypointChainIsContinuousInPositionAndTangentAtEveryJoin) {
  for (int n = 0; n < wt::random_path_count(); ++n) {
    const auto w = wt::random_waypoints(100 + n);
    auto built = wc::BezierPath::from_waypoints(w);
    ASSERT_TRUE(built.ok()) << built.error().message();
    const wc::BezierPath& path = built.value();
    for (std::size_t i = 1; i < path.segment_count(); ++i) {
      const double s = path.segment_start_s(i);
      const wc::PathPoint before = path.at(s - 1e-9), after = path.at(s + 1e-9);
      EXPECT_WITHIN((before.p_m - after.p_m).norm(), 0.0, wt::absolute(1e-8));
      EXPECT_WITHIN(after.heading_rad - before.heading_rad, 0.0, wt::absolute(1e-7));
      // G2 where the waypoint asks for a curvature
      if (w[i].curvature_1pm) {
        EXPECT_WITHIN(before.curvature_1pm, *w[i].curvature_1pm, wt::absolute(1e-6));
        EXPECT_WITHIN(after.curvature_1pm, *w[i].curvature_1pm, wt::absolute(1e-6));
      }
    }
  }
}

TEST(BezierPath, PassesEveryWaypointWithItsHeading) {
  for (int n = 0; n < wt::random_path_count(); ++n) {
    const auto w = wt::random_waypoints(200 + n);
    const wc::BezierPath path = build(w);
    for (std::size_t i = 0; i < w.size(); ++i) {
      const double s = path.segment_start_s(i);
      const wc::PathPoint p = path.at(s);
      EXPECT_WITHIN(p.p_m.x(), w[i].x_m, wt::absolute(1e-9));
      EXPECT_WITHIN(p.p_m.y(), w[i].y_m, wt::absolute(1e-9));
      EXPECT_WITHIN(std::remainder(p.heading_rad - w[i].heading_rad, 2.0 * wt::kPi), 0.0,
                    wt::absolute(1e-9));
    }
  }
}

TEST(BezierPath, StartAndEndHeadingsRoundTripThroughControlLegs) {
  // headings -> control points -> path -> headings, for a range of headings
  for (double h0 = -3.0; h0 <= 3.0; h0 += 0.75) {
    const double h1 = h0 + 0.6;
    const Eigen::Vector2d p0(1.0, 2.0),
        p3 = p0 + 2.0 * Eigen::Vector2d(std::cos(h0 + 0.3), std::sin(h0 + 0.3));
    const std::vector<Eigen::Vector2d> cp = {
        p0, p0 + 0.7 * Eigen::Vector2d(std::cos(h0), std::sin(h0)),
        p3 - 0.5 * Eigen::Vector2d(std::cos(h1), std::sin(h1)), p3};
    auto path = wc::BezierPath::from_control_points(cp, wc::Continuity::kG1);
    ASSERT_TRUE(path.ok()) << path.error().message();
    const wc::PathPoint a = path.value().at(0.0), b = path.value().at(path.value().length_m());
    EXPECT_WITHIN(std::remainder(a.heading_rad - h0, 2.0 * wt::kPi), 0.0, wt::absolute(1e-12));
    EXPECT_WITHIN(std::remainder(b.heading_rad - h1, 2.0 * wt::kPi), 0.0, wt::absolute(1e-12));
  }
}

TEST(BezierPath, ArcLengthMatchesAFinePolyline) {
  for (int n = 0; n < wt::random_path_count(); ++n) {
    const wc::BezierPath path = build(wt::random_waypoints(300 + n));
    for (std::size_t i = 0; i < path.segment_count(); ++i) {
      const double L = path.segment_start_s(i + 1) - path.segment_start_s(i);
      EXPECT_WITHIN(L, polyline_length(path.segment(i), 0.0, 1.0), wt::absolute(1e-6));
      // an interior point: the arc length from the segment start to k(s) is s
      const double s = path.segment_start_s(i) + 0.37 * L;
      const wc::PathPoint p = path.at(s);
      EXPECT_WITHIN(polyline_length(path.segment(i), 0.0, p.k), 0.37 * L, wt::absolute(1e-6));
    }
  }
}

TEST(BezierPath, ArcLengthParameterisationEqualisesSegmentsAsInTheDissertation) {
  // dissertation fig. 7.10: 20 segments, std 0.1463 (even k), 0.0869 (cubic interpolator),
  // 0.001555 m (rk4 arc length); segment lengths are the chords between consecutive points
  auto built = wc::BezierPath::from_control_points(wt::dissertation_curve(), wc::Continuity::kG1);
  ASSERT_TRUE(built.ok()) << built.error().message();
  const wc::BezierPath& path = built.value();
  const wc::CubicBezier& b = path.segment(0);
  const int N = 20;
  const double L = path.length_m();

  // evenly spaced k
  std::vector<double> even, cubic, arc;
  for (int i = 0; i < N; ++i)
    even.push_back((b.point((i + 1.0) / N) - b.point(1.0 * i / N)).norm());

  // cubic interpolator: k(s) the cubic through (s(k_j), k_j) at k_j = 0, 1/3, 2/3, 1
  const double kj[4] = {0.0, 1.0 / 3.0, 2.0 / 3.0, 1.0};
  double sj[4];
  for (int j = 0; j < 4; ++j) sj[j] = polyline_length(b, 0.0, kj[j]);
  const auto k_cubic = [&](double s) {
    double k = 0.0;
    for (int j = 0; j < 4; ++j) {
      double w = 1.0;
      for (int m = 0; m < 4; ++m)
        if (m != j) w *= (s - sj[m]) / (sj[j] - sj[m]);
      k += w * kj[j];
    }
    return k;
  };
  for (int i = 0; i < N; ++i)
    cubic.push_back((b.point(k_cubic(L * (i + 1) / N)) - b.point(k_cubic(L * i / N))).norm());

  // the arc-length table
  for (int i = 0; i < N; ++i)
    arc.push_back((path.at(L * (i + 1) / N).p_m - path.at(L * i / N).p_m).norm());

  // equal arcs: the chords differ only by curvature, 2/kappa sin(kappa ds / 2)
  std::vector<double> exact_chord;
  for (int i = 0; i < N; ++i) {
    const double s0 = L * i / N, s1 = L * (i + 1) / N;
    double lo = 0.0, hi = 1.0, k0 = 0.0, k1 = 0.0;
    for (double target : {s0, s1}) {
      lo = 0.0;
      hi = 1.0;
      for (int it = 0; it < 60; ++it) {
        const double mid = 0.5 * (lo + hi);
        (polyline_length(b, 0.0, mid, 4000) < target ? lo : hi) = mid;
      }
      (target == s0 ? k0 : k1) = 0.5 * (lo + hi);
    }
    exact_chord.push_back((b.point(k1) - b.point(k0)).norm());
  }

  // coarse rk4, one step of L / N per segment (no table), as a plain integration would do
  std::vector<double> coarse;
  {
    const double h = L / N;
    const auto f = [&](double k) { return 1.0 / b.d1(std::clamp(k, 0.0, 1.0)).norm(); };
    double k = 0.0;
    for (int i = 0; i < N; ++i) {
      const double f1 = f(k), f2 = f(k + 0.5 * h * f1), f3 = f(k + 0.5 * h * f2),
                   f4 = f(k + h * f3);
      const double k_next = k + h / 6.0 * (f1 + 2.0 * f2 + 2.0 * f3 + f4);
      coarse.push_back((b.point(std::min(k_next, 1.0)) - b.point(k)).norm());
      k = k_next;
    }
  }

  // the arcs themselves are equal
  std::vector<double> arc_len;
  for (int i = 0; i < N; ++i)
    arc_len.push_back(polyline_length(b, path.at(L * i / N).k, path.at(L * (i + 1) / N).k));

  std::printf(
      "segment length std [m]: even k %.4f, cubic interpolator %.4f, arc length %.6f "
      "(chords of exactly equal arcs %.6f; arc lengths %.2e; coarse rk4 %.6f); mean %.4f m\n",
      std_dev(even), std_dev(cubic), std_dev(arc), std_dev(exact_chord), std_dev(arc_len),
      std_dev(coarse), L / N);
  EXPECT_WITHIN(std_dev(even), 0.1463, wt::absolute(0.005));
  EXPECT_WITHIN(std_dev(cubic), 0.0869, wt::absolute(0.005));
  EXPECT_LT(std_dev(arc), 0.005);
  EXPECT_LT(std_dev(arc_len), 1e-6);
  for (int i = 0; i < N; ++i) EXPECT_WITHIN(arc[i], exact_chord[i], wt::absolute(1e-6));
}

TEST(BezierPath, HeadingAndCurvatureDerivativesMatchCentralDifferencesInS) {
  // richardson-extrapolated central differences (error O(h^4)) of f along s
  const auto fd = [](const wc::BezierPath& path, double s, double h, auto f) {
    const auto d = [&](double hh) { return (f(path.at(s + hh)) - f(path.at(s - hh))) / (2 * hh); };
    return (4.0 * d(0.5 * h) - d(h)) / 3.0;
  };
  for (int n = 0; n < wt::random_path_count(); ++n) {
    const wc::BezierPath path = build(wt::random_waypoints(400 + n));
    const double h = 1e-4;
    for (double s = 0.05; s < path.length_m() - 0.05; s += 0.137) {
      if (path.segment_at(s - 2 * h) != path.segment_at(s + 2 * h)) continue;
      const wc::PathPoint c = path.at(s);
      // d heading / ds = kappa, d position / ds = unit tangent
      EXPECT_WITHIN(fd(path, s, h, [](const wc::PathPoint& p) { return p.heading_rad; }),
                    c.curvature_1pm, (wt::Tolerance{1e-6, 1e-6}));
      const Eigen::Vector2d dp((path.at(s + h).p_m - path.at(s - h).p_m) / (2 * h));
      EXPECT_WITHIN(dp.norm(), 1.0, wt::absolute(1e-6 + h * h * c.curvature_1pm * c.curvature_1pm));
      EXPECT_WITHIN(fd(path, s, h, [](const wc::PathPoint& p) { return p.curvature_1pm; }),
                    c.dcurvature_ds_1pm2, (wt::Tolerance{1e-5, 1e-5}));
      EXPECT_WITHIN(fd(path, s, h, [](const wc::PathPoint& p) { return p.dcurvature_ds_1pm2; }),
                    c.d2curvature_ds2_1pm3, (wt::Tolerance{1e-4, 1e-5}));
    }
  }
}

TEST(BezierPath, CoincidentWaypointsAreRejectedNamingTheSegment) {
  auto p = wc::BezierPath::from_waypoints({wt::wp(0, 0, 0), wt::wp(2, 0, 0), wt::wp(2, 0, 0.3)});
  ASSERT_FALSE(p.ok());
  EXPECT_EQ(p.error().segment, 1);
  EXPECT_NE(p.error().rule.find("coincide"), std::string::npos) << p.error().rule;
}

TEST(BezierPath, HeadingThePathCannotTakeIsRejectedNamingTheSegment) {
  // waypoint 1 faces back towards waypoint 0 when the chord to waypoint 2 points ahead
  auto p = wc::BezierPath::from_waypoints({wt::wp(0, 0, 0), wt::wp(2, 0, 0), wt::wp(4, 0.5, 3.0)});
  ASSERT_FALSE(p.ok());
  EXPECT_EQ(p.error().segment, 1);
  EXPECT_NE(p.error().rule.find("off the chord"), std::string::npos) << p.error().rule;
}

TEST(BezierPath, BrokenJoinsAreRejectedWithTheirRule) {
  using V = Eigen::Vector2d;
  // a kink: the second segment leaves at 90 deg to the first's arrival
  auto kink = wc::BezierPath::from_control_points(
      {V(0, 0), V(1, 0), V(2, 0), V(3, 0), V(3, 1), V(3, 2), V(3, 3)}, wc::Continuity::kG1);
  ASSERT_FALSE(kink.ok());
  EXPECT_EQ(kink.error().segment, 1);
  EXPECT_NE(kink.error().rule.find("G1"), std::string::npos) << kink.error().rule;

  // tangent continuous but curvature jumps from 0 to non-zero: fine for G1, not for G2
  const std::vector<V> cp = {V(0, 0), V(1, 0), V(2, 0), V(3, 0), V(4, 0), V(5, 1), V(5, 2)};
  EXPECT_TRUE(wc::BezierPath::from_control_points(cp, wc::Continuity::kG1).ok());
  auto g2 = wc::BezierPath::from_control_points(cp, wc::Continuity::kG2);
  ASSERT_FALSE(g2.ok());
  EXPECT_EQ(g2.error().segment, 1);
  EXPECT_NE(g2.error().rule.find("G2"), std::string::npos) << g2.error().rule;

  // a zero-length control leg leaves the heading undefined
  auto leg = wc::BezierPath::from_control_points({V(0, 0), V(0, 0), V(2, 1), V(3, 1)},
                                                 wc::Continuity::kG1);
  ASSERT_FALSE(leg.ok());
  EXPECT_EQ(leg.error().segment, 0);
  EXPECT_NE(leg.error().rule.find("zero-length"), std::string::npos) << leg.error().rule;

  // a cusp: the curve stops and reverses
  auto cusp = wc::BezierPath::from_control_points({V(0, 0), V(2, 1), V(0, 1), V(2, 0)},
                                                  wc::Continuity::kG1);
  ASSERT_FALSE(cusp.ok());
  EXPECT_EQ(cusp.error().segment, 0);
  EXPECT_NE(cusp.error().rule.find("cusp"), std::string::npos) << cusp.error().rule;
}

TEST(BezierPath, WaypointsDrawnForTheCentreOfMassShiftBackAlongTheHeading) {
  const double d = 0.2;
  const std::vector<wc::Waypoint> com = {wt::wp(0, 0, 0.3), wt::wp(2, 1, 1.2)};
  const auto axle = wc::axle_waypoints_from_com(com, d);
  for (std::size_t i = 0; i < com.size(); ++i) {
    // C = P + d (cos th, sin th) with the kept heading
    EXPECT_WITHIN(axle[i].x_m + d * std::cos(axle[i].heading_rad), com[i].x_m, wt::absolute(1e-15));
    EXPECT_WITHIN(axle[i].y_m + d * std::sin(axle[i].heading_rad), com[i].y_m, wt::absolute(1e-15));
    EXPECT_EQ(axle[i].heading_rad, com[i].heading_rad);
  }
}
