#include "wheeltwin/input/json_text.hpp"

#include <cmath>
#include <cstdio>

#include "wheeltwin/input/strict_yaml.hpp"

namespace wheeltwin::input {

std::string json_quoted(std::string_view s) {
  std::string out = "\"";
  while (!s.empty()) {
    // the longest clean prefix goes through as it is, then one offending byte is escaped
    std::size_t bad = s.size();
    const auto problem = text_problem(s, &bad);
    if (!problem) bad = s.size();
    for (const char c : s.substr(0, bad)) {
      if (c == '"' || c == '\\') out += '\\';
      out += c;
    }
    if (bad == s.size()) break;
    const auto b = static_cast<unsigned char>(s[bad]);
    if (b < 0x80) {
      char buf[8];
      std::snprintf(buf, sizeof buf, "\\u%04x", b);
      out += buf;
      s.remove_prefix(bad + 1);
    } else if (b == 0xC2 && bad + 1 < s.size() && static_cast<unsigned char>(s[bad + 1]) >= 0x80 &&
               static_cast<unsigned char>(s[bad + 1]) <= 0x9F) {
      // a C1 control character: valid UTF-8, escaped
      char buf[8];
      std::snprintf(buf, sizeof buf, "\\u%04x", static_cast<unsigned char>(s[bad + 1]));
      out += buf;
      s.remove_prefix(bad + 2);
    } else {
      out += "\xEF\xBF\xBD";
      s.remove_prefix(bad + 1);
    }
  }
  return out + "\"";
}

std::string json_number(double v) {
  if (!std::isfinite(v)) return "null";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.10g", v);
  return buf;
}

}  // namespace wheeltwin::input
