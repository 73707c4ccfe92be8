#include "wheeltwin/batch/merge.hpp"

#include <algorithm>
#include <map>
#include <set>
#include <stdexcept>

#include "wheeltwin/input/setup_error.hpp"

namespace wheeltwin::batch {

namespace fs = std::filesystem;

MergeOutcome merge_results(const std::vector<ResultsSet>& sets) {
  if (sets.empty()) throw std::runtime_error("merge: no results to merge");
  MergeOutcome out;
  out.merged.plan = sets.front().plan;
  for (const ResultsSet& s : sets) {
    if (s.plan != out.merged.plan)
      throw std::runtime_error(
          "merge: the inputs come from different plans (other scenario files or sweeps)");
  }
  // first row of each id wins; later ones are duplicates
  const std::set<std::string> in_plan(out.merged.plan.begin(), out.merged.plan.end());
  std::map<std::string, const ResultRow*> by_id;
  for (const ResultsSet& s : sets) {
    for (const ResultRow& r : s.rows) {
      if (!in_plan.count(r.id)) {
        out.unknown.push_back(r.id);
        continue;
      }
      if (!by_id.emplace(r.id, &r).second) out.duplicates.push_back(r.id);
    }
  }
  for (const std::string& id : out.merged.plan) {
    const auto it = by_id.find(id);
    if (it == by_id.end()) {
      out.missing.push_back(id);
      continue;
    }
    out.merged.rows.push_back(*it->second);
  }
  return out;
}

std::vector<fs::path> find_results_files(const std::vector<fs::path>& dirs) {
  std::vector<fs::path> files;
  for (const fs::path& d : dirs) {
    if (fs::is_regular_file(d)) {
      files.push_back(d);
      continue;
    }
    std::vector<fs::path> shards;
    if (fs::is_directory(d)) {
      for (const auto& e : fs::directory_iterator(d)) {
        const std::string name = e.path().filename().string();
        if (name.rfind("results.shard-", 0) == 0 && e.path().extension() == ".json")
          shards.push_back(e.path());
      }
    }
    if (shards.empty()) {
      if (!fs::is_regular_file(d / "results.json"))
        throw input::SetupError(d.string(), "no results.json or results.shard-*.json");
      files.push_back(d / "results.json");
      continue;
    }
    std::sort(shards.begin(), shards.end());
    files.insert(files.end(), shards.begin(), shards.end());
  }
  return files;
}

}  // namespace wheeltwin::batch
