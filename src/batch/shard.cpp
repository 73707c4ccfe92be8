#include "wheeltwin/batch/shard.hpp"

#include <cstdlib>
#include <stdexcept>

namespace wheeltwin::batch {
namespace {

bool parse_int(const std::string& s, long& out) {
  if (s.empty()) return false;
  char* end = nullptr;
  out = std::strtol(s.c_str(), &end, 10);
  return end && *end == '\0';
}

}  // namespace

Shard parse_shard(const std::string& text) {
  const auto slash = text.find('/');
  long k = 0, n = 0;
  if (slash == std::string::npos || !parse_int(text.substr(0, slash), k) ||
      !parse_int(text.substr(slash + 1), n) || n < 1 || k < 0 || k >= n || n > 1000000) {
    throw std::invalid_argument("--shard " + text + ": must be K/N with 0 <= K < N (K is 0-based)");
  }
  return Shard{static_cast<int>(k), static_cast<int>(n)};
}

std::optional<Shard> shard_from_environment() {
  const char* id = std::getenv("SLURM_ARRAY_TASK_ID");
  const char* count = std::getenv("SLURM_ARRAY_TASK_COUNT");
  if (!id || !count) return std::nullopt;
  const char* min = std::getenv("SLURM_ARRAY_TASK_MIN");
  long i = 0, n = 0, lo = 0;
  if (!parse_int(id, i) || !parse_int(count, n) || (min && !parse_int(min, lo)) || i - lo < 0 ||
      i - lo >= n) {
    throw std::invalid_argument(
        "SLURM_ARRAY_TASK_ID/SLURM_ARRAY_TASK_MIN/SLURM_ARRAY_TASK_COUNT do not describe a share "
        "(use a contiguous array such as --array=0-N-1, or pass --shard K/N)");
  }
  return Shard{static_cast<int>(i - lo), static_cast<int>(n)};
}

std::vector<std::size_t> shard_indices(std::size_t n, const Shard& s) {
  std::vector<std::size_t> out;
  for (std::size_t i = static_cast<std::size_t>(s.index); i < n;
       i += static_cast<std::size_t>(s.count))
    out.push_back(i);
  return out;
}

std::string results_stem(const Shard& s) {
  if (s.count == 1) return "results";
  return "results.shard-" + std::to_string(s.index) + "-of-" + std::to_string(s.count);
}

}  // namespace wheeltwin::batch
