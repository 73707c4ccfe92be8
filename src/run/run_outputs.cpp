#include "run/run_outputs.hpp"

#include <unistd.h>

#include <cmath>
#include <fstream>
#include <stdexcept>

#include "contact/road_map.hpp"
#include "scenario/number_text.hpp"

namespace wheeltwin::run {

namespace fs = std::filesystem;

const char* const kTimeseriesColumns[] = {"t_s",
                                          "ref_x_m",
                                          "ref_y_m",
                                          "ref_th_rad",
                                          "ref_v_mps",
                                          "ref_w_radps",
                                          "x_m",
                                          "y_m",
                                          "th_rad",
                                          "v_mps",
                                          "w_radps",
                                          "e_x_m",
                                          "e_y_m",
                                          "e_th_rad",
                                          "pos_err_m",
                                          "wheel_speed_r_radps",
                                          "wheel_speed_l_radps",
                                          "tau_r_Nm",
                                          "tau_l_Nm",
                                          "fn_r_N",
                                          "fn_l_N",
                                          "slip_r_mps",
                                          "slip_l_mps",
                                          "theta_r",
                                          "theta_l",
                                          "z_r_m",
                                          "z_l_m",
                                          "px_m",
                                          "py_m",
                                          "ctrl_status"};

// appended when the controller ran the EKF: its estimates beside the truth columns above
const char* const kEstimateColumns[] = {
    "est_px_m",   "est_py_m",       "est_th_rad",     "est_v_mps", "est_w_radps",    "est_fn_r_N",
    "est_fn_l_N", "est_slip_r_mps", "est_slip_l_mps", "est_theta", "est_theta_sigma"};

namespace {

std::string timeseries_csv(const Recorder& rec) {
  std::string out;
  out.reserve(rec.rows().size() * 400 + 512);
  for (std::size_t i = 0; i < std::size(kTimeseriesColumns); ++i) {
    if (i) out += ',';
    out += kTimeseriesColumns[i];
  }
  const bool estimates = !rec.rows().empty() && rec.rows().front().estimate.present;
  if (estimates) {
    for (const char* c : kEstimateColumns) {
      out += ',';
      out += c;
    }
  }
  out += '\n';
  for (const Row& r : rec.rows()) {
    const double cols[] = {r.t_s,
                           r.ref_C.x(),
                           r.ref_C.y(),
                           r.ref.pose.z(),
                           r.ref.eta.x(),
                           r.ref.eta.y(),
                           r.pose_C.x(),
                           r.pose_C.y(),
                           r.pose_C.z(),
                           r.eta.x(),
                           r.eta.y(),
                           r.error.x(),
                           r.error.y(),
                           r.error.z(),
                           r.pos_err_m,
                           r.wheel_speed_radps.x(),
                           r.wheel_speed_radps.y(),
                           r.torque_Nm.x(),
                           r.torque_Nm.y(),
                           r.normal_load_N.x(),
                           r.normal_load_N.y(),
                           r.slip_mps.x(),
                           r.slip_mps.y(),
                           r.theta.x(),
                           r.theta.y(),
                           r.bristle_m.x(),
                           r.bristle_m.y(),
                           r.pose_P.x(),
                           r.pose_P.y()};
    for (double c : cols) {
      scenario::append_lossless(out, c);
      out += ',';
    }
    out += std::to_string(r.ctrl_status);
    if (estimates) {
      const sim::EstimateSample& e = r.estimate;
      const double est[] = {
          e.pose_P.x(),        e.pose_P.y(),        e.pose_P.z(),   e.eta.x(),      e.eta.y(),
          e.normal_load_N.x(), e.normal_load_N.y(), e.slip_mps.x(), e.slip_mps.y(), e.theta,
          e.theta_sigma};
      for (double c : est) {
        out += ',';
        scenario::append_lossless(out, c);
      }
    }
    out += '\n';
  }
  return out;
}

std::string replay_csv(const Recorder& rec) {
  std::string out;
  out += "t_s";
  for (int i = 0; i < rec.nq(); ++i) out += ",qpos_" + std::to_string(i);
  out += '\n';
  for (std::size_t k = 0; k < rec.rows().size(); ++k) {
    scenario::append_lossless(out, rec.rows()[k].t_s);
    const double* q = rec.qpos(k);
    for (int i = 0; i < rec.nq(); ++i) {
      out += ',';
      scenario::append_lossless(out, q[i]);
    }
    out += '\n';
  }
  return out;
}

// json has no NaN: write null
nlohmann::json num(double v) {
  return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json();
}

}  // namespace

void write_file_atomic(const fs::path& path, const std::string& text) {
  const fs::path tmp = path.string() + ".tmp." + std::to_string(::getpid());
  {
    std::ofstream f(tmp, std::ios::binary | std::ios::trunc);
    if (!f) throw std::runtime_error(tmp.string() + ": cannot open for writing");
    f.write(text.data(), static_cast<std::streamsize>(text.size()));
    f.flush();
    if (!f) throw std::runtime_error(tmp.string() + ": write failed");
  }
  std::error_code ec;
  fs::rename(tmp, path, ec);
  if (ec) throw std::runtime_error(path.string() + ": cannot rename into place: " + ec.message());
}

nlohmann::json summary_json(const scenario::Scenario& s, const RunResult& r) {
  nlohmann::json j;
  j["scenario"] = {{"name", s.name},
                   {"file", s.file.string()},
                   {"sha256", s.source_sha256},
                   {"description", s.description},
                   {"reported", s.reported},
                   {"seed", s.seed}};
  j["model"] = r.model_path;
  j["controller"] = s.controller.type;
  j["gains"] = s.controller.gains;  // the scenario's (others: the law's defaults)
  j["gains_file"] = s.controller.gains_file;
  j["state_source"] = s.controller.state_source;
  j["sensors"] = s.sensors.model;
  j["deploy"] = s.deploy.mode;
  j["contact_model"] = r.contact_model;
  j["status"] = to_string(r.status);
  j["cause"] = r.cause;
  const Metrics& m = r.metrics;
  j["metrics"] = {{"rms_position_error_m", num(m.rms_position_error_m)},
                  {"max_position_error_m", num(m.max_position_error_m)},
                  {"final_position_error_m", num(m.final_position_error_m)},
                  {"rms_heading_error_rad", num(m.rms_heading_error_rad)},
                  {"max_heading_error_rad", num(m.max_heading_error_rad)},
                  {"settle_time_0p1m_s", num(m.settle_time_0p1m_s)},
                  {"control_energy_J", num(m.control_energy_J)},
                  {"peak_torque_Nm", num(m.peak_torque_Nm)},
                  {"sim_time_s", num(r.t_end_s)},
                  {"wall_time_s", num(r.wall_time_s)},
                  {"real_time_factor", num(r.wall_time_s > 0 ? r.t_end_s / r.wall_time_s : NAN)},
                  {"control_errors", r.control_errors},
                  {"peak_slip_ratio_r", num(m.peak_slip_ratio_r)},
                  {"peak_slip_ratio_l", num(m.peak_slip_ratio_l)},
                  {"slip_time_above_r_s", num(m.slip_time_above_r_s)},
                  {"slip_time_above_l_s", num(m.slip_time_above_l_s)},
                  {"torque_sign_changes_per_s", num(m.torque_sign_changes_per_s)},
                  {"peak_longitudinal_accel_mps2", num(m.peak_longitudinal_accel_mps2)},
                  {"peak_lateral_accel_mps2", num(m.peak_lateral_accel_mps2)},
                  {"peak_jerk_mps3", num(m.peak_jerk_mps3)},
                  {"stopping_distance_m", num(m.stopping_distance_m)},
                  {"torque_saturation_time_s", num(m.torque_saturation_time_s)}};
  nlohmann::json checks = nlohmann::json::array();
  bool all = true;
  for (const Check& c : r.checks) {
    checks.push_back({{"name", c.name},
                      {"bound", c.bound},
                      {"measured", c.measured},
                      {"pass", c.pass},
                      {"from_s", s.expect.from_s}});
    all = all && c.pass;
  }
  j["expectations"] = checks;
  nlohmann::json events = nlohmann::json::array();
  for (const RunEvent& e : r.events) {
    nlohmann::json x = {{"t_s", e.t_s},
                        {"end_s", e.end_s >= 0.0 ? nlohmann::json(e.end_s) : nlohmann::json()},
                        {"kind", e.kind},
                        {"cause", e.cause},
                        {"explained_by", e.explained_by.empty() ? nlohmann::json()
                                                                : nlohmann::json(e.explained_by)}};
    if (e.kind == "collision") {
      x["bodies"] = e.bodies;
      x["peak_force_N"] = num(e.peak_force_N);
    }
    events.push_back(std::move(x));
  }
  j["events"] = events;
  if (s.deploy.mode == "sil" || s.deploy.mode == "hil") {
    j["feasibility"] = {{"ok", r.feasibility.ok},
                        {"start_ramp_end_s", r.feasibility.start_ramp_end_s},
                        {"start_ramp_lag_m", r.feasibility.start_ramp_lag_m}};
    if (!r.feasibility.ok) {
      j["feasibility"]["t_s"] = r.feasibility.t_s;
      j["feasibility"]["limit"] = r.feasibility.limit;
      j["feasibility"]["what"] = r.feasibility.what;
    }
  }
  // a run that did not finish ok was not checked: null, not true
  j["expectations_met"] = r.status == RunStatus::kOk ? nlohmann::json(all) : nlohmann::json();
  j["failed_expectations"] = failed_check_names(r.checks);
  const control::PlatformParams& p = r.nominal;
  j["platform"] = {
      {"m_kg", p.m_kg}, {"m_w_kg", p.m_w_kg}, {"I_kgm2", p.I_kgm2}, {"I_w_kgm2", p.I_w_kgm2},
      {"R_m", p.R_m},   {"r_m", p.r_m},       {"d_m", p.d_m}};
  return j;
}

void write_run_outputs(const fs::path& dir, const scenario::Scenario& s, const RunResult& r) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) throw std::runtime_error(dir.string() + ": cannot create directory: " + ec.message());
  write_file_atomic(dir / "timeseries.csv", timeseries_csv(r.recorder));
  write_file_atomic(dir / "replay.csv", replay_csv(r.recorder));
  write_file_atomic(dir / "road.json", contact::road_json(s.road) + "\n");
  write_file_atomic(
      dir / "summary.json",
      summary_json(s, r).dump(2, ' ', false, nlohmann::json::error_handler_t::replace) + "\n");
}

}  // namespace wheeltwin::run
