#include "run/metrics.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace wheeltwin::run {

Metrics compute_metrics(const std::vector<Row>& rows) {
  Metrics m;
  if (rows.empty()) return m;
  double sum_pos2 = 0, sum_th2 = 0;
  long last_outside = -1;  // last row with |C - C_r| >= 0.1 m
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const Row& r = rows[i];
    sum_pos2 += r.pos_err_m * r.pos_err_m;
    sum_th2 += r.error.z() * r.error.z();
    m.max_position_error_m = std::max(m.max_position_error_m, r.pos_err_m);
    m.max_heading_error_rad = std::max(m.max_heading_error_rad, std::abs(r.error.z()));
    m.peak_torque_Nm = std::max(m.peak_torque_Nm, r.torque_Nm.cwiseAbs().maxCoeff());
    if (r.pos_err_m >= 0.1) last_outside = static_cast<long>(i);
    // mechanical power at the wheels, rectangle rule over the log interval
    if (i + 1 < rows.size()) {
      const double dt = rows[i + 1].t_s - r.t_s;
      m.control_energy_J += dt * (std::abs(r.torque_Nm.x() * r.wheel_speed_radps.x()) +
                                  std::abs(r.torque_Nm.y() * r.wheel_speed_radps.y()));
    }
  }
  const double n = static_cast<double>(rows.size());
  m.rms_position_error_m = std::sqrt(sum_pos2 / n);
  m.rms_heading_error_rad = std::sqrt(sum_th2 / n);
  m.final_position_error_m = rows.back().pos_err_m;
  const long n_rows = static_cast<long>(rows.size());
  m.settle_time_0p1m_s = last_outside < 0 ? rows.front().t_s
                         : last_outside + 1 < n_rows
                             ? rows[static_cast<std::size_t>(last_outside + 1)].t_s
                             : std::numeric_limits<double>::quiet_NaN();
  m.sim_time_s = rows.back().t_s;
  return m;
}

std::vector<Check> evaluate_expectations(const scenario::ExpectSpec& expect,
                                         const std::vector<Row>& rows) {
  std::vector<Check> out;
  auto worst = [&](auto value) {
    double w = 0.0;
    for (const Row& r : rows) {
      if (r.t_s + 1e-12 >= expect.from_s) w = std::max(w, value(r));
    }
    return w;
  };
  auto add = [&](const char* name, const std::optional<double>& bound, auto value) {
    if (!bound) return;
    Check c{name, *bound, worst(value), false};
    c.pass = c.measured < c.bound;
    out.push_back(c);
  };
  add("position_error_below_m", expect.position_error_below_m,
      [](const Row& r) { return r.pos_err_m; });
  add("heading_error_below_rad", expect.heading_error_below_rad,
      [](const Row& r) { return std::abs(r.error.z()); });
  add("speed_error_below_mps", expect.speed_error_below_mps,
      [](const Row& r) { return std::abs(r.eta.x() - r.ref.eta.x()); });
  return out;
}

}  // namespace wheeltwin::run
