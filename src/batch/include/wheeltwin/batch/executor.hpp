// Running many scenarios in one process: one shared read-only mjModel per distinct plant
// (loaded up-front, before any worker starts, because mj_loadXML takes a global lock and
// sets MuJoCo's warning hook once) and a pool of worker threads, each run with its own
// Simulation and ControlLoop.
#pragma once

#include <atomic>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "wheeltwin/model/chair_model.hpp"
#include "wheeltwin/run/run_scenario.hpp"
#include "wheeltwin/scenario/scenario.hpp"

namespace wheeltwin::batch {

/// The models of a set of scenarios, shared read-only by every worker.
class ModelCache {
 public:
  /// Loads the plant and the nominal model of every scenario not loaded yet (call before
  /// starting workers). A model that fails to load is remembered with its error.
  void prepare(const std::vector<const scenario::Scenario*>& scenarios);
  /// Runs s on its models; never throws: a load failure or an exception of the run gives
  /// a result with status error and the cause. s must have been prepared.
  run::RunResult run(const scenario::Scenario& s,
                     const run::RunOptions& options = {}) const noexcept;
  /// Number of distinct plant models held.
  std::size_t plants() const noexcept { return plants_.size(); }

 private:
  struct Entry {
    model::ChairModel model;
    std::string error;  ///< Non-empty when loading failed.
  };
  std::map<std::string, Entry> plants_;   ///< By plant key (model path + plant changes).
  std::map<std::string, Entry> nominal_;  ///< By model path.
};

/// The key of the distinct plant model a scenario runs on.
std::string plant_key(const scenario::Scenario& s);

/// Calls work(i) for i in [0, count) on jobs worker threads (jobs <= 1: the calling thread),
/// handing out indices in order; stops handing out new ones once *stop is true.
void parallel_for(std::size_t count, int jobs, const std::function<void(std::size_t)>& work,
                  const std::atomic<bool>* stop = nullptr);

}  // namespace wheeltwin::batch
