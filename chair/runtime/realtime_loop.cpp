#include "wheeltwin/runtime/realtime_loop.hpp"

#include <pthread.h>
#include <sched.h>
#include <sys/mman.h>

#include <cerrno>
#include <cstring>

namespace wheeltwin::runtime {

RealtimeSetup setup_realtime(int fifo_priority) {
  RealtimeSetup s;
  // memory: lock current and future pages so that page faults cannot stall the loop
  if (::mlockall(MCL_CURRENT | MCL_FUTURE) == 0) {
    s.memory_locked = true;
    s.report += "mlockall: ok\n";
  } else {
    s.report += std::string("mlockall: refused (") + std::strerror(errno) +
                "): running with pageable memory\n";
  }
  // scheduling: SCHED_FIFO for this thread
  sched_param sp{};
  sp.sched_priority = fifo_priority;
  const int rc = pthread_setschedparam(pthread_self(), SCHED_FIFO, &sp);
  if (rc == 0) {
    s.fifo = true;
    s.report += "SCHED_FIFO priority " + std::to_string(fifo_priority) + ": ok\n";
  } else {
    s.report += std::string("SCHED_FIFO: refused (") + std::strerror(rc) +
                "): running under the default scheduler\n";
  }
  return s;
}

void JitterStats::add(std::int64_t late_ns) noexcept {
  const std::int64_t ns = late_ns < 0 ? 0 : late_ns;
  const std::size_t bin = static_cast<std::size_t>(ns / 1000);
  ++bins_[bin < kBins ? bin : kBins];
  if (ns > max_ns_) max_ns_ = ns;
  ++count_;
}

double JitterStats::quantile_s(double q) const noexcept {
  if (count_ == 0) return 0.0;
  const double target = q * static_cast<double>(count_);
  std::uint64_t seen = 0;
  for (std::size_t i = 0; i <= kBins; ++i) {
    seen += bins_[i];
    if (static_cast<double>(seen) >= target) {
      return i < kBins ? static_cast<double>(i + 1) * 1e-6 : max_s();
    }
  }
  return max_s();
}

}  // namespace wheeltwin::runtime
