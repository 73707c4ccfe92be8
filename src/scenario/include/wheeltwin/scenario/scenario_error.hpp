// Validation errors of scenario-like YAML files, worded
// "file:line:column: key.path = value: rule".
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

namespace wheeltwin::scenario {

/// One violated rule, located in its file.
struct Issue {
  std::string file;      ///< File the value came from.
  int line = 0;          ///< 1-based line, 0 when unknown.
  int column = 0;        ///< 1-based column, 0 when unknown.
  std::string key_path;  ///< Dotted key path, e.g. "road.patches[1].theta".
  std::string value;     ///< The offending value as written ("" when missing).
  std::string rule;      ///< The rule it violates, e.g. "must be > 0".
  /// False when the node had no position of its own (absent, or built rather than parsed) and
  /// the document's start (line 1) stands in for it.
  bool exact = true;

  /// "file:line:column: key.path = value: rule".
  std::string to_string() const;
};

/// Thrown by loaders when a file violates one or more rules; what() lists them all, one a line.
class ValidationError : public std::runtime_error {
 public:
  explicit ValidationError(std::vector<Issue> issues);
  const std::vector<Issue>& issues() const noexcept { return issues_; }

 private:
  std::vector<Issue> issues_;
};

}  // namespace wheeltwin::scenario
