// wheeltwin envelope: the envelope Monte Carlo's table and figure per stratum from batch
// results, several batches (the traction stage off and on) side by side.
#include <algorithm>
#include <filesystem>
#include <iostream>

#include "commands.hpp"
#include "exit_codes.hpp"
#include "wheeltwin/batch/envelope_report.hpp"
#include "wheeltwin/batch/results.hpp"
#include "wheeltwin/render/figures.hpp"

namespace wheeltwin::cli {

namespace fs = std::filesystem;

Action add_envelope(CLI::App& app) {
  struct Options {
    std::vector<std::string> dirs;
    std::vector<std::string> labels;
    std::vector<std::string> by = {"controller.type"};
    std::string out;
    batch::EnvelopeBounds bounds;
    bool no_figure = false;
  };
  auto o = std::make_shared<Options>();
  auto* cmd = app.add_subcommand(
      "envelope",
      "Classify envelope Monte Carlo batches per stratum: tipped, diverged, slip, reference "
      "feasibility with position or cross-track error, delay (docs/batch-and-tuning.md)");
  cmd->add_option("BATCH_DIR", o->dirs, "Batch output folders (or results.json files)")->required();
  cmd->add_option("--label", o->labels, "A label per batch (default: the folder name)");
  cmd->add_option("--by", o->by,
                  "Swept or sampled keys that split a scenario's runs into strata, besides the "
                  "scenario name (default: controller.type)");
  cmd->add_option("--out", o->out, "Output folder: envelope.csv, .md, .json, envelope.png")
      ->required();
  cmd->add_option("--slip-over-s", o->bounds.slip_over_s,
                  "Allowed time with |slip| > 0.3 m/s [s] (default 0.5)");
  cmd->add_option("--position-m", o->bounds.feasible_position_m,
                  "Feasible references: allowed position error from 3 s [m] (default 0.10)");
  cmd->add_option("--cross-track-m", o->bounds.infeasible_cross_track_m,
                  "Infeasible references: allowed cross-track error [m] (default 0.15)");
  cmd->add_flag("--no-figure", o->no_figure, "Write no figure");
  return [o] {
    if (!o->labels.empty() && o->labels.size() != o->dirs.size()) {
      std::cerr << "envelope: --label given " << o->labels.size() << " times for " << o->dirs.size()
                << " batches\n";
      return kExitInvalidInput;
    }
    std::vector<batch::StratumCounts> counts;
    try {
      for (std::size_t i = 0; i < o->dirs.size(); ++i) {
        fs::path p = o->dirs[i];
        if (fs::is_directory(p)) p /= "results.json";
        const batch::ResultsSet set = batch::read_results_json(p);
        const std::string label = o->labels.empty()
                                      ? fs::path(o->dirs[i]).lexically_normal().filename().string()
                                      : o->labels[i];
        const auto c = batch::classify_envelope(set.rows, label, o->by, o->bounds);
        counts.insert(counts.end(), c.begin(), c.end());
      }
    } catch (const std::exception& e) {
      std::cerr << "envelope: " << e.what() << '\n';
      return kExitInvalidInput;
    }
    // the batches' rows of one stratum next to each other
    std::stable_sort(counts.begin(), counts.end(),
                     [](const batch::StratumCounts& a, const batch::StratumCounts& b) {
                       if ((a.stratum == "all") != (b.stratum == "all")) return b.stratum == "all";
                       return a.stratum < b.stratum;
                     });
    try {
      fs::create_directories(o->out);
      batch::write_envelope_report(counts, o->bounds, o->out);
    } catch (const std::exception& e) {
      std::cerr << "envelope: " << e.what() << '\n';
      return kExitInternal;
    }
    std::cout << "wrote " << (fs::path(o->out) / "envelope.md").string() << ", .csv, .json\n";
    if (!o->no_figure) {
      const render::Result f = render::render_bars_figure(
          fs::path(o->out) / "envelope.csv", "row_label",
          {"tipped_pct", "diverged_pct", "slip_over_pct", "feasible_position_missed_pct",
           "infeasible_cross_track_missed_pct"},
          "envelope Monte Carlo: share of runs failing each bound, per stratum", "runs [%]",
          fs::path(o->out) / "envelope.png");
      if (!f) {
        std::cerr << "envelope: " << f.error << '\n';
        return kExitInternal;
      }
      std::cout << "wrote " << (fs::path(o->out) / "envelope.png").string() << ", .pdf\n";
    }
    for (const batch::StratumCounts& c : counts) {
      if (c.stratum == "all")
        std::cout << c.label << ": " << c.runs << " runs, " << c.tipped << " tipped, " << c.diverged
                  << " diverged, " << c.slip_over << " slip over bound, " << c.feasible
                  << " feasible (" << c.feasible_position_ok << " within "
                  << o->bounds.feasible_position_m << " m), " << c.infeasible << " infeasible ("
                  << c.infeasible_cross_track_ok << " within " << o->bounds.infeasible_cross_track_m
                  << " m cross-track)\n";
    }
    return kExitOk;
  };
}

}  // namespace wheeltwin::cli
