// Progress of a batch on stderr: on a terminal one live line (done/total, failed, runs/s,
// ETA) rewritten in place, otherwise a plain line every few seconds; nothing when quiet.
#pragma once

#include <chrono>
#include <cstddef>
#include <mutex>

namespace wheeltwin::batch {

/// Thread-safe progress reporter of one batch.
class Progress {
 public:
  /// total runs to do now (already finished ones excluded); quiet prints nothing.
  Progress(std::size_t total, bool quiet);
  /// One run finished (failed: its status is not ok).
  void finished(bool failed);
  /// Prints the final line.
  void close();

 private:
  void print(bool final_line);

  std::mutex mutex_;
  std::size_t total_, done_ = 0, failed_ = 0;
  bool quiet_, tty_;
  std::chrono::steady_clock::time_point start_, last_;
};

}  // namespace wheeltwin::batch
