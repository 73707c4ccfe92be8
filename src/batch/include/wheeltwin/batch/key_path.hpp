// Dotted key paths into a YAML document ("road.theta", "road.patches[1].theta",
// "controller.gains.k_x"): how sweeps and Monte Carlo samples change one scalar.
#pragma once

#include <yaml-cpp/yaml.h>

#include <string>

namespace wheeltwin::batch {

/// Sets the scalar at key_path in root to text, creating missing mappings on the way.
/// The node keeps its position in the file when it existed, so validation messages still
/// name the original line. Returns an empty string on success, else why the path cannot
/// be set (a segment is not a mapping, an index is out of range, the target is not a
/// scalar).
std::string set_scalar(YAML::Node root, const std::string& key_path, const std::string& text);

/// True when key_path is well formed: segments of [A-Za-z0-9_] with optional [index].
bool valid_key_path(const std::string& key_path);

}  // namespace wheeltwin::batch
