#include "run/run_scenario.hpp"

#include <chrono>
#include <cmath>
#include <stdexcept>

#include "contact/contact_factory.hpp"
#include "contact/road_map.hpp"
#include "deploy/deployed_run.hpp"
#ifdef WHEELTWIN_HAVE_FAULTS
#include "faults/fault_injector.hpp"
#endif
#include "run/run_verdict.hpp"
#include "scenario/reference_builder.hpp"
#include "sim/simulation.hpp"
#include "sim/twin_loop.hpp"
#include "wheeltwin/control/control_loop.hpp"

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
  }
  return "error";
}

sim::PlantChanges plant_changes(const scenario::Scenario& s) {
  sim::PlantChanges c;
  c.occupant_kg = s.plant.occupant_kg.value_or(-1.0);
  c.mass_scale = s.plant.mass_scale;
  c.floor_friction = s.road.friction;
  c.nuserdata = contact::contact_state_size(s.road);
  c.extra_world_xml = contact::road_world_xml(s.road);
  c.timestep_s = s.physics.timestep_s;
  c.integrator = s.physics.integrator == "implicit" ? mjINT_IMPLICIT : mjINT_EULER;
  return c;
}

std::unique_ptr<control::ReferenceTrajectory> make_reference(const scenario::Scenario& s) {
  auto built = scenario::build_reference(s.reference, s.initial_pose);
  if (!built.ok()) throw std::runtime_error("reference: " + built.error().message());
  return std::move(built).value();
}

namespace {

// the fault hook of the scenario's faults (null when none)
std::unique_ptr<deploy::FaultHook> fault_hook(const scenario::Scenario& s) {
  if (s.faults.empty()) return nullptr;
#ifdef WHEELTWIN_HAVE_FAULTS
  return faults::make_fault_hook(s.faults, s.seed);
#else
  throw std::runtime_error("faults: this build has no fault injection (layer faults)");
#endif
}

}  // namespace

RunResult run_scenario(const scenario::Scenario& s, const sim::ChairModel& plant,
                       const control::PlatformParams& nominal) {
  RunResult out;
  out.model_path = plant.path.string();
  out.nominal = nominal;
  const bool deployed = s.deploy.mode == "sil" || s.deploy.mode == "hil";

  // controller: the chair's ControlLoop configured from the scenario
  control::LoopConfig lc;
  lc.platform = nominal;
  lc.rate_hz = s.controller.rate_hz;
  lc.torque_limit_Nm = s.controller.torque_limit_Nm;
  lc.torque_rate_limit_Nmps = s.controller.torque_rate_limit_Nmps;
  lc.state_source = s.controller.state_source == "oracle" ? control::StateSource::kOracle
                                                          : control::StateSource::kEstimated;
  lc.slip_estimator.assumed_theta = s.controller.assumed_theta;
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
  const auto reference = make_reference(s);
  const sim::TwinSchedule schedule{s.duration_s, s.controller.rate_hz, s.log.rate_hz};
  const double log_dt = std::max(
      plant.model->opt.timestep,
      std::round(1.0 / (s.log.rate_hz * plant.model->opt.timestep)) * plant.model->opt.timestep);
  out.recorder.reserve(static_cast<std::size_t>(s.duration_s / log_dt) + 2, plant.model->nq);

  const auto wall0 = std::chrono::steady_clock::now();
  const sim::StepCheck settled =
      sim.reset(s.initial_pose.x_m, s.initial_pose.y_m, s.initial_pose.heading_rad);
  sim::TwinResult tr;
  if (settled.ok && deployed) {
    // through the chair runtime: in process (SIL) or a controller process over the link (HIL)
    const auto hook = fault_hook(s);
    const deploy::DeployedRun d =
        deploy::run_deployed(s, sim, *reference, out.recorder, hook.get());
    if (!d.error.empty()) {
      out.status = RunStatus::kError;
      out.cause = d.error;
      return out;
    }
    tr = d.twin;
    out.nominal = d.platform;
    out.deploy_report = d.report;
    out.hil = d.hil;
  } else if (settled.ok) {
    tr = sim::run_twin(sim, controller, *reference, schedule, out.recorder);
  } else {
    tr.diverged = true;
    tr.cause = settled.cause;
  }
  out.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();

  out.t_end_s = tr.t_end_s;
  out.control_errors = tr.control_errors;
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
  out.metrics = compute_metrics(
      out.recorder.rows(), MetricLimits{.wheel_radius_m = nominal.r_m,
                                        .torque_limit_Nm = s.controller.torque_limit_Nm,
                                        .stop_from_s = scenario::earliest_fault_onset_s(s.faults)});
  apply_verdict(out, s.controller.rate_hz, tr.first_error_t_s,
                scenario::earliest_fault_onset_s(s.faults));
  if (out.status == RunStatus::kOk)
    out.checks = evaluate_expectations(s.expect, out.recorder.rows());
  return out;
}

sim::ChairModel load_plant(const scenario::Scenario& s) {
  return contact::prepare_chair(sim::load_chair_model(s.model, plant_changes(s)), s.road);
}

RunResult run_scenario(const scenario::Scenario& s) {
  const sim::ChairModel nominal = sim::load_chair_model(s.model);
  return run_scenario(s, load_plant(s), nominal.platform);
}

}  // namespace wheeltwin::run
