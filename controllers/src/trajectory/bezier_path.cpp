#include "wheeltwin/control/trajectory/bezier_path.hpp"

#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

namespace wheeltwin::control {

namespace {

constexpr double kPi = 3.14159265358979323846;

double cross(const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return a.x() * b.y() - a.y() * b.x();
}

double wrap_angle(double a) {
  return std::remainder(a, 2.0 * kPi);
}

std::string num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.4g", v);
  return buf;
}

// arc length of one segment between k0 and k1: 5-point Gauss-Legendre on equal panels
double arc_length(const CubicBezier& b, double k0, double k1, int panels) {
  static constexpr double x[5] = {0.0, -0.5384693101056831, 0.5384693101056831, -0.9061798459386640,
                                  0.9061798459386640};
  static constexpr double w[5] = {0.5688888888888889, 0.4786286704993665, 0.4786286704993665,
                                  0.2369268850561891, 0.2369268850561891};
  const double h = (k1 - k0) / panels;
  double sum = 0.0;
  for (int p = 0; p < panels; ++p) {
    const double mid = k0 + (p + 0.5) * h;
    for (int i = 0; i < 5; ++i) sum += w[i] * b.d1(mid + 0.5 * h * x[i]).norm();
  }
  return 0.5 * h * sum;
}

// dk/ds = 1 / |Q'(k)|, the arc-length ode
double dk_ds(const CubicBezier& b, double k) {
  return 1.0 / b.d1(std::clamp(k, 0.0, 1.0)).norm();
}

}  // namespace

Eigen::Vector2d CubicBezier::point(double k) const noexcept {
  const double u = 1.0 - k;
  return u * u * u * p[0] + 3.0 * u * u * k * p[1] + 3.0 * u * k * k * p[2] + k * k * k * p[3];
}

Eigen::Vector2d CubicBezier::d1(double k) const noexcept {
  const double u = 1.0 - k;
  return 3.0 * (u * u * (p[1] - p[0]) + 2.0 * u * k * (p[2] - p[1]) + k * k * (p[3] - p[2]));
}

Eigen::Vector2d CubicBezier::d2(double k) const noexcept {
  return 6.0 * ((1.0 - k) * (p[2] - 2.0 * p[1] + p[0]) + k * (p[3] - 2.0 * p[2] + p[1]));
}

Eigen::Vector2d CubicBezier::d3() const noexcept {
  return 6.0 * (p[3] - 3.0 * p[2] + 3.0 * p[1] - p[0]);
}

double CubicBezier::curvature(double k) const noexcept {
  const Eigen::Vector2d q1 = d1(k);
  const double D = q1.squaredNorm();
  return cross(q1, d2(k)) / (D * std::sqrt(D));
}

TrajectoryResult<BezierPath> BezierPath::from_control_points(
    const std::vector<Eigen::Vector2d>& points, Continuity continuity, const PathOptions& options) {
  if (points.size() < 4 || (points.size() - 1) % 3 != 0)
    return TrajectoryError{
        -1, "control points: need 3n + 1 points with n >= 1, got " + std::to_string(points.size())};
  std::vector<CubicBezier> segs((points.size() - 1) / 3);
  for (std::size_t i = 0; i < segs.size(); ++i)
    segs[i].p = {points[3 * i], points[3 * i + 1], points[3 * i + 2], points[3 * i + 3]};
  return from_segments(std::move(segs), continuity, options);
}

