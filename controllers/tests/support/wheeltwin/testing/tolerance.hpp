// The one tolerance helper of the test suites: a value matches when it is within
// abs + rel * |expected| of the expected value.
#pragma once

#include <gtest/gtest.h>

#include <cmath>
#include <sstream>
#include <string>

namespace wheeltwin::testing {

/// An absolute and a relative tolerance; a value passes within abs + rel * |expected|.
struct Tolerance {
  double abs = 0.0;
  double rel = 0.0;
  double bound(double expected) const { return abs + rel * std::abs(expected); }
};

/// Absolute tolerance only.
inline Tolerance absolute(double a) {
  return {a, 0.0};
}
/// Relative tolerance only.
inline Tolerance relative(double r) {
  return {0.0, r};
}

/// Passes when actual is finite and within tol of expected; the failure message states both
/// values, the difference and the bound.
inline ::testing::AssertionResult within(double actual, double expected, Tolerance tol,
                                         const std::string& what = "") {
  const double diff = std::abs(actual - expected);
  if (std::isfinite(actual) && diff <= tol.bound(expected)) return ::testing::AssertionSuccess();
  std::ostringstream s;
  s.precision(10);
  s << (what.empty() ? "value" : what) << ": actual " << actual << ", expected " << expected
    << ", |diff| " << diff << " > bound " << tol.bound(expected) << " (abs " << tol.abs << ", rel "
    << tol.rel << ")";
  return ::testing::AssertionFailure() << s.str();
}

}  // namespace wheeltwin::testing

// the tolerance is the variadic tail so that a braced Tolerance{a, r} needs no parentheses
#define EXPECT_WITHIN(actual, expected, ...) \
  EXPECT_TRUE(::wheeltwin::testing::within((actual), (expected), (__VA_ARGS__), #actual))
#define ASSERT_WITHIN(actual, expected, ...) \
  ASSERT_TRUE(::wheeltwin::testing::within((actual), (expected), (__VA_ARGS__), #actual))
