#include "wheeltwin/run/traction_metrics.hpp"

#include <algorithm>
#include <cmath>

namespace wheeltwin::run {

TractionAccumulator::TractionAccumulator(double from_s, double slip_bound_mps)
    : slip_bound_mps_(slip_bound_mps), path_(kCrossTrackWindow_s, kCrossTrackAhead_s, from_s) {}

void TractionAccumulator::reserve(std::size_t rows) {
  path_.reserve(std::min(rows, kCrossTrackRows));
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
  path_.add(r.t_s, r.ref_C.head<2>(), r.pose_C.head<2>());
}

TractionMetrics TractionAccumulator::metrics() const {
  TractionMetrics m = m_;
  m.max_path_error_m = path_.max_m();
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
