#include <algorithm>
#include <cstdio>
#include <iostream>
#include <thread>

#include "commands.hpp"
#include "exit_codes.hpp"
#include "wheeltwin/tune/tuner.hpp"

namespace wheeltwin::cli {

Action add_tune(CLI::App& app) {
  struct Options {
    std::string file;
    std::string out;
    int jobs = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
    bool quiet = false;
  };
  auto o = std::make_shared<Options>();
  auto* cmd = app.add_subcommand("tune", "Tune controller gains on a scenario set (NLopt)");
  cmd->add_option("TUNE", o->file, "Tuning file (YAML)")->required()->check(CLI::ExistingFile);
  cmd->add_option("--out", o->out, "Output folder: history.csv, best_gains.yaml, report.md")
      ->required();
  cmd->add_option("-j,--jobs", o->jobs, "Worker threads per evaluation")
      ->check(CLI::Range(1, 1024));
  cmd->add_flag("-q,--quiet", o->quiet, "Print only the result");
  return [o] {
    tune::TuneSpec spec;
    try {
      spec = tune::load_tune_spec(o->file);
    } catch (const std::exception& e) {
      std::cerr << e.what() << '\n';
      return kExitInvalidInput;
    }
    const bool quiet = o->quiet;
    const tune::TuneResult r = tune::tune(spec, o->jobs, [quiet](const tune::Evaluation& e) {
      if (quiet) return;
      std::fprintf(stderr, "evaluation %d: objective %.6g (%zu/%zu failed)\n", e.index,
                   e.score.objective, e.score.failed, e.score.runs);
    });
    tune::write_tune_outputs(o->out, spec, r);
    const double d = r.default_tuning.objective, t = r.tuned_tuning.objective;
    std::printf(
        "%s: objective %.6g -> %.6g (%+.1f %%) after %zu evaluations (%s); held-out %.6g -> "
        "%.6g; outputs in %s\n",
        spec.name.c_str(), d, t, d != 0 ? 100.0 * (t - d) / d : 0.0, r.history.size(),
        r.stop_reason.c_str(), r.default_held_out.objective, r.tuned_held_out.objective,
        o->out.c_str());
    return r.tuned_tuning.failed > 0 ? kExitRunFailed : kExitOk;
  };
}

}  // namespace wheeltwin::cli
