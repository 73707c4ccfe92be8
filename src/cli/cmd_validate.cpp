#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <iostream>
#include <stdexcept>
#include <string>
#include <vector>

#include "commands.hpp"
#include "exit_codes.hpp"
#include "wheeltwin/batch/referenced_files.hpp"
#include "wheeltwin/batch/run_cost.hpp"
#include "wheeltwin/batch/run_plan.hpp"
#include "wheeltwin/deploy/reference_feasibility.hpp"
#include "wheeltwin/gains/gains_file.hpp"
#include "wheeltwin/input/setup_error.hpp"
#include "wheeltwin/scenario/scenario_loader.hpp"
#include "wheeltwin/tune/tune_spec.hpp"

namespace wheeltwin::cli {
namespace {

enum class FileKind { kScenario, kTuning, kGains };

// what a file holds, from its top-level keys: a tuning file names its scenario sets, a gains
// file its law; anything else (unparsable YAML included) is checked as a scenario
FileKind kind_of(const std::string& file) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(file, ec) ||
      std::filesystem::file_size(file, ec) > (16u << 20) || ec)
    return FileKind::kScenario;
  try {
    const YAML::Node root = YAML::LoadFile(file);
    if (!root.IsMap()) return FileKind::kScenario;
    if (root["scenarios"].IsDefined() && !root["duration_s"].IsDefined()) return FileKind::kTuning;
    if (root["law"].IsDefined() && !root["duration_s"].IsDefined()) return FileKind::kGains;
  } catch (const YAML::Exception&) {
  }
  return FileKind::kScenario;
}

// checks one file; the text after "FILE: ok" (with dry_run, the lines of its projected cost)
std::string validate_file(const std::string& f, bool dry_run) {
  switch (kind_of(f)) {
    case FileKind::kTuning: {
      const tune::TuneSpec t = tune::load_tune_spec(f);
      return " (tuning file: law " + t.law + ", " + std::to_string(t.gains.size()) +
             " tuned gains, " + std::to_string(t.tuning.runs.size()) + " tuning runs, " +
             std::to_string(t.held_out.runs.size()) + " held out)";
    }
    case FileKind::kGains: {
      const gains::GainsDocument g = gains::load_gains_file(f);
      return " (gains file: law " + g.law + ", " + std::to_string(g.gains.size()) + " gains)";
    }
    case FileKind::kScenario:
      break;
  }
  // expanded as the batch expands it: every sweep point and sample is checked, deployed runs
  // also against the runtime configuration's limits
  const batch::RunPlan plan = batch::make_plan({f});
  // and the files it references, loaded as a run loads them
  const std::vector<std::string> errors = batch::referenced_file_errors(plan);
  if (!errors.empty()) {
    std::string all;
    for (const std::string& e : errors) all += (all.empty() ? "" : "\n") + e;
    throw std::runtime_error(all);
  }
  for (const batch::RunSpec& r : plan.runs) deploy::require_feasible(r.scenario);
  const std::size_t runs = plan.runs.size();
  std::string what = runs != 1 ? " (" + std::to_string(runs) + " runs)" : "";
  if (dry_run) {
    for (const std::string& line : batch::describe_cost(batch::project_plan(plan)))
      what += "\n" + line;
  }
  return what;
}

}  // namespace

Action add_validate(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "validate",
      "Check scenario files (sweeps and Monte Carlo expanded), tuning files and gains files "
      "without running them");
  auto files = std::make_shared<std::vector<std::string>>();
  auto dry_run = std::make_shared<bool>(false);
  cmd->add_option("FILE", *files, "Scenario, tuning or gains YAML files")
      ->required()
      ->check(CLI::ExistingFile);
  cmd->add_flag("--dry-run", *dry_run,
                "Also print what each scenario file will cost: runs, simulated seconds, physics "
                "steps, log rows, the projected output size and each cap it is checked against");
  return [files, dry_run] {
    int code = kExitOk;
    for (const std::string& f : *files) {
      try {
        // checked before anything is printed: an invalid file never reads "ok"
        const std::string what = validate_file(f, *dry_run);
        std::cout << f << ": ok" << what << '\n';
      } catch (const std::exception& e) {
        std::cerr << e.what() << '\n';
        code = kExitInvalidInput;
      }
    }
    return code;
  };
}

}  // namespace wheeltwin::cli
