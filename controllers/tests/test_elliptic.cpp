// Elliptic low-pass design: the dissertation's filter meets its spec, and the design agrees
// with independent computations (AGM complete integrals, Chebyshev and first-order limits).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <complex>

#include "wheeltwin/control/elliptic_design.hpp"
#include "wheeltwin/testing/tolerance.hpp"

namespace wc = wheeltwin::control;
using wheeltwin::testing::absolute;
using wheeltwin::testing::relative;

namespace {

// complete elliptic integral of the first kind by the arithmetic-geometric mean
double complete_k(double k) {
  double a = 1.0, b = std::sqrt(1.0 - k * k);
  for (int i = 0; i < 40; ++i) {
    const double an = 0.5 * (a + b);
    b = std::sqrt(a * b);
    a = an;
  }
  return M_PI / (2.0 * a);
}

double gain_dB(const wc::SosFilter& f, double f_hz, double fs_hz) {
  return 20.0 * std::log10(std::abs(f.response(f_hz, fs_hz)));
}

}  // namespace

TEST(EllipticDesign, DissertationFilterMeetsPassAndStopBandSpec) {
  const wc::EllipticSpec spec;  // 3rd order, 10 Hz, 0.5 dB, 40 dB, 200 Hz
  wc::EllipticLowpass lp;
  ASSERT_EQ(wc::design_elliptic_lowpass(spec, &lp), wc::Status::kOk);
  ASSERT_EQ(lp.filter.size(), 2u);

  // pass band: ripple between 0 and -Rp, reaching both (equiripple)
  double pb_min = 0.0, pb_max = -100.0;
  for (int i = 0; i <= 2000; ++i) {
    const double g = gain_dB(lp.filter, spec.passband_hz * i / 2000.0, spec.sample_rate_hz);
    pb_min = std::min(pb_min, g);
    pb_max = std::max(pb_max, g);
  }
  EXPECT_GE(pb_min, -spec.ripple_dB - 1e-9);
  EXPECT_LE(pb_max, 1e-9);
  EXPECT_WITHIN(pb_min, -spec.ripple_dB, absolute(1e-6));
  EXPECT_WITHIN(pb_max, 0.0, absolute(1e-6));

  // stop band: at least Rs from the computed edge to Nyquist, and the bound is tight
  EXPECT_GT(lp.stopband_hz, spec.passband_hz);
  EXPECT_LT(lp.stopband_hz, 0.5 * spec.sample_rate_hz);
  double sb_max = -400.0;
  for (int i = 0; i <= 4000; ++i) {
    const double f = lp.stopband_hz + (0.5 * spec.sample_rate_hz - lp.stopband_hz) * i / 4000.0;
    sb_max = std::max(sb_max, gain_dB(lp.filter, f, spec.sample_rate_hz));
  }
  EXPECT_LE(sb_max, -spec.stopband_dB + 1e-6);
  EXPECT_WITHIN(sb_max, -spec.stopband_dB, absolute(1e-3));
  EXPECT_WITHIN(lp.filter.dc_gain(), 1.0, absolute(1e-12));
  std::printf("elliptic 3rd order: stop-band edge %.3f Hz\n", lp.stopband_hz);
}

TEST(EllipticDesign, SelectivitySolvesTheDegreeEquation) {
  for (int order = 2; order <= 6; ++order) {
    wc::EllipticSpec spec;
    spec.order = order;
    wc::EllipticPrototype p;
    ASSERT_EQ(wc::design_elliptic_prototype(spec, &p), wc::Status::kOk);
    // N K(k') / K(k) = K(k1') / K(k1), integrals by AGM (independent of the Landen code)
    const double lhs = order * complete_k(std::sqrt(1.0 - p.k * p.k)) / complete_k(p.k);
    const double rhs = complete_k(std::sqrt(1.0 - p.k1 * p.k1)) / complete_k(p.k1);
    EXPECT_WITHIN(lhs, rhs, relative(1e-9)) << "order " << order;
  }
}

TEST(EllipticDesign, DigitalZerosFallOnTheMappedAnalogueZeros) {
  const wc::EllipticSpec spec;
  wc::EllipticLowpass lp;
  ASSERT_EQ(wc::design_elliptic_lowpass(spec, &lp), wc::Status::kOk);
  const double wp = std::tan(M_PI * spec.passband_hz / spec.sample_rate_hz);
  for (std::size_t i = 0; i < lp.analog.n_pairs; ++i) {
    const double f0 = spec.sample_rate_hz / M_PI * std::atan(wp * lp.analog.zero_radps[i]);
    EXPECT_WITHIN(std::abs(lp.filter.response(f0, spec.sample_rate_hz)), 0.0, absolute(1e-10));
  }
}

