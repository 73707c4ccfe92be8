// The runs a batch consists of: scenario files (or folders of them) expanded by their
// `sweep:` and `monte_carlo:` blocks into validated scenarios with stable ids.
//
// sweep: a mapping whose keys are scalar key paths (road.theta, controller.gains.k_x,
// plant.occupant_kg, initial_pose.x_m, road.patches[0].theta, ...) and whose values are a
// list of values or a range {from, to, step} / {from, to, count}. Axes combine as a
// cartesian product, first key outermost. The key `zip` holds a list of groups, each a
// mapping of key paths to equally long lists that advance together (one axis per group).
//
// monte_carlo: {seed, count, vary: {key path: distribution}} with distributions
// {uniform: [min, max]}, {normal: [mean, std]} (optional clamp: [lo, hi]) and
// {choice: [values...]}. Every sweep point gets the same count samples (common random
// numbers), sample k drawn from (seed, k) only.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "wheeltwin/scenario/scenario.hpp"

namespace wheeltwin::batch {

/// (key path, value as text) pairs, in the order of the file.
using Values = std::vector<std::pair<std::string, std::string>>;

/// One run of a batch.
struct RunSpec {
  std::string id;               ///< Stable id: scenario name + hash of the resolved document.
  std::string file;             ///< The scenario file it came from.
  int point = 0;                ///< Index of the sweep point within its file (0 without a sweep).
  int sample = -1;              ///< Monte Carlo sample index (-1 without monte_carlo).
  Values sweep_values;          ///< The sweep point's values.
  Values sample_values;         ///< The Monte Carlo sample's values.
  scenario::Scenario scenario;  ///< Validated, ready to run.
};

/// Most runs one file may expand to (sweep points x Monte Carlo samples).
inline constexpr std::size_t kMaxRunsPerFile = 1000000;

/// The work an expansion did: what a rejected file costs (tests count it).
struct ExpandStats {
  std::size_t documents_parsed = 0;   ///< YAML parses of the file's text.
  std::size_t scenarios_checked = 0;  ///< Scenario validations (one per run, and the base).
};

/// The runs of a batch, in a fixed order (files in command-line order, folders sorted by
/// name, then sweep points, then samples); duplicates (same id) appear once.
struct RunPlan {
  std::vector<RunSpec> runs;
  std::vector<std::string> duplicates;  ///< Ids that appeared more than once (kept once).
};

/// The scenario files named by inputs: files as given, folders by their *.yaml / *.yml
/// files sorted by name. Throws std::runtime_error for a path that does not exist.
std::vector<std::filesystem::path> collect_scenario_files(
    const std::vector<std::filesystem::path>& inputs);

/// Expands one scenario file. Throws input::SetupError listing every issue (with
/// file, line and the sweep point that caused it) or std::runtime_error for unreadable files.
/// overrides (`--set KEY=VALUE`) are set in every run after its sweep and sample values and
/// join its sweep_values (so results show them as columns and they change the run's id).
/// A run that fails with exactly the issues of the file's base scenario (the file without its
/// sweep and monte_carlo blocks) stops the expansion: the error is the file's own, and the
/// other runs would repeat it. When stats is given, it receives the work done.
std::vector<RunSpec> expand_file(const std::filesystem::path& file, const Values& overrides = {},
                                 ExpandStats* stats = nullptr);

/// Expands every file of inputs into one plan. Throws like expand_file.
RunPlan make_plan(const std::vector<std::filesystem::path>& inputs, const Values& overrides = {});

/// Parses `KEY=VALUE` (a valid key path, a non-empty value) into overrides; returns why not
/// (empty on success).
std::string parse_override(const std::string& text, Values& overrides);

/// "k=v, k=v" of values (for listings).
std::string describe(const Values& values);

}  // namespace wheeltwin::batch
