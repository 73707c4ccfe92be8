// Loading scenario files: YAML -> validated Scenario. Every violation is reported with
// file, line, column, key path, value and rule before anything runs.
#pragma once

#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <string>

#include "wheeltwin/scenario/scenario.hpp"

namespace wheeltwin::scenario {

/// Reads and validates the scenario file at path. Relative paths inside it (model) resolve
/// against the file's folder. Throws input::SetupError (all issues found) or
/// std::runtime_error (unreadable file, YAML syntax error, with file and line).
Scenario load_scenario(const std::filesystem::path& path);

/// The base scenario of a run family: the file at path with its sweep and monte_carlo
/// blocks left out (a plain scenario file loads as load_scenario does). *family tells
/// whether there was such a block. Throws input::SetupError or std::runtime_error.
Scenario load_base_scenario(const std::filesystem::path& path, bool* family);

/// Validates scenario text; file_label names it in messages, base_dir resolves relative paths.
Scenario parse_scenario(const std::string& text, const std::string& file_label,
                        const std::filesystem::path& base_dir);

/// Validates an already parsed document root (marks give the lines in messages); file_label
/// names it, base_dir resolves relative paths, hash_text is hashed into source_sha256. Keys
/// `sweep` and `monte_carlo` are rejected here: the batch layer expands and strips them.
/// Throws input::SetupError listing every issue.
Scenario parse_scenario_node(const YAML::Node& root, const std::string& file_label,
                             const std::filesystem::path& base_dir, const std::string& hash_text);

/// The bundled chair model, WHEELTWIN_MODEL_DIR/wheelchair.xml unless the environment
/// variable WHEELTWIN_MODEL_DIR names another folder.
std::filesystem::path default_model_path();

}  // namespace wheeltwin::scenario
