// Paths shared by the trajectory tests: seeded random waypoint chains, the dissertation's
// comparison curve, and the three showcase paths.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <random>
#include <vector>

#include "wheeltwin/control/trajectory/bezier_path.hpp"

namespace wheeltwin::testing {

constexpr double kPi = 3.14159265358979323846;

/// A waypoint with position [m] and heading [rad], automatic legs, free curvature.
inline control::Waypoint wp(double x_m, double y_m, double heading_rad) {
  control::Waypoint w;
  w.x_m = x_m;
  w.y_m = y_m;
  w.heading_rad = heading_rad;
  return w;
}

/// The same with the arriving leg [m] and the curvature to meet [1/m].
inline control::Waypoint wp(double x_m, double y_m, double heading_rad, double leg_in_m,
                            double curvature_1pm) {
  control::Waypoint w = wp(x_m, y_m, heading_rad);
  w.leg_in_m = leg_in_m;
  w.curvature_1pm = curvature_1pm;
  return w;
}

/// Number of random paths: WHEELTWIN_TRAJ_RANDOM_PATHS, else fallback (small for CI).
inline int random_path_count(int fallback = 6) {
  const char* env = std::getenv("WHEELTWIN_TRAJ_RANDOM_PATHS");
  return env ? std::max(1, std::atoi(env)) : fallback;
}

/// A random chain of 2..6 segments moving forwards: chords 0.8-3 m long turning by up to
/// 70 deg from one to the next, each heading the mean of its chords' directions +-15 deg.
/// Every third waypoint asks for zero curvature (G2 there) when the geometry allows it
/// (the tangent lines must meet ahead); otherwise the request is dropped.
inline std::vector<control::Waypoint> random_waypoints(unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (;;) {
    const int segments = 2 + static_cast<int>(u(rng) * 5.0);
    std::vector<double> chord_dir(segments);
    double dir = (u(rng) - 0.5) * 2.0 * kPi;
    for (double& c : chord_dir) {
      c = dir;
      dir += (u(rng) - 0.5) * 2.0 * 70.0 * kPi / 180.0;
    }
    std::vector<control::Waypoint> w(segments + 1);
    double x = 0.0, y = 0.0;
    for (int i = 0; i <= segments; ++i) {
      const double in = chord_dir[i > 0 ? i - 1 : 0], out = chord_dir[i < segments ? i : i - 1];
      w[i].x_m = x;
      w[i].y_m = y;
      w[i].heading_rad = 0.5 * (in + out) + (u(rng) - 0.5) * 2.0 * 15.0 * kPi / 180.0;
      if (i < segments) {
        const double step = 0.8 + 2.2 * u(rng);
        x += step * std::cos(chord_dir[i]);
        y += step * std::sin(chord_dir[i]);
      }
    }
    // keep each zero-curvature request that still builds; redraw when nothing builds
    if (!control::BezierPath::from_waypoints(w).ok()) continue;
    for (int i = 2; i <= segments; i += 3) {
      w[i].curvature_1pm = 0.0;
      if (!control::BezierPath::from_waypoints(w).ok()) w[i].curvature_1pm.reset();
    }
    return w;
  }
}

/// One cubic Bezier in the box of the dissertation's Fig. 7.7 (x 1-4.5 m, y 1-4 m) whose
/// length (5.23 m) and 20-step segment statistics match the dissertation's comparison.
inline std::vector<Eigen::Vector2d> dissertation_curve() {
  return {{3.96, 2.26}, {-0.37, -0.35}, {2.53, 3.63}, {3.15, 3.52}};
}

/// Showcase 1: corridor y in [0, 2] m, doorway 0.8 m wide in the wall y = 2 for x in
/// [4.6, 5.4] m, room beyond. Waypoints of P; straight (zero curvature) through the door.
inline std::vector<control::Waypoint> corridor_doorway() {
  return {wp(0.0, 0.6, 0.0), wp(3.4, 0.6, 0.0), wp(5.0, 1.2, kPi / 2.0, 0.3, 0.0),
          wp(5.0, 2.8, kPi / 2.0, 0.0, 0.0), wp(6.5, 4.0, 0.0)};
}

/// Showcase 2: figure eight through the origin, loops centred near (+-2, 0) m.
inline std::vector<control::Waypoint> figure_eight() {
  const double d = kPi / 180.0;
  return {wp(0.0, 0.0, 45 * d),   wp(2.0, 1.2, 0.0),       wp(3.2, 0.0, -90 * d),
          wp(2.0, -1.2, 180 * d), wp(0.0, 0.0, 135 * d),   wp(-2.0, 1.2, 180 * d),
          wp(-3.2, 0.0, 270 * d), wp(-2.0, -1.2, 360 * d), wp(0.0, 0.0, 405 * d)};
}

/// Showcase 3: forward parking from an aisle (heading 0 along y = 0) into a bay 1.2 m wide
/// (x in [3.4, 4.6] m) whose entrance is the line y = 1.2; straight into the bay.
inline std::vector<control::Waypoint> parking_bay() {
  return {wp(0.0, 0.0, 0.0), wp(2.0, 0.0, 0.0), wp(4.0, 1.4, kPi / 2.0, 0.4, 0.0),
          wp(4.0, 2.4, kPi / 2.0, 0.0, 0.0)};
}

}  // namespace wheeltwin::testing
