// Named controller gains: each law publishes a table of GainSpec, and a GainSet carries
// values by name in fixed storage, so configuring a law needs no parsing inside the library.
#pragma once

#include <array>
#include <cstddef>
#include <span>
#include <string_view>

namespace wheeltwin::control {

/// Description of one tunable gain of a law: its default, its admissible range and its unit.
struct GainSpec {
  const char* name;         ///< Key used in scenarios and gain files, e.g. "k_x".
  double default_value;     ///< Value used when the configuration omits it.
  double min_value;         ///< Smallest admissible value (inclusive).
  double max_value;         ///< Largest admissible value (inclusive).
  const char* unit;         ///< Unit as text, e.g. "1/s".
  const char* description;  ///< One line for help texts and reports.
};

/// A fixed-capacity set of (name, value) pairs. Names are views of the law's GainSpec
/// names or of strings owned by the caller for the lifetime of the set.
class GainSet {
 public:
  static constexpr std::size_t kCapacity = 32;

  /// Sets or replaces a value. Returns false when the set is full.
  bool set(std::string_view name, double value) noexcept;
  /// Returns the value for name, or fallback when absent.
  double get(std::string_view name, double fallback) const noexcept;
  /// True when name has a value.
  bool contains(std::string_view name) const noexcept;
  std::size_t size() const noexcept { return size_; }
  std::string_view name(std::size_t i) const noexcept { return names_[i]; }
  double value(std::size_t i) const noexcept { return values_[i]; }

 private:
  std::array<std::string_view, kCapacity> names_{};
  std::array<double, kCapacity> values_{};
  std::size_t size_ = 0;
};

/// Finds the spec called name in specs; nullptr when absent.
const GainSpec* find_gain(std::span<const GainSpec> specs, std::string_view name) noexcept;

/// Reads every gain of specs from gains (defaults where absent) into values, in the order of
/// specs (values.size() >= specs.size()). Returns false, leaving values partly written, when a
/// value lies outside its [min_value, max_value] or is not finite.
bool read_gains(std::span<const GainSpec> specs, const GainSet& gains,
                std::span<double> values) noexcept;

}  // namespace wheeltwin::control
