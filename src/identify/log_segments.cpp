#include "wheeltwin/identify/log_segments.hpp"

#include <unistd.h>

#include <atomic>
#include <cmath>
#include <filesystem>
#include <map>
#include <memory>
#include <mutex>
#include <stdexcept>

#include "wheeltwin/batch/executor.hpp"
#include "wheeltwin/control/tracking_error.hpp"
#include "wheeltwin/deploy/deployed_run.hpp"
#include "wheeltwin/run/run_scenario.hpp"
#include "wheeltwin/runtime/motor_model.hpp"
#include "wheeltwin/scenario/road_loader.hpp"

namespace wheeltwin::identify {

namespace fs = std::filesystem;

FitLog prepare_log(const std::vector<std::string>& files, const std::string& against,
                   const std::string& tyre, const std::string& scenario_file) {
  FitLog out;
  out.name = files.front();
  out.data = run::read_log_files(files, out.warnings);
  run::ReplayOptions ro;
  ro.scenario = scenario_file;
  out.run = run::logged_run(out.data, out.name, ro);
  for (const std::string& w : out.run.warnings) out.warnings.push_back(w);
  // the nominal twin: the model's own plant, the given tyre
  const scenario::PlantSpec& pl = out.run.scenario.plant;
  if (pl.occupant_kg || pl.mass_scale != 1.0 || pl.inertia_scale != 1.0 ||
      pl.motor_constant_scale != 1.0 || pl.wheel_damping_Nms) {
    out.warnings.push_back(out.name +
                           ": the logged scenario's plant section is not used: the fit starts "
                           "from the model's nominal values");
  }
  out.run.scenario.plant = {};
  if (!tyre.empty()) out.run.scenario.road.tyre = scenario::load_tyre(scenario::tyre_file(tyre));
  const run::flightlog::LogData& d = out.data;
  if (d.lost_reported > 0 || d.seq_gaps > 0) {
    out.warnings.push_back(out.name + ": " + std::to_string(d.lost_reported + d.seq_gaps) +
                           " records lost: the segments across them compare shifted records");
  }
  // the pose and speeds: the twin's truth where the log has it (and asked), else the estimate
  const bool has_truth = d.channel("true_x_m") >= 0 && d.records() > 0 &&
                         std::isfinite(d.at(0, d.channel("true_x_m")));
  if (against == "true" && !has_truth)
    throw std::runtime_error(out.name + ": --against true: the log has no ground truth (true_*)");
  out.pose_channels = (against == "est" || !has_truth) ? "est" : "true";
  const std::string p = out.pose_channels + "_";
  const char* pose[] = {"x_m", "y_m", "th_rad", "v_mps", "w_radps"};
  for (int i = 0; i < 5; ++i) {
    out.ch[i] = d.channel(p + pose[i]);
    if (out.ch[i] < 0) throw std::runtime_error(out.name + ": no channel " + p + pose[i]);
  }
  out.ch[5] = d.channel("enc_speed_r_radps");
  out.ch[6] = d.channel("enc_speed_l_radps");
  out.ch[7] = d.channel("motor_current_r_A");
  out.ch[8] = d.channel("motor_current_l_A");
  if (out.ch[5] < 0 || out.ch[6] < 0)
    throw std::runtime_error(out.name + ": no channel enc_speed_{r,l}_radps");
  if (d.channel("t_s") < 0) throw std::runtime_error(out.name + ": no channel t_s");

  // the nominal twin: the unmodified model, the configured motor
  scenario::Scenario bare = out.run.scenario;
  bare.plant = {};
  const model::ChairModel plant = run::load_plant(bare);
  out.platform = plant.platform;
  out.nominal.occupant_kg = plant.model->body_mass[plant.ids.occupant_body];
  out.nominal.wheel_damping_Nms = plant.model->dof_damping[plant.ids.wheel_dof[0]];
  if (out.run.deployed) {
    out.motor = deploy::deployed_config(out.run.scenario).motor;
  }
  out.nominal.motor_constant_NmpA = out.motor.torque_constant_NmpA;
  out.actuation = run::logged_actuation(d, out.run.deployed);
  return out;
}

std::vector<Segment> make_segments(const std::vector<FitLog>& logs, double segment_s) {
  std::vector<Segment> out;
  for (std::size_t i = 0; i < logs.size(); ++i) {
    const std::size_t n = logs[i].data.records();
    const auto len = std::max<std::size_t>(
        2, static_cast<std::size_t>(std::lround(segment_s * logs[i].run.rate_hz)));
    for (std::size_t k0 = 0; k0 + 1 < n; k0 += len) {
      const std::size_t k1 = std::min(n, k0 + len);
      if (k1 - k0 < len / 2 && !out.empty() && out.back().log == i) {
        out.back().k1 = k1;  // a short tail joins the segment before it
      } else {
        out.push_back({i, k0, k1});
      }
    }
  }
  return out;
}

std::size_t compared_records(const Segment& seg, std::size_t stride) {
  return (seg.k1 - seg.k0 - 1) / stride;
}

namespace {

// the plants of the rollouts, by plant key: a fit's rollouts share a few distinct plants
std::shared_ptr<const model::ChairModel> cached_plant(const scenario::Scenario& s) {
  static std::mutex mutex;
  static std::map<std::string, std::shared_ptr<const model::ChairModel>> cache;
  const std::string key = batch::plant_key(s);
  {
    const std::lock_guard<std::mutex> lock(mutex);
    const auto it = cache.find(key);
    if (it != cache.end()) return it->second;
  }
  auto plant = std::make_shared<const model::ChairModel>(run::load_plant(s));
  const std::lock_guard<std::mutex> lock(mutex);
  if (cache.size() >= 64) cache.clear();  // bounded: a fit moves on from old points
  return cache.emplace(key, plant).first->second;
}

}  // namespace

bool rollout(const FitLog& log, const Segment& seg, const std::vector<ParamDef>& defs,
             const double* values, std::size_t stride, Rollout& out, std::string* cause,
             double warmup_s) {
  const run::flightlog::LogData& d = log.data;
  scenario::Scenario s = log.run.scenario;
  for (std::size_t i = 0; i < defs.size(); ++i) apply(defs[i], values[i], s, log.nominal);
  // the segment: from its logged state, as long as its records, ideal sensors (the rollout's
  // wheel speeds are the plant's own)
  const std::size_t k0 = seg.k0;
  s.initial_pose = {d.at(k0, log.ch[0]), d.at(k0, log.ch[1]), d.at(k0, log.ch[2])};
  s.duration_s = static_cast<double>(seg.k1 - k0 - 1) / log.run.rate_hz;
  s.sensors.model = scenario::SensorModel::kIdeal;
  s.faults.clear();
  const double v0 = d.at(k0, log.ch[3]), w0 = d.at(k0, log.ch[4]);
  sim::StartMotion motion;
  motion.v_mps = v0;
  motion.w_radps = w0;
  motion.wheel_radps[0] = (v0 + log.platform.R_m * w0) / log.platform.r_m;
  motion.wheel_radps[1] = (v0 - log.platform.R_m * w0) / log.platform.r_m;

  deploy::LoggedActuation act;
  act.pwm = log.actuation.pwm;
  auto slice = [&](const auto& from, auto& to) {
    if (from.size() >= seg.k1) to.assign(from.begin() + k0, from.begin() + seg.k1);
  };
  slice(log.actuation.pwm_r, act.pwm_r);
  slice(log.actuation.pwm_l, act.pwm_l);
  slice(log.actuation.drive_enable, act.drive_enable);
  slice(log.actuation.torque_r_Nm, act.torque_r_Nm);
  slice(log.actuation.torque_l_Nm, act.torque_l_Nm);
  const runtime::MotorParams motor = act.pwm ? deploy::plant_motor(s, log.motor) : log.motor;

  // in motion: warmed up along the logged motion of the warmup_s before k0, under the logged
  // actuation through the twin's motor model (at the logged motion's wheel speeds)
  const auto before = static_cast<std::size_t>(std::lround(warmup_s * log.run.rate_hz));
  if (k0 > 0 && before > 0 && (std::abs(v0) > 1e-3 || std::abs(w0) > 1e-3)) {
    const std::size_t w0k = k0 > before ? k0 - before : 0;
    const deploy::LoggedActuation& a = log.actuation;
    motion.warmup_period_s = 1.0 / log.run.rate_hz;
    motion.warmup_pose[0] = d.at(w0k, log.ch[0]);
    motion.warmup_pose[1] = d.at(w0k, log.ch[1]);
    motion.warmup_pose[2] = d.at(w0k, log.ch[2]);
    for (std::size_t k = w0k; k < k0; ++k) {
      const double v = d.at(k, log.ch[3]), w = d.at(k, log.ch[4]);
      if (!std::isfinite(v) || !std::isfinite(w)) continue;
      motion.warmup_v_mps.push_back(v);
      motion.warmup_w_radps.push_back(w);
      double tau[2] = {0.0, 0.0};
      for (int i = 0; i < 2; ++i) {
        const std::vector<double>& pwm = i == 0 ? a.pwm_r : a.pwm_l;
        const std::vector<double>& torque = i == 0 ? a.torque_r_Nm : a.torque_l_Nm;
        const double wheel = (v + (i == 0 ? 1 : -1) * log.platform.R_m * w) / log.platform.r_m;
        if (a.pwm && k < pwm.size() && (k >= a.drive_enable.size() || a.drive_enable[k])) {
          tau[i] = runtime::torque_for_pwm(motor, pwm[k], wheel);
        } else if (!a.pwm && k < torque.size()) {
          tau[i] = torque[k];
        }
        if (!std::isfinite(tau[i])) tau[i] = 0.0;
      }
      motion.warmup_torque_r_Nm.push_back(tau[0]);
      motion.warmup_torque_l_Nm.push_back(tau[1]);
    }
  }

  // the replay's own flight log, in a file of this process
  static std::atomic<long> counter{0};
  const fs::path tmp =
      fs::temp_directory_path() / ("wheeltwin-identify-" + std::to_string(::getpid()) + "-" +
                                   std::to_string(counter.fetch_add(1)) + ".wtlog");
  run::RunOptions ro;
  ro.flight_log = tmp.string();
  ro.open_loop = &act;
  ro.start_motion = motion;
  if (act.pwm) ro.open_loop_motor = motor;
  const run::LoggedReference reference(
      d, log.run.rate_hz, run::LoggedReference::From::kPath,
      Eigen::Vector3d(s.initial_pose.x_m, s.initial_pose.y_m, s.initial_pose.heading_rad));
  ro.reference = &reference;
  run::RunResult r;
  run::flightlog::LogData sim;
  try {
    const std::shared_ptr<const model::ChairModel> plant = cached_plant(s);
    r = run::run_scenario(s, *plant, plant->platform, ro);
    if (r.status == run::RunStatus::kOk || r.status == run::RunStatus::kLimited)
      sim = run::flightlog::read_log(tmp.string());
  } catch (const std::exception& e) {
    std::error_code ec;
    fs::remove(tmp, ec);
    if (cause) *cause = e.what();
    return false;
  }
  std::error_code ec;
  fs::remove(tmp, ec);
  if (sim.records() == 0) {
    if (cause) *cause = std::string(run::to_string(r.status)) + ": " + r.cause;
    return false;
  }
  const char* sim_names[kResidualChannels] = {
      "true_x_m",          "true_y_m",          "true_th_rad",
      "true_v_mps",        "true_w_radps",      "enc_speed_r_radps",
      "enc_speed_l_radps", "motor_current_r_A", "motor_current_l_A"};
  int sc[kResidualChannels];
  for (int c = 0; c < kResidualChannels; ++c) sc[c] = sim.channel(sim_names[c]);
  const std::size_t n = compared_records(seg, stride);
  out.sim.assign(n, {});
  out.logged.assign(n, {});
  out.t_s.assign(n, 0.0);
  const int t = d.channel("t_s");
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t j = (i + 1) * stride;  // record of the segment
    const std::size_t k = k0 + j;
    out.t_s[i] = d.at(k, t);
    for (int c = 0; c < kResidualChannels; ++c) {
      const bool have = log.ch[c] >= 0 && sc[c] >= 0 && j < sim.records();
      out.sim[i][c] = have ? sim.at(j, sc[c]) : NAN;
      out.logged[i][c] = have ? d.at(k, log.ch[c]) : NAN;
    }
    // headings compared as the smallest angle between them
    out.sim[i][2] = out.logged[i][2] + control::wrap_angle(out.sim[i][2] - out.logged[i][2]);
  }
  return true;
}

}  // namespace wheeltwin::identify
