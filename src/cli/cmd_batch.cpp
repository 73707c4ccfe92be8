#include <algorithm>
#include <atomic>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <optional>
#include <string>
#include <thread>

#include "commands.hpp"
#include "exit_codes.hpp"
#include "stop_signal.hpp"
#include "video_options.hpp"
#include "wheeltwin/batch/batch_runner.hpp"
#include "wheeltwin/batch/results.hpp"
#include "wheeltwin/batch/run_cost.hpp"
#include "wheeltwin/batch/run_plan.hpp"
#include "wheeltwin/batch/shard.hpp"
#include "wheeltwin/input/setup_error.hpp"
#include "wheeltwin/render/figures.hpp"
#include "wheeltwin/render/render_runs.hpp"

namespace wheeltwin::cli {
namespace {

// a --metric-figure METRIC:PARAMETER[:GROUP]
struct MetricFigure {
  std::string metric, param, group;
};

std::optional<MetricFigure> parse_metric_figure(const std::string& spec) {
  const auto colon = spec.find(':');
  if (colon == std::string::npos || colon == 0 || colon + 1 == spec.size()) return std::nullopt;
  MetricFigure m{spec.substr(0, colon), spec.substr(colon + 1), ""};
  if (const auto second = m.param.find(':'); second != std::string::npos) {
    m.group = m.param.substr(second + 1);
    m.param = m.param.substr(0, second);
  }
  if (m.param.empty()) return std::nullopt;
  return m;
}

}  // namespace

Action add_batch(CLI::App& app) {
  struct Options {
    std::vector<std::string> inputs;
    std::string out;
    int jobs = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
    std::string shard;
    bool quiet = false;
    bool dry_run = false;
    bool video = false;
    bool figures = false;
    std::vector<std::string> metric_figures;  // METRIC:PARAMETER
    std::vector<std::string> sets;            // KEY=VALUE overrides
    VideoOptions video_options;
  };
  auto o = std::make_shared<Options>();
  auto* cmd = app.add_subcommand(
      "batch", "Run scenario files and folders (with their sweeps and Monte Carlo samples)");
  cmd->add_option("SCENARIO_OR_DIR", o->inputs, "Scenario files or folders of them")->required();
  cmd->add_option("--out", o->out, "Output folder: runs/<id>/, results.csv, results.json");
  cmd->add_option("-j,--jobs", o->jobs, "Worker threads (default: the number of cores)")
      ->check(CLI::Range(1, 1024));
  cmd->add_option("--shard", o->shard,
                  "Run only share K/N (K 0-based); default from SLURM_ARRAY_TASK_ID/COUNT");
  cmd->add_flag("-q,--quiet", o->quiet, "No progress output");
  cmd->add_flag("--dry-run", o->dry_run, "List the runs the inputs expand to and exit");
  cmd->add_option("--set", o->sets,
                  "KEY=VALUE set in every run after its sweep and sample values (repeatable), "
                  "e.g. --set controller.traction.enabled=false");
  cmd->add_flag("--video", o->video,
                "Render runs/<id>/video.mp4 for each run (video options below)");
  cmd->add_flag("--figures", o->figures, "Write each run's PNG figures into runs/<id>/");
  cmd->add_option("--metric-figure", o->metric_figures,
                  "METRIC:PARAMETER[:GROUP]: plot a results.csv metric against a swept key, one "
                  "line per value of GROUP (default: the other swept key), failed runs marked, "
                  "e.g. rms_position_error_m:road.theta (writes DIR/METRIC_vs_PARAMETER.png, "
                  ".pdf)");
  add_video_options(cmd, o->video_options);
  return [o] {
    batch::RunPlan plan;
    batch::Shard shard;
    try {
      if (!o->shard.empty()) {
        shard = batch::parse_shard(o->shard);
      } else if (const auto env = batch::shard_from_environment()) {
        shard = *env;
      }
      std::vector<std::filesystem::path> inputs(o->inputs.begin(), o->inputs.end());
      batch::Values overrides;
      for (const std::string& set : o->sets) {
        const std::string why = batch::parse_override(set, overrides);
        if (!why.empty()) {
          std::cerr << "batch: " << why << '\n';
          return kExitInvalidInput;
        }
      }
      plan = batch::make_plan(inputs, overrides);
    } catch (const std::exception& e) {
      std::cerr << e.what() << '\n';
      return kExitInvalidInput;
    }
    if (plan.runs.empty()) {
      std::cerr << "batch: no scenario in";
      for (const std::string& in : o->inputs) std::cerr << ' ' << in;
      std::cerr << " (a folder must hold *.yaml or *.yml scenario files)\n";
      return kExitInvalidInput;
    }
    // --metric-figure names, checked before anything runs
    for (const std::string& spec : o->metric_figures) {
      const std::optional<MetricFigure> f = parse_metric_figure(spec);
      std::string why = f ? batch::check_figure_columns(plan, f->metric, f->param)
                          : "must be METRIC:PARAMETER[:GROUP]";
      if (why.empty() && !f->group.empty())
        why = batch::check_figure_columns(plan, f->metric, f->group);
      if (!why.empty()) {
        std::cerr << "batch: --metric-figure " << spec << ": " << why << '\n';
        return kExitInvalidInput;
      }
    }
    for (const std::string& id : plan.duplicates)
      std::cerr << "note: run " << id << " appears more than once; it runs once\n";
    const auto share = batch::shard_indices(plan.runs.size(), shard);
    if (o->dry_run) {
      for (std::size_t i : share) {
        const batch::RunSpec& r = plan.runs[i];
        std::string values = batch::describe(r.sweep_values);
        const std::string sample = batch::describe(r.sample_values);
        if (!sample.empty()) values += (values.empty() ? "" : ", ") + sample;
        std::printf("%s  %s point %d sample %d%s%s\n", r.id.c_str(), r.file.c_str(), r.point,
                    r.sample, values.empty() ? "" : ": ", values.c_str());
      }
      batch::VideoCost video;
      video.enabled = o->video;
      if (o->video) {
        render::RenderOptions ro;
        std::string option_error;
        if (!to_render_options(o->video_options, ro, option_error)) {
          std::cerr << "batch: " << option_error << '\n';
          return kExitInvalidInput;
        }
        video = {true, ro.fps, ro.width, ro.height, ro.t_begin_s, ro.t_end_s};
      }
      try {
        for (const std::string& line :
             batch::describe_cost(batch::project_share(plan, share, video), ""))
          std::printf("%s\n", line.c_str());
      } catch (const std::exception& e) {
        std::cerr << e.what() << '\n';
        return kExitInvalidInput;
      }
      // the count last: scripts read it with tail -1
      std::printf("%zu runs", share.size());
      if (shard.count > 1)
        std::printf(" in share %d/%d of %zu", shard.index, shard.count, plan.runs.size());
      std::printf("\n");
      return kExitOk;
    }
    if (o->out.empty()) {
      std::cerr << "batch: --out DIR is required (unless --dry-run)\n";
      return kExitInvalidInput;
    }
    const std::atomic<bool>& stop = catch_stop_signals();
    batch::BatchOptions opt;
    opt.out_dir = o->out;
    opt.jobs = o->jobs;
    opt.shard = shard;
    opt.quiet = o->quiet;
    opt.stop = &stop;
    const batch::BatchOutcome r = batch::run_batch(plan, opt);
    if (!o->quiet) {
      std::printf(
          "%zu runs%s: %zu already done, %zu ran now, %zu failed, %zu failed expectations%s; "
          "results in %s\n",
          r.in_shard,
          shard.count > 1
              ? (" in share " + std::to_string(shard.index) + "/" + std::to_string(shard.count))
                    .c_str()
              : "",
          r.already_done, r.ran, r.failed, r.failed_expectations.size(),
          r.interrupted ? ", INTERRUPTED (rerun to resume)" : "", r.results_json.string().c_str());
    }
    // runs that ended ok but missed an expectation: always named, even with --quiet
    if (!r.failed_expectations.empty()) {
      std::printf("%zu runs failed expectations:\n", r.failed_expectations.size());
      for (const std::string& f : r.failed_expectations) std::printf("  %s\n", f.c_str());
    }
    if (r.interrupted) return kExitIncomplete;
    int code = r.failed > 0 || !r.failed_expectations.empty() ? kExitRunFailed : kExitOk;

    // outputs people look at, from the files just written (skipped runs keep theirs)
    render::RenderOptions ro;
    std::string option_error;
    if (o->video && !to_render_options(o->video_options, ro, option_error)) {
      std::cerr << "batch: " << option_error << '\n';
      return kExitInvalidInput;
    }
    for (const auto& dir :
         std::filesystem::directory_iterator(std::filesystem::path(o->out) / "runs")) {
      if (!dir.is_directory() || !std::filesystem::exists(dir.path() / "summary.json")) continue;
      // runs rendered by an earlier, resumed call keep their files
      const bool figures = o->figures && !std::filesystem::exists(dir.path() / "fig_errors.png");
      const bool video = o->video && !std::filesystem::exists(dir.path() / "video.mp4");
      if (!render_run_extras(dir.path(), figures, video, ro, "batch")) code = kExitInternal;
    }
    for (const std::string& spec : o->metric_figures) {
      // parsed and checked before the batch ran
      const MetricFigure m = *parse_metric_figure(spec);
      const auto png = std::filesystem::path(o->out) / (m.metric + "_vs_" + m.param + ".png");
      const render::Result f =
          render::render_batch_figure(std::filesystem::path(o->out) / "results.csv", m.metric,
                                      m.param, png, "gnuplot", m.group);
      if (!f) {
        std::cerr << "batch: --metric-figure " << spec << ": " << f.error << '\n';
        code = kExitInternal;
      } else if (!o->quiet) {
        std::printf("wrote %s\n", png.string().c_str());
      }
    }
    return code;
  };
}

}  // namespace wheeltwin::cli
