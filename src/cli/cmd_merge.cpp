#include <cstdio>
#include <iostream>

#include "commands.hpp"
#include "exit_codes.hpp"
#include "wheeltwin/batch/merge.hpp"

namespace wheeltwin::cli {

Action add_merge(CLI::App& app) {
  struct Options {
    std::vector<std::string> dirs;
    std::string out;
    bool quiet = false;
  };
  auto o = std::make_shared<Options>();
  auto* cmd =
      app.add_subcommand("merge", "Combine shard results of one batch into one results set");
  cmd->add_option("DIR", o->dirs, "Batch output folders (or results*.json files)")->required();
  cmd->add_option("--out", o->out,
                  "Folder for results.csv/json and points.csv (default: first DIR)");
  cmd->add_flag("-q,--quiet", o->quiet, "Print nothing but problems");
  return [o] {
    std::vector<batch::ResultsSet> sets;
    try {
      std::vector<std::filesystem::path> dirs(o->dirs.begin(), o->dirs.end());
      for (const auto& f : batch::find_results_files(dirs))
        sets.push_back(batch::read_results_json(f));
    } catch (const std::exception& e) {
      std::cerr << e.what() << '\n';
      return kExitInvalidInput;
    }
    batch::MergeOutcome m;
    try {
      m = batch::merge_results(sets);
    } catch (const std::exception& e) {
      std::cerr << e.what() << '\n';
      return kExitInvalidInput;
    }
    const std::filesystem::path out =
        std::filesystem::path(o->out.empty() ? o->dirs.front() : o->out);
    batch::write_results(out, "results", m.merged);
    for (const auto& id : m.duplicates) std::cerr << "duplicate: " << id << '\n';
    for (const auto& id : m.missing) std::cerr << "missing: " << id << '\n';
    for (const auto& id : m.unknown) std::cerr << "not in the plan: " << id << '\n';
    std::size_t failed = 0, missed = 0;
    for (const auto& r : m.merged.rows) {
      failed += r.status != "ok";
      missed += r.failed_expectation();
    }
    if (!o->quiet) {
      std::printf(
          "merged %zu inputs: %zu of %zu runs, %zu duplicates, %zu missing, %zu failed, %zu failed "
          "expectations; results in %s\n",
          sets.size(), m.merged.rows.size(), m.merged.plan.size(), m.duplicates.size(),
          m.missing.size(), failed, missed, (out / "results.json").string().c_str());
    }
    if (!m.duplicates.empty() || !m.missing.empty() || !m.unknown.empty()) return kExitIncomplete;
    return failed > 0 || missed > 0 ? kExitRunFailed : kExitOk;
  };
}

}  // namespace wheeltwin::cli
