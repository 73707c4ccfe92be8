// The metrics of summary.json ("metrics"): one table of {name, unit, accessor} that the
// summary writer, the run verdict and batch read, so a metric is named in one place.
#pragma once

#include <span>

#include "wheeltwin/run/run_scenario.hpp"

namespace wheeltwin::run {

/// One metric of a run's summary.
struct SummaryMetric {
  const char* name;  ///< Key in summary.json's "metrics" (and a batch results column).
  const char* unit;  ///< Its unit as text ("-" for a count or a ratio).
  double (*value)(const RunResult& r);  ///< The value of run r (NaN: undefined, written null).
  bool integer = false;                 ///< Written as an integer (a count or a flag).
  bool every_ok_run = false;  ///< Every ok run defines it: non-finite makes the run an error.
  bool wall_clock = false;    ///< Depends on the machine's speed, not on the run alone.
};

/// Every summary metric, in the order the verdict checks them.
std::span<const SummaryMetric> summary_metrics() noexcept;

/// The summary metric called name; nullptr when none is.
const SummaryMetric* find_summary_metric(const char* name) noexcept;

}  // namespace wheeltwin::run
