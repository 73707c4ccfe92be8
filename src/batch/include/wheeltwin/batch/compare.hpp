// `wheeltwin compare`: a metric table of two batches side by side. Runs pair up by
// (scenario name, sweep point, sample), so batches of the same files with other gains or
// code compare run by run.
#pragma once

#include <string>

#include "wheeltwin/batch/results.hpp"

namespace wheeltwin::batch {

/// The table: run counts, failures and expectation pass rates of each side (overall and on
/// the paired runs), then per metric the mean over the paired runs that are ok on both
/// sides, of A and of B, B - A and the change in percent. Throws std::runtime_error when no
/// run pairs.
std::string compare_table(const ResultsSet& a, const ResultsSet& b, const std::string& label_a,
                          const std::string& label_b);

}  // namespace wheeltwin::batch
