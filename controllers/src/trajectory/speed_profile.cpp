#include "wheeltwin/control/trajectory/speed_profile.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

namespace wheeltwin::control {

namespace {

std::string num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.4g", v);
  return buf;
}

// timing of a symmetric s-curve between rates va and vb
struct SCurve {
  double Tj = 0.0, Ta = 0.0;
  double T() const { return 2.0 * Tj + Ta; }
};

SCurve s_curve(double va, double vb, const MotionLimits& lim) {
  const double dv = std::abs(vb - va);
  SCurve c;
  if (dv <= 0.0) return c;
  if (dv >= lim.a_max * lim.a_max / lim.j_max) {
    c.Tj = lim.a_max / lim.j_max;
    c.Ta = dv / lim.a_max - c.Tj;
  } else {
    c.Tj = std::sqrt(dv / lim.j_max);
  }
  return c;
}

// distance of the s-curve: its rate is symmetric about the mean, so mean x duration
double s_curve_distance(double va, double vb, const MotionLimits& lim) {
  return 0.5 * (va + vb) * s_curve(va, vb, lim).T();
}

}  // namespace

TrajectoryResult<SpeedProfile> SpeedProfile::plan(double length,
                                                  const std::vector<double>& cell_cap,
                                                  const MotionLimits& limits,
                                                  double speed_quantum) {
  // limits must be positive and finite
  const auto bad = [](double v) { return !std::isfinite(v) || v <= 0.0; };
  if (bad(length)) return TrajectoryError{-1, "length = " + num(length) + ": must be > 0"};
  if (bad(limits.v_max))
    return TrajectoryError{-1, "v_max = " + num(limits.v_max) + ": must be > 0"};
  if (bad(limits.a_max))
    return TrajectoryError{-1, "a_max = " + num(limits.a_max) + ": must be > 0"};
  if (bad(limits.j_max))
    return TrajectoryError{-1, "j_max = " + num(limits.j_max) + ": must be > 0"};
  if (!std::isfinite(speed_quantum) || speed_quantum < 0.0)
    return TrajectoryError{-1, "speed_quantum = " + num(speed_quantum) + ": must be >= 0"};
  for (std::size_t i = 0; i < cell_cap.size(); ++i)
    if (bad(cell_cap[i]))
      return TrajectoryError{-1, "speed cap of cell " + std::to_string(i) + " = " +
                                     num(cell_cap[i]) + ": must be > 0"};

  // plateau levels: caps rounded down to the quantum, equal neighbours merged
  const std::size_t cells = std::max<std::size_t>(cell_cap.size(), 1);
  const double cell_len = length / static_cast<double>(cells);
  std::vector<double> level, len;
  for (std::size_t i = 0; i < cells; ++i) {
    double c = std::min(limits.v_max, cell_cap.empty() ? limits.v_max : cell_cap[i]);
    if (speed_quantum > 0.0 && c >= speed_quantum)
      c = std::floor(c / speed_quantum * (1.0 + 1e-12)) * speed_quantum;
    if (!level.empty() && level.back() == c) {
      len.back() += cell_len;
    } else {
      level.push_back(c);
      len.push_back(cell_len);
    }
  }
  const std::size_t n = level.size();

  // lower plateaus too short for their s-curves; levels only fall, so this terminates
  const auto need = [&](std::size_t i, double L) {
    const double prev = i > 0 ? level[i - 1] : 0.0;
    const double next = i + 1 < n ? level[i + 1] : 0.0;
    return (L > prev ? s_curve_distance(prev, L, limits) : 0.0) +
           (L > next ? s_curve_distance(L, next, limits) : 0.0);
  };
  bool changed = true;
  for (int sweep = 0; changed; ++sweep) {
    if (sweep > 100000) return TrajectoryError{-1, "speed profile: plateau levels did not settle"};
    changed = false;
    for (std::size_t i = 0; i < n; ++i) {
      if (need(i, level[i]) <= len[i] * (1.0 + 1e-12)) continue;
      double lo = 0.0, hi = level[i];
      for (int it = 0; it < 80; ++it) {
        const double mid = 0.5 * (lo + hi);
        (need(i, mid) <= len[i] ? lo : hi) = mid;
      }
      level[i] = lo;
      changed = true;
    }
  }

  // phases: s-curve up into a plateau, cruise, s-curve down out of it
  SpeedProfile prof;
  prof.length_ = length;
  double t = 0.0, q = 0.0;
  const auto push = [&](double va, double vb, double cruise_len) {
    Phase p;
    p.t0 = t;
    p.q0 = q;
    p.v0 = va;
    if (cruise_len > 0.0) {
      p.T = cruise_len / va;
      prof.knots_.push_back(t);
    } else {
      const SCurve c = s_curve(va, vb, limits);
      p.sigma = vb > va ? 1.0 : -1.0;
      p.Tj = c.Tj;
      p.Ta = c.Ta;
      p.j = limits.j_max;
      p.T = c.T();
      for (double k : {0.0, c.Tj, c.Tj + c.Ta}) prof.knots_.push_back(t + k);
    }
    if (p.T <= 0.0) return;
    q = eval(p, p.T).q;
    t += p.T;
    prof.phases_.push_back(p);
  };
  for (std::size_t i = 0; i < n; ++i) {
    const double L = level[i];
    const double prev = i > 0 ? level[i - 1] : 0.0;
    const double next = i + 1 < n ? level[i + 1] : 0.0;
    const double up = L > prev ? s_curve_distance(prev, L, limits) : 0.0;
    const double down = L > next ? s_curve_distance(L, next, limits) : 0.0;
    if (L > prev) push(prev, L, 0.0);
    const double cruise = len[i] - up - down;
    if (cruise > 0.0 && L > 0.0) push(L, L, cruise);
    if (L > next) push(L, next, 0.0);
  }
  prof.duration_ = t;
  prof.knots_.push_back(t);
  std::sort(prof.knots_.begin(), prof.knots_.end());
  return prof;
}

