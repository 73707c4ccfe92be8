#include "wheeltwin/control/elliptic_design.hpp"

#include <cmath>

namespace wheeltwin::control {
namespace {

using cplx = std::complex<double>;

// descending Landen sequence of moduli k = v_0 > v_1 > ... until v_M is below rounding
struct Landen {
  static constexpr int kMax = 12;
  std::array<double, kMax + 1> v{};
  int m = 0;
};

Landen landen(double k) noexcept {
  Landen l;
  l.v[0] = k;
  while (l.m < Landen::kMax && l.v[l.m] > 1e-17) {
    const double kp = l.v[l.m];
    const double next = kp / (1.0 + std::sqrt(1.0 - kp * kp));
    l.v[++l.m] = next * next;
  }
  return l;
}

// ascending recursion from the circular function to cd or sn of (u K, k)
cplx ascend(cplx w, const Landen& l) noexcept {
  for (int n = l.m; n >= 1; --n) w = (1.0 + l.v[n]) * w / (1.0 + l.v[n] * w * w);
  return w;
}

// cd(u K, k) and sn(u K, k), u in units of the quarter period K
cplx cde(cplx u, double k) noexcept {
  return ascend(std::cos(u * (M_PI / 2.0)), landen(k));
}
cplx sne(cplx u, double k) noexcept {
  return ascend(std::sin(u * (M_PI / 2.0)), landen(k));
}

// inverse of sn in units of K: descend w through the Landen moduli, then arcsin
cplx asne(cplx w, double k) noexcept {
  const Landen l = landen(k);
  for (int n = 1; n <= l.m; ++n) {
    const double v_prev = l.v[n - 1];
    w = w / (1.0 + std::sqrt(1.0 - w * w * v_prev * v_prev)) * (2.0 / (1.0 + l.v[n]));
  }
  return 1.0 - std::acos(w) * (2.0 / M_PI);
}

bool valid(const EllipticSpec& s) noexcept {
  const int max_order = 2 * static_cast<int>(SosFilter::kMaxSections);
  return s.order >= 1 && s.order <= max_order && std::isfinite(s.sample_rate_hz) &&
         s.sample_rate_hz > 0.0 && std::isfinite(s.passband_hz) && s.passband_hz > 0.0 &&
         s.passband_hz < 0.5 * s.sample_rate_hz && std::isfinite(s.ripple_dB) &&
         s.ripple_dB > 0.0 && std::isfinite(s.stopband_dB) && s.stopband_dB > s.ripple_dB;
}

}  // namespace

Status design_elliptic_prototype(const EllipticSpec& spec, EllipticPrototype* out) noexcept {
  if (!out || !valid(spec)) return Status::kInvalidParameter;
  EllipticPrototype p;
  const int n = spec.order;
  const std::size_t pairs = static_cast<std::size_t>(n / 2);
  p.eps_p = std::sqrt(std::pow(10.0, spec.ripple_dB / 10.0) - 1.0);
  const double eps_s = std::sqrt(std::pow(10.0, spec.stopband_dB / 10.0) - 1.0);
  p.k1 = p.eps_p / eps_s;

  // degree equation, exact form: k' = k1'^N prod sn(u_i K1', k1')^4
  const double k1p = std::sqrt(1.0 - p.k1 * p.k1);
  double prod = 1.0;
  for (std::size_t i = 1; i <= pairs; ++i) {
    const double u = (2.0 * static_cast<double>(i) - 1.0) / n;
    prod *= std::real(sne(u, k1p));
  }
  const double kp = std::pow(k1p, n) * std::pow(prod, 4);
  p.k = std::sqrt(1.0 - kp * kp);

  // zeros and poles of the prototype with pass-band edge 1 rad/s
  const cplx j(0.0, 1.0);
  const double v0 = std::real(-j * asne(j / p.eps_p, p.k1)) / n;
  p.n_pairs = pairs;
  for (std::size_t i = 1; i <= pairs; ++i) {
    const double u = (2.0 * static_cast<double>(i) - 1.0) / n;
    p.zero_radps[i - 1] = 1.0 / (p.k * std::real(cde(u, p.k)));
    p.pole_radps[i - 1] = j * cde(cplx(u, -v0), p.k);
  }
  p.has_real_pole = (n % 2) == 1;
  p.real_pole_radps = p.has_real_pole ? std::real(j * sne(cplx(0.0, v0), p.k)) : 0.0;
  *out = p;
  return Status::kOk;
}

Status design_elliptic_lowpass(const EllipticSpec& spec, EllipticLowpass* out) noexcept {
  EllipticPrototype proto;
  if (!out || design_elliptic_prototype(spec, &proto) != Status::kOk) {
    return Status::kInvalidParameter;
  }
  // pre-warped pass-band edge for s = (1 - q)/(1 + q)
  const double wp = std::tan(M_PI * spec.passband_hz / spec.sample_rate_hz);
  std::array<Biquad, SosFilter::kMaxSections> sos{};
  std::size_t count = 0;

  // conjugate pairs: (s^2 + wz^2) / (s^2 - 2 Re(p) s + |p|^2), unity gain at DC
  for (std::size_t i = 0; i < proto.n_pairs; ++i) {
    const double wz2 = std::pow(wp * proto.zero_radps[i], 2);
    const cplx pole = wp * proto.pole_radps[i];
    const double a0 = std::norm(pole);
    const double a1 = -2.0 * pole.real();
    const double d0 = 1.0 + a1 + a0;
    Biquad b;
    b.a1 = 2.0 * (a0 - 1.0) / d0;
    b.a2 = (1.0 - a1 + a0) / d0;
    const double dc_scale = a0 / wz2;
    b.b0 = dc_scale * (1.0 + wz2) / d0;
    b.b1 = dc_scale * 2.0 * (wz2 - 1.0) / d0;
    b.b2 = b.b0;
    sos[count++] = b;
  }

  // real pole of odd orders: -p / (s - p)
  if (proto.has_real_pole) {
    const double p0 = wp * proto.real_pole_radps;
    Biquad b;
    b.b0 = -p0 / (1.0 - p0);
    b.b1 = b.b0;
    b.a1 = (-1.0 - p0) / (1.0 - p0);
    sos[count++] = b;
  }

  // even orders peak at the pass-band ripple, so their DC gain is 1/sqrt(1 + eps_p^2)
  if (!proto.has_real_pole) {
    const double g = 1.0 / std::sqrt(1.0 + proto.eps_p * proto.eps_p);
    sos[0].b0 *= g;
    sos[0].b1 *= g;
    sos[0].b2 *= g;
  }

  out->filter.set_sections(sos, count);
  out->analog = proto;
  out->passband_hz = spec.passband_hz;
  out->stopband_hz = spec.sample_rate_hz / M_PI * std::atan(wp / proto.k);
  return Status::kOk;
}

}  // namespace wheeltwin::control