TrajectoryResult<BezierPath> BezierPath::from_waypoints(const std::vector<Waypoint>& waypoints,
                                                        const PathOptions& options) {
  if (waypoints.size() < 2)
    return TrajectoryError{-1,
                           "waypoints: need at least 2, got " + std::to_string(waypoints.size())};
  if (!(options.auto_leg_fraction > 0.0))
    return TrajectoryError{
        -1, "auto_leg_fraction = " + num(options.auto_leg_fraction) + ": must be > 0"};
  std::vector<CubicBezier> segs(waypoints.size() - 1);
  for (std::size_t i = 0; i + 1 < waypoints.size(); ++i) {
    const Waypoint& a = waypoints[i];
    const Waypoint& b = waypoints[i + 1];
    const int seg = static_cast<int>(i);
    const Eigen::Vector2d p0(a.x_m, a.y_m), p3(b.x_m, b.y_m);
    const Eigen::Vector2d t0(std::cos(a.heading_rad), std::sin(a.heading_rad));
    const Eigen::Vector2d t3(std::cos(b.heading_rad), std::sin(b.heading_rad));
    const Eigen::Vector2d c = p3 - p0;
    const double chord = c.norm();

    // geometry the segment cannot take
    if (!p0.allFinite() || !p3.allFinite() || !std::isfinite(a.heading_rad) ||
        !std::isfinite(b.heading_rad))
      return TrajectoryError{
          seg, "waypoint " + std::to_string(i) + " or " + std::to_string(i + 1) + " is not finite"};
    if (chord < 1e-6)
      return TrajectoryError{
          seg, "waypoints " + std::to_string(i) + " and " + std::to_string(i + 1) + " coincide"};
    const double off0 = std::acos(std::clamp(t0.dot(c) / chord, -1.0, 1.0));
    const double off3 = std::acos(std::clamp(t3.dot(c) / chord, -1.0, 1.0));
    if (off0 >= kPi / 2.0)
      return TrajectoryError{seg, "heading at waypoint " + std::to_string(i) + " is " +
                                      num(off0 * 180.0 / kPi) + " deg off the chord to waypoint " +
                                      std::to_string(i + 1) + ": must be < 90 deg"};
    if (off3 >= kPi / 2.0)
      return TrajectoryError{
          seg, "heading at waypoint " + std::to_string(i + 1) + " is " + num(off3 * 180.0 / kPi) +
                   " deg off the chord from waypoint " + std::to_string(i) + ": must be < 90 deg"};

    // leg lengths: given, automatic, or solved for the requested end curvatures
    double a0 = a.leg_out_m > 0.0 ? a.leg_out_m : options.auto_leg_fraction * chord;
    double a1 = b.leg_in_m > 0.0 ? b.leg_in_m : options.auto_leg_fraction * chord;
    if (a.curvature_1pm || b.curvature_1pm) {
      // kappa(0) = 2/3 cross(t0, c - a1 t3) / a0^2, kappa(1) = 2/3 cross(t3, a0 t0 - c) / a1^2
      const double A = cross(t0, c), B = cross(t0, t3), C = cross(t3, c);
      bool solved = false;
      for (int it = 0; it < 200 && !solved; ++it) {
        Eigen::Vector2d F = Eigen::Vector2d::Zero();
        Eigen::Matrix2d J = Eigen::Matrix2d::Zero();
        int rows = 0;
        if (a.curvature_1pm) {
          const double k0 = *a.curvature_1pm;
          F(rows) = 2.0 / 3.0 * (A - a1 * B) - k0 * a0 * a0;
          J.row(rows) << -2.0 * k0 * a0, -2.0 / 3.0 * B;
          ++rows;
        }
        if (b.curvature_1pm) {
          const double k1 = *b.curvature_1pm;
          F(rows) = 2.0 / 3.0 * (-a0 * B - C) - k1 * a1 * a1;
          J.row(rows) << -2.0 / 3.0 * B, -2.0 * k1 * a1;
          ++rows;
        }
        if (F.head(rows).norm() < 1e-12 * chord) {
          solved = true;
          break;
        }
        // newton step (minimum-norm when one curvature is given), halved to keep legs positive
        Eigen::Vector2d step;
        if (rows == 2) {
          if (std::abs(J.determinant()) < 1e-300) break;
          step = -J.inverse() * F;
        } else {
          const Eigen::Vector2d g = J.row(0).transpose();
          if (g.squaredNorm() < 1e-300) break;
          step = -F(0) / g.squaredNorm() * g;
        }
        double lambda = 1.0;
        while (lambda > 1e-6 &&
               (a0 + lambda * step(0) <= 1e-3 * chord || a1 + lambda * step(1) <= 1e-3 * chord))
          lambda *= 0.5;
        a0 += lambda * step(0);
        a1 += lambda * step(1);
      }
      if (!solved || a0 > 10.0 * chord || a1 > 10.0 * chord)
        return TrajectoryError{seg, "the curvature requested at waypoint " + std::to_string(i) +
                                        " or " + std::to_string(i + 1) +
                                        " cannot be met with positive control legs"};
    }
    segs[i].p = {p0, p0 + a0 * t0, p3 - a1 * t3, p3};
  }
  return from_segments(std::move(segs), Continuity::kG1, options);
}

