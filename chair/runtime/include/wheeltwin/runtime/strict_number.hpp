// A number given on a command line (wheeltwin-controller, wheeltwin-host): the whole text,
// finite and within bounds, or a refusal.
#pragma once

namespace wheeltwin::runtime {

/// Parses text as a number that is the whole of it, finite and in [lo, hi] into *out.
/// False (and *out untouched) otherwise.
bool strict_number(const char* text, double lo, double hi, double* out) noexcept;

}  // namespace wheeltwin::runtime
