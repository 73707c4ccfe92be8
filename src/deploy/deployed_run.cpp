#include "wheeltwin/deploy/deployed_run.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <optional>
#include <stdexcept>

#include "wheeltwin/control/tracking_law.hpp"
#include "wheeltwin/deploy/deployed_driver.hpp"
#include "wheeltwin/deploy/flight_log_hooks.hpp"
#include "wheeltwin/deploy/sil_runtime.hpp"
#include "wheeltwin/host/scenario_plan.hpp"
#include "wheeltwin/input/setup_error.hpp"

namespace wheeltwin::deploy {

namespace fs = std::filesystem;

fs::path default_config_path() {
  if (const char* dir = std::getenv("WHEELTWIN_CONFIG_DIR")) return fs::path(dir) / "chair.yaml";
  return fs::path(WHEELTWIN_CONFIG_DIR) / "chair.yaml";
}

runtime::MotorParams plant_motor(const scenario::Scenario& s,
                                 const runtime::MotorParams& configured) {
  runtime::MotorParams m = configured;
  m.torque_constant_NmpA *= s.plant.motor_constant_scale;
  m.back_emf_Vsprad *= s.plant.motor_constant_scale;
  return m;
}

runtime::RuntimeConfig deployed_config(const scenario::Scenario& s) {
  if (s.controller.state_source == control::StateSource::kOracle) {
    throw std::runtime_error(std::string("deploy.") + input::to_string(s.deploy.mode) +
                             ": controller.state_source oracle cannot be deployed (the chair "
                             "has no ground truth); use estimated");
  }
  const fs::path file = s.deploy.config.empty() ? default_config_path() : s.deploy.config;
  runtime::RuntimeConfig c = runtime::load_config(file.string());
  if (s.deploy.config_as_is) {
    // the chair's own file runs unchanged: the twin only has to keep its pace
    if (c.loop.rate_hz != s.controller.rate_hz) {
      throw input::SetupError(file.string(),
                              "loop.rate_hz " + std::to_string(c.loop.rate_hz) +
                                  " differs from the scenario's controller.rate_hz " +
                                  std::to_string(s.controller.rate_hz) +
                                  " (deploy.config_as_is runs the file unchanged)");
    }
    return c;
  }

  // the scenario's controller replaces the file's; gain names view the law's own specs
  c.law = s.controller.type;
  c.gains = control::GainSet{};
  const auto law = control::make_law(c.law);
  if (!law) throw std::runtime_error("deploy: unknown law '" + c.law + "'");
  for (const auto& [name, value] : s.controller.gains) {
    const control::GainSpec* spec = control::find_gain(law->gain_specs(), name);
    if (spec == nullptr)
      throw std::runtime_error("deploy: '" + name + "' is not a gain of " + c.law);
    c.gains.set(spec->name, value);
  }
  c.loop.rate_hz = s.controller.rate_hz;
  c.loop.torque_limit_Nm = s.controller.torque_limit_Nm;
  c.loop.torque_rate_limit_Nmps = s.controller.torque_rate_limit_Nmps;
  c.loop.state_source = control::StateSource::kEstimated;
  c.loop.traction = s.controller.traction;
  return c;
}

scenario::DeployCommand command_mode(const scenario::Scenario& s) {
  if (s.deploy.command) return *s.deploy.command;
  for (const scenario::FaultSpec& f : s.faults) {
    if (f.target == "command" && f.kind != "off") return scenario::DeployCommand::kVelocity;
  }
  return scenario::DeployCommand::kTrajectory;
}

scenario::ReferenceSpec deployed_reference(const scenario::Scenario& s) {
  if (!s.deploy.deployed()) return s.reference;
  const fs::path file = s.deploy.config.empty() ? default_config_path() : s.deploy.config;
  return host::runtime_capped(s.reference, runtime::load_config(file.string()).safety);
}

DeployedRun run_deployed(const scenario::Scenario& s, sim::Simulation& sim,
                         const control::ReferenceTrajectory& reference, sim::SampleSink& sink,
                         FaultHook* hook, const DeployOptions& options) {
  DeployedRun out;
  runtime::RuntimeConfig config;
  try {
    config = deployed_config(s);
  } catch (const std::exception& e) {
    out.error = e.what();
    return out;
  }
  out.platform = config.loop.platform;
  out.safety = config.safety;
  const Eigen::Vector3d start_P{s.initial_pose.x_m, s.initial_pose.y_m, s.initial_pose.heading_rad};
  const bool trajectory = command_mode(s) == scenario::DeployCommand::kTrajectory;
  out.feasibility =
      check_feasibility(reference, s.duration_s, s.controller.rate_hz, config, start_P, trajectory);
  if (!out.feasibility.ok && !s.deploy.allow_limited) {
    out.error = feasibility_issue(s, out.feasibility).to_string();
    return out;
  }

  // the runtime: in process, or a controller process over the link
  SilRuntime sil;
  std::unique_ptr<HilRuntime> hil;
  RuntimePort* port = nullptr;
  if (s.deploy.mode == scenario::DeployMode::kSil) {
    if (!sil.configure(config, &out.error)) return out;
    port = &sil;
  } else if (s.deploy.mode == scenario::DeployMode::kHil) {
    HilOptions ho = options.hil;
    if (s.deploy.config_as_is) ho.controller_config = s.deploy.config;
    ho.external_host = s.deploy.external_host;
    hil = HilRuntime::launch(config, s.duration_s, ho, &out.error);
    if (!hil) return out;
    port = hil.get();
  } else {
    out.error = std::string("deploy.mode '") + input::to_string(s.deploy.mode) +
                "' does not run the chair runtime";
    return out;
  }

  // the twin as the chair's I/O, the runtime up at rest, then the loop
  const ChairIoParams io{plant_motor(s, config.motor), runtime::MotorThermalParams{}};
  DeployedDriver driver(sim, io, *port, hook);
  if (trajectory) driver.stream_reference(&reference, start_P, 1.0 / s.controller.rate_hz);
  if (!driver.prepare(&out.error)) return out;
  InterventionLog log(config.safety);
  driver.record_interventions(&log);
  const sim::TwinSchedule schedule{s.duration_s, s.controller.rate_hz, s.log.rate_hz, options.stop};
  std::optional<DeployedLogHook> log_hook;
  if (options.recorder != nullptr)
    log_hook.emplace(driver, hil ? nullptr : &sil, *options.recorder);
  out.twin = sim::run_twin(sim, driver, reference, schedule, sink,
                           {log_hook ? &*log_hook : nullptr, options.collisions});
  out.interventions = log.intervals();
  out.interventions_dropped = log.dropped();
  char line[384];
  std::snprintf(
      line, sizeof line,
      "%s (%s mode): %ld control periods, %llu samples and %llu host messages withheld by faults",
      port->name(), input::to_string(command_mode(s)), out.twin.control_steps,
      static_cast<unsigned long long>(driver.samples_withheld()),
      static_cast<unsigned long long>(driver.commands_withheld()));
  out.report = line;
  if (hil) {
    out.hil = hil->stats();
    out.controller_exit = hil->stop_controller();
    std::snprintf(
        line, sizeof line,
        "; %s; twin thread %s; link up in %.2f s, %llu actuation frames, %llu stale "
        "periods, %llu dropped, longest wait %.1f ms, longest sample gap %.1f ms; ",
        out.hil.realtime ? "real time kept" : "REAL TIME NOT KEPT (results may differ from SIL)",
        out.hil.fifo ? "SCHED_FIFO" : "not real-time", out.hil.connect_s,
        static_cast<unsigned long long>(out.hil.actuation_frames),
        static_cast<unsigned long long>(out.hil.stale_periods),
        static_cast<unsigned long long>(out.hil.dropped_frames), out.hil.max_wait_s * 1e3,
        out.hil.max_sample_gap_s * 1e3);
    out.report += line + out.controller_exit;
  }
  return out;
}

}  // namespace wheeltwin::deploy
