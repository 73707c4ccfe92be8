// The cross-track error of a run fed one row at a time: the distance of the chair's point
// from the polyline its reference traced within a time window around each instant, in memory
// bounded by the window (a ring of the window's rows), so that a run's metrics do not grow
// with its length.
#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <vector>

namespace wheeltwin::run {

/// Max and RMS distance of the points from the reference path within [t - back_s, t + ahead_s].
class PathErrorAccumulator {
 public:
  PathErrorAccumulator() = default;
  /// back_s, ahead_s [s]: the window of the reference path searched around each instant;
  /// from_s [s]: instants before it do not count.
  PathErrorAccumulator(double back_s, double ahead_s, double from_s = -1e300)
      : back_s_(back_s), ahead_s_(ahead_s), from_s_(from_s) {}
  /// Room for the window's rows: at most capacity rows are kept (set-up); a window holding
  /// more rows is cut to the newest capacity.
  void reserve(std::size_t capacity);
  /// Adds the next instant t_s [s] (in time order) with the reference point and the chair's.
  /// Allocates nothing after reserve().
  void add(double t_s, const Eigen::Vector2d& reference, const Eigen::Vector2d& actual) noexcept;
  /// Largest distance [m] over the counted instants added so far (0 when none).
  double max_m() const noexcept;
  /// RMS distance [m] over them (NaN when none).
  double rms_m() const noexcept;
  /// Instants counted so far.
  std::size_t counted() const noexcept;

 private:
  struct Point {
    double t_s;
    Eigen::Vector2d reference, actual;
  };
  const Point& at(std::size_t k) const noexcept { return ring_[(head_ + k) % ring_.size()]; }
  // the distance of the point at ring position k from the path in the ring around it
  double distance(std::size_t k) const noexcept;
  // adds the point at ring position k to the sums
  static void count(double d, double& max, double& sum2, std::size_t& n) noexcept;
  // the totals with every point not yet evaluated evaluated now
  void totals(double& max, double& sum2, std::size_t& n) const noexcept;

  double back_s_ = 30.0, ahead_s_ = 2.0, from_s_ = -1e300;
  std::vector<Point> ring_;
  std::size_t head_ = 0, size_ = 0;  // oldest point, points kept
  std::size_t pending_ = 0;          // ring position of the first point not yet evaluated
  double max_ = 0.0, sum2_ = 0.0;
  std::size_t n_ = 0;
};

}  // namespace wheeltwin::run
