// Combining the results of several shards (or batches of the same plan) into one set in
// plan order, detecting runs present twice and runs of the plan present nowhere.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "wheeltwin/batch/results.hpp"

namespace wheeltwin::batch {

/// The merged set and what was wrong with the inputs.
struct MergeOutcome {
  ResultsSet merged;                    ///< Rows in plan order, shard 0 of 1.
  std::vector<std::string> duplicates;  ///< Ids found in more than one input (first kept).
  std::vector<std::string> missing;     ///< Ids of the plan found in no input.
  std::vector<std::string> unknown;     ///< Ids not in the plan (dropped).
};

/// Merges sets that share one plan. Throws std::runtime_error when the plans differ or
/// sets is empty.
MergeOutcome merge_results(const std::vector<ResultsSet>& sets);

/// The results files of dirs: every DIR/results.shard-K-of-N.json (sorted) when there are
/// any (a merge's own results.json is then ignored), else DIR/results.json; a path naming
/// a file is taken as it is.
/// Throws std::runtime_error when an input holds none.
std::vector<std::filesystem::path> find_results_files(
    const std::vector<std::filesystem::path>& dirs);

}  // namespace wheeltwin::batch
