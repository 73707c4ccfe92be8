#include "wheeltwin/run/run_scenario.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "ekf_sensor_settings.hpp"
#include "wheeltwin/contact/contact_factory.hpp"
#include "wheeltwin/contact/road_map.hpp"
#include "wheeltwin/control/control_loop.hpp"
#include "wheeltwin/deploy/deployed_run.hpp"
#include "wheeltwin/deploy/flight_log_hooks.hpp"
#include "wheeltwin/deploy/runtime_log_merge.hpp"
#include "wheeltwin/faults/fault_injector.hpp"
#include "wheeltwin/run/run_verdict.hpp"
#include "wheeltwin/scenario/reference_builder.hpp"
#include "wheeltwin/sim/simulation.hpp"
#include "wheeltwin/sim/twin_loop.hpp"

namespace wheeltwin::run {

namespace control = wheeltwin::control;

const char* to_string(RunStatus s) noexcept {
  switch (s) {
    case RunStatus::kOk:
      return "ok";
    case RunStatus::kDiverged:
      return "diverged";
    case RunStatus::kTipped:
      return "tipped";
    case RunStatus::kError:
      return "error";
    case RunStatus::kLimited:
      return "limited";
    case RunStatus::kCollided:
      return "collided";
    case RunStatus::kInterrupted:
      return "interrupted";
  }
  return "error";
}

model::PlantChanges plant_changes(const scenario::Scenario& s) {
  model::PlantChanges c;
  c.occupant_kg = s.plant.occupant_kg;
  c.mass_scale = s.plant.mass_scale;
  c.inertia_scale = s.plant.inertia_scale;
  c.wheel_damping_Nms = s.plant.wheel_damping_Nms;
  c.floor_friction = s.road.friction;
  c.nuserdata = contact::contact_state_size(s.road);
  c.extra_world_xml = contact::road_world_xml(s.road);
  c.timestep_s = s.physics.timestep_s;
  c.integrator =
      s.physics.integrator == scenario::Integrator::kImplicit ? mjINT_IMPLICIT : mjINT_EULER;
  return c;
}

std::unique_ptr<control::ReferenceTrajectory> make_reference(const scenario::Scenario& s) {
  // deployed: the planner keeps within the runtime's yaw limits
  auto built = scenario::build_reference(deploy::deployed_reference(s), s.initial_pose);
  if (!built.ok()) throw std::runtime_error("reference: " + built.error().message());
  return std::move(built).value();
}

namespace {

// the fault hook of the scenario's faults (null when none)
std::unique_ptr<deploy::FaultHook> fault_hook(const scenario::Scenario& s) {
  if (s.faults.empty()) return nullptr;
  return faults::make_fault_hook(s.faults, s.seed);
}

// the runtime's log of a HIL run merged into the twin's: one line on what happened
std::string merge_hil_log(const runtime::flightlog::LogWriter& w,
                          const std::filesystem::path& runtime_log, bool host_channels) {
  if (w.files().size() != 1) return "the twin's log rotated: the runtime's log is not merged";
  if (!std::filesystem::exists(runtime_log))
    return "the controller wrote no log " + runtime_log.string() + ": its estimate is missing";
  try {
    const deploy::MergeReport m =
        deploy::merge_runtime_log(w.files().front(), runtime_log, host_channels);
    return "the runtime's estimate merged from " + runtime_log.string() + " (" +
           std::to_string(m.matched) + " of " + std::to_string(m.twin_periods) + " periods)";
  } catch (const std::exception& e) {
    return std::string("the runtime's log is not merged: ") + e.what();
  }
}

}  // namespace

control::LoopConfig loop_config(const scenario::Scenario& s, const model::ChairModel& plant,
                                const control::PlatformParams& nominal) {
  control::LoopConfig lc;
  lc.platform = nominal;
  lc.rate_hz = s.controller.rate_hz;
  lc.torque_limit_Nm = s.controller.torque_limit_Nm;
  lc.torque_rate_limit_Nmps = s.controller.torque_rate_limit_Nmps;
  lc.state_source = s.controller.state_source;
  lc.slip_estimator.assumed_theta = s.controller.assumed_theta;
  lc.traction = s.controller.traction;
  // the stage knows the configured occupant (on the chair: traction.mass_kg in its
  // configuration); the plant's other changes (mass_scale) stay unknown to the controller
  if (s.plant.occupant_kg && lc.traction.mass_kg == 0.0) {
    lc.traction.mass_kg = nominal.m_kg + *s.plant.occupant_kg - plant.model_occupant_kg;
  }
  // the EKF: the road's tyre, the assumed theta as its prior, the IMU where the model has it
  lc.estimator = s.controller.estimator;
  lc.ekf.tyre = s.road.tyre.lugre.longitudinal;
  lc.ekf.theta_prior = s.controller.assumed_theta;
  lc.ekf.theta_min = std::min(lc.ekf.theta_min, lc.ekf.theta_prior);
  lc.ekf.theta_max = std::max(lc.ekf.theta_max, lc.ekf.theta_prior);
  const int imu = mj_name2id(plant.model.get(), mjOBJ_SITE, "imu");
  if (imu >= 0) {
    lc.ekf.imu_position_m = {plant.model->site_pos[3 * imu], plant.model->site_pos[3 * imu + 1]};
  }
  apply_sensor_settings(s.sensors, &lc.ekf);
  return lc;
}

RunResult run_scenario(const scenario::Scenario& s, const model::ChairModel& plant,
                       const control::PlatformParams& nominal, const RunOptions& options) {
  const std::string& flight_log = options.flight_log;
  RunResult out;
  out.model_path = plant.path.string();
  out.nominal = nominal;
  out.plant_platform = plant.platform;
  const bool deployed = s.deploy.deployed() && options.open_loop == nullptr;

  // controller: the chair's ControlLoop configured from the scenario
  const control::LoopConfig lc = loop_config(s, plant, nominal);
  control::GainSet gains;
  for (const auto& [name, value] : s.controller.gains) gains.set(name, value);
  control::ControlLoop controller;
  const control::Status cs = controller.configure(lc, s.controller.type, gains);
  if (cs != control::Status::kOk && !deployed) {
    out.status = RunStatus::kError;
    out.cause = std::string("controller configuration failed: ") + control::to_string(cs);
    return out;
  }

  // physics and contact
  auto contact = contact::make_contact_model(s.road, plant);
  out.contact_model = contact->name();
  sim::Simulation sim(plant, std::move(contact), sim::PhysicsSettings{});
  sim.configure_sensors(s.sensors, s.seed);
  const auto own_reference = options.reference ? nullptr : make_reference(s);
  const control::ReferenceTrajectory* reference =
      options.reference ? options.reference : own_reference.get();
  const sim::TwinSchedule schedule{s.duration_s, s.controller.rate_hz, s.log.rate_hz, options.stop};
  const double log_dt = std::max(
      plant.model->opt.timestep,
      std::round(1.0 / (s.log.rate_hz * plant.model->opt.timestep)) * plant.model->opt.timestep);
  const std::size_t log_rows = static_cast<std::size_t>(s.duration_s / log_dt) + 2;
  if (options.stream_dir.empty()) {
    out.recorder.reserve(log_rows, plant.model->nq);
  } else {
    out.recorder.stream_to(options.stream_dir, log_rows, plant.model->nq);
  }
  out.recorder.measure(MetricLimits{.wheel_radius_m = nominal.r_m,
                                    .torque_limit_Nm = s.controller.torque_limit_Nm,
                                    .stop_from_s = scenario::earliest_fault_onset_s(s.faults)},
                       s.expect);
  // the reference against friction and load margins (models without casters: unknown)
  if (plant.ids.caster_geom[0] >= 0 && plant.ids.caster_geom[1] >= 0)
    out.recorder.classify_reference(measure_statics(plant), s.road);

  // the flight recorder, when asked for: the runtime's log format, the twin's truth added
  runtime::FlightRecorder recorder;
  if (!flight_log.empty()) {
    std::string error;
    try {
      if (!recorder.open(flight_log, deploy::twin_log_identity(s), runtime::twin_channels(), {},
                         &error)) {
        out.status = RunStatus::kError;
        out.cause = error;
        return out;
      }
    } catch (const std::exception& e) {
      out.status = RunStatus::kError;
      out.cause = std::string("flight log: ") + e.what();
      return out;
    }
  }
  deploy::PlainLogHook log_hook(sim, controller, recorder);
  std::unique_ptr<deploy::LoggedActuationDriver> open_loop;
  std::unique_ptr<deploy::OpenLoopLogHook> open_loop_hook;
  if (options.open_loop) {
    open_loop = std::make_unique<deploy::LoggedActuationDriver>(
        sim, deploy::ChairIoParams{options.open_loop_motor, {}, {}}, *options.open_loop);
    open_loop_hook = std::make_unique<deploy::OpenLoopLogHook>(sim, *open_loop,
                                                               options.open_loop->pwm, recorder);
  }

  const auto wall0 = std::chrono::steady_clock::now();
  sim::StepCheck settled =
      sim.reset(s.initial_pose.x_m, s.initial_pose.y_m, s.initial_pose.heading_rad);
  if (settled.ok && options.start_motion) settled = sim.set_motion(*options.start_motion);
  sim::TwinResult tr;
  std::filesystem::path runtime_log;
  sim::CollisionMonitor collisions(plant.model.get(), plant.ids);
  if (settled.ok && deployed) {
    // through the chair runtime: in process (SIL) or a controller process over the link (HIL)
    const auto hook = fault_hook(s);
    deploy::DeployOptions deploy_options;
    deploy_options.recorder = recorder.is_open() ? &recorder : nullptr;
    deploy_options.stop = options.stop;
    deploy_options.collisions = &collisions;
    // HIL: the controller logs its internals beside the twin's log, merged in after the run
    if (recorder.is_open() && s.deploy.mode == scenario::DeployMode::kHil) {
      const std::filesystem::path twin_file = recorder.writer().files().front();
      runtime_log = twin_file.parent_path() / (twin_file.stem().string() + "-runtime.wtlog");
      deploy_options.hil.runtime_log = runtime_log;
    }
    const deploy::DeployedRun d =
        deploy::run_deployed(s, sim, *reference, out.recorder, hook.get(), deploy_options);
    out.feasibility = d.feasibility;
    if (!d.error.empty()) {
      out.status = RunStatus::kError;
      out.cause = d.error;
      return out;
    }
    tr = d.twin;
    out.nominal = d.platform;
    out.deploy_report = d.report;
    out.hil = d.hil;
    out.events = supervisor_events(d.interventions, s, d.safety, d.feasibility.start_ramp_end_s);
  } else if (settled.ok && open_loop) {
    tr = sim::run_twin(sim, *open_loop, *reference, schedule, out.recorder,
                       {recorder.is_open() ? open_loop_hook.get() : nullptr, &collisions});
  } else if (settled.ok) {
    tr = sim::run_twin(sim, controller, *reference, schedule, out.recorder,
                       {recorder.is_open() ? &log_hook : nullptr, &collisions});
  } else {
    tr.diverged = true;
    tr.cause = settled.cause;
  }
  out.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  if (recorder.is_open()) {
    recorder.close();
    const auto& w = recorder.writer();
    out.flight_log_report = "flight log " + w.files().back() + ": " +
                            std::to_string(w.records_written()) + " records, " +
                            std::to_string(w.records_lost()) + " lost" +
                            (w.write_error().empty() ? "" : "; " + w.write_error());
    if (!runtime_log.empty())
      out.flight_log_report += "; " + merge_hil_log(w, runtime_log, s.deploy.external_host);
  }

  out.t_end_s = tr.t_end_s;
  out.control_errors = tr.control_errors;
  if (tr.interrupted) {
    out.status = RunStatus::kInterrupted;
    out.cause = std::string(tr.cause) + " at t = " + std::to_string(tr.t_end_s) + " s";
  }
  if (tr.aborted) {
    out.status = RunStatus::kError;
    out.cause = std::string(tr.cause) + " at t = " + std::to_string(tr.t_end_s) + " s";
  }
  if (tr.tipped) {
    out.status = RunStatus::kTipped;
    out.cause = std::string(tr.cause) + " at t = " + std::to_string(tr.t_end_s) + " s";
  }
  if (tr.diverged) {
    out.status = RunStatus::kDiverged;
    out.cause = std::string(tr.cause ? tr.cause : "diverged") +
                " at t = " + std::to_string(tr.t_end_s) + " s" +
                (settled.ok ? "" : " (while settling)");
  }
  out.metrics = out.recorder.metrics();
  out.traction = out.recorder.traction();
  out.estimation = out.recorder.estimation();
  if (const auto limits = out.recorder.reference_limits()) {
    out.reference_limits = *limits;
    out.reference_limits_known = true;
  }
  // a controller that erred in most periods or a non-finite output is never ok
  apply_verdict(out, s.controller.rate_hz, tr.first_error_t_s,
                scenario::earliest_fault_onset_s(s.faults));
  // collisions join the supervisor's events; either can make an ok run a failed one
  for (const sim::CollisionEvent& c : collisions.events()) {
    RunEvent e;
    e.t_s = c.start_s;
    e.end_s = c.end_s;
    e.kind = "collision";
    e.bodies = sim::collision_bodies(plant.model.get(), c);
    e.peak_force_N = c.peak_force_N;
    char line[96];
    std::snprintf(line, sizeof line, "contact force peaks at %.0f N at t = %.3f s", c.peak_force_N,
                  c.peak_t_s);
    e.cause = line;
    if (s.expect.collision) e.explained_by = "expect.collision";
    out.events.push_back(std::move(e));
  }
  std::stable_sort(out.events.begin(), out.events.end(),
                   [](const RunEvent& a, const RunEvent& b) { return a.t_s < b.t_s; });
  if (out.status == RunStatus::kOk) {
    if (const RunEvent* e = first_unexplained(out.events, nullptr, true)) {
      out.status = RunStatus::kCollided;
      out.cause = "collision at " + describe(*e);
    } else if (const RunEvent* e2 = first_unexplained(out.events, nullptr, false)) {
      out.status = RunStatus::kLimited;
      out.cause = "the runtime intervened at " + describe(*e2) + "; no scripted fault explains it";
    }
  }
  if (out.status == RunStatus::kOk) {
    out.checks = out.recorder.checks();
    if (s.expect.collision) {
      const bool hit = !collisions.events().empty();
      out.checks.push_back(Check{"collision", 1.0, hit ? 1.0 : 0.0, hit});
    }
  }
  return out;
}

model::ChairModel load_plant(const scenario::Scenario& s) {
  return contact::prepare_chair(model::load_chair_model(s.model, plant_changes(s)), s.road);
}

RunResult run_scenario(const scenario::Scenario& s, const RunOptions& options) {
  const model::ChairModel nominal = model::load_chair_model(s.model);
  return run_scenario(s, load_plant(s), nominal.platform, options);
}

}  // namespace wheeltwin::run
