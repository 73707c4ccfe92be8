#include <iostream>
#include <string>
#include <vector>

#include "batch/referenced_files.hpp"
#include "batch/run_plan.hpp"
#include "cli/commands.hpp"
#include "cli/exit_codes.hpp"
#include "scenario/scenario_error.hpp"
#include "scenario/scenario_loader.hpp"

namespace wheeltwin::cli {

Action add_validate(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "validate", "Check scenario files (sweeps and Monte Carlo expanded) without running them");
  auto files = std::make_shared<std::vector<std::string>>();
  cmd->add_option("FILE", *files, "Scenario YAML files")->required()->check(CLI::ExistingFile);
  return [files] {
    int code = kExitOk;
    for (const std::string& f : *files) {
      try {
        // expanded as the batch expands it: every sweep point and sample is checked
        const batch::RunPlan plan = batch::make_plan({f});
        const std::size_t runs = plan.runs.size();
        // and the files it references, loaded as a run loads them
        const std::vector<std::string> errors = batch::referenced_file_errors(plan);
        if (!errors.empty()) {
          for (const std::string& e : errors) std::cerr << e << '\n';
          code = kExitInvalidInput;
          continue;
        }
        std::cout << f << ": ok";
        if (runs != 1) std::cout << " (" << runs << " runs)";
        std::cout << '\n';
      } catch (const scenario::ValidationError& e) {
        std::cerr << e.what() << '\n';
        code = kExitInvalidInput;
      } catch (const std::exception& e) {
        std::cerr << e.what() << '\n';
        code = kExitInvalidInput;
      }
    }
    return code;
  };
}

}  // namespace wheeltwin::cli
