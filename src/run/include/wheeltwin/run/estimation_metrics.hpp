// Estimation errors of a run whose controller ran the EKF: the RMS and the largest error of
// each estimated quantity against the twin's truth, accumulated row by row. Written to
// summary.json's "estimation" block.
#pragma once

#include <array>
#include <cstddef>
#include <vector>

#include "wheeltwin/run/timeseries_columns.hpp"

namespace wheeltwin::run {

/// RMS and largest absolute error of one quantity (units of the quantity).
struct ErrorStats {
  double rms = 0.0;
  double max = 0.0;
};

/// The quantities compared, in the order of EstimationMetrics::errors.
enum class Estimated {
  kSpeed,      ///< Body speed v [m/s] against the chassis's.
  kYawRate,    ///< Yaw rate w [rad/s].
  kHeading,    ///< Heading of P [rad] (wrapped difference).
  kPosition,   ///< Position of P [m] (distance).
  kLoadRight,  ///< Right drive wheel normal load [N] against the tyre model's (fn_r_N).
  kLoadLeft,   ///< Left [N].
  kSlipRight,  ///< Right slip speed [m/s].
  kSlipLeft,   ///< Left [m/s].
  kTheta,      ///< Road condition [-] against the right tyre's patch.
};
inline constexpr std::size_t kEstimatedCount = 9;

/// The name of a quantity in summary.json (unit in the suffix), e.g. "speed_mps".
const char* estimated_name(Estimated q) noexcept;

/// The estimation errors of one run.
struct EstimationMetrics {
  bool present = false;  ///< The rows carried estimates (the controller ran the EKF).
  std::size_t rows = 0;  ///< Rows compared.
  std::array<ErrorStats, kEstimatedCount> errors{};
  /// Share of the rows where the true theta lay within the estimate's 2 sigma [-].
  double theta_within_2sigma_share = 0.0;
};

/// The estimation errors of a run fed one row at a time. add() allocates nothing.
class EstimationAccumulator {
 public:
  /// Adds the next row; rows without estimates are skipped.
  void add(const Row& row) noexcept;
  /// The metrics of the rows added so far.
  EstimationMetrics metrics() const noexcept;

 private:
  std::size_t rows_ = 0, theta_inside_ = 0;
  std::array<double, kEstimatedCount> sum2_{}, max_{};
};

/// Computes the metrics of rows kept in memory (the same sums as the accumulator).
EstimationMetrics compute_estimation_metrics(const std::vector<Row>& rows);

}  // namespace wheeltwin::run
