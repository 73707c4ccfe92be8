// Keeps a run's samples in memory, preallocated for the whole run, for the outputs and
// the metrics.
#pragma once

#include <vector>

#include "sim/sample.hpp"

namespace wheeltwin::run {

/// One logged row (a Sample without the replay pointer).
using Row = sim::Sample;

/// A SampleSink that stores rows and replay states. reserve() first: record() never
/// allocates while the reservation holds (extra rows beyond it are dropped and counted).
class Recorder final : public sim::SampleSink {
 public:
  /// Reserves room for rows samples of nq replay values each.
  void reserve(std::size_t rows, int nq);
  void record(const sim::Sample& sample) noexcept override;

  const std::vector<Row>& rows() const noexcept { return rows_; }
  /// Replay state of row i (nq values).
  const double* qpos(std::size_t i) const noexcept { return qpos_.data() + i * nq_; }
  int nq() const noexcept { return nq_; }
  std::size_t dropped() const noexcept { return dropped_; }

 private:
  std::vector<Row> rows_;
  std::vector<double> qpos_;
  int nq_ = 0;
  std::size_t dropped_ = 0;
};

}  // namespace wheeltwin::run
