#include "wheeltwin/scenario/scenario_error.hpp"

#include <sstream>

namespace wheeltwin::scenario {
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
  s << file << ':' << line << ':' << column << ": " << key_path;
  if (!value.empty()) s << " = " << value;
  s << ": " << rule;
  return s.str();
}

ValidationError::ValidationError(std::vector<Issue> issues)
    : std::runtime_error(join(issues)), issues_(std::move(issues)) {}

}  // namespace wheeltwin::scenario
