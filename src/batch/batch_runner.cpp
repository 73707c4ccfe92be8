#include "wheeltwin/batch/batch_runner.hpp"

#include <fstream>
#include <mutex>
#include <stdexcept>

#include "progress.hpp"
#include "wheeltwin/batch/executor.hpp"
#include "wheeltwin/run/run_outputs.hpp"

namespace wheeltwin::batch {

namespace fs = std::filesystem;

std::optional<nlohmann::json> read_complete_run(const fs::path& run_dir) {
  std::ifstream in(run_dir / "summary.json");
  if (!in) return std::nullopt;
  try {
    nlohmann::json j = nlohmann::json::parse(in);
    if (!j.is_object() || !j.contains("status")) return std::nullopt;
    return j;
  } catch (const nlohmann::json::exception&) {
    return std::nullopt;
  }
}

BatchOutcome run_batch(const RunPlan& plan, const BatchOptions& opt) {
  BatchOutcome out;
  const fs::path runs_dir = opt.out_dir / "runs";
  fs::create_directories(runs_dir);
  const std::vector<std::size_t> share = shard_indices(plan.runs.size(), opt.shard);
  out.in_shard = share.size();

  // what is left: runs without a complete summary (half-written ones are cleared)
  std::vector<const RunSpec*> pending;
  for (std::size_t i : share) {
    const RunSpec& r = plan.runs[i];
    if (read_complete_run(runs_dir / r.id)) {
      ++out.already_done;
      continue;
    }
    fs::remove_all(runs_dir / r.id);
    pending.push_back(&r);
  }

  // models up-front, then the workers
  ModelCache models;
  std::vector<const scenario::Scenario*> scenarios;
  for (const RunSpec* r : pending) scenarios.push_back(&r->scenario);
  models.prepare(scenarios);
  Progress progress(pending.size(), opt.quiet);
  std::atomic<std::size_t> ran{0};
  std::atomic<bool> stop{false};
  std::mutex error_mutex;
  std::string io_error;
  parallel_for(
      pending.size(), opt.jobs,
      [&](std::size_t k) {
        const RunSpec& spec = *pending[k];
        // the log streams into the run's folder: a worker's memory does not grow with the run
        run::RunOptions streamed;
        streamed.stream_dir = runs_dir / spec.id;
        const run::RunResult r = models.run(spec.scenario, streamed);
        bool failed = r.status != run::RunStatus::kOk;
        try {
          try {
            run::write_run_outputs(runs_dir / spec.id, spec.scenario, r);
          } catch (const std::exception& e) {
            // this run's outputs could not be written: the run is an error with that cause,
            // and the batch goes on unless even that summary cannot be written
            run::RunResult error;
            error.status = run::RunStatus::kError;
            error.cause = std::string("its outputs could not be written: ") + e.what();
            run::write_run_outputs(runs_dir / spec.id, spec.scenario, error);
            failed = true;
          }
        } catch (const std::exception& e) {
          // an output that cannot be written at all stops the batch (the disk is the problem)
          std::lock_guard<std::mutex> lock(error_mutex);
          if (io_error.empty()) io_error = e.what();
          stop = true;
          return;
        }
        ran.fetch_add(1);
        progress.finished(failed);
        if (opt.stop && opt.stop->load()) stop = true;
      },
      &stop);
  progress.close();
  out.ran = ran.load();
  if (!io_error.empty()) throw std::runtime_error(io_error);

  // the results of the share, read back from every complete run
  ResultsSet set;
  set.shard_index = opt.shard.index;
  set.shard_count = opt.shard.count;
  for (const RunSpec& r : plan.runs) set.plan.push_back(r.id);
  for (std::size_t i : share) {
    const RunSpec& r = plan.runs[i];
    const auto summary = read_complete_run(runs_dir / r.id);
    if (!summary) {
      out.interrupted = true;
      continue;
    }
    set.rows.push_back(row_from_summary(r, *summary));
    const ResultRow& row = set.rows.back();
    if (row.status != "ok") ++out.failed;
    if (row.failed_expectation())
      out.failed_expectations.push_back(row.id + ": " + row.failed_expectations);
  }
  const std::string stem = results_stem(opt.shard);
  write_results(opt.out_dir, stem, set);
  out.results_json = opt.out_dir / (stem + ".json");
  return out;
}

}  // namespace wheeltwin::batch
