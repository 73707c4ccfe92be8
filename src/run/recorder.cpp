#include "run/recorder.hpp"

namespace wheeltwin::run {

void Recorder::reserve(std::size_t rows, int nq) {
  nq_ = nq;
  rows_.clear();
  rows_.reserve(rows);
  qpos_.clear();
  qpos_.reserve(rows * static_cast<std::size_t>(nq));
  dropped_ = 0;
}

void Recorder::record(const sim::Sample& sample) noexcept {
  if (rows_.size() == rows_.capacity()) {
    ++dropped_;
    return;
  }
  rows_.push_back(sample);
  rows_.back().qpos = nullptr;
  for (int i = 0; i < nq_ && i < sample.nq; ++i) qpos_.push_back(sample.qpos[i]);
}

}  // namespace wheeltwin::run