ProfileSample SpeedProfile::eval(const Phase& p, double tau) noexcept {
  ProfileSample o;
  if (p.sigma == 0.0) {
    o.q = p.q0 + p.v0 * tau;
    o.v = p.v0;
    return o;
  }
  // jerk up, constant acceleration, jerk down
  const double sg = p.sigma, j = p.j, ap = j * p.Tj;
  const double v1 = p.v0 + sg * 0.5 * j * p.Tj * p.Tj;
  const double q1 = p.v0 * p.Tj + sg * j * p.Tj * p.Tj * p.Tj / 6.0;
  const double v2 = v1 + sg * ap * p.Ta;
  const double q2 = q1 + v1 * p.Ta + sg * 0.5 * ap * p.Ta * p.Ta;
  double dq;
  if (tau < p.Tj) {
    o.jerk = sg * j;
    o.a = sg * j * tau;
    o.v = p.v0 + sg * 0.5 * j * tau * tau;
    dq = p.v0 * tau + sg * j * tau * tau * tau / 6.0;
  } else if (tau < p.Tj + p.Ta) {
    const double u = tau - p.Tj;
    o.a = sg * ap;
    o.v = v1 + sg * ap * u;
    dq = q1 + v1 * u + sg * 0.5 * ap * u * u;
  } else {
    const double u = std::min(tau, p.T) - p.Tj - p.Ta;
    o.jerk = -sg * j;
    o.a = sg * (ap - j * u);
    o.v = v2 + sg * (ap * u - 0.5 * j * u * u);
    dq = q2 + v2 * u + sg * (0.5 * ap * u * u - j * u * u * u / 6.0);
  }
  o.q = p.q0 + dq;
  return o;
}

ProfileSample SpeedProfile::at(double t_s) const noexcept {
  ProfileSample o;
  if (phases_.empty() || !(t_s > 0.0)) return o;
  if (t_s >= duration_) {
    o.q = length_;
    return o;
  }
  // the phase holding t_s
  const auto it = std::upper_bound(phases_.begin(), phases_.end(), t_s,
                                   [](double t, const Phase& p) { return t < p.t0; });
  const Phase& p = *(it - 1);
  o = eval(p, t_s - p.t0);
  o.q = std::clamp(o.q, 0.0, length_);
  return o;
}

}  // namespace wheeltwin::control
