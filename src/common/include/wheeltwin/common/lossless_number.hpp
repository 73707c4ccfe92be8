// Text of a double that reads back to the very same double (17 significant digits): what
// run outputs, results tables, run ids and generated configurations write, so that they are
// deterministic and lossless.
#pragma once

#include <cstdio>
#include <string>

namespace wheeltwin::common {

/// Appends the lossless text of v to out.
inline void append_lossless(std::string& out, double v) {
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%.17g", v);
  out += buf;
}

/// The lossless text of v.
inline std::string lossless_text(double v) {
  std::string s;
  append_lossless(s, v);
  return s;
}

}  // namespace wheeltwin::common