TEST(EllipticDesign, HighStopBandTendsToChebyshevPoles) {
  // with Rs -> infinity the elliptic prototype becomes Chebyshev type I, whose poles are
  // -sinh(a) sin(t_i) + j cosh(a) cos(t_i), a = asinh(1/eps)/N, t_i = (2i - 1) pi / (2N)
  wc::EllipticSpec spec;
  spec.order = 5;
  spec.stopband_dB = 300.0;
  wc::EllipticPrototype p;
  ASSERT_EQ(wc::design_elliptic_prototype(spec, &p), wc::Status::kOk);
  const double a = std::asinh(1.0 / p.eps_p) / spec.order;
  for (std::size_t i = 1; i <= p.n_pairs; ++i) {
    const double t = (2.0 * i - 1.0) * M_PI / (2.0 * spec.order);
    const std::complex<double> expected(-std::sinh(a) * std::sin(t), std::cosh(a) * std::cos(t));
    EXPECT_WITHIN(p.pole_radps[i - 1].real(), expected.real(), absolute(1e-6));
    EXPECT_WITHIN(p.pole_radps[i - 1].imag(), expected.imag(), absolute(1e-6));
  }
  EXPECT_WITHIN(p.real_pole_radps, -std::sinh(a), absolute(1e-6));
}

TEST(EllipticDesign, FirstOrderIsOnePoleAtTheRippleEdge) {
  // N = 1: |H(j1)|^2 = 1/(1 + eps^2) puts the pole at -1/eps
  wc::EllipticSpec spec;
  spec.order = 1;
  wc::EllipticPrototype p;
  ASSERT_EQ(wc::design_elliptic_prototype(spec, &p), wc::Status::kOk);
  EXPECT_WITHIN(p.real_pole_radps, -1.0 / p.eps_p, relative(1e-9));
}

TEST(EllipticDesign, EvenOrderPeaksAtUnityAndMeetsSpec) {
  wc::EllipticSpec spec;
  spec.order = 4;
  spec.ripple_dB = 1.0;
  spec.stopband_dB = 60.0;
  wc::EllipticLowpass lp;
  ASSERT_EQ(wc::design_elliptic_lowpass(spec, &lp), wc::Status::kOk);
  EXPECT_WITHIN(gain_dB(lp.filter, 0.0, spec.sample_rate_hz), -spec.ripple_dB, absolute(1e-9));
  double sb_max = -400.0;
  for (int i = 0; i <= 4000; ++i) {
    const double f = lp.stopband_hz + (0.5 * spec.sample_rate_hz - lp.stopband_hz) * i / 4000.0;
    sb_max = std::max(sb_max, gain_dB(lp.filter, f, spec.sample_rate_hz));
  }
  EXPECT_LE(sb_max, -spec.stopband_dB + 1e-6);
}

TEST(EllipticDesign, PolesOfEverySectionAreInsideTheUnitCircle) {
  for (int order = 1; order <= 8; ++order) {
    wc::EllipticSpec spec;
    spec.order = order;
    wc::EllipticLowpass lp;
    ASSERT_EQ(wc::design_elliptic_lowpass(spec, &lp), wc::Status::kOk);
    for (std::size_t i = 0; i < lp.filter.size(); ++i) {
      const wc::Biquad& b = lp.filter.section(i);
      // stability triangle of 1 + a1 q + a2 q^2
      EXPECT_LT(std::abs(b.a2), 1.0) << "order " << order;
      EXPECT_LT(std::abs(b.a1), 1.0 + b.a2) << "order " << order;
    }
  }
}

TEST(EllipticDesign, RejectsOutOfRangeSpecs) {
  wc::EllipticLowpass lp;
  wc::EllipticSpec s;
  s.order = 0;
  EXPECT_EQ(wc::design_elliptic_lowpass(s, &lp), wc::Status::kInvalidParameter);
  s = {};
  s.passband_hz = 120.0;
  EXPECT_EQ(wc::design_elliptic_lowpass(s, &lp), wc::Status::kInvalidParameter);
  s = {};
  s.stopband_dB = 0.2;
  EXPECT_EQ(wc::design_elliptic_lowpass(s, &lp), wc::Status::kInvalidParameter);
  s = {};
  s.ripple_dB = std::nan("");
  EXPECT_EQ(wc::design_elliptic_lowpass(s, &lp), wc::Status::kInvalidParameter);
}
