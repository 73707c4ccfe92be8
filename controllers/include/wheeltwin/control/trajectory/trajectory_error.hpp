// Set-up errors of the trajectory generator: which segment broke which rule.
#pragma once

#include <string>
#include <utility>
#include <variant>

namespace wheeltwin::control {

/// A rule a path, a speed profile or a sequence violated at set-up. `segment` is the index of
/// the Bezier segment (or sequence piece) at fault, or -1 when the rule is not tied to one
/// (e.g. a non-positive limit). `rule` is a short sentence naming the value and the rule.
struct TrajectoryError {
  int segment = -1;  ///< Index of the offending segment or piece; -1 when global.
  std::string rule;  ///< What was violated, e.g. "waypoints 1 and 2 coincide".

  /// "segment 2: <rule>" or "<rule>" when global.
  std::string message() const {
    return segment >= 0 ? "segment " + std::to_string(segment) + ": " + rule : rule;
  }
};

/// Either a built value or the error that stopped the build. Set-up code only; nothing in it
/// throws unless value() is called on an error (a programming error).
template <class T>
class TrajectoryResult {
 public:
  TrajectoryResult(T value) : v_(std::move(value)) {}                // NOLINT: implicit by design
  TrajectoryResult(TrajectoryError error) : v_(std::move(error)) {}  // NOLINT: implicit by design

  /// True when a value was built.
  bool ok() const noexcept { return v_.index() == 0; }
  explicit operator bool() const noexcept { return ok(); }

  /// The built value; only valid when ok().
  T& value() & { return std::get<0>(v_); }
  const T& value() const& { return std::get<0>(v_); }
  T&& value() && { return std::get<0>(std::move(v_)); }

  /// The error; only valid when !ok().
  const TrajectoryError& error() const { return std::get<1>(v_); }

 private:
  std::variant<T, TrajectoryError> v_;
};

}  // namespace wheeltwin::control
