#include "wheeltwin/run/timeseries_columns.hpp"

#include <cstdio>

#include "wheeltwin/common/lossless_number.hpp"
#include "wheeltwin/common/timeseries_column_names.hpp"

namespace wheeltwin::run {

namespace {

namespace column = common::column;

constexpr TimeseriesColumn kColumns[] = {
    {column::t_s, [](const Row& r) { return r.t_s; }},
    {column::ref_x_m, [](const Row& r) { return r.ref_C.x(); }},
    {column::ref_y_m, [](const Row& r) { return r.ref_C.y(); }},
    {column::ref_th_rad, [](const Row& r) { return r.ref.pose.z(); }},
    {column::ref_v_mps, [](const Row& r) { return r.ref.eta.x(); }},
    {column::ref_w_radps, [](const Row& r) { return r.ref.eta.y(); }},
    {column::x_m, [](const Row& r) { return r.pose_C.x(); }},
    {column::y_m, [](const Row& r) { return r.pose_C.y(); }},
    {column::th_rad, [](const Row& r) { return r.pose_C.z(); }},
    {column::v_mps, [](const Row& r) { return r.eta.x(); }},
    {column::w_radps, [](const Row& r) { return r.eta.y(); }},
    {column::e_x_m, [](const Row& r) { return r.error.x(); }},
    {column::e_y_m, [](const Row& r) { return r.error.y(); }},
    {column::e_th_rad, [](const Row& r) { return r.error.z(); }},
    {column::pos_err_m, [](const Row& r) { return r.pos_err_m; }},
    {column::wheel_speed_r_radps, [](const Row& r) { return r.wheel_speed_radps.x(); }},
    {column::wheel_speed_l_radps, [](const Row& r) { return r.wheel_speed_radps.y(); }},
    {column::tau_r_Nm, [](const Row& r) { return r.torque_Nm.x(); }},
    {column::tau_l_Nm, [](const Row& r) { return r.torque_Nm.y(); }},
    {column::fn_r_N, [](const Row& r) { return r.normal_load_N.x(); }},
    {column::fn_l_N, [](const Row& r) { return r.normal_load_N.y(); }},
    {column::slip_r_mps, [](const Row& r) { return r.slip_mps.x(); }},
    {column::slip_l_mps, [](const Row& r) { return r.slip_mps.y(); }},
    {column::theta_r, [](const Row& r) { return r.theta.x(); }},
    {column::theta_l, [](const Row& r) { return r.theta.y(); }},
    {column::z_r_m, [](const Row& r) { return r.bristle_m.x(); }},
    {column::z_l_m, [](const Row& r) { return r.bristle_m.y(); }},
    {column::px_m, [](const Row& r) { return r.pose_P.x(); }},
    {column::py_m, [](const Row& r) { return r.pose_P.y(); }},
    {column::fn_solve_r_N, [](const Row& r) { return r.loads.wheel_N[0]; }},
    {column::fn_solve_l_N, [](const Row& r) { return r.loads.wheel_N[1]; }},
    {column::fn_caster_r_N, [](const Row& r) { return r.loads.wheel_N[2]; }},
    {column::fn_caster_l_N, [](const Row& r) { return r.loads.wheel_N[3]; }},
    {column::fn_antitip_r_N, [](const Row& r) { return r.loads.anti_tip_N[0]; }},
    {column::fn_antitip_l_N, [](const Row& r) { return r.loads.anti_tip_N[1]; }},
    {column::ctrl_status, [](const Row& r) { return static_cast<double>(r.ctrl_status); }, true},
};

constexpr TimeseriesColumn kTractionColumns[] = {
    {column::reference_delay_s, [](const Row& r) { return r.reference_delay_s; }},
    {column::governor_active, [](const Row& r) { return r.path_rate < 1.0 ? 1.0 : 0.0; }, true},
    {column::law_tau_r_Nm, [](const Row& r) { return r.law_torque_Nm.x(); }},
    {column::law_tau_l_Nm, [](const Row& r) { return r.law_torque_Nm.y(); }},
    {column::stage_tau_r_Nm, [](const Row& r) { return r.stage_torque_Nm.x(); }},
    {column::stage_tau_l_Nm, [](const Row& r) { return r.stage_torque_Nm.y(); }},
    {column::cap_r_Nm, [](const Row& r) { return r.wheel_cap_Nm.x(); }},
    {column::cap_l_Nm, [](const Row& r) { return r.wheel_cap_Nm.y(); }},
};

constexpr TimeseriesColumn kEstimateColumns[] = {
    {"est_px_m", [](const Row& r) { return r.estimate.pose_P.x(); }},
    {"est_py_m", [](const Row& r) { return r.estimate.pose_P.y(); }},
    {"est_th_rad", [](const Row& r) { return r.estimate.pose_P.z(); }},
    {"est_v_mps", [](const Row& r) { return r.estimate.eta.x(); }},
    {"est_w_radps", [](const Row& r) { return r.estimate.eta.y(); }},
    {"est_fn_r_N", [](const Row& r) { return r.estimate.normal_load_N.x(); }},
    {"est_fn_l_N", [](const Row& r) { return r.estimate.normal_load_N.y(); }},
    {"est_slip_r_mps", [](const Row& r) { return r.estimate.slip_mps.x(); }},
    {"est_slip_l_mps", [](const Row& r) { return r.estimate.slip_mps.y(); }},
    {"est_theta", [](const Row& r) { return r.estimate.theta; }},
    {"est_theta_sigma", [](const Row& r) { return r.estimate.theta_sigma; }},
};

void append_values(std::string& out, const Row& row, std::span<const TimeseriesColumn> columns,
                   bool first) {
  for (const TimeseriesColumn& c : columns) {
    if (!first) out += ',';
    first = false;
    const double v = c.value(row);
    if (c.integer) {
      char buf[24];
      std::snprintf(buf, sizeof buf, "%lld", static_cast<long long>(v));
      out += buf;
    } else {
      common::append_lossless(out, v);
    }
  }
}

}  // namespace

std::span<const TimeseriesColumn> timeseries_columns() noexcept {
  return kColumns;
}

std::span<const TimeseriesColumn> traction_columns() noexcept {
  return kTractionColumns;
}

std::span<const TimeseriesColumn> estimate_columns() noexcept {
  return kEstimateColumns;
}

ColumnGroups column_groups(const Row& first) noexcept {
  return {first.traction, first.estimate.present};
}

void append_timeseries_header(std::string& out, ColumnGroups groups) {
  bool first = true;
  const auto names = [&](std::span<const TimeseriesColumn> columns) {
    for (const TimeseriesColumn& c : columns) {
      if (!first) out += ',';
      first = false;
      out += c.name;
    }
  };
  names(kColumns);
  if (groups.traction) names(kTractionColumns);
  if (groups.estimate) names(kEstimateColumns);
  out += '\n';
}

void append_timeseries_row(std::string& out, const Row& row, ColumnGroups groups) {
  append_values(out, row, kColumns, true);
  if (groups.traction) append_values(out, row, kTractionColumns, false);
  if (groups.estimate) append_values(out, row, kEstimateColumns, false);
  out += '\n';
}

void append_replay_header(std::string& out, int nq) {
  out += "t_s";
  for (int i = 0; i < nq; ++i) out += ",qpos_" + std::to_string(i);
  out += '\n';
}

void append_replay_row(std::string& out, double t_s, const double* q, int nq) {
  common::append_lossless(out, t_s);
  for (int i = 0; i < nq; ++i) {
    out += ',';
    common::append_lossless(out, q[i]);
  }
  out += '\n';
}

}  // namespace wheeltwin::run
