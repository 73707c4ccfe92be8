// `wheeltwin replay LOG`: a flight log replayed in the twin, open loop (the logged actuation
// drives the plant) or closed loop (the logged reference through the same controller build),
// with the sim-vs-log comparison (docs/log-format.md, "Replay").
#include <cstdio>
#include <filesystem>
#include <iostream>

#include "commands.hpp"
#include "exit_codes.hpp"
#include "video_options.hpp"
#include "wheeltwin/input/setup_error.hpp"
#include "wheeltwin/render/figures.hpp"
#include "wheeltwin/run/log_replay.hpp"
#include "wheeltwin/runtime/log_summary.hpp"

namespace wheeltwin::cli {

Action add_replay(CLI::App& app) {
  struct Options {
    std::vector<std::string> logs;
    std::string out, model, scenario;
    bool open_loop = false, closed_loop = false, figures = false, video = false;
    double segment_s = 10.0;
    VideoOptions video_options;
  };
  auto o = std::make_shared<Options>();
  auto* cmd = app.add_subcommand(
      "replay",
      "Replay a flight log in the twin (open loop: the logged PWM or torque drives the plant; "
      "closed loop: the logged reference drives the same controller) and compare with the log");
  cmd->add_option("LOG", o->logs, "Flight log (rotated segments in order)")
      ->required()
      ->check(CLI::ExistingFile);
  cmd->add_option("--out", o->out, "Output folder (created)")->required();
  cmd->add_option("--model", o->model, "Model file instead of the logged scenario's")
      ->check(CLI::ExistingFile);
  cmd->add_option("--scenario", o->scenario,
                  "Scenario for a log that carries none (the chair's runtime): road, model, start "
                  "pose")
      ->check(CLI::ExistingFile);
  auto* ol =
      cmd->add_flag("--open-loop", o->open_loop, "Logged actuation drives the plant (default)");
  cmd->add_flag("--closed-loop", o->closed_loop, "Logged reference drives the controller")
      ->excludes(ol);
  cmd->add_option("--segment", o->segment_s, "Length of the comparison's segments [s]")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  cmd->add_flag("--figures", o->figures, "Also write the run's figures and fig_replay.png");
  cmd->add_flag("--video", o->video,
                "Also render DIR/video.mp4 (open loop: the logged path is the ghost)");
  add_video_options(cmd, o->video_options);
  return [o] {
    render::RenderOptions ro;
    std::string error;
    if (o->video && !to_render_options(o->video_options, ro, error)) {
      std::cerr << "replay: " << error << '\n';
      return kExitInvalidInput;
    }
    run::flightlog::LogData log;
    std::vector<std::string> read_warnings;
    try {
      log = run::read_log_files(o->logs, read_warnings);
    } catch (const std::exception& e) {
      std::cerr << e.what() << '\n';
      return kExitInvalidInput;
    }
    for (const std::string& w : read_warnings)
      std::fprintf(stderr, "replay: warning: %s\n", w.c_str());
    run::ReplayOptions opt;
    opt.closed_loop = o->closed_loop;
    opt.model = o->model;
    opt.scenario = o->scenario;
    opt.segment_s = o->segment_s;
    run::ReplayOutcome r;
    try {
      r = run::replay_log(log, o->logs.front(), opt, o->out);
    } catch (const input::SetupError& e) {
      std::cerr << e.what() << '\n';
      return kExitInvalidInput;
    } catch (const run::flightlog::LogError& e) {
      std::cerr << e.what() << '\n';
      return kExitInternal;
    } catch (const std::exception& e) {
      std::cerr << "replay: " << e.what() << '\n';
      return kExitInvalidInput;
    }
    for (const std::string& w : r.run.warnings)
      std::fprintf(stderr, "replay: warning: %s\n", w.c_str());
    const run::SegmentErrors& g = r.comparison.overall;
    std::printf("%s: %s replay of a %s log (%s), %zu periods: %s%s%s\n",
                r.run.scenario.name.c_str(), o->closed_loop ? "closed-loop" : "open-loop",
                r.run.source.c_str(),
                r.comparison.pose_channels == "true" ? "against its truth" : "against its estimate",
                r.comparison.rows.size(), run::to_string(r.result.status),
                r.result.cause.empty() ? "" : ": ", r.result.cause.c_str());
    std::printf(
        "  position error rms %.4g m, max %.4g m; speed rms %.4g m/s, max %.4g m/s; yaw rate rms "
        "%.4g rad/s; wheel speed rms %.4g rad/s",
        g.position_m.rms, g.position_m.max, g.speed_mps.rms, g.speed_mps.max, g.yaw_rate_radps.rms,
        g.wheel_speed_radps.rms);
    if (g.current_A.samples > 0) std::printf("; current rms %.4g A", g.current_A.rms);
    std::printf("\n  outputs in %s\n", o->out.c_str());
    int code = r.result.status == run::RunStatus::kOk ? kExitOk : kExitRunFailed;
    if (r.result.status == run::RunStatus::kError) return kExitRunFailed;
    if (o->figures) {
      const std::filesystem::path dir = o->out;
      const render::Result f =
          render::render_replay_figure(dir / "replay_compare.csv", dir / "fig_replay.png");
      if (!f) {
        std::cerr << "replay: figure: " << f.error << '\n';
        code = kExitInternal;
      }
    }
    if ((o->figures || o->video) && !render_run_extras(o->out, o->figures, o->video, ro, "replay"))
      code = kExitInternal;
    return code;
  };
}

}  // namespace wheeltwin::cli
