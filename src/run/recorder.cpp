#include "wheeltwin/run/recorder.hpp"

#include <cmath>
#include <optional>

#include "wheeltwin/run/csv_stream.hpp"

namespace wheeltwin::run {

// the two files of a streamed run
struct Recorder::Streams {
  std::optional<CsvStream> timeseries, replay;
};

const char* non_finite_field(const Row& row) noexcept {
  if (!row.ref.pose.allFinite()) return "reference pose";
  if (!row.ref.eta.allFinite()) return "reference speed";
  if (!row.ref_C.allFinite()) return "reference centre of mass";
  if (!row.pose_C.allFinite() || !row.pose_P.allFinite()) return "chair pose";
  if (!std::isfinite(row.pos_err_m) || !row.error.allFinite()) return "tracking error";
  if (!row.eta.allFinite() || !row.wheel_speed_radps.allFinite()) return "chair speed";
  if (!row.torque_Nm.allFinite()) return "torque";
  return nullptr;
}

void Recorder::reserve(std::size_t rows, int nq) {
  nq_ = nq;
  capacity_ = rows;
  rows_.clear();
  rows_.reserve(rows);
  qpos_.clear();
  qpos_.reserve(rows * static_cast<std::size_t>(nq));
  recorded_ = dropped_ = 0;
  stream_.reset();
  traction_.reserve(rows);
  estimation_ = EstimationAccumulator{};
}

void Recorder::stream_to(const std::filesystem::path& dir, std::size_t rows, int nq) {
  reserve(0, nq);
  capacity_ = rows;
  traction_.reserve(rows);
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) throw std::runtime_error(dir.string() + ": cannot create directory: " + ec.message());
  auto s = std::make_shared<Streams>();
  s->timeseries.emplace(dir / "timeseries.csv");
  s->replay.emplace(dir / "replay.csv");
  append_replay_header(s->replay->line_buffer(), nq);
  s->replay->commit_line();
  stream_ = std::move(s);
}

void Recorder::measure(const MetricLimits& limits, const scenario::ExpectSpec& expect) {
  metrics_ = MetricsAccumulator(limits);
  metrics_.reserve(capacity_);
  checks_ = ExpectationAccumulator(expect);
  traction_ = TractionAccumulator(expect.from_s);
  traction_.reserve(capacity_);
}

void Recorder::classify_reference(const ChairStatics& c, const scenario::RoadSpec& road) {
  classifier_ = std::make_shared<ReferenceClassifier>(c, road);
}

void Recorder::record(const sim::Sample& sample) noexcept {
  if (recorded_ == capacity_) {
    ++dropped_;
    return;
  }
  ++recorded_;
  metrics_.add(sample);
  checks_.add(sample);
  traction_.add(sample);
  estimation_.add(sample);
  if (classifier_) classifier_->add(sample);
  if (non_finite_field_ == nullptr) {
    non_finite_field_ = run::non_finite_field(sample);
    non_finite_t_s_ = sample.t_s;
  }
  if (stream_) {
    // the header once the first row says whether the traction stage's and the EKF's columns
    // follow
    if (recorded_ == 1) {
      groups_ = column_groups(sample);
      append_timeseries_header(stream_->timeseries->line_buffer(), groups_);
      stream_->timeseries->commit_line();
    }
    append_timeseries_row(stream_->timeseries->line_buffer(), sample, groups_);
    stream_->timeseries->commit_line();
    append_replay_row(stream_->replay->line_buffer(), sample.t_s, sample.qpos,
                      std::min(nq_, sample.nq));
    stream_->replay->commit_line();
    return;
  }
  rows_.push_back(sample);
  rows_.back().qpos = nullptr;
  for (int i = 0; i < nq_ && i < sample.nq; ++i) qpos_.push_back(sample.qpos[i]);
}

void Recorder::finish_stream(const std::filesystem::path& dir) const {
  if (!stream_) return;
  if (recorded_ == 0 && !stream_->timeseries->finished()) {
    append_timeseries_header(stream_->timeseries->line_buffer(), {});
    stream_->timeseries->commit_line();
  }
  stream_->timeseries->finish(dir);
  stream_->replay->finish(dir);
}

}  // namespace wheeltwin::run
