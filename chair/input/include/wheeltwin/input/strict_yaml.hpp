// Strict YAML: a file holds exactly one document of valid UTF-8 text without control
// characters, and no mapping holds a key twice. yaml-cpp alone accepts all of these (a second
// document is ignored, the first of two duplicate keys wins), so every YAML the project reads
// goes through parse_strict().
#pragma once

#include <yaml-cpp/yaml.h>

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "wheeltwin/input/setup_error.hpp"

namespace wheeltwin::input {

/// Most nodes one document may expand to (aliases included).
inline constexpr std::size_t kMaxYamlNodes = 1'000'000;

/// The first byte sequence of text that is not valid UTF-8 or is a control character other than
/// tab, line feed and carriage return, worded as a rule; nullopt when the text is clean.
/// offset (when given) receives its byte offset.
std::optional<std::string> text_problem(std::string_view text, std::size_t* offset = nullptr);

/// The parsed document and what breaks strictness; root is null when problems is not empty.
struct StrictDocument {
  YAML::Node root;
  /// Each violated rule, located in the text: the key path is "<document>" for the text as
  /// a whole, the rule e.g. "duplicate key (first given at line 3)".
  std::vector<input::Issue> problems;
};

/// Parses text as strict YAML: control characters, invalid UTF-8, syntax errors, a second
/// document, duplicate keys and documents expanding past kMaxYamlNodes are problems.
/// file names the text in the problems.
StrictDocument parse_strict(const std::string& text, const std::string& file = "");

}  // namespace wheeltwin::input