TrajectoryResult<BezierPath> BezierPath::from_segments(std::vector<CubicBezier> segments,
                                                       Continuity continuity,
                                                       const PathOptions& options) {
  if (!(options.table_step_m > 0.0))
    return TrajectoryError{-1, "table_step_m = " + num(options.table_step_m) + ": must be > 0"};
  BezierPath path;
  path.segs_ = std::move(segments);
  const std::size_t n = path.segs_.size();

  // per-segment rules: finite points, non-zero legs, no cusp, no kink
  for (std::size_t i = 0; i < n; ++i) {
    const CubicBezier& b = path.segs_[i];
    const int seg = static_cast<int>(i);
    for (const auto& q : b.p)
      if (!q.allFinite()) return TrajectoryError{seg, "control point is not finite"};
    const double scale =
        (b.p[1] - b.p[0]).norm() + (b.p[2] - b.p[1]).norm() + (b.p[3] - b.p[2]).norm();
    if ((b.p[1] - b.p[0]).norm() < 1e-9 * std::max(scale, 1e-3) ||
        (b.p[3] - b.p[2]).norm() < 1e-9 * std::max(scale, 1e-3))
      return TrajectoryError{seg, "zero-length control leg: the end heading is undefined"};
    for (int j = 0; j <= 256; ++j) {
      const double k = j / 256.0;
      if (b.d1(k).norm() < 1e-3 * scale)
        return TrajectoryError{seg, "cusp: |dQ/dk| vanishes near k = " + num(k)};
    }
    for (int j = 0; j <= 256; ++j) {
      const double k = j / 256.0;
      if (std::abs(b.curvature(k)) > options.max_abs_curvature_1pm)
        return TrajectoryError{seg, "kink: |curvature| = " + num(std::abs(b.curvature(k))) +
                                        " 1/m at k = " + num(k) + " exceeds " +
                                        num(options.max_abs_curvature_1pm)};
    }
  }

  // join rules: position, tangent, and curvature when asked
  for (std::size_t i = 0; i + 1 < n; ++i) {
    const CubicBezier& a = path.segs_[i];
    const CubicBezier& b = path.segs_[i + 1];
    const int seg = static_cast<int>(i + 1);
    const double scale = std::max({(a.p[3] - a.p[0]).norm(), (b.p[3] - b.p[0]).norm(), 1e-3});
    if ((a.p[3] - b.p[0]).norm() > 1e-9 * scale)
      return TrajectoryError{seg, "join with segment " + std::to_string(i) + " has a gap of " +
                                      num((a.p[3] - b.p[0]).norm()) + " m"};
    const Eigen::Vector2d ta = (a.p[3] - a.p[2]).normalized();
    const Eigen::Vector2d tb = (b.p[1] - b.p[0]).normalized();
    const double turn = std::atan2(cross(ta, tb), ta.dot(tb));
    if (std::abs(turn) > 1e-6)
      return TrajectoryError{seg, "G1: tangent turns by " + num(turn * 180.0 / kPi) +
                                      " deg at the join with segment " + std::to_string(i)};
    if (continuity == Continuity::kG2) {
      const double ka = a.curvature(1.0), kb = b.curvature(0.0);
      if (std::abs(ka - kb) > 1e-6 * (1.0 + std::abs(ka)))
        return TrajectoryError{seg, "G2: curvature jumps from " + num(ka) + " to " + num(kb) +
                                        " 1/m at the join with segment " + std::to_string(i)};
    }
  }

  // arc-length table: RK4 on dk/ds = 1/|Q'(k)| in equal steps of s per segment
  path.seg_s0_.assign(1, 0.0);
  double heading = std::atan2(path.segs_[0].d1(0.0).y(), path.segs_[0].d1(0.0).x());
  for (std::size_t i = 0; i < n; ++i) {
    const CubicBezier& b = path.segs_[i];
    const double L = arc_length(b, 0.0, 1.0, 64);
    // rk4 from k = 0; halve the step until the integral closes at k = 1 to 1e-10
    int steps = std::max(4, static_cast<int>(std::ceil(L / options.table_step_m)));
    std::vector<double> ks;
    for (;;) {
      const double h = L / steps;
      ks.assign(1, 0.0);
      double k = 0.0;
      for (int j = 1; j <= steps; ++j) {
        const double f1 = dk_ds(b, k);
        const double f2 = dk_ds(b, k + 0.5 * h * f1);
        const double f3 = dk_ds(b, k + 0.5 * h * f2);
        const double f4 = dk_ds(b, k + h * f3);
        k += h / 6.0 * (f1 + 2.0 * f2 + 2.0 * f3 + f4);
        ks.push_back(k);
      }
      if (std::abs(k - 1.0) <= 1e-10) break;
      if (steps > (1 << 20))
        return TrajectoryError{static_cast<int>(i),
                               "arc-length integration ends at k = " + num(k) + " instead of 1"};
      steps *= 2;
    }
    ks.back() = 1.0;
    path.seg_h_.push_back(L / steps);
    path.seg_node0_.push_back(path.node_k_.size());
    path.seg_s0_.push_back(path.seg_s0_.back() + L);
    for (double k : ks) {
      const Eigen::Vector2d q1 = b.d1(k);
      heading += wrap_angle(std::atan2(q1.y(), q1.x()) - heading);
      path.node_k_.push_back(k);
      path.node_dk_ds_.push_back(1.0 / q1.norm());
      path.node_heading_.push_back(heading);
      path.max_abs_curvature_ = std::max(path.max_abs_curvature_, std::abs(b.curvature(k)));
    }
  }
  return path;
}

