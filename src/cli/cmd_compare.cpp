#include <iostream>

#include "commands.hpp"
#include "exit_codes.hpp"
#include "wheeltwin/batch/compare.hpp"
#include "wheeltwin/batch/merge.hpp"

namespace wheeltwin::cli {

Action add_compare(CLI::App& app) {
  struct Options {
    std::string a, b;
  };
  auto o = std::make_shared<Options>();
  auto* cmd = app.add_subcommand("compare", "Print the metrics of two batches side by side");
  cmd->add_option("DIR_A", o->a, "First batch folder (or results.json)")->required();
  cmd->add_option("DIR_B", o->b, "Second batch folder (or results.json)")->required();
  return [o] {
    // each side: its results, shards merged when it has no results.json
    auto load = [](const std::string& dir) {
      std::vector<batch::ResultsSet> sets;
      for (const auto& f : batch::find_results_files({dir}))
        sets.push_back(batch::read_results_json(f));
      return batch::merge_results(sets).merged;
    };
    batch::ResultsSet a, b;
    try {
      a = load(o->a);
      b = load(o->b);
    } catch (const std::exception& e) {
      std::cerr << e.what() << '\n';
      return kExitInvalidInput;
    }
    try {
      std::cout << batch::compare_table(a, b, o->a, o->b);
    } catch (const std::runtime_error& e) {
      std::cerr << e.what() << '\n';
      return kExitInvalidInput;
    }
    return kExitOk;
  };
}

}  // namespace wheeltwin::cli
