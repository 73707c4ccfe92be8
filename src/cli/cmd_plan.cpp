#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <nlohmann/json.hpp>

#include "commands.hpp"
#include "exit_codes.hpp"
#include "wheeltwin/control/trajectory/plan_summary.hpp"
#include "wheeltwin/deploy/deployed_run.hpp"
#include "wheeltwin/deploy/reference_feasibility.hpp"
#include "wheeltwin/render/figures.hpp"
#include "wheeltwin/run/run_outputs.hpp"
#include "wheeltwin/scenario/reference_builder.hpp"
#include "wheeltwin/scenario/scenario_loader.hpp"

namespace wheeltwin::cli {
namespace {

// most rows of plan.csv
constexpr double kMaxPlanRows = 1e6;

}  // namespace

Action add_plan(CLI::App& app) {
  struct Options {
    std::string scenario, out, runtime_config;
    double dt_s = 0.01;
    bool no_figure = false;
  };
  auto o = std::make_shared<Options>();
  auto* cmd = app.add_subcommand(
      "plan",
      "Write a scenario's reference table (plan.csv), its summary and its figure (a sweep or "
      "Monte Carlo file: its base scenario)");
  cmd->add_option("SCENARIO", o->scenario, "Scenario YAML file")
      ->required()
      ->check(CLI::ExistingFile);
  cmd->add_option("--out", o->out, "Output folder (created)")->required();
  cmd->add_option("--dt", o->dt_s, "Sample interval [s]")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  cmd->add_flag("--no-figure", o->no_figure, "Skip plan.png");
  cmd->add_option(
         "--runtime-config", o->runtime_config,
         "Runtime configuration whose limits the reference must keep (exit 1 when "
         "beyond them; without it the scenario's deploy.config, else "
         "chair/config/chair.yaml, is checked and only a deployed scenario must keep them)")
      ->check(CLI::ExistingFile);
  return [o] {
    scenario::Scenario s;
    bool family = false;
    try {
      s = scenario::load_base_scenario(o->scenario, &family);
      if (family) {
        std::printf(
            "%s: a run family: planning its base scenario (sweep and monte_carlo values "
            "not applied)\n",
            o->scenario.c_str());
      }
    } catch (const std::exception& e) {
      std::cerr << e.what() << '\n';
      return kExitInvalidInput;
    }
    auto built = scenario::build_reference(deploy::deployed_reference(s), s.initial_pose);
    if (!built.ok()) {
      std::cerr << o->scenario << ": reference: " << built.error().message() << '\n';
      return kExitInvalidInput;
    }
    // planned references end by themselves; endless ones are sampled over the scenario
    const auto& traj = *built.value();
    const double horizon = std::isfinite(traj.duration_s()) ? 0.0 : s.duration_s;
    // the table's rows are bounded: dt over the planned duration
    const double span_s = std::isfinite(traj.duration_s()) ? traj.duration_s() : s.duration_s;
    if (span_s / o->dt_s > kMaxPlanRows) {
      std::cerr << o->scenario << ": --dt " << o->dt_s << " s gives " << span_s / o->dt_s
                << " rows over " << span_s << " s: at most " << kMaxPlanRows << " (raise --dt)\n";
      return kExitInvalidInput;
    }
    std::vector<control::PlanRow> rows;
    const auto summary = control::summarise_plan(traj, o->dt_s, &rows, horizon);
    if (!summary.ok()) {
      std::cerr << o->scenario << ": " << summary.error().message() << '\n';
      return kExitInvalidInput;
    }
    const std::filesystem::path dir = o->out;
    std::filesystem::create_directories(dir);
    std::string csv =
        "t_s,s_m,x_m,y_m,heading_rad,v_mps,w_radps,curvature_1pm,a_long_mps2,a_lat_mps2,jerk_"
        "mps3\n";
    char line[512];
    for (const control::PlanRow& r : rows) {
      std::snprintf(line, sizeof(line),
                    "%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g\n", r.t_s,
                    r.s_m, r.x_m, r.y_m, r.heading_rad, r.v_mps, r.w_radps, r.curvature_1pm,
                    r.a_long_mps2, r.a_lat_mps2, r.jerk_mps3);
      csv += line;
    }
    const control::PlanSummary& p = summary.value();
    // the runtime's limits, as the safety supervisor applies them to the host's commands
    std::filesystem::path config_file = o->runtime_config;
    if (config_file.empty())
      config_file = s.deploy.config.empty() ? deploy::default_config_path() : s.deploy.config;
    deploy::Feasibility feasible;
    try {
      feasible = deploy::check_feasibility(
          traj, s.duration_s, s.controller.rate_hz, runtime::load_config(config_file.string()),
          {s.initial_pose.x_m, s.initial_pose.y_m, s.initial_pose.heading_rad},
          deploy::command_mode(s) == scenario::DeployCommand::kTrajectory);
    } catch (const std::exception& e) {
      std::cerr << config_file.string() << ": " << e.what() << '\n';
      return kExitInvalidInput;
    }
    nlohmann::json j = {{"scenario", s.name},
                        {"reference_type", scenario::type_name(s.reference)},
                        {"length_m", p.length_m},
                        {"duration_s", p.duration_s},
                        {"peak_speed_mps", p.peak_speed_mps},
                        {"peak_yaw_rate_radps", p.peak_yaw_rate_radps},
                        {"peak_a_long_mps2", p.peak_a_long_mps2},
                        {"peak_a_lat_mps2", p.peak_a_lat_mps2},
                        {"peak_jerk_mps3", p.peak_jerk_mps3},
                        {"rows", p.row_count},
                        {"runtime_config", config_file.string()},
                        {"runtime_feasible", feasible.ok}};
    if (!feasible.ok) {
      j["runtime_limit"] = feasible.limit;
      j["runtime_limit_t_s"] = feasible.t_s;
      j["runtime_limit_what"] = feasible.what;
    }
    try {
      run::write_file_atomic(dir / "plan.csv", csv);
      run::write_file_atomic(
          dir / "plan_summary.json",
          j.dump(2, ' ', false, nlohmann::json::error_handler_t::replace) + "\n");
    } catch (const std::exception& e) {
      std::cerr << e.what() << '\n';
      return kExitInternal;
    }
    std::printf(
        "%s: %s, %.2f m in %.2f s, peak v %.2f m/s, w %.2f rad/s, a_long %.2f, a_lat %.2f m/s^2, "
        "jerk %.2f m/s^3\n",
        s.name.c_str(), scenario::type_name(s.reference), p.length_m, p.duration_s,
        p.peak_speed_mps, p.peak_yaw_rate_radps, p.peak_a_long_mps2, p.peak_a_lat_mps2,
        p.peak_jerk_mps3);
    // the limits bind a scenario that deploys, or when asked for
    const bool binding = !o->runtime_config.empty() || s.deploy.deployed();
    if (feasible.ok) {
      std::printf("runtime limits (%s): within them\n", config_file.string().c_str());
    } else {
      input::Issue i;
      i.file = s.file.string();
      i.line = s.reference.line;
      i.key_path = "reference";
      i.value = scenario::type_name(s.reference);
      char at[64];
      std::snprintf(at, sizeof at, "%.3f", feasible.t_s);
      i.rule =
          std::string("beyond the runtime's limits (") + config_file.string() + "): at t = " + at +
          " s " + feasible.what +
          (binding ? ""
                   : " (a note: the scenario does not deploy; --runtime-config makes it binding)");
      std::cerr << i.to_string() << '\n';
    }
    if (!o->no_figure) {
      const render::Result r = render::render_plan_figure(dir / "plan.csv", dir / "plan.png");
      if (!r) {
        std::cerr << "plan: figure: " << r.error << '\n';
        return kExitInternal;
      }
    }
    return feasible.ok || !binding ? kExitOk : kExitRunFailed;
  };
}

}  // namespace wheeltwin::cli
