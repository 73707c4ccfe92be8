// The message of an expected error, for tests that pin what a user reads.
#pragma once

#include <string>
#include <utility>

namespace wheeltwin::testing {

/// The what() of the Error that fn() throws; "" when it throws none.
template <class Error, class Fn>
std::string error_message(Fn&& fn) {
  try {
    std::forward<Fn>(fn)();
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

}  // namespace wheeltwin::testing
