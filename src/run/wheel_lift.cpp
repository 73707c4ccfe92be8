#include "wheeltwin/run/wheel_lift.hpp"

#include <algorithm>
#include <cstdio>
#include <stdexcept>

namespace wheeltwin::run {

const char* to_string(LiftClass c) noexcept {
  switch (c) {
    case LiftClass::kNoLift:
      return "no wheel lift";
    case LiftClass::kTransientLift:
      return "transient wheel lift";
    case LiftClass::kAntiTipLoad:
      return "anti-tip rollers take load";
    case LiftClass::kTipped:
      return "tips over";
  }
  return "tips over";
}

int lift_score(LiftClass c) noexcept {
  return 3 - static_cast<int>(c);
}

namespace {

// slack on duration comparisons: sample times accumulate rounding [s]
constexpr double kTimeEps_s = 1e-9;

// longest run of samples where pred(i) holds, as a duration (first sample to the first one
// after; an open run at the end adds one sample interval); start of that run in *start
template <class Pred>
double longest_interval(const std::vector<double>& t, Pred pred, double* start) {
  double best = 0.0;
  std::size_t n = t.size();
  std::size_t i = 0;
  while (i < n) {
    if (!pred(i)) {
      ++i;
      continue;
    }
    std::size_t j = i;
    while (j < n && pred(j)) ++j;
    const double end = j < n ? t[j] : t[n - 1] + (n > 1 ? t[n - 1] - t[n - 2] : 0.0);
    if (end - t[i] > best) {
      best = end - t[i];
      if (start) *start = t[i];
    }
    i = j;
  }
  return best;
}

}  // namespace

LiftScore score_wheel_lift(const LoadTrace& tr, const LiftRules& rules) {
  const std::size_t n = tr.t_s.size();
  if (tr.wheel_N.size() != n || tr.anti_tip_N.size() != n ||
      (!tr.transition.empty() && tr.transition.size() != n))
    throw std::invalid_argument(
        "load trace: t_s, wheel_N, anti_tip_N and transition differ in length");
  for (std::size_t i = 1; i < n; ++i) {
    if (!(tr.t_s[i] > tr.t_s[i - 1]))
      throw std::invalid_argument("load trace: t_s must increase (sample " + std::to_string(i) +
                                  ")");
  }
  LiftScore s;
  const auto in_transition = [&](std::size_t i, int w) {
    return !tr.transition.empty() && tr.transition[i][static_cast<std::size_t>(w)];
  };
  bool have_min = false;
  for (std::size_t i = 0; i < n; ++i) {
    for (int w = 0; w < 4; ++w) {
      const double f = tr.wheel_N[i][static_cast<std::size_t>(w)];
      if (!in_transition(i, w) && (!have_min || f < s.min_load_N)) {
        s.min_load_N = f;
        s.min_load_t_s = tr.t_s[i];
        s.min_load_wheel = w;
        have_min = true;
      }
    }
    for (double f : tr.anti_tip_N[i]) s.peak_anti_tip_N = std::max(s.peak_anti_tip_N, f);
  }
  double best_lift = 0.0;
  for (int w = 0; w < 4; ++w) {
    double start = -1.0;
    const double d = longest_interval(
        tr.t_s,
        [&](std::size_t i) {
          return tr.wheel_N[i][static_cast<std::size_t>(w)] < rules.contact_load_N &&
                 !in_transition(i, w);
        },
        &start);
    s.longest_lift_s[static_cast<std::size_t>(w)] = d;
    if (d > rules.min_lift_s + kTimeEps_s && d > best_lift) {
      best_lift = d;
      s.lifted_wheel = w;
    }
    if (d > rules.min_lift_s + kTimeEps_s && (s.first_lift_t_s < 0 || start < s.first_lift_t_s))
      s.first_lift_t_s = start;
  }
  for (int a = 0; a < 2; ++a) {
    s.anti_tip_time_s =
        std::max(s.anti_tip_time_s, longest_interval(
                                        tr.t_s,
                                        [&](std::size_t i) {
                                          return tr.anti_tip_N[i][static_cast<std::size_t>(a)] >
                                                 rules.anti_tip_load_N;
                                        },
                                        nullptr));
  }
  char line[160];
  if (tr.tipped) {
    s.cls = LiftClass::kTipped;
    std::snprintf(line, sizeof line, "the chair went over");
  } else if (s.anti_tip_time_s > rules.min_anti_tip_s + kTimeEps_s) {
    s.cls = LiftClass::kAntiTipLoad;
    std::snprintf(line, sizeof line, "an anti-tip roller carried up to %.0f N for %.3f s",
                  s.peak_anti_tip_N, s.anti_tip_time_s);
  } else if (s.lifted_wheel >= 0) {
    s.cls = LiftClass::kTransientLift;
    std::snprintf(line, sizeof line, "%s off the ground for %.3f s from t = %.3f s",
                  kGroundWheelNames[s.lifted_wheel], best_lift, s.first_lift_t_s);
  } else {
    s.cls = LiftClass::kNoLift;
    std::snprintf(line, sizeof line, "lowest load %.0f N (%s at t = %.3f s)", s.min_load_N,
                  s.min_load_wheel >= 0 ? kGroundWheelNames[s.min_load_wheel] : "-",
                  s.min_load_t_s);
  }
  s.detail = line;
  return s;
}

}  // namespace wheeltwin::run
