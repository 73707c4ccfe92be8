// Biquad cascade: the sections run in transposed direct form II must give the same output as
// the expanded transfer function's difference equation, and reset() must remove transients.
#include <gtest/gtest.h>

#include <array>
#include <random>
#include <vector>

#include "wheeltwin/control/iir_filter.hpp"
#include "wheeltwin/testing/tolerance.hpp"

namespace wc = wheeltwin::control;
using wheeltwin::testing::absolute;
using wheeltwin::testing::relative;

namespace {

// two stable sections: a resonant pair and a first-order low-pass
std::array<wc::Biquad, wc::SosFilter::kMaxSections> example_sections() {
  std::array<wc::Biquad, wc::SosFilter::kMaxSections> s{};
  s[0] = {0.2, 0.3, 0.1, -1.1, 0.5};
  s[1] = {0.4, 0.4, 0.0, -0.2, 0.0};
  return s;
}

// polynomial product in q = z^-1
std::vector<double> multiply(const std::vector<double>& a, const std::vector<double>& b) {
  std::vector<double> c(a.size() + b.size() - 1, 0.0);
  for (std::size_t i = 0; i < a.size(); ++i) {
    for (std::size_t k = 0; k < b.size(); ++k) c[i + k] += a[i] * b[k];
  }
  return c;
}

}  // namespace

TEST(IirFilter, CascadeMatchesExpandedDifferenceEquation) {
  const auto s = example_sections();
  wc::SosFilter f;
  f.set_sections(s, 2);
  const std::vector<double> num =
      multiply({s[0].b0, s[0].b1, s[0].b2}, {s[1].b0, s[1].b1, s[1].b2});
  const std::vector<double> den = multiply({1.0, s[0].a1, s[0].a2}, {1.0, s[1].a1, s[1].a2});

  std::mt19937 rng(7);
  std::normal_distribution<double> noise(0.0, 1.0);
  std::vector<double> x(400), y(400, 0.0);
  for (double& v : x) v = noise(rng);
  for (std::size_t n = 0; n < x.size(); ++n) {
    double acc = 0.0;
    for (std::size_t i = 0; i < num.size() && i <= n; ++i) acc += num[i] * x[n - i];
    for (std::size_t i = 1; i < den.size() && i <= n; ++i) acc -= den[i] * y[n - i];
    y[n] = acc;
    EXPECT_WITHIN(f.step(x[n]), y[n], absolute(1e-12));
  }
}

TEST(IirFilter, ResetToConstantInputGivesNoTransient) {
  wc::SosFilter f;
  f.set_sections(example_sections(), 2);
  const double dc = f.dc_gain();
  EXPECT_WITHIN(dc, (0.6 / 0.4) * (0.8 / 0.8), relative(1e-12));
  f.reset(2.5);
  for (int i = 0; i < 50; ++i) EXPECT_WITHIN(f.step(2.5), 2.5 * dc, absolute(1e-12));
}

TEST(IirFilter, ResponseAtDcAndNyquistMatchesCoefficientSums) {
  wc::SosFilter f;
  const auto s = example_sections();
  f.set_sections(s, 2);
  EXPECT_WITHIN(std::abs(f.response(0.0, 200.0)), f.dc_gain(), relative(1e-12));
  // at Nyquist q = -1: (b0 - b1 + b2) / (1 - a1 + a2) per section
  const double nyq = (s[0].b0 - s[0].b1 + s[0].b2) / (1.0 - s[0].a1 + s[0].a2) *
                     (s[1].b0 - s[1].b1 + s[1].b2) / (1.0 - s[1].a1 + s[1].a2);
  EXPECT_WITHIN(f.response(100.0, 200.0).real(), nyq, absolute(1e-12));
}
