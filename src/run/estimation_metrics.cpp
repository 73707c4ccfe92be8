#include "wheeltwin/run/estimation_metrics.hpp"

#include <algorithm>
#include <cmath>

#include "wheeltwin/control/tracking_error.hpp"

namespace wheeltwin::run {

const char* estimated_name(Estimated q) noexcept {
  switch (q) {
    case Estimated::kSpeed:
      return "speed_mps";
    case Estimated::kYawRate:
      return "yaw_rate_radps";
    case Estimated::kHeading:
      return "heading_rad";
    case Estimated::kPosition:
      return "position_m";
    case Estimated::kLoadRight:
      return "load_right_N";
    case Estimated::kLoadLeft:
      return "load_left_N";
    case Estimated::kSlipRight:
      return "slip_right_mps";
    case Estimated::kSlipLeft:
      return "slip_left_mps";
    case Estimated::kTheta:
      return "theta";
  }
  return "";
}

void EstimationAccumulator::add(const Row& row) noexcept {
  const sim::EstimateSample& e = row.estimate;
  if (!e.present) return;
  const double err[kEstimatedCount] = {
      e.eta.x() - row.eta.x(),
      e.eta.y() - row.eta.y(),
      control::wrap_angle(e.pose_P.z() - row.pose_P.z()),
      std::hypot(e.pose_P.x() - row.pose_P.x(), e.pose_P.y() - row.pose_P.y()),
      e.normal_load_N.x() - row.normal_load_N.x(),
      e.normal_load_N.y() - row.normal_load_N.y(),
      e.slip_mps.x() - row.slip_mps.x(),
      e.slip_mps.y() - row.slip_mps.y(),
      e.theta - row.theta.x()};
  for (std::size_t i = 0; i < kEstimatedCount; ++i) {
    sum2_[i] += err[i] * err[i];
    max_[i] = std::max(max_[i], std::abs(err[i]));
  }
  if (std::abs(err[kEstimatedCount - 1]) <= 2.0 * e.theta_sigma) ++theta_inside_;
  ++rows_;
}

EstimationMetrics EstimationAccumulator::metrics() const noexcept {
  EstimationMetrics m;
  m.present = rows_ > 0;
  m.rows = rows_;
  if (!m.present) return m;
  const double n = static_cast<double>(rows_);
  for (std::size_t i = 0; i < kEstimatedCount; ++i) {
    m.errors[i] = {std::sqrt(sum2_[i] / n), max_[i]};
  }
  m.theta_within_2sigma_share = static_cast<double>(theta_inside_) / n;
  return m;
}

EstimationMetrics compute_estimation_metrics(const std::vector<Row>& rows) {
  EstimationAccumulator acc;
  for (const Row& r : rows) acc.add(r);
  return acc.metrics();
}

}  // namespace wheeltwin::run
