// The fixed-rate loop of the chair's main controller: absolute deadlines on CLOCK_MONOTONIC
// through clock_nanosleep, SCHED_FIFO and mlockall where permitted (reported when not), and
// wake-up jitter and deadline-miss statistics kept in fixed storage.
#pragma once

#include <time.h>

#include <array>
#include <atomic>
#include <cstdint>
#include <string>

namespace wheeltwin::runtime {

/// What the real-time set-up achieved.
struct RealtimeSetup {
  bool memory_locked = false;  ///< mlockall(MCL_CURRENT | MCL_FUTURE) succeeded.
  bool fifo = false;           ///< SCHED_FIFO at the requested priority succeeded.
  std::string report;          ///< One line per item, with the reason when refused.
};

/// Tries mlockall and SCHED_FIFO (priority 1-99) for the calling thread. Never fails: what
/// was refused is reported. Set-up only.
RealtimeSetup setup_realtime(int fifo_priority);

/// Wake-up lateness statistics: a histogram of 1 us bins up to 20 ms, plus the maximum.
class JitterStats {
 public:
  static constexpr std::size_t kBins = 20000;
  void add(std::int64_t late_ns) noexcept;
  /// Quantile q in [0, 1] of the lateness [s] (bin upper edge).
  double quantile_s(double q) const noexcept;
  double max_s() const noexcept { return static_cast<double>(max_ns_) * 1e-9; }
  std::uint64_t count() const noexcept { return count_; }

 private:
  std::array<std::uint32_t, kBins + 1> bins_{};
  std::int64_t max_ns_ = 0;
  std::uint64_t count_ = 0;
};

/// Result of a run.
struct LoopStats {
  std::uint64_t cycles = 0;
  std::uint64_t deadline_misses = 0;  ///< Periods whose step ended after the next deadline.
  std::int64_t last_late_ns = 0;      ///< How late the current (or last) period woke [ns].
  JitterStats jitter{};
};

/// Runs step(t_s) every period_s until cycles periods have run (0: until stop is set).
/// t_s is the monotonic time of the deadline [s]. A late period is counted as a miss and the
/// schedule skips ahead instead of bursting.
template <typename Step>
void run_fixed_rate(double period_s, std::uint64_t cycles, const std::atomic<bool>& stop,
                    Step&& step, LoopStats* stats) noexcept {
  const std::int64_t period_ns = static_cast<std::int64_t>(period_s * 1e9);
  timespec now{};
  clock_gettime(CLOCK_MONOTONIC, &now);
  std::int64_t deadline =
      static_cast<std::int64_t>(now.tv_sec) * 1000000000LL + now.tv_nsec + period_ns;
  while ((cycles == 0 || stats->cycles < cycles) && !stop.load(std::memory_order_relaxed)) {
    // sleep to the absolute deadline, then measure how late we woke
    const timespec ts{static_cast<time_t>(deadline / 1000000000LL),
                      static_cast<long>(deadline % 1000000000LL)};
    while (clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &ts, nullptr) != 0) {
    }
    clock_gettime(CLOCK_MONOTONIC, &now);
    const std::int64_t woke = static_cast<std::int64_t>(now.tv_sec) * 1000000000LL + now.tv_nsec;
    stats->last_late_ns = woke - deadline;
    stats->jitter.add(woke - deadline);
    step(static_cast<double>(deadline) * 1e-9);
    ++stats->cycles;

    // the next deadline; a step that ran past it is a miss, and missed periods are skipped
    clock_gettime(CLOCK_MONOTONIC, &now);
    const std::int64_t done = static_cast<std::int64_t>(now.tv_sec) * 1000000000LL + now.tv_nsec;
    deadline += period_ns;
    if (done > deadline) {
      ++stats->deadline_misses;
      deadline += ((done - deadline) / period_ns + 1) * period_ns;
    }
  }
}

}  // namespace wheeltwin::runtime
