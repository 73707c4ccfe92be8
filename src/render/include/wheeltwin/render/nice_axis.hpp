// Axis ranges and tick values by the 1-2-5 rule, for the inset plots of videos.
#pragma once

#include <string>
#include <vector>

namespace wheeltwin::render {

/// An axis from `lo` to `hi` with ticks every `step` (1, 2 or 5 times a power of ten), `count`
/// ticks including both ends, labelled with `decimals` digits after the point.
struct NiceAxis {
  double lo = 0.0, hi = 1.0, step = 0.2;
  int count = 6;
  int decimals = 1;
  /// printf format of a tick label, e.g. "%.2f".
  std::string format() const;
  /// The tick labels, lo first.
  std::vector<std::string> labels() const;
};

/// The smallest 1-2-5 axis with at most `max_ticks` ticks (>= 2) that holds [lo, hi]. A span
/// below `min_span` (> 0) is widened to it (upwards from lo, or around zero when lo < 0).
NiceAxis nice_axis(double lo, double hi, int max_ticks, double min_span);

}  // namespace wheeltwin::render
