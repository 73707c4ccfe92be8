#include "wheeltwin/input/setup_error.hpp"

#include <sstream>

namespace wheeltwin::input {
namespace {

std::string join(const std::vector<Issue>& issues) {
  std::ostringstream s;
  for (std::size_t i = 0; i < issues.size(); ++i) {
    if (i) s << '\n';
    s << issues[i].to_string();
  }
  return s.str();
}

}  // namespace

std::string Issue::to_string() const {
  std::ostringstream s;
  if (line == 0 && key_path.empty()) {
    if (!file.empty()) s << file << ": ";
    s << rule;
    return s.str();
  }
  s << file << ':' << line << ':' << column << ": " << key_path;
  if (!value.empty()) s << " = " << value;
  s << ": " << rule;
  return s.str();
}

SetupError::SetupError(std::vector<Issue> issues)
    : std::runtime_error(join(issues)), issues_(std::move(issues)) {
  if (issues_.empty()) issues_.push_back(Issue{});
}

SetupError::SetupError(Issue issue) : SetupError(std::vector<Issue>{std::move(issue)}) {}

SetupError::SetupError(const std::string& file, const std::string& rule)
    : SetupError(Issue{file, 0, 0, "", "", rule}) {}

}  // namespace wheeltwin::input
