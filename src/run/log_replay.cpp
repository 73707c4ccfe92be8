#include "wheeltwin/run/log_replay.hpp"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "wheeltwin/control/tracking_error.hpp"
#include "wheeltwin/deploy/deployed_run.hpp"
#include "wheeltwin/input/setup_error.hpp"
#include "wheeltwin/run/run_outputs.hpp"
#include "wheeltwin/runtime/flight_recorder.hpp"
#include "wheeltwin/runtime/log_summary.hpp"
#include "wheeltwin/scenario/scenario_loader.hpp"

namespace wheeltwin::run {

namespace fs = std::filesystem;

namespace {

// the channel called name, or a located error
int need(const flightlog::LogData& log, const std::string& log_name, const std::string& name) {
  const int c = log.channel(name);
  if (c < 0) throw input::SetupError(log_name, "no channel '" + name + "' to replay from");
  return c;
}

std::string text_of(const fs::path& p) {
  std::ifstream f(p, std::ios::binary);
  if (!f) throw input::SetupError(p.string(), "cannot read");
  return {std::istreambuf_iterator<char>(f), std::istreambuf_iterator<char>()};
}

void add(ErrorStat& e, double d) {
  if (!std::isfinite(d)) return;
  e.rms += d * d;  // the sum of squares until finish()
  e.max = std::max(e.max, std::abs(d));
  ++e.samples;
}

void finish(ErrorStat& e) {
  e.rms = e.samples > 0 ? std::sqrt(e.rms / e.samples) : 0.0;
}

void finish(SegmentErrors& s) {
  for (ErrorStat* e : {&s.position_m, &s.heading_rad, &s.speed_mps, &s.yaw_rate_radps,
                       &s.wheel_speed_radps, &s.current_A})
    finish(*e);
}

nlohmann::json stat_json(const ErrorStat& e) {
  if (e.samples == 0) return nullptr;
  return {{"rms", e.rms}, {"max", e.max}, {"samples", e.samples}};
}

nlohmann::json segment_json(const SegmentErrors& s) {
  return {{"t0_s", s.t0_s},
          {"t1_s", s.t1_s},
          {"position_m", stat_json(s.position_m)},
          {"heading_rad", stat_json(s.heading_rad)},
          {"speed_mps", stat_json(s.speed_mps)},
          {"yaw_rate_radps", stat_json(s.yaw_rate_radps)},
          {"wheel_speed_radps", stat_json(s.wheel_speed_radps)},
          {"current_A", stat_json(s.current_A)}};
}

}  // namespace

flightlog::LogData read_log_files(const std::vector<std::string>& files,
                                  std::vector<std::string>& warnings) {
  flightlog::LogData log = flightlog::read_log(files.front());
  for (std::size_t i = 1; i < files.size(); ++i)
    flightlog::append_segment(&log, flightlog::read_log(files[i]), files[i]);
  for (const std::string& p : log.problems) warnings.push_back(p);
  if (log.trailing_bytes > 0 || !log.clean_end) {
    warnings.push_back(files.back() + " was cut (no end record" +
                       (log.trailing_bytes > 0 ? ", a partial last record" : "") + "): using its " +
                       std::to_string(log.records()) + " whole records");
  }
  return log;
}

LoggedRun logged_run(const flightlog::LogData& log, const std::string& log_name,
                     const ReplayOptions& options) {
  LoggedRun out;
  out.source = log.meta_value("source");
  const std::string build = log.meta_value("build_id");
  if (build != runtime::build_id()) {
    out.warnings.push_back("the log was written by build " + build + ", this is " +
                           runtime::build_id() +
                           ": the controller and the model may differ from the logged run's");
  }
  out.rate_hz = std::atof(log.meta_value("rate_hz", "200").c_str());
  if (!(out.rate_hz > 0.0)) throw input::SetupError(log_name, "rate_hz is not a rate");
  out.deployed = out.source != "twin";

  // the scenario: the header's text, resolved where its file was
  std::string text, file;
  if (!options.scenario.empty()) {
    file = options.scenario;
    text = text_of(file);
  } else if (out.source == "twin") {
    text = log.meta_value("config");
    file = log.meta_value("config_name");
  } else if (out.source == "twin-sil" || out.source == "twin-hil") {
    text = log.meta_value("scenario");
    file = log.meta_value("scenario_file");
  } else {
    throw input::SetupError(log_name, "source '" + out.source +
                                          "' carries no scenario: give --scenario FILE (the "
                                          "road, the model and the chair's start pose to "
                                          "replay it on)");
  }
  if (text.empty()) {
    throw options.scenario.empty()
        ? input::SetupError(log_name, "the header holds no scenario text")
        : input::SetupError(options.scenario, "empty (no scenario to replay on)");
  }
  const fs::path base = fs::path(file).parent_path();
  out.scenario = scenario::parse_scenario(text, file + " (from " + log_name + ")", base);
  scenario::Scenario& s = out.scenario;
  if (!options.model.empty()) s.model = options.model;
  // the replay lasts as long as the log
  if (log.records() < 2) throw input::SetupError(log_name, "fewer than 2 records to replay");
  s.duration_s = static_cast<double>(log.records() - 1) / out.rate_hz;
  s.controller.rate_hz = out.rate_hz;
  s.expect = {};
  // the log is what happened: its reference is replayed even where the runtime's limits
  // shaped it (a host that started the trajectory from rest mid-log, say)
  s.deploy.allow_limited = true;
  // HIL closed loop runs the same runtime build in process: no link, no real-time pacing
  if (s.deploy.mode == scenario::DeployMode::kHil) {
    s.deploy.mode = scenario::DeployMode::kSil;
    if (options.closed_loop)
      out.warnings.push_back(
          "a HIL log replays closed loop through the in-process runtime (SIL): the same "
          "runtime build and configuration, without the link");
  }
  return out;
}

LoggedReference::LoggedReference(const flightlog::LogData& log, double rate_hz, From from,
                                 const Eigen::Vector3d& start_pose)
    : rate_(rate_hz) {
  rows_.resize(log.records());
  const bool from_command = from == From::kCommand;
  const int cv = log.channel("cmd_v_mps"), cw = log.channel("cmd_w_radps");
  // the path: the truth where the log has it, else the estimate
  const bool truth = log.channel("true_x_m") >= 0 && log.records() > 0 &&
                     std::isfinite(log.at(0, log.channel("true_x_m")));
  const std::string p = truth ? "true_" : "est_";
  const int px = log.channel(p + "x_m"), py = log.channel(p + "y_m"),
            pt = log.channel(p + "th_rad"), pv = log.channel(p + "v_mps"),
            pw = log.channel(p + "w_radps");
  const int rx = log.channel("ref_x_m"), ry = log.channel("ref_y_m"),
            rt = log.channel("ref_th_rad"), rv = log.channel("ref_v_mps"),
            rw = log.channel("ref_w_radps"), rvd = log.channel("ref_v_dot_mps2"),
            rwd = log.channel("ref_w_dot_radps2");
  const double dt = 1.0 / rate_hz;
  Eigen::Vector3d pose = start_pose;
  for (std::size_t k = 0; k < rows_.size(); ++k) {
    control::Reference& r = rows_[k];
    if (from_command) {
      // the host's command speeds, integrated as the runtime integrates them
      const double v = log.at(k, cv), w = log.at(k, cw);
      r.eta = {std::isfinite(v) ? v : 0.0, std::isfinite(w) ? w : 0.0};
      r.pose = pose;
      pose += dt * Eigen::Vector3d(r.eta.x() * std::cos(pose.z()), r.eta.x() * std::sin(pose.z()),
                                   r.eta.y());
    } else if (from == From::kPath) {
      r.pose = {log.at(k, px), log.at(k, py), log.at(k, pt)};
      r.eta = {log.at(k, pv), log.at(k, pw)};
    } else {
      r.pose = {log.at(k, rx), log.at(k, ry), log.at(k, rt)};
      r.eta = {log.at(k, rv), log.at(k, rw)};
      r.eta_dot = {log.at(k, rvd), log.at(k, rwd)};
    }
  }
}

control::Reference LoggedReference::at(double t_s) const noexcept {
  if (rows_.empty()) return {};
  const double u = std::max(0.0, t_s * rate_ + 1e-6);
  const auto k = std::min(static_cast<std::size_t>(u), rows_.size() - 1);
  return rows_[k];
}

deploy::LoggedActuation logged_actuation(const flightlog::LogData& log, bool deployed) {
  deploy::LoggedActuation a;
  a.pwm = deployed;
  const std::size_t n = log.records();
  if (deployed) {
    const int pr = need(log, "log", "pwm_r"), pl = need(log, "log", "pwm_l"),
              de = need(log, "log", "drive_enable");
    for (std::size_t k = 0; k < n; ++k) {
      a.pwm_r.push_back(log.at(k, pr));
      a.pwm_l.push_back(log.at(k, pl));
      a.drive_enable.push_back(log.at(k, de) != 0.0);
    }
  } else {
    // the torque held on the plant; the law's output after its limits where the plant's is absent
    int tr = log.channel("plant_torque_r_Nm"), tl = log.channel("plant_torque_l_Nm");
    if (tr < 0 || tl < 0) {
      tr = need(log, "log", "torque_r_Nm");
      tl = need(log, "log", "torque_l_Nm");
    }
    for (std::size_t k = 0; k < n; ++k) {
      a.torque_r_Nm.push_back(log.at(k, tr));
      a.torque_l_Nm.push_back(log.at(k, tl));
    }
  }
  return a;
}

ReplayComparison compare_logs(const flightlog::LogData& logged, const flightlog::LogData& replayed,
                              double segment_s) {
  ReplayComparison out;
  // the twin's truth where both have it, else the chair's estimate
  const bool truth =
      logged.channel("true_x_m") >= 0 && replayed.channel("true_x_m") >= 0 &&
      std::isfinite(logged.records() ? logged.at(0, logged.channel("true_x_m")) : NAN);
  out.pose_channels = truth ? "true" : "est";
  const std::string p = out.pose_channels + "_";
  const char* names[] = {"x_m", "y_m", "th_rad", "v_mps", "w_radps"};
  int lc[5], rc[5];
  for (int i = 0; i < 5; ++i) {
    lc[i] = logged.channel(p + names[i]);
    rc[i] = replayed.channel("true_" + std::string(names[i]));
    if (lc[i] < 0 || rc[i] < 0) throw std::runtime_error("compare: no channel " + p + names[i]);
  }
  const int lw[2] = {logged.channel("enc_speed_r_radps"), logged.channel("enc_speed_l_radps")};
  const int rw[2] = {replayed.channel("enc_speed_r_radps"), replayed.channel("enc_speed_l_radps")};
  const int li[2] = {logged.channel("motor_current_r_A"), logged.channel("motor_current_l_A")};
  const int ri[2] = {replayed.channel("motor_current_r_A"), replayed.channel("motor_current_l_A")};
  const int lt = logged.channel("t_s");
  const std::size_t n = std::min(logged.records(), replayed.records());
  out.overall.t0_s = n ? logged.at(0, lt) : 0.0;
  out.overall.t1_s = n ? logged.at(n - 1, lt) : 0.0;
  for (std::size_t k = 0; k < n; ++k) {
    const double t = logged.at(k, lt);
    const auto seg = static_cast<std::size_t>(std::max(0.0, (t - out.overall.t0_s) / segment_s));
    while (out.segments.size() <= seg) {
      SegmentErrors s;
      s.t0_s = out.overall.t0_s + static_cast<double>(out.segments.size()) * segment_s;
      s.t1_s = s.t0_s + segment_s;
      out.segments.push_back(s);
    }
    double a[5], b[5];
    for (int i = 0; i < 5; ++i) {
      a[i] = logged.at(k, lc[i]);
      b[i] = replayed.at(k, rc[i]);
    }
    const double dp = std::hypot(b[0] - a[0], b[1] - a[1]);
    const double dth = control::wrap_angle(b[2] - a[2]);
    for (SegmentErrors* s : {&out.segments[seg], &out.overall}) {
      add(s->position_m, dp);
      add(s->heading_rad, dth);
      add(s->speed_mps, b[3] - a[3]);
      add(s->yaw_rate_radps, b[4] - a[4]);
      for (int j = 0; j < 2; ++j) {
        if (lw[j] >= 0 && rw[j] >= 0)
          add(s->wheel_speed_radps, replayed.at(k, rw[j]) - logged.at(k, lw[j]));
        if (li[j] >= 0 && ri[j] >= 0)
          add(s->current_A, replayed.at(k, ri[j]) - logged.at(k, li[j]));
      }
    }
    out.rows.push_back({t, a[0], a[1], a[2], a[3], a[4], b[0], b[1], b[2], b[3], b[4], dp});
  }
  for (SegmentErrors& s : out.segments) {
    s.t1_s = std::min(s.t1_s, out.overall.t1_s);
    finish(s);
  }
  finish(out.overall);
  return out;
}

ReplayOutcome replay_log(const flightlog::LogData& log, const std::string& log_name,
                         const ReplayOptions& options, const fs::path& out_dir) {
  ReplayOutcome out;
  out.run = logged_run(log, log_name, options);
  const scenario::Scenario& s = out.run.scenario;
  fs::create_directories(out_dir);
  const fs::path replay_log_path = out_dir / "replay.wtlog";

  RunOptions ro;
  ro.flight_log = replay_log_path.string();
  const Eigen::Vector3d start(s.initial_pose.x_m, s.initial_pose.y_m, s.initial_pose.heading_rad);
  // closed loop: what the law or the runtime was given; open loop: the logged path (the
  // video's ghost and the run's errors)
  // (a twin log whose host was another process: the reference the runtime's law tracked)
  const bool external_host = log.meta_value("deploy_host") == "external";
  const LoggedReference::From from = !options.closed_loop ? LoggedReference::From::kPath
                                     : out.run.deployed && !external_host
                                         ? LoggedReference::From::kCommand
                                         : LoggedReference::From::kReference;
  for (const char* c : {"cmd_v_mps", "cmd_w_radps", "ref_x_m", "ref_y_m", "ref_th_rad", "ref_v_mps",
                        "ref_w_radps", "ref_v_dot_mps2", "ref_w_dot_radps2", "t_s"})
    need(log, log_name, c);
  if (!options.closed_loop) {
    for (const char* c : {"x_m", "y_m", "th_rad", "v_mps", "w_radps"})
      need(log, log_name, std::string("est_") + c);
  }
  const LoggedReference reference(log, out.run.rate_hz, from, start);
  ro.reference = &reference;
  deploy::LoggedActuation actuation;
  if (!options.closed_loop) {
    actuation = logged_actuation(log, out.run.deployed);
    ro.open_loop = &actuation;
    if (out.run.deployed)
      ro.open_loop_motor = deploy::plant_motor(s, deploy::deployed_config(s).motor);
  }
  out.result = run_scenario(s, ro);
  write_run_outputs(out_dir, s, out.result);
  if (out.result.status == RunStatus::kError) return out;

  const flightlog::LogData replayed = flightlog::read_log(replay_log_path.string());
  out.comparison = compare_logs(log, replayed, options.segment_s);

  // per period and per segment tables, and the report
  std::string csv =
      "t_s,log_x_m,log_y_m,log_th_rad,log_v_mps,log_w_radps,sim_x_m,sim_y_m,sim_th_rad,sim_v_mps,"
      "sim_w_radps,pos_err_m\n";
  char line[512];
  for (const auto& r : out.comparison.rows) {
    std::snprintf(line, sizeof line,
                  "%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g\n", r[0],
                  r[1], r[2], r[3], r[4], r[5], r[6], r[7], r[8], r[9], r[10], r[11]);
    csv += line;
  }
  write_file_atomic(out_dir / "replay_compare.csv", csv);
  std::string seg =
      "t0_s,t1_s,pos_rms_m,pos_max_m,heading_rms_rad,speed_rms_mps,speed_max_mps,yaw_rate_rms_"
      "radps,"
      "wheel_speed_rms_radps,current_rms_A\n";
  for (const SegmentErrors& g : out.comparison.segments) {
    std::snprintf(line, sizeof line, "%.6g,%.6g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g\n", g.t0_s,
                  g.t1_s, g.position_m.rms, g.position_m.max, g.heading_rad.rms, g.speed_mps.rms,
                  g.speed_mps.max, g.yaw_rate_radps.rms, g.wheel_speed_radps.rms,
                  g.current_A.samples ? g.current_A.rms : NAN);
    seg += line;
  }
  write_file_atomic(out_dir / "replay_segments.csv", seg);
  nlohmann::json j = {{"log", log_name},
                      {"source", out.run.source},
                      {"mode", options.closed_loop ? "closed-loop" : "open-loop"},
                      {"drive", options.closed_loop ? "logged reference through the controller"
                                : out.run.deployed  ? "logged PWM through the motor model"
                                                    : "logged wheel torque"},
                      {"scenario", s.name},
                      {"model", s.model.string()},
                      {"status", to_string(out.result.status)},
                      {"cause", out.result.cause},
                      {"warnings", out.run.warnings},
                      {"pose_channels", out.comparison.pose_channels},
                      {"periods_compared", out.comparison.rows.size()},
                      {"overall", segment_json(out.comparison.overall)}};
  j["segments"] = nlohmann::json::array();
  for (const SegmentErrors& g : out.comparison.segments) j["segments"].push_back(segment_json(g));
  write_file_atomic(out_dir / "replay.json",
                    j.dump(2, ' ', false, nlohmann::json::error_handler_t::replace) + "\n");
  return out;
}

}  // namespace wheeltwin::run
