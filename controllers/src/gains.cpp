#include "wheeltwin/control/gains.hpp"

namespace wheeltwin::control {

bool GainSet::set(std::string_view name, double value) noexcept {
  for (std::size_t i = 0; i < size_; ++i) {
    if (names_[i] == name) {
      values_[i] = value;
      return true;
    }
  }
  if (size_ == kCapacity) return false;
  names_[size_] = name;
  values_[size_] = value;
  ++size_;
  return true;
}

double GainSet::get(std::string_view name, double fallback) const noexcept {
  for (std::size_t i = 0; i < size_; ++i) {
    if (names_[i] == name) return values_[i];
  }
  return fallback;
}

bool GainSet::contains(std::string_view name) const noexcept {
  for (std::size_t i = 0; i < size_; ++i) {
    if (names_[i] == name) return true;
  }
  return false;
}

const GainSpec* find_gain(std::span<const GainSpec> specs, std::string_view name) noexcept {
  for (const GainSpec& s : specs) {
    if (name == s.name) return &s;
  }
  return nullptr;
}

bool read_gains(std::span<const GainSpec> specs, const GainSet& gains,
                std::span<double> values) noexcept {
  if (values.size() < specs.size()) return false;
  for (std::size_t i = 0; i < specs.size(); ++i) {
    const double v = gains.get(specs[i].name, specs[i].default_value);
    if (!(v >= specs[i].min_value && v <= specs[i].max_value)) return false;
    values[i] = v;
  }
  return true;
}

}  // namespace wheeltwin::control
