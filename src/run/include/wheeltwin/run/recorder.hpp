// The run's log sink: every logged row feeds the metrics and the expectation checks, and is
// either kept in memory (preallocated for the whole run) or streamed to timeseries.csv and
// replay.csv as the run goes, so that a run's memory does not grow with its length.
#pragma once

#include <filesystem>
#include <memory>
#include <optional>
#include <vector>

#include "wheeltwin/run/estimation_metrics.hpp"
#include "wheeltwin/run/metrics.hpp"
#include "wheeltwin/run/reference_limits.hpp"
#include "wheeltwin/run/timeseries_columns.hpp"
#include "wheeltwin/run/traction_metrics.hpp"
#include "wheeltwin/sim/sample.hpp"

namespace wheeltwin::run {

class CsvStream;

/// A SampleSink for one run. reserve() or stream_to() first: record() never allocates
/// after that (rows beyond the reservation are dropped and counted, in both modes).
class Recorder final : public sim::SampleSink {
 public:
  /// Keeps up to rows samples of nq replay values each in memory.
  void reserve(std::size_t rows, int nq);
  /// Streams up to rows samples of nq replay values each to dir/timeseries.csv and
  /// dir/replay.csv (written under temporary names; finish_stream() puts them in place), and
  /// keeps none in memory. Creates dir. Throws std::runtime_error naming the file when a
  /// file cannot be opened.
  void stream_to(const std::filesystem::path& dir, std::size_t rows, int nq);
  /// The metrics limits and expect block the rows are measured against (before recording).
  void measure(const MetricLimits& limits, const scenario::ExpectSpec& expect);
  /// Also classifies the logged reference against the friction and load limits of the chair
  /// c on road (set-up, before recording).
  void classify_reference(const ChairStatics& c, const scenario::RoadSpec& road);
  void record(const sim::Sample& sample) noexcept override;

  /// The rows kept in memory (empty when streaming).
  const std::vector<Row>& rows() const noexcept { return rows_; }
  /// Replay state of kept row i (nq values).
  const double* qpos(std::size_t i) const noexcept { return qpos_.data() + i * nq_; }
  int nq() const noexcept { return nq_; }
  std::size_t dropped() const noexcept { return dropped_; }
  /// Rows recorded (kept or streamed).
  std::size_t recorded() const noexcept { return recorded_; }

  /// The metrics of the recorded rows (with the limits given to measure()).
  Metrics metrics() const noexcept { return metrics_.metrics(); }
  /// The reference's verdict (classify_reference() asked and at least two rows recorded).
  std::optional<ReferenceLimits> reference_limits() const noexcept {
    if (!classifier_ || recorded_ < 2) return std::nullopt;
    return classifier_->result();
  }
  /// The traction stage's metrics of the recorded rows (present when the stage ran).
  TractionMetrics traction() const { return traction_.metrics(); }
  /// The EKF's estimation errors of the recorded rows (present when the controller ran it).
  EstimationMetrics estimation() const noexcept { return estimation_.metrics(); }
  /// The expectation checks of the recorded rows (the expect block given to measure()).
  std::vector<Check> checks() const { return checks_.checks(); }
  /// The first recorded row with a non-finite logged quantity: its field (nullptr: none).
  const char* non_finite_field() const noexcept { return non_finite_field_; }
  /// Time of that row [s].
  double non_finite_t_s() const noexcept { return non_finite_t_s_; }

  /// True when the rows are streamed to files rather than kept.
  bool streaming() const noexcept { return stream_ != nullptr; }
  /// Streaming: flushes both files and renames them into dir (the folder streamed to, or
  /// another one on the same file system). Throws std::runtime_error naming the file when a
  /// write failed during the run or now. A second call does nothing.
  void finish_stream(const std::filesystem::path& dir) const;

 private:
  struct Streams;
  std::vector<Row> rows_;
  std::vector<double> qpos_;
  int nq_ = 0;
  std::size_t capacity_ = 0;
  std::size_t recorded_ = 0;
  std::size_t dropped_ = 0;
  ColumnGroups groups_;  // the optional timeseries columns, fixed by the first row
  MetricsAccumulator metrics_;
  ExpectationAccumulator checks_;
  TractionAccumulator traction_;
  EstimationAccumulator estimation_;
  std::shared_ptr<ReferenceClassifier> classifier_;  // shared: a RunResult stays copyable
  const char* non_finite_field_ = nullptr;
  double non_finite_t_s_ = 0.0;
  std::shared_ptr<Streams> stream_;  // shared: a RunResult stays copyable
};

/// The first logged quantity of row that is not finite (its name); nullptr when all are.
const char* non_finite_field(const Row& row) noexcept;

}  // namespace wheeltwin::run
