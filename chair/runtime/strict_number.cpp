#include "wheeltwin/runtime/strict_number.hpp"

#include <cerrno>
#include <cmath>
#include <cstdlib>

namespace wheeltwin::runtime {

bool strict_number(const char* text, double lo, double hi, double* out) noexcept {
  char* end = nullptr;
  errno = 0;
  const double v = std::strtod(text, &end);
  if (end == text || *end != '\0' || errno == ERANGE || !std::isfinite(v) || v < lo || v > hi)
    return false;
  *out = v;
  return true;
}

}  // namespace wheeltwin::runtime
