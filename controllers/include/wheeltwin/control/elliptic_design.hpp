// Elliptic (Cauer) low-pass design in code: the analogue prototype from Jacobi elliptic
// functions, then the bilinear transform with pre-warping, giving a biquad cascade.
//
// Method (S. J. Orfanidis, "Lecture Notes on Elliptic Filter Design", 2006): with
// eps_p = sqrt(10^(Rp/10) - 1), eps_s = sqrt(10^(Rs/10) - 1) and k1 = eps_p / eps_s, the
// selectivity k follows from the degree equation N K'/K = K1'/K1, solved exactly by
// k' = k1'^N prod_i sn(u_i K1', k1')^4, u_i = (2i - 1)/N. For the pass-band edge 1 rad/s the
// prototype has zeros j / (k cd(u_i K, k)), poles j cd((u_i - j v0) K, k) and, for odd N, a
// real pole j sn(j v0 K, k), with v0 = -j asn(j / eps_p, k1) / N (asn in units of K). The
// Jacobi functions are evaluated by descending Landen transformations (exact to rounding
// after a few steps). The stop-band edge is 1/k times the pass-band edge. The pass band
// ripples between 0 and -Rp dB, the stop band between -Rs dB and zero (-infinity dB).
// The bilinear transform s = (1 - z^-1)/(1 + z^-1) maps the analogue pass-band edge
// tan(pi f_p / f_s) onto f_p exactly.
#pragma once

#include <array>
#include <complex>
#include <cstddef>

#include "wheeltwin/control/iir_filter.hpp"
#include "wheeltwin/control/types.hpp"

namespace wheeltwin::control {

/// Specification of an elliptic low-pass. The defaults are the dissertation's filter
/// (ch. 8.3): 3rd order, 10 Hz pass band, 40 dB stop band, at 200 Hz, with a 0.5 dB
/// pass-band ripple (the dissertation does not state the ripple; 0.5 dB keeps the speed
/// estimate within 6 % in the pass band).
struct EllipticSpec {
  int order = 3;                  ///< Filter order N, 1..2 SosFilter::kMaxSections.
  double passband_hz = 10.0;      ///< Pass-band edge f_p [Hz], 0 < f_p < f_s / 2.
  double ripple_dB = 0.5;         ///< Pass-band ripple Rp [dB], > 0.
  double stopband_dB = 40.0;      ///< Minimum stop-band attenuation Rs [dB], > Rp.
  double sample_rate_hz = 200.0;  ///< Sample rate f_s [Hz].
};

/// The analogue prototype normalised to a pass-band edge of 1 rad/s.
struct EllipticPrototype {
  static constexpr std::size_t kMaxPairs = SosFilter::kMaxSections;
  double k = 0.0;           ///< Selectivity: pass-band edge / stop-band edge [-].
  double k1 = 0.0;          ///< Discrimination eps_p / eps_s [-].
  double eps_p = 0.0;       ///< Pass-band ripple factor [-].
  std::size_t n_pairs = 0;  ///< Number of conjugate pole/zero pairs, floor(N/2).
  std::array<double, kMaxPairs> zero_radps{};                ///< Zeros at +-j zero_radps [rad/s].
  std::array<std::complex<double>, kMaxPairs> pole_radps{};  ///< Upper-half-plane poles.
  bool has_real_pole = false;                                ///< True for odd N.
  double real_pole_radps = 0.0;                              ///< The real pole (odd N), < 0.
};

/// A designed digital low-pass: the cascade and the band edges it guarantees.
struct EllipticLowpass {
  SosFilter filter;          ///< The filter, unity gain at the pass-band peak.
  EllipticPrototype analog;  ///< The normalised prototype it came from.
  double passband_hz = 0.0;  ///< Pass-band edge [Hz] (ripple <= Rp below it).
  double stopband_hz = 0.0;  ///< Stop-band edge [Hz] (attenuation >= Rs above it).
};

/// Designs the analogue prototype. Returns kInvalidParameter for an out-of-range spec.
Status design_elliptic_prototype(const EllipticSpec& spec, EllipticPrototype* out) noexcept;

/// Designs the digital low-pass. Returns kInvalidParameter for an out-of-range spec; out is
/// then unchanged.
Status design_elliptic_lowpass(const EllipticSpec& spec, EllipticLowpass* out) noexcept;

}  // namespace wheeltwin::control
