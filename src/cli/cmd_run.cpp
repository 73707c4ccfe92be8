#include <cstdio>
#include <filesystem>
#include <iostream>

#include "commands.hpp"
#include "exit_codes.hpp"
#include "stop_signal.hpp"
#include "video_options.hpp"
#include "wheeltwin/deploy/reference_feasibility.hpp"
#include "wheeltwin/input/setup_error.hpp"
#include "wheeltwin/run/metrics.hpp"
#include "wheeltwin/run/output_lock.hpp"
#include "wheeltwin/run/run_outputs.hpp"
#include "wheeltwin/run/run_scenario.hpp"
#include "wheeltwin/scenario/scenario_loader.hpp"

namespace wheeltwin::cli {

Action add_run(CLI::App& app) {
  struct Options {
    std::string scenario;
    std::string out;
    bool quiet = false;
    bool video = false;
    bool figures = false;
    std::string deploy;
    std::string log;
    std::string traction;
    std::string deploy_config;
    double external_host_s = -1.0;
    VideoOptions video_options;
  };
  auto o = std::make_shared<Options>();
  auto* cmd = app.add_subcommand("run", "Run one scenario and write its outputs to a folder");
  cmd->add_option("SCENARIO", o->scenario, "Scenario YAML file")
      ->required()
      ->check(CLI::ExistingFile);
  cmd->add_option("--out", o->out, "Output folder (created)")->required();
  cmd->add_flag("-q,--quiet", o->quiet, "Print nothing but errors");
  cmd->add_flag("--video", o->video, "Also render DIR/video.mp4 (options below)");
  cmd->add_flag("--figures", o->figures, "Also write the PNG figures into DIR");
  cmd->add_option("--deploy", o->deploy,
                  "Run through the chair runtime: sil (in process) or hil (a wheeltwin-controller "
                  "process over the link); overrides the scenario's deploy.mode")
      ->check(CLI::IsMember({input::to_string(scenario::DeployMode::kSil),
                             input::to_string(scenario::DeployMode::kHil)}));
  cmd->add_option("--deploy-config", o->deploy_config,
                  "The runtime configuration of a deployed run (the scenario's controller on "
                  "top); overrides deploy.config")
      ->check(CLI::ExistingFile);
  cmd->add_option("--external-host", o->external_host_s,
                  "HIL: the host is another process (wheeltwin-host) at the configuration's "
                  "link.host peer address, with its link.key_file; the twin plays the chair "
                  "alone, for the scenario's duration plus SECONDS of waiting for the host")
      ->check(CLI::Range(0.0, 3600.0));
  cmd->add_option("--log", o->log,
                  "Flight log of every control period (a file, or a new file in a directory), "
                  "in the runtime's format: wheeltwin log info|export reads it");
  cmd->add_option("--traction", o->traction,
                  "Traction and stability stage on or off; overrides the scenario's "
                  "controller.traction.enabled (docs/traction.md)")
      ->check(CLI::IsMember({"on", "off"}));
  add_video_options(cmd, o->video_options);
  return [o] {
    render::RenderOptions ro;
    std::string option_error;
    if (o->video && !to_render_options(o->video_options, ro, option_error)) {
      std::cerr << "run: " << option_error << '\n';
      return kExitInvalidInput;
    }
    scenario::Scenario s;
    try {
      s = scenario::load_scenario(o->scenario);
    } catch (const std::exception& e) {
      std::cerr << e.what() << '\n';
      return kExitInvalidInput;
    }
    if (!o->traction.empty()) s.controller.traction.enabled = o->traction == "on";
    if (!o->deploy.empty()) {
      if (s.controller.state_source == control::StateSource::kOracle) {
        std::cerr << o->scenario << ": --deploy " << o->deploy
                  << ": controller.state_source oracle cannot be deployed; use estimated\n";
        return kExitInvalidInput;
      }
      s.deploy.mode = *input::parse<scenario::DeployMode>(o->deploy);
    }
    if (!o->deploy_config.empty()) s.deploy.config = std::filesystem::absolute(o->deploy_config);
    if (o->external_host_s >= 0.0) {
      if (s.deploy.mode != scenario::DeployMode::kHil) {
        std::cerr << o->scenario << ": --external-host needs --deploy hil (or deploy.mode hil)\n";
        return kExitInvalidInput;
      }
      s.deploy.external_host = true;
      s.duration_s += o->external_host_s;
      // the host's clock, not the twin's, times the reference: the twin's tracking errors
      // and expectations do not apply (the runtime's log, merged, holds what it followed)
      s.expect = {};
      if (!o->quiet) {
        std::printf(
            "%s: the twin plays the chair for %.3f s; wheeltwin-host drives it (the "
            "scenario's tracking errors are against the twin's clock and do not apply; "
            "expectations are not checked)\n",
            s.name.c_str(), s.duration_s);
        std::fflush(stdout);
      }
    }
    // a deployed reference the runtime's limits cannot follow is refused before the run
    try {
      deploy::require_feasible(s);
    } catch (const std::exception& e) {
      std::cerr << e.what() << '\n';
      return kExitInvalidInput;
    }
    try {
      // the folder is claimed before simulating: not writable, or written by another run, fails now
      const run::OutputLock lock(o->out);
      // SIGINT/SIGTERM end the run at its next logged instant; its outputs are written (the
      // log streams into the folder as the run goes)
      const run::RunResult r = run::run_scenario(
          s, run::RunOptions{
                 .flight_log = o->log, .stop = &catch_stop_signals(), .stream_dir = o->out});
      run::write_run_outputs(o->out, s, r);
      if (!o->quiet) {
        const run::Metrics& m = r.metrics;
        std::printf(
            "%s: %s%s%s | rms pos err %.4f m, max heading err %.2f deg, final %.4f m, "
            "settled (<0.1 m) at %.2f s, energy %.1f J, peak torque %.1f N m, %.0fx real time\n",
            s.name.c_str(), run::to_string(r.status), r.cause.empty() ? "" : ": ", r.cause.c_str(),
            m.rms_position_error_m, m.max_heading_error_rad * 57.29577951, m.final_position_error_m,
            m.settle_time_0p1m_s, m.control_energy_J, m.peak_torque_Nm,
            r.wall_time_s > 0 ? r.t_end_s / r.wall_time_s : 0.0);
        if (!r.deploy_report.empty()) std::printf("  %s\n", r.deploy_report.c_str());
        if (!r.flight_log_report.empty()) std::printf("  %s\n", r.flight_log_report.c_str());
        if (r.feasibility.start_ramp_end_s > 0.0) {
          std::printf(
              "  start from rest: the runtime reaches the reference speeds at %.3f s, "
              "%.3f m behind the reference (it does not catch up: velocity commands)\n",
              r.feasibility.start_ramp_end_s, r.feasibility.start_ramp_lag_m);
        }
        for (const run::RunEvent& e : r.events) {
          std::printf("  event %s%s\n", run::describe(e).c_str(),
                      e.explained_by.empty() ? " [UNEXPLAINED]" : "");
        }
        for (const run::Check& c : r.checks) {
          std::printf("  expect %-24s from %.1f s: measured %.4g, bound %.4g: %s\n", c.name.c_str(),
                      s.expect.from_s, c.measured, c.bound, c.pass ? "pass" : "FAIL");
        }
        std::printf("  outputs in %s\n", o->out.c_str());
      }
      // figures and video from the files just written (a diverged run still gets them)
      // a run that ended ok but missed an expectation fails too (its status stays ok)
      const std::string missed = run::failed_check_names(r.checks);
      if (r.status == run::RunStatus::kOk && !missed.empty()) {
        std::fprintf(stderr, "%s: expectations not met: %s (exit %d)\n", s.name.c_str(),
                     missed.c_str(), kExitRunFailed);
      }
      int code = r.status == run::RunStatus::kOk && missed.empty() ? kExitOk : kExitRunFailed;
      if (r.status == run::RunStatus::kInterrupted) code = kExitIncomplete;
      if (!render_run_extras(o->out, o->figures, o->video, ro, "run")) code = kExitInternal;
      return code;
    } catch (const std::exception& e) {
      std::cerr << o->scenario << ": " << e.what() << '\n';
      return kExitInternal;
    }
  };
}

}  // namespace wheeltwin::cli
