#include "wheeltwin/control/iir_filter.hpp"

#include <cmath>

namespace wheeltwin::control {

void SosFilter::set_sections(const std::array<Biquad, kMaxSections>& sections,
                             std::size_t n) noexcept {
  n_ = n < kMaxSections ? n : kMaxSections;
  sections_ = sections;
  reset(0.0);
}

double SosFilter::step(double x) noexcept {
  // transposed direct form II, section by section
  double y = x;
  for (std::size_t i = 0; i < n_; ++i) {
    const Biquad& s = sections_[i];
    auto& w = state_[i];
    const double out = s.b0 * y + w[0];
    w[0] = s.b1 * y - s.a1 * out + w[1];
    w[1] = s.b2 * y - s.a2 * out;
    y = out;
  }
  return y;
}

void SosFilter::reset(double x) noexcept {
  // steady state of each section for a constant input: out = g in, delays from the recursion
  double in = x;
  for (std::size_t i = 0; i < kMaxSections; ++i) {
    if (i >= n_) {
      state_[i] = {0.0, 0.0};
      continue;
    }
    const Biquad& s = sections_[i];
    const double den = 1.0 + s.a1 + s.a2;
    const double out = den != 0.0 ? in * (s.b0 + s.b1 + s.b2) / den : 0.0;
    state_[i][1] = s.b2 * in - s.a2 * out;
    state_[i][0] = s.b1 * in - s.a1 * out + state_[i][1];
    in = out;
  }
}

std::complex<double> SosFilter::response(double f_hz, double fs_hz) const noexcept {
  const std::complex<double> q = std::polar(1.0, -2.0 * M_PI * f_hz / fs_hz);
  std::complex<double> h = 1.0;
  for (std::size_t i = 0; i < n_; ++i) {
    const Biquad& s = sections_[i];
    h *= (s.b0 + q * (s.b1 + q * s.b2)) / (1.0 + q * (s.a1 + q * s.a2));
  }
  return h;
}

double SosFilter::dc_gain() const noexcept {
  double g = 1.0;
  for (std::size_t i = 0; i < n_; ++i) {
    const Biquad& s = sections_[i];
    g *= (s.b0 + s.b1 + s.b2) / (1.0 + s.a1 + s.a2);
  }
  return g;
}

}  // namespace wheeltwin::control
