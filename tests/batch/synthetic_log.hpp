// Synthetic run logs for the metrics tests: rows every 0.01 s whose values a test sets by hand.
#pragma once

#include <cmath>
#include <vector>

#include "wheeltwin/run/metrics.hpp"

namespace wheeltwin::run {

/// Rows every 0.01 s for duration_s [s]; f fills each row from its time.
template <typename F>
std::vector<Row> log_of(double duration_s, F f) {
  std::vector<Row> rows;
  const int n = static_cast<int>(std::lround(duration_s / 0.01));
  for (int i = 0; i <= n; ++i) {
    Row r;
    r.t_s = 0.01 * i;
    f(r);
    rows.push_back(r);
  }
  return rows;
}

}  // namespace wheeltwin::run
