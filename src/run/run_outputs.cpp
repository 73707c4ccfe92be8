#include "wheeltwin/run/run_outputs.hpp"

#include <unistd.h>

#include <cmath>
#include <fstream>
#include <stdexcept>

#include "wheeltwin/contact/road_map.hpp"
#include "wheeltwin/run/summary_metrics.hpp"
#include "wheeltwin/run/timeseries_columns.hpp"

namespace wheeltwin::run {

namespace fs = std::filesystem;

namespace {

std::string timeseries_csv(const Recorder& rec) {
  std::string out;
  out.reserve(rec.rows().size() * 400 + 512);
  // the traction stage's and the EKF's columns follow when they ran
  const ColumnGroups groups =
      rec.rows().empty() ? ColumnGroups{} : column_groups(rec.rows().front());
  append_timeseries_header(out, groups);
  for (const Row& r : rec.rows()) append_timeseries_row(out, r, groups);
  return out;
}

std::string replay_csv(const Recorder& rec) {
  std::string out;
  append_replay_header(out, rec.nq());
  for (std::size_t k = 0; k < rec.rows().size(); ++k) {
    append_replay_row(out, rec.rows()[k].t_s, rec.qpos(k), rec.nq());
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
  j["state_source"] = input::to_string(s.controller.state_source);
  j["sensors"] = input::to_string(s.sensors.model);
  j["deploy"] = input::to_string(s.deploy.mode);
  j["contact_model"] = r.contact_model;
  j["status"] = to_string(r.status);
  j["cause"] = r.cause;
  nlohmann::json metrics = nlohmann::json::object();
  for (const SummaryMetric& m : summary_metrics()) {
    const double v = m.value(r);
    metrics[m.name] = m.integer && std::isfinite(v) ? nlohmann::json(std::llround(v)) : num(v);
  }
  j["metrics"] = metrics;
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
  if (r.traction.present) {
    const TractionMetrics& t = r.traction;
    j["traction"] = {{"reference_delay_s", num(t.max_reference_delay_s)},
                     {"final_reference_delay_s", num(t.final_reference_delay_s)},
                     {"governor_active_s", num(t.governor_active_s)},
                     {"max_path_error_m", num(t.max_path_error_m)},
                     {"path_error_from_s", s.expect.from_s},
                     {"longest_slip_above_0p3mps_s", num(t.longest_slip_above_s)},
                     {"slip_above_0p3mps_total_s", num(t.slip_above_total_s)}};
  }
  if (r.estimation.present) {
    // the EKF's estimates against the truth over every logged row
    nlohmann::json est = {
        {"rows", r.estimation.rows},
        {"theta_within_2sigma_share", num(r.estimation.theta_within_2sigma_share)}};
    for (std::size_t i = 0; i < kEstimatedCount; ++i) {
      const ErrorStats& e = r.estimation.errors[i];
      est[estimated_name(static_cast<Estimated>(i))] = {{"rms", num(e.rms)}, {"max", num(e.max)}};
    }
    j["estimation"] = est;
  }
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
  if (s.deploy.deployed()) {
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
  // the simulated chair's own (plant keys applied), which the controller may not know
  const control::PlatformParams& q = r.plant_platform;
  j["plant_platform"] = {{"m_kg", q.m_kg}, {"I_kgm2", q.I_kgm2}, {"d_m", q.d_m}};
  return j;
}

void write_run_outputs(const fs::path& dir, const scenario::Scenario& s, const RunResult& r) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) throw std::runtime_error(dir.string() + ": cannot create directory: " + ec.message());
  if (r.recorder.streaming()) {
    r.recorder.finish_stream(dir);
  } else {
    write_file_atomic(dir / "timeseries.csv", timeseries_csv(r.recorder));
    write_file_atomic(dir / "replay.csv", replay_csv(r.recorder));
  }
  write_file_atomic(dir / "road.json", contact::road_json(s.road) + "\n");
  write_file_atomic(
      dir / "summary.json",
      summary_json(s, r).dump(2, ' ', false, nlohmann::json::error_handler_t::replace) + "\n");
}

}  // namespace wheeltwin::run
