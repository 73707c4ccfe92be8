// The one error of set-up: every reader of a file the tools are given (scenarios, tyre and
// tuning files, gains files, the runtime's configuration, models, input files) throws
// SetupError, located at the file, line, column and key of the value that breaks a rule. The
// command line catches it and exits with "bad input" (2). The control step never throws: it
// returns a status (docs/architecture.md, "Set-up errors and typed schema").
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

namespace wheeltwin::input {

/// One violated rule, located in its file.
struct Issue {
  std::string file;      ///< File the value came from (the path as given).
  int line = 0;          ///< 1-based line, 0 when unknown.
  int column = 0;        ///< 1-based column, 0 when unknown.
  std::string key_path;  ///< Dotted key path, e.g. "road.patches[1].theta" ("" for the file).
  std::string value;     ///< The offending value as written ("" when missing).
  std::string rule;      ///< The rule it violates, e.g. "must be > 0".
  /// False when the node had no position of its own (absent, or built rather than parsed) and
  /// the document's start (line 1) stands in for it.
  bool exact = true;

  /// "file:line:column: key.path = value: rule" (" = value" only when there is a value); an
  /// issue of the whole file (no line, no key) is "file: rule".
  std::string to_string() const;
};

/// Thrown by set-up code when an input violates one or more rules; what() lists them all, one
/// a line.
class SetupError : public std::runtime_error {
 public:
  explicit SetupError(std::vector<Issue> issues);
  explicit SetupError(Issue issue);
  /// An issue of the whole file (cannot be opened, is not a regular file, is no model...).
  SetupError(const std::string& file, const std::string& rule);

  const std::vector<Issue>& issues() const noexcept { return issues_; }
  /// The first issue's rule, e.g. "is a FIFO: must be a regular file".
  const std::string& rule() const noexcept { return issues_.front().rule; }

 private:
  std::vector<Issue> issues_;
};

}  // namespace wheeltwin::input
