#include "progress.hpp"

#include <unistd.h>

#include <cstdio>

namespace wheeltwin::batch {

Progress::Progress(std::size_t total, bool quiet)
    : total_(total),
      quiet_(quiet),
      tty_(::isatty(STDERR_FILENO) == 1),
      start_(std::chrono::steady_clock::now()),
      last_(start_) {}

void Progress::finished(bool failed) {
  std::lock_guard<std::mutex> lock(mutex_);
  ++done_;
  if (failed) ++failed_;
  const auto now = std::chrono::steady_clock::now();
  // a terminal line five times a second, a plain line every ten seconds
  const double every_s = tty_ ? 0.2 : 10.0;
  if (std::chrono::duration<double>(now - last_).count() >= every_s) {
    last_ = now;
    print(false);
  }
}

void Progress::close() {
  std::lock_guard<std::mutex> lock(mutex_);
  print(true);
}

void Progress::print(bool final_line) {
  if (quiet_) return;
  const double elapsed_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  const double rate = elapsed_s > 0 ? static_cast<double>(done_) / elapsed_s : 0.0;
  const double eta_s = rate > 0 ? static_cast<double>(total_ - done_) / rate : 0.0;
  std::fprintf(stderr, "%s%zu/%zu done, %zu failed, %.2f runs/s, ETA %.0f s%s", tty_ ? "\r" : "",
               done_, total_, failed_, rate, eta_s, tty_ && !final_line ? "   " : "\n");
  std::fflush(stderr);
}

}  // namespace wheeltwin::batch
