// Text for hand-written JSON output: strings quoted and escaped, numbers that are always valid
// JSON. Whatever a name holds (quotes, backslashes, control characters, bytes that are not
// UTF-8), the file stays valid JSON.
#pragma once

#include <string>
#include <string_view>

namespace wheeltwin::input {

/// s as a JSON string literal with its quotes: '"' and '\' escaped, control characters as
/// \u00XX, each byte that is not part of valid UTF-8 replaced by U+FFFD.
std::string json_quoted(std::string_view s);

/// v as a JSON number with 10 significant digits; null when v is not finite.
std::string json_number(double v);

}  // namespace wheeltwin::input
