#include "run/traction_metrics.hpp"

#include <algorithm>
#include <cmath>

namespace wheeltwin::run {

double distance_to_path(const Eigen::Vector2d& p, const std::vector<Eigen::Vector2d>& path,
                        std::size_t first, std::size_t last) {
  double best = (p - path[first]).norm();
  for (std::size_t i = first; i < last; ++i) {
    const Eigen::Vector2d a = path[i], ab = path[i + 1] - a;
    const double len2 = ab.squaredNorm();
    const double t = len2 > 0.0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
    best = std::min(best, (p - (a + t * ab)).norm());
  }
  return best;
}

void TractionAccumulator::reserve(std::size_t rows) {
  path_.reserve(rows);
  pose_.reserve(rows);
  counted_.reserve(rows);
}

void TractionAccumulator::add(const Row& r) noexcept {
  if (!r.traction) return;
  // the interval from the previous row: governor time and slip stretches
  if (any_) {
    const double dt = r.t_s - prev_.t_s;
    if (prev_.path_rate < 1.0) m_.governor_active_s += dt;
    bool above_any = false;
    for (int w = 0; w < 2; ++w) {
      const bool above = std::abs(prev_.slip_mps[w]) > slip_bound_mps_;
      stretch_[w] = above ? stretch_[w] + dt : 0.0;
      m_.longest_slip_above_s = std::max(m_.longest_slip_above_s, stretch_[w]);
      above_any = above_any || above;
    }
    if (above_any) m_.slip_above_total_s += dt;
  }
  any_ = true;
  m_.present = true;
  m_.max_reference_delay_s = std::max(m_.max_reference_delay_s, r.reference_delay_s);
  m_.final_reference_delay_s = r.reference_delay_s;
  prev_ = r;
  prev_.qpos = nullptr;
  if (path_.size() < path_.capacity()) {
    path_.push_back(r.ref_C.head<2>());
    pose_.push_back(r.pose_C.head<2>());
    counted_.push_back(r.t_s + 1e-12 >= from_s_);
  }
}

TractionMetrics TractionAccumulator::metrics() const {
  TractionMetrics m = m_;
  const std::size_t n = path_.size();
  for (std::size_t i = 0; i < n; ++i) {
    if (!counted_[i]) continue;
    const std::size_t first = i > kPathWindowRows ? i - kPathWindowRows : 0;
    const std::size_t last = std::min(n - 1, i + kPathWindowRows);
    m.max_path_error_m = std::max(m.max_path_error_m, distance_to_path(pose_[i], path_, first, last));
  }
  return m;
}

TractionMetrics compute_traction_metrics(const std::vector<Row>& rows, double from_s,
                                         double slip_bound_mps) {
  TractionAccumulator acc(from_s, slip_bound_mps);
  acc.reserve(rows.size());
  for (const Row& r : rows) acc.add(r);
  return acc.metrics();
}

}  // namespace wheeltwin::run
