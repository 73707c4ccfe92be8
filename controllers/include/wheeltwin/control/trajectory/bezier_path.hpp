// Chains of cubic Bezier segments with an arc-length parameterisation (dissertation ch. 7.1-7.3):
// built once from waypoints or control points, then evaluated at arc length s without allocation.
#pragma once

#include <Eigen/Core>
#include <array>
#include <cstddef>
#include <optional>
#include <vector>

#include "wheeltwin/control/trajectory/trajectory_error.hpp"

namespace wheeltwin::control {

/// One cubic Bezier segment Q(k) = sum_i p_i C(3,i) (1-k)^(3-i) k^i for k in [0, 1]. Control
/// points are in metres in the world frame; the start heading is that of p1 - p0 and the end
/// heading that of p3 - p2.
struct CubicBezier {
  std::array<Eigen::Vector2d, 4> p;  ///< Control points p0..p3 [m].

  /// Q(k) [m].
  Eigen::Vector2d point(double k) const noexcept;
  /// dQ/dk [m].
  Eigen::Vector2d d1(double k) const noexcept;
  /// d2Q/dk2 [m].
  Eigen::Vector2d d2(double k) const noexcept;
  /// d3Q/dk3 [m], constant for a cubic.
  Eigen::Vector2d d3() const noexcept;
  /// Signed curvature (x' y'' - y' x'') / (x'^2 + y'^2)^(3/2) at k [1/m], positive to the left.
  double curvature(double k) const noexcept;
};

/// The path's geometry at one arc length.
struct PathPoint {
  Eigen::Vector2d p_m = Eigen::Vector2d::Zero();  ///< Position on the path [m].
  double heading_rad = 0.0;    ///< Tangent heading, continuous (unwrapped) along the path [rad].
  double curvature_1pm = 0.0;  ///< Signed curvature kappa [1/m].
  double dcurvature_ds_1pm2 = 0.0;    ///< d kappa / ds [1/m^2].
  double d2curvature_ds2_1pm3 = 0.0;  ///< d^2 kappa / ds^2 [1/m^3].
  double k = 0.0;                     ///< Bezier parameter of the segment at this s [-].
  std::size_t segment = 0;            ///< Index of the segment holding this s.
};

/// A waypoint the path passes with a given heading. Leg lengths are the distances from the
/// waypoint to its neighbouring inner control points (0 picks auto_leg_fraction x chord).
/// When curvature_1pm is set, the legs of both adjacent segments are solved so that the path's
/// curvature there equals it (G2 at that waypoint); the given legs then only seed the solve.
struct Waypoint {
  double x_m = 0.0;          ///< Position x [m].
  double y_m = 0.0;          ///< Position y [m].
  double heading_rad = 0.0;  ///< Heading of the path at the waypoint [rad].
  double leg_in_m = 0.0;     ///< Length of the control leg arriving here [m]; 0 = automatic.
  double leg_out_m = 0.0;    ///< Length of the control leg leaving here [m]; 0 = automatic.
  std::optional<double> curvature_1pm;  ///< Curvature to meet here [1/m]; unset = free (G1).
};

/// Continuity demanded at the joins of explicit control points.
enum class Continuity {
  kG1,  ///< Position and tangent direction continuous.
  kG2,  ///< Also curvature continuous.
};

/// Set-up options of a path.
struct PathOptions {
  double auto_leg_fraction = 1.0 / 3.0;  ///< Automatic leg length as a fraction of the chord [-].
  double table_step_m = 0.01;            ///< RK4 step of the arc-length table [m].
  double max_abs_curvature_1pm = 50.0;   ///< Larger curvature is a kink, rejected [1/m].
};

/// A chain of cubic Bezier segments, G1 (or G2) at the joins, parameterised by arc length.
/// The arc-length table is the RK4 integral of dk/ds = 1/|Q'(k)| in equal steps of at most
/// table_step_m per segment (halved until the integral closes at k = 1 to 1e-10). Between
/// nodes k(s) is the cubic Hermite interpolant of the node values and slopes, refined by one
/// Newton step on the Gauss-Legendre arc length from the node, so equal steps in s give equal
/// arc lengths to about 1e-10 m and |dP/ds| = 1 to rounding.
class BezierPath {
 public:
  /// Builds from 3n + 1 control points (n >= 1 segments; point 3i is the join of segments
  /// i-1 and i). Errors name the segment and the rule: too few points, a zero-length control
  /// leg, a cusp (|Q'| vanishing), a join that is not G1 (or G2 when asked), a kink above
  /// max_abs_curvature_1pm.
  static TrajectoryResult<BezierPath> from_control_points(
      const std::vector<Eigen::Vector2d>& points, Continuity continuity,
      const PathOptions& options = {});

  /// Builds one segment per consecutive pair of waypoints (at least 2). Errors name the
  /// segment and the rule: coincident waypoints, a heading more than 90 deg off the chord to
  /// the next waypoint (the path cannot take it without a loop), a curvature that positive
  /// legs cannot meet, and every rule of from_control_points.
  static TrajectoryResult<BezierPath> from_waypoints(const std::vector<Waypoint>& waypoints,
                                                     const PathOptions& options = {});

  /// Total arc length [m].
  double length_m() const noexcept { return seg_s0_.back(); }
  /// Number of segments.
  std::size_t segment_count() const noexcept { return segs_.size(); }
  /// Segment i (i < segment_count()).
  const CubicBezier& segment(std::size_t i) const { return segs_[i]; }
  /// Arc length at the start of segment i; i = segment_count() gives length_m() [m].
  double segment_start_s(std::size_t i) const noexcept { return seg_s0_[i]; }
  /// Index of the segment holding s (s clamped to [0, length]).
  std::size_t segment_at(double s_m) const noexcept;
  /// Geometry at arc length s_m (clamped to [0, length]). Never allocates.
  PathPoint at(double s_m) const noexcept;
  /// Largest |curvature| over the arc-length table nodes [1/m].
  double max_abs_curvature_1pm() const noexcept { return max_abs_curvature_; }

 private:
  static TrajectoryResult<BezierPath> from_segments(std::vector<CubicBezier> segments,
                                                    Continuity continuity,
                                                    const PathOptions& options);

  std::vector<CubicBezier> segs_;
  std::vector<double> seg_s0_;          // arc length at each segment start, plus the total [m]
  std::vector<double> seg_h_;           // table step of each segment [m]
  std::vector<std::size_t> seg_node0_;  // index of each segment's first table node
  std::vector<double> node_k_;          // k at each node
  std::vector<double> node_dk_ds_;      // dk/ds at each node [1/m]
  std::vector<double> node_heading_;    // unwrapped heading at each node [rad]
  double max_abs_curvature_ = 0.0;
};

/// Waypoints for the axle midpoint P from waypoints drawn for the centre of mass C, which
/// lies d_m ahead of P on the heading (reference Fig. 7.5): each waypoint is moved back by
/// d_m along its heading, the heading, legs and curvature are kept. The chair's C then
/// passes every drawn waypoint exactly with the drawn heading; between waypoints it stays
/// close to, but not exactly on, the drawn curve (compare with centre_of_mass_point()).
std::vector<Waypoint> axle_waypoints_from_com(const std::vector<Waypoint>& com_waypoints,
                                              double d_m);

}  // namespace wheeltwin::control
