#include "run/traction_metrics.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace wheeltwin::run {

double distance_to_path(const Eigen::Vector2d& p, const std::vector<Eigen::Vector2d>& path) {
  double best = (p - path.front()).norm();
  for (std::size_t i = 0; i + 1 < path.size(); ++i) {
    const Eigen::Vector2d a = path[i], ab = path[i + 1] - a;
    const double len2 = ab.squaredNorm();
    const double t = len2 > 0.0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
    best = std::min(best, (p - (a + t * ab)).norm());
  }
  return best;
}

TractionMetrics compute_traction_metrics(const std::vector<Row>& rows, double from_s,
                                         double slip_bound_mps) {
  TractionMetrics m;
  if (rows.empty() || !rows.front().traction) return m;
  m.present = true;
  std::vector<Eigen::Vector2d> path;
  path.reserve(rows.size());
  for (const Row& r : rows) path.push_back(r.ref_C.head<2>());
  Eigen::Vector2d stretch = Eigen::Vector2d::Zero();  // current time above the bound per wheel
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const Row& r = rows[i];
    m.max_reference_delay_s = std::max(m.max_reference_delay_s, r.reference_delay_s);
    if (r.t_s + 1e-12 >= from_s) {
      m.max_path_error_m = std::max(m.max_path_error_m, distance_to_path(r.pose_C.head<2>(), path));
    }
    if (i + 1 == rows.size()) break;
    const double dt = rows[i + 1].t_s - r.t_s;
    if (r.path_rate < 1.0) m.governor_active_s += dt;
    bool any = false;
    for (int w = 0; w < 2; ++w) {
      const bool above = std::abs(r.slip_mps[w]) > slip_bound_mps;
      stretch[w] = above ? stretch[w] + dt : 0.0;
      m.longest_slip_above_s = std::max(m.longest_slip_above_s, stretch[w]);
      any = any || above;
    }
    if (any) m.slip_above_total_s += dt;
  }
  m.final_reference_delay_s = rows.back().reference_delay_s;
  return m;
}

}  // namespace wheeltwin::run