std::size_t BezierPath::segment_at(double s_m) const noexcept {
  const auto it = std::upper_bound(seg_s0_.begin() + 1, seg_s0_.end() - 1, s_m);
  return static_cast<std::size_t>(it - (seg_s0_.begin() + 1));
}

PathPoint BezierPath::at(double s_m) const noexcept {
  PathPoint out;
  const double s = std::clamp(s_m, 0.0, length_m());
  const std::size_t seg = segment_at(s);
  const CubicBezier& b = segs_[seg];

  // node interval and cubic hermite interpolation of k(s)
  const double h = seg_h_[seg];
  const std::size_t n0 = seg_node0_[seg];
  const std::size_t steps =
      (seg + 1 < segs_.size() ? seg_node0_[seg + 1] : node_k_.size()) - n0 - 1;
  const double u = (s - seg_s0_[seg]) / h;
  const std::size_t j = std::min(static_cast<std::size_t>(std::max(u, 0.0)), steps - 1);
  const double tau = std::clamp(u - static_cast<double>(j), 0.0, 1.0);
  const double t2 = tau * tau, t3 = t2 * tau;
  double k = std::clamp((2.0 * t3 - 3.0 * t2 + 1.0) * node_k_[n0 + j] +
                            (t3 - 2.0 * t2 + tau) * h * node_dk_ds_[n0 + j] +
                            (-2.0 * t3 + 3.0 * t2) * node_k_[n0 + j + 1] +
                            (t3 - t2) * h * node_dk_ds_[n0 + j + 1],
                        0.0, 1.0);
  // one newton step on s(k) = s_node + integral of |Q'| from the node, exact to rounding
  const double k_node = node_k_[n0 + j];
  k = std::clamp(
      k - (static_cast<double>(j) * h + arc_length(b, k_node, k, 1) - (s - seg_s0_[seg])) /
              b.d1(k).norm(),
      0.0, 1.0);

  // curvature kappa = N / D^(3/2) and its k-derivatives (Q'''' = 0 for a cubic)
  const Eigen::Vector2d q1 = b.d1(k), q2 = b.d2(k), q3 = b.d3();
  const double D = q1.squaredNorm(), D1 = 2.0 * q1.dot(q2), D2 = 2.0 * (q2.dot(q2) + q1.dot(q3));
  const double N = cross(q1, q2), N1 = cross(q1, q3), N2 = cross(q2, q3);
  const double sq = std::sqrt(D), D32 = D * sq, D52 = D32 * D, D72 = D52 * D;
  const double kappa = N / D32;
  const double kappa_k = N1 / D32 - 1.5 * N * D1 / D52;
  const double kappa_kk =
      N2 / D32 - 3.0 * N1 * D1 / D52 - 1.5 * N * D2 / D52 + 3.75 * N * D1 * D1 / D72;

  // chain rule to arc length with dk/ds = 1/sqrt(D)
  const double node_heading = node_heading_[n0 + j];
  out.p_m = b.point(k);
  out.heading_rad = node_heading + wrap_angle(std::atan2(q1.y(), q1.x()) - node_heading);
  out.curvature_1pm = kappa;
  out.dcurvature_ds_1pm2 = kappa_k / sq;
  out.d2curvature_ds2_1pm3 = kappa_kk / D - 0.5 * kappa_k * D1 / (D * D);
  out.k = k;
  out.segment = seg;
  return out;
}

std::vector<Waypoint> axle_waypoints_from_com(const std::vector<Waypoint>& com_waypoints,
                                              double d_m) {
  std::vector<Waypoint> out = com_waypoints;
  for (Waypoint& w : out) {
    w.x_m -= d_m * std::cos(w.heading_rad);
    w.y_m -= d_m * std::sin(w.heading_rad);
  }
  return out;
}

}  // namespace wheeltwin::control
