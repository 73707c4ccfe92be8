// Splitting a batch into N shares for cluster job arrays: share K (0-based) holds the
// plan's runs i with i mod N == K, so every share is deterministic and the shares are
// disjoint and complete.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

namespace wheeltwin::batch {

/// Share index (0-based) of count shares.
struct Shard {
  int index = 0;
  int count = 1;
};

/// Parses "K/N" with 0 <= K < N. Throws std::invalid_argument with the rule otherwise.
Shard parse_shard(const std::string& text);

/// The share of a Slurm array task: index SLURM_ARRAY_TASK_ID - SLURM_ARRAY_TASK_MIN (MIN
/// taken as 0 when unset) of SLURM_ARRAY_TASK_COUNT; empty outside an array. Throws
/// std::invalid_argument when the variables are inconsistent.
std::optional<Shard> shard_from_environment();

/// Indices in [0, n) of shard s, ascending.
std::vector<std::size_t> shard_indices(std::size_t n, const Shard& s);

/// File stem of a shard's results: "results" for 0/1, else "results.shard-K-of-N".
std::string results_stem(const Shard& s);

}  // namespace wheeltwin::batch
