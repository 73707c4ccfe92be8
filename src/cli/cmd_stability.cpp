// wheeltwin stability: the dynamic stability test set after ISO 7176-2 through SIL, scored on
// the wheel-lift scale, with a table, figures of the lowest wheel load and videos of the worst.
#include <cmath>
#include <filesystem>
#include <iostream>
#include <map>

#include "commands.hpp"
#include "exit_codes.hpp"
#include "stop_signal.hpp"
#include "video_options.hpp"
#include "wheeltwin/batch/run_plan.hpp"
#include "wheeltwin/batch/stability_suite.hpp"
#include "wheeltwin/common/timeseries_column_names.hpp"
#include "wheeltwin/deploy/reference_feasibility.hpp"
#include "wheeltwin/render/figures.hpp"
#include "wheeltwin/render/render_runs.hpp"
#include "wheeltwin/run/output_lock.hpp"
#include "wheeltwin/run/run_outputs.hpp"

namespace wheeltwin::cli {

namespace fs = std::filesystem;

namespace {

// the ground-wheel load columns of timeseries.csv (contact solve)
const std::vector<std::string> kLoadColumns = {
    common::column::fn_solve_r_N, common::column::fn_solve_l_N, common::column::fn_caster_r_N,
    common::column::fn_caster_l_N};

// the file's own sweep values besides the slope (the overrides follow them)
std::string variant_of(const batch::RunSpec& spec, std::size_t n_overrides) {
  std::string out;
  const std::size_t own =
      spec.sweep_values.size() - std::min(n_overrides, spec.sweep_values.size());
  for (std::size_t i = 0; i < own; ++i) {
    const auto& [k, v] = spec.sweep_values[i];
    if (k != "road.slope.angle_deg") out += (out.empty() ? "" : " ") + k + "=" + v;
  }
  return out;
}

// "rearward-start-uphill_6deg", "kerb-climb-50mm_0deg_p1" for a second sweep point
std::string run_name(const batch::RunSpec& spec, double slope_deg, bool has_variant) {
  char deg[48];
  std::snprintf(deg, sizeof deg, "_%gdeg", slope_deg);
  std::string name = spec.scenario.name + deg;
  if (has_variant) name += "_p" + std::to_string(spec.point);
  return name;
}

}  // namespace

Action add_stability(CLI::App& app) {
  struct Options {
    std::vector<std::string> inputs;
    std::string config;
    std::string gains;
    std::string out;
    std::vector<std::string> sets;
    bool no_video = false;
    bool quiet = false;
    int videos = 3;
    VideoOptions video;
  };
  auto o = std::make_shared<Options>();
  auto* cmd = app.add_subcommand(
      "stability",
      "Dynamic stability tests after ISO 7176-2 through the chair runtime (SIL), scored on the "
      "wheel-lift scale (docs/stability.md)");
  cmd->add_option("SCENARIO_OR_DIR", o->inputs,
                  "Test scenarios or folders of them (default: scenarios/stability)");
  cmd->add_option("--config", o->config,
                  "Runtime configuration whose controller and limits the tests run (default: "
                  "chair/config/chair.yaml)");
  cmd->add_option("--gains", o->gains, "Gains file layered on the configuration's gains");
  cmd->add_option("--out", o->out, "Output folder: runs/, stability.csv/.json/.md, figures, videos")
      ->required();
  cmd->add_option("--set", o->sets,
                  "KEY=VALUE set in every test after the configuration (repeatable), e.g. "
                  "--set controller.traction.enabled=false");
  cmd->add_flag("--no-video", o->no_video, "Write no videos");
  cmd->add_option("--videos", o->videos, "Videos of this many worst tests (default 3)")
      ->check(CLI::Range(0, 100));
  cmd->add_flag("-q,--quiet", o->quiet, "Print nothing but problems and the table's path");
  add_video_options(cmd, o->video);
  return [o] {
    render::RenderOptions ro;
    std::string error;
    if (o->video.camera == "top") o->video.camera = "chase";
    if (!to_render_options(o->video, ro, error)) {
      std::cerr << "stability: " << error << '\n';
      return kExitInvalidInput;
    }
    // the plan: the tests with the configuration's controller and limits, then --set
    batch::RunPlan plan;
    std::size_t n_overrides = 0;
    try {
      batch::Values overrides = batch::stability_overrides(o->config, o->gains);
      for (const std::string& set : o->sets) {
        const std::string why = batch::parse_override(set, overrides);
        if (!why.empty()) {
          std::cerr << "stability: " << why << '\n';
          return kExitInvalidInput;
        }
      }
      n_overrides = overrides.size();
      std::vector<fs::path> inputs(o->inputs.begin(), o->inputs.end());
      if (inputs.empty()) inputs.emplace_back("scenarios/stability");
      plan = batch::make_plan(inputs, overrides);
      for (const batch::RunSpec& r : plan.runs) deploy::require_feasible(r.scenario);
    } catch (const std::exception& e) {
      std::cerr << e.what() << '\n';
      return kExitInvalidInput;
    }
    if (plan.runs.empty()) {
      std::cerr << "stability: no test scenario in the inputs\n";
      return kExitInvalidInput;
    }
    const fs::path out(o->out);
    int code = kExitOk;
    std::vector<batch::StabilityRow> rows;
    try {
      const run::OutputLock lock(out);
      std::map<std::string, std::vector<render::FigureSeries>> per_test;
      // the controller's nominal platform of each model file, loaded once for all its runs
      std::map<fs::path, control::PlatformParams> nominal_of;
      for (const batch::RunSpec& spec : plan.runs) {
        const scenario::Scenario& s = spec.scenario;
        const double slope_deg = s.road.slope_rad * 180.0 / 3.14159265358979323846;
        const std::string variant = variant_of(spec, n_overrides);
        const std::string name = run_name(spec, slope_deg, !variant.empty());
        const fs::path dir = out / "runs" / name;
        auto nominal = nominal_of.find(s.model);
        if (nominal == nominal_of.end())
          nominal = nominal_of.emplace(s.model, model::load_chair_model(s.model).platform).first;
        const model::ChairModel plant = run::load_plant(s);
        run::RunOptions options;
        options.stop = &catch_stop_signals();
        const run::RunResult r = run::run_scenario(s, plant, nominal->second, options);
        run::write_run_outputs(dir, s, r);
        batch::StabilityRow row;
        row.test = s.name;
        row.file = spec.file;
        row.variant = variant;
        row.slope_deg = slope_deg;
        row.run_dir = fs::path("runs") / name;
        row.status = run::to_string(r.status);
        row.cause = r.cause;
        row.score = run::score_wheel_lift(batch::load_trace(r, s, plant));
        if (r.status == run::RunStatus::kDiverged || r.status == run::RunStatus::kError)
          code = kExitRunFailed;
        if (r.status == run::RunStatus::kInterrupted) {
          std::cerr << "stability: interrupted in " << name
                    << "; the table holds the tests before\n";
          code = kExitIncomplete;
          break;
        }
        if (!o->quiet) {
          std::printf("%-40s %-9s %-28s %s (%.1f s simulated in %.1f s)\n", name.c_str(),
                      row.status.c_str(), run::to_string(row.score.cls), row.score.detail.c_str(),
                      r.t_end_s, r.wall_time_s);
        }
        per_test[s.name].push_back({dir / "timeseries.csv", name});
        rows.push_back(std::move(row));
      }
      batch::write_stability_table(rows, out);
      std::cout << "wrote " << (out / "stability.md").string() << ", .csv, .json\n";
      // figures: the lowest ground-wheel load over time, one per test, a curve per slope
      for (const auto& [test, series] : per_test) {
        const render::Result f = render::render_min_series_figure(
            series, kLoadColumns, test + ": lowest wheel load (drive wheels and casters)",
            "lowest normal load [N]", out / ("fig_min_load_" + test + ".png"));
        if (!f) {
          std::cerr << "stability: " << f.error << '\n';
          code = kExitInternal;
        }
      }
      // videos of the worst tests
      if (!o->no_video) {
        for (std::size_t i : batch::worst_rows(rows, static_cast<std::size_t>(o->videos))) {
          const fs::path dir = out / rows[i].run_dir;
          const std::vector<fs::path> dirs = {dir};
          render::RenderOptions one = ro;
          char slope[32];
          std::snprintf(slope, sizeof slope, " %g deg: ", rows[i].slope_deg);
          one.labels = {rows[i].test + (rows[i].variant.empty() ? "" : " " + rows[i].variant) +
                        slope + run::to_string(rows[i].score.cls)};
          const render::Result v = render::render_runs(dirs, dir / "video.mp4", one);
          if (!v) {
            std::cerr << "stability: " << v.error << '\n';
            code = kExitInternal;
          } else {
            for (const auto& f : v.files) std::cout << "wrote " << f.string() << '\n';
          }
        }
      }
    } catch (const std::exception& e) {
      std::cerr << "stability: " << e.what() << '\n';
      if (!rows.empty()) batch::write_stability_table(rows, out);
      return kExitInternal;
    }
    return code;
  };
}

}  // namespace wheeltwin::cli
