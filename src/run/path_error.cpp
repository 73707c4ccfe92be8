#include "wheeltwin/run/path_error.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace wheeltwin::run {

namespace {

// distance of p from the segment a-b
double segment_distance(const Eigen::Vector2d& a, const Eigen::Vector2d& b,
                        const Eigen::Vector2d& p) {
  const Eigen::Vector2d ab = b - a;
  const double len2 = ab.squaredNorm();
  const double t = len2 > 0.0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
  return (p - (a + t * ab)).norm();
}

}  // namespace

void PathErrorAccumulator::reserve(std::size_t capacity) {
  ring_.assign(std::max<std::size_t>(capacity, 2), Point{0.0, {}, {}});
  head_ = size_ = pending_ = 0;
  max_ = sum2_ = 0.0;
  n_ = 0;
}

double PathErrorAccumulator::distance(std::size_t k) const noexcept {
  const Point& p = at(k);
  std::size_t first = k, last = k;
  while (first > 0 && at(first - 1).t_s >= p.t_s - back_s_) --first;
  while (last + 1 < size_ && at(last + 1).t_s <= p.t_s + ahead_s_) ++last;
  double best = (p.actual - at(first).reference).norm();
  for (std::size_t i = first; i < last; ++i)
    best = std::min(best, segment_distance(at(i).reference, at(i + 1).reference, p.actual));
  return best;
}

void PathErrorAccumulator::count(double d, double& max, double& sum2, std::size_t& n) noexcept {
  max = std::max(max, d);
  sum2 += d * d;
  ++n;
}

void PathErrorAccumulator::add(double t_s, const Eigen::Vector2d& reference,
                               const Eigen::Vector2d& actual) noexcept {
  if (ring_.empty()) return;
  // a full ring: the oldest point leaves (evaluated first when it still waits)
  if (size_ == ring_.size()) {
    if (pending_ == 0) {
      if (at(0).t_s + 1e-12 >= from_s_) count(distance(0), max_, sum2_, n_);
      pending_ = 1;
    }
    head_ = (head_ + 1) % ring_.size();
    --size_;
    --pending_;
  }
  ring_[(head_ + size_) % ring_.size()] = Point{t_s, reference, actual};
  ++size_;
  // every waiting point whose window ahead is now complete
  while (pending_ < size_ && at(pending_).t_s + ahead_s_ < t_s) {
    if (at(pending_).t_s + 1e-12 >= from_s_) count(distance(pending_), max_, sum2_, n_);
    ++pending_;
  }
  // points older than every waiting point's window behind are no longer needed
  while (pending_ > 0 && pending_ < size_ && at(0).t_s < at(pending_).t_s - back_s_) {
    head_ = (head_ + 1) % ring_.size();
    --size_;
    --pending_;
  }
}

void PathErrorAccumulator::totals(double& max, double& sum2, std::size_t& n) const noexcept {
  max = max_;
  sum2 = sum2_;
  n = n_;
  for (std::size_t k = pending_; k < size_; ++k) {
    if (at(k).t_s + 1e-12 >= from_s_) count(distance(k), max, sum2, n);
  }
}

double PathErrorAccumulator::max_m() const noexcept {
  double max, sum2;
  std::size_t n;
  totals(max, sum2, n);
  return max;
}

double PathErrorAccumulator::rms_m() const noexcept {
  double max, sum2;
  std::size_t n;
  totals(max, sum2, n);
  return n > 0 ? std::sqrt(sum2 / static_cast<double>(n))
               : std::numeric_limits<double>::quiet_NaN();
}

std::size_t PathErrorAccumulator::counted() const noexcept {
  double max, sum2;
  std::size_t n;
  totals(max, sum2, n);
  return n;
}

}  // namespace wheeltwin::run
