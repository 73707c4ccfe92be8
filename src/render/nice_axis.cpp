#include "wheeltwin/render/nice_axis.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace wheeltwin::render {

std::string NiceAxis::format() const {
  return "%." + std::to_string(decimals) + "f";
}

std::vector<std::string> NiceAxis::labels() const {
  std::vector<std::string> out;
  char text[64];
  for (int i = 0; i < count; ++i) {
    const double value = lo + i * step;
    // no "-0.00"
    std::snprintf(text, sizeof text, format().c_str(), std::abs(value) < 0.5 * step ? 0.0 : value);
    out.emplace_back(text);
  }
  return out;
}

NiceAxis nice_axis(double lo, double hi, int max_ticks, double min_span) {
  max_ticks = std::max(max_ticks, 2);
  if (!std::isfinite(lo) || !std::isfinite(hi)) lo = hi = 0.0;
  if (hi < lo) std::swap(lo, hi);
  if (hi - lo < min_span) {
    if (lo < 0.0 && hi > 0.0) {
      const double c = 0.5 * (lo + hi);
      lo = c - 0.5 * min_span;
      hi = c + 0.5 * min_span;
    } else if (hi <= 0.0 && lo < 0.0) {
      lo = hi - min_span;
    } else {
      hi = lo + min_span;
    }
  }
  // smallest step of 1, 2 or 5 x 10^k that covers [lo, hi] within max_ticks ticks
  const double raw = (hi - lo) / (max_ticks - 1);
  double power = std::pow(10.0, std::floor(std::log10(raw)));
  NiceAxis a;
  for (int guard = 0; guard < 4; ++guard, power *= 10.0) {
    for (double m : {1.0, 2.0, 5.0}) {
      const double step = m * power;
      const double first = std::floor(lo / step + 1e-9) * step;
      const double last = std::ceil(hi / step - 1e-9) * step;
      const int count = static_cast<int>(std::lround((last - first) / step)) + 1;
      if (count <= max_ticks) {
        a.lo = first;
        a.hi = last;
        a.step = step;
        a.count = std::max(count, 2);
        if (count < 2) a.hi = first + step;
        a.decimals = std::max(0, static_cast<int>(-std::floor(std::log10(step) + 1e-9)));
        return a;
      }
    }
  }
  return a;
}

}  // namespace wheeltwin::render
