// Reading the `road` block of a scenario and the tyre parameter files of models/tyres/.
#pragma once

#include <filesystem>
#include <string>

#include "wheeltwin/scenario/road_spec.hpp"
#include "wheeltwin/scenario/yaml_reader.hpp"

namespace wheeltwin::scenario {

/// Reads and validates `road` from the scenario's top-level mapping (absent: defaults).
/// `road.tyre` names a parameter set in models/tyres/ (or a path to one); its file is read
/// with load_tyre() and its own issues are thrown as a input::SetupError.
RoadSpec read_road(MapReader& scenario_root);

/// The file of a tyre parameter set: name_or_path if it names an existing file, else
/// <model dir>/tyres/<name>.yaml (model dir: $WHEELTWIN_MODEL_DIR or the source tree's).
std::filesystem::path tyre_file(const std::string& name_or_path);

/// Loads a tyre parameter set. Throws input::SetupError naming file, line, key and rule.
TyreSpec load_tyre(const std::filesystem::path& file);

}  // namespace wheeltwin::scenario
