#include "wheeltwin/deploy/reference_feasibility.hpp"

#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "wheeltwin/deploy/deployed_run.hpp"
#include "wheeltwin/scenario/reference_builder.hpp"

namespace wheeltwin::deploy {

namespace fs = std::filesystem;

namespace {

Feasibility infeasible(double t_s, const char* limit, double value, double bound,
                       const char* quantity, const char* unit) {
  Feasibility f;
  f.ok = false;
  f.t_s = t_s;
  f.limit = limit;
  f.value = value;
  f.bound = bound;
  char line[256];
  std::snprintf(line, sizeof line, "%s = %.6g %s is beyond %s = %.6g", quantity, value, unit, limit,
                bound);
  f.what = line;
  return f;
}

}  // namespace

Feasibility check_feasibility(const control::ReferenceTrajectory& reference, double duration_s,
                              double rate_hz, const runtime::RuntimeConfig& config,
                              const Eigen::Vector3d& start_pose_P, bool trajectory_mode) {
  const runtime::SafetyLimits& l = config.safety;
  const double dt = 1.0 / rate_hz;
  // what the watchdog and the overrun stop imply for the host's command period
  if (dt > l.command_timeout_s) {
    return infeasible(0.0, "safety.command_timeout_s", dt, l.command_timeout_s,
                      "the command period 1/controller.rate_hz", "s");
  }
  if (dt > l.loop_overrun_s) {
    return infeasible(0.0, "safety.loop_overrun_s", dt, l.loop_overrun_s,
                      "the control period 1/controller.rate_hz", "s");
  }

  // the supervisor's limiter on the commands, from rest (the runtime starts standing)
  Feasibility out;
  double sp_v = 0.0, sp_w = 0.0, prev_v = 0.0, prev_w = 0.0;
  bool caught_up = false;
  Eigen::Vector3d pose = start_pose_P;  // where the reference speeds lead, as the runtime
  const long n = std::lround(duration_s * rate_hz);
  for (long k = 0; k <= n; ++k) {
    const double t = static_cast<double>(k) * dt;
    const control::Reference r = reference.at(t);
    const double v = r.eta.x(), w = r.eta.y();
    if (!std::isfinite(v) || !std::isfinite(w)) {
      return infeasible(t, "finite speeds", v, 0.0, "v_r", "m/s");
    }
    // the pose the speeds lead to (the runtime integrates them; it never sees the pose)
    if (k > 0) {
      pose.x() += dt * prev_v * std::cos(pose.z());
      pose.y() += dt * prev_v * std::sin(pose.z());
      pose.z() += dt * prev_w;
    }
    const double off_m = (r.pose.head<2>() - pose.head<2>()).norm();
    if (!trajectory_mode && off_m > kPoseReachTolerance_m) {
      Feasibility f = infeasible(t, "velocity-command mode", off_m, kPoseReachTolerance_m,
                                 "the reference pose's distance from where its speeds lead", "m");
      f.what +=
          " (the runtime receives body speeds only; a reference pose that its speeds do "
          "not lead to, e.g. a hold at another pose, cannot be reached)";
      return f;
    }
    if (std::abs(v) > l.speed_limit_mps) {
      return infeasible(t, "safety.speed_limit_mps", v, l.speed_limit_mps, "v_r", "m/s");
    }
    if (std::abs(w) > l.yaw_rate_limit_radps) {
      return infeasible(t, "safety.yaw_rate_limit_radps", w, l.yaw_rate_limit_radps, "w_r",
                        "rad/s");
    }
    // the setpoint follows within one period's step at the acceleration limits
    const double step_v = l.accel_limit_mps2 * dt, step_w = l.yaw_accel_limit_radps2 * dt;
    const bool lag_v = std::abs(v - sp_v) > step_v * (1.0 + 1e-9);
    const bool lag_w = std::abs(w - sp_w) > step_w * (1.0 + 1e-9);
    if (caught_up && (lag_v || lag_w)) {
      return lag_v ? infeasible(t, "safety.accel_limit_mps2", (v - prev_v) / dt, l.accel_limit_mps2,
                                "dv_r/dt", "m/s^2")
                   : infeasible(t, "safety.yaw_accel_limit_radps2", (w - prev_w) / dt,
                                l.yaw_accel_limit_radps2, "dw_r/dt", "rad/s^2");
    }
    if (!caught_up) out.start_ramp_lag_m += dt * std::abs(v - sp_v);
    sp_v = lag_v ? sp_v + std::copysign(step_v, v - sp_v) : v;
    sp_w = lag_w ? sp_w + std::copysign(step_w, w - sp_w) : w;
    if (!caught_up && !lag_v && !lag_w) {
      caught_up = true;
      out.start_ramp_end_s = t;
    }
    prev_v = v;
    prev_w = w;
  }
  return out;
}

Feasibility check_feasibility(const scenario::Scenario& s,
                              const control::ReferenceTrajectory& reference) {
  return check_feasibility(reference, s.duration_s, s.controller.rate_hz, deployed_config(s),
                           {s.initial_pose.x_m, s.initial_pose.y_m, s.initial_pose.heading_rad},
                           command_mode(s) == scenario::DeployCommand::kTrajectory);
}

input::Issue feasibility_issue(const scenario::Scenario& s, const Feasibility& f) {
  const fs::path config = s.deploy.config.empty() ? default_config_path() : s.deploy.config;
  char at[64];
  std::snprintf(at, sizeof at, "%.3f", f.t_s);
  input::Issue i;
  i.file = s.file.string();
  i.line = s.reference.line;
  i.key_path = "reference";
  i.value = scenario::type_name(s.reference);
  i.rule = std::string("the chair runtime cannot follow it (deploy.mode ") +
           input::to_string(s.deploy.mode) + ", " + input::to_string(command_mode(s)) +
           " mode): at t = " + at + " s " + f.what + " (" + config.string() +
           "); set deploy.allow_limited: true to run it anyway (its status will be limited)";
  return i;
}

void require_feasible(const scenario::Scenario& s) {
  if (!s.deploy.deployed()) return;
  if (s.deploy.allow_limited) return;
  auto built = scenario::build_reference(deployed_reference(s), s.initial_pose);
  if (!built.ok()) throw std::runtime_error("reference: " + built.error().message());
  const Feasibility f = check_feasibility(s, *built.value());
  if (!f.ok) throw input::SetupError({feasibility_issue(s, f)});
}

}  // namespace wheeltwin::deploy
