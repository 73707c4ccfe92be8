// The names a set-up file gives an enumerated key: one table of {value, name} per enum,
// from which both directions (value to name, name to value) and the list of allowed names
// in messages are derived, so the loader, the writers and the command line cannot disagree.
#pragma once

#include <array>
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace wheeltwin::input {

/// One value of an enum and the name files and outputs give it.
template <class E>
struct EnumName {
  E value;
  const char* name;
};

/// Specialise for an enum E with a member `static constexpr std::array<EnumName<E>, N> table`
/// listing every value once, in the order messages list them.
template <class E>
struct EnumNames;

/// An enum with a name table.
template <class E>
concept NamedEnum = requires {
  EnumNames<E>::table;
};

/// The name of e ("" for a value outside the table).
template <NamedEnum E>
constexpr const char* to_string(E e) noexcept {
  for (const EnumName<E>& n : EnumNames<E>::table) {
    if (n.value == e) return n.name;
  }
  return "";
}

/// The value named text; nullopt when no value has that name (names are case-sensitive).
template <NamedEnum E>
constexpr std::optional<E> parse(std::string_view text) noexcept {
  for (const EnumName<E>& n : EnumNames<E>::table) {
    if (text == n.name) return n.value;
  }
  return std::nullopt;
}

/// Every name of E, in table order (the allowed values of a key).
template <NamedEnum E>
std::vector<std::string> names() {
  std::vector<std::string> out;
  for (const EnumName<E>& n : EnumNames<E>::table) out.emplace_back(n.name);
  return out;
}

}  // namespace wheeltwin::input
