// A cascade of second-order sections (biquads): the IIR filter of the chair's estimators.
// Fixed capacity, no allocation, no exceptions.
#pragma once

#include <array>
#include <complex>
#include <cstddef>

namespace wheeltwin::control {

/// One second-order section H(q) = (b0 + b1 q + b2 q^2) / (1 + a1 q + a2 q^2), q = z^-1.
struct Biquad {
  double b0 = 1.0, b1 = 0.0, b2 = 0.0;  ///< Numerator coefficients [-].
  double a1 = 0.0, a2 = 0.0;            ///< Denominator coefficients, a0 = 1 [-].
};

/// A cascade of up to kMaxSections biquads run in transposed direct form II. A first-order
/// section is a biquad with b2 = a2 = 0. Filtering never allocates and never throws.
class SosFilter {
 public:
  static constexpr std::size_t kMaxSections = 4;

  SosFilter() = default;
  /// Takes the first n sections of sections (n <= kMaxSections; more are ignored) and clears
  /// the state.
  void set_sections(const std::array<Biquad, kMaxSections>& sections, std::size_t n) noexcept;

  /// Filters one sample.
  double step(double x) noexcept;
  /// Sets the state to the steady state of a constant input x (no start-up transient).
  void reset(double x = 0.0) noexcept;
  /// Frequency response at f_hz [Hz] for sample rate fs_hz [Hz].
  std::complex<double> response(double f_hz, double fs_hz) const noexcept;
  /// Gain at DC, the product of the sections' DC gains [-].
  double dc_gain() const noexcept;

  std::size_t size() const noexcept { return n_; }
  const Biquad& section(std::size_t i) const noexcept { return sections_[i]; }

 private:
  std::array<Biquad, kMaxSections> sections_{};
  std::array<std::array<double, 2>, kMaxSections> state_{};  // transposed DF-II delays
  std::size_t n_ = 0;
};

}  // namespace wheeltwin::control
