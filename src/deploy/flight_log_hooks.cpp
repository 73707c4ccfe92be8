#include "wheeltwin/deploy/flight_log_hooks.hpp"

#include <fstream>
#include <iterator>

#include "wheeltwin/deploy/deployed_run.hpp"
#include "wheeltwin/sim/sensors.hpp"

namespace wheeltwin::deploy {
namespace {

// the twin's side of every record: time, cycle, ground truth, the torque at the wheels
void twin_side(double t_s, std::uint64_t cycle, const control::Oracle& truth,
               const Eigen::Vector2d& torque_Nm, runtime::PeriodRecord* r) noexcept {
  r->timing.t_s = t_s;
  r->timing.cycle = cycle;
  r->timing.wake_late_s = NAN;  // simulated time: no wall-clock timing
  r->timing.step_s = NAN;
  r->truth = truth;
  r->plant_torque_Nm = torque_Nm;
}

// the twin's own sensors at t_s, as a plain run's controller reads them
void twin_sensors(const sim::Simulation& sim, double t_s, runtime::PeriodRecord* r) noexcept {
  r->sample_ok = true;
  r->sample.meas = sim::read_measurements(sim.model(), sim.data(), sim.chair().ids, t_s,
                                          sim.start_heading_rad());
  r->sample.safety.range_m = r->sample.meas.range_m;
}

// a state nobody in this run estimated
control::PlantState unknown_state() noexcept {
  control::PlantState s;
  s.pose_P.setConstant(NAN);
  s.eta.setConstant(NAN);
  s.wheel_speed_radps.setConstant(NAN);
  s.bristle_m.setConstant(NAN);
  s.normal_load_N.setConstant(NAN);
  s.theta.setConstant(NAN);
  return s;
}

std::string file_text(const std::filesystem::path& p) {
  std::ifstream f(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(f), std::istreambuf_iterator<char>()};
}

}  // namespace

void PlainLogHook::on_period(double t_s, const control::Oracle& truth,
                             const control::Reference& ref, control::Status status,
                             const Eigen::Vector2d& torque_Nm) noexcept {
  runtime::PeriodRecord r;
  twin_side(t_s, cycle_++, truth, torque_Nm, &r);
  twin_sensors(sim_, t_s, &r);
  // no host: the command columns carry the reference speeds a host would send
  r.command = runtime::MotionCommand{t_s, ref.eta.x(), ref.eta.y(), cycle_};
  r.ref = ref;
  r.state = controller_.state();
  r.estimates_slip = controller_.estimates_slip();
  r.law_torque_Nm = controller_.law_torque_Nm();
  r.torque_Nm = torque_Nm;
  r.status = static_cast<int>(status);
  recorder_.record(r);
}

void DeployedLogHook::on_period(double t_s, const control::Oracle& truth,
                                const control::Reference& ref, control::Status status,
                                const Eigen::Vector2d& torque_Nm) noexcept {
  runtime::PeriodRecord r;
  const runtime::MotionCommand& cmd = driver_.last_command();
  const bool sent = driver_.last_command_sent();
  if (sil_ != nullptr) {
    runtime::fill_period(sil_->controller(), sil_->last_report(), driver_.last_sample(),
                         driver_.last_sample_ok(), sent ? &cmd : nullptr, &r);
  } else {
    // HIL: the link's two directions; the runtime's internals are its own log's
    r.sample_ok = driver_.last_sample_ok();
    r.sample = driver_.last_sample();
    r.have_command = sent;
    r.command = cmd;
    r.ref = ref;
    r.state = unknown_state();
    r.status = static_cast<int>(status);
    r.have_actuation = true;
    r.actuation = driver_.io().applied();
  }
  twin_side(t_s, cycle_++, truth, torque_Nm, &r);
  r.motor_current_A = driver_.io().current_A();
  recorder_.record(r);
}

void OpenLoopLogHook::on_period(double t_s, const control::Oracle& truth,
                                const control::Reference& ref, control::Status status,
                                const Eigen::Vector2d& torque_Nm) noexcept {
  runtime::PeriodRecord r;
  twin_side(t_s, cycle_++, truth, torque_Nm, &r);
  twin_sensors(sim_, t_s, &r);
  r.ref = ref;
  r.state = unknown_state();
  r.status = static_cast<int>(status);
  if (pwm_) {
    r.have_actuation = true;
    r.actuation = driver_.io().applied();
    r.motor_current_A = driver_.io().current_A();
  } else {
    r.torque_Nm = driver_.held_torque_Nm();
  }
  recorder_.record(r);
}

runtime::LogIdentity twin_log_identity(const scenario::Scenario& s) {
  runtime::LogIdentity id;
  const std::string scenario_text = s.file.empty() ? std::string() : file_text(s.file);
  if (s.deploy.deployed()) {
    id = runtime::runtime_identity(deployed_config(s));
    id.source = std::string("twin-") + input::to_string(s.deploy.mode);
    id.extra.push_back({"scenario_file", s.file.string()});
    // another process was the host: its reference is in the runtime's ref_* channels
    if (s.deploy.external_host) id.extra.push_back({"deploy_host", "external"});
    id.extra.push_back({"scenario", scenario_text});
  } else {
    id.source = "twin";
    id.config_name = s.file.string();
    id.config_text = scenario_text;
    id.law = s.controller.type;
    for (const auto& [name, value] : s.controller.gains) id.gains.set(name, value);
    id.rate_hz = s.controller.rate_hz;
  }
  id.extra.push_back({"scenario_name", s.name});
  id.extra.push_back({"scenario_sha256", s.source_sha256});
  id.extra.push_back({"model", s.model.string()});
  id.extra.push_back({"seed", std::to_string(s.seed)});
  return id;
}

}  // namespace wheeltwin::deploy
