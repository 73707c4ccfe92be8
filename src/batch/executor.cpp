#include "wheeltwin/batch/executor.hpp"

#include <algorithm>
#include <cstdio>
#include <optional>
#include <thread>

namespace wheeltwin::batch {

std::string plant_key(const scenario::Scenario& s) {
  const model::PlantChanges c = run::plant_changes(s);
  // every change the plant differs by; an absent one (the model's value) keys as "-"
  const auto text = [](std::optional<double> v) {
    char b[32];
    std::snprintf(b, sizeof(b), "%.17g", v.value_or(0.0));
    return v ? std::string(b) : std::string("-");
  };
  const std::string changes =
      "|" + text(c.occupant_kg) + "|" + text(c.mass_scale) + "|" + text(c.inertia_scale) + "|" +
      text(c.wheel_damping_Nms) + "|" + text(c.floor_friction) + "|" + std::to_string(c.nuserdata) +
      "|" + text(c.timestep_s) + "|" +
      (c.integrator ? std::to_string(static_cast<int>(*c.integrator)) : "-") + "|";
  return s.model.string() + changes + input::to_string(s.road.contact) + "|" +
         std::to_string(s.road.slope_rad) + "|" + std::to_string(s.road.slope_heading_rad) + "|" +
         c.extra_world_xml;
}

void ModelCache::prepare(const std::vector<const scenario::Scenario*>& scenarios) {
  for (const scenario::Scenario* s : scenarios) {
    // one load per distinct key, in the calling thread
    auto load = [](std::map<std::string, Entry>& into, const std::string& key,
                   const std::filesystem::path& path, const model::PlantChanges& changes) {
      if (into.count(key)) return;
      Entry e;
      try {
        e.model = model::load_chair_model(path, changes);
      } catch (const std::exception& ex) {
        e.error = ex.what();
      }
      into.emplace(key, std::move(e));
    };
    load(nominal_, s->model.string(), s->model, model::PlantChanges{});
    if (!plants_.count(plant_key(*s))) {
      Entry e;
      try {
        e.model = run::load_plant(*s);
      } catch (const std::exception& ex) {
        e.error = ex.what();
      }
      plants_.emplace(plant_key(*s), std::move(e));
    }
  }
}

run::RunResult ModelCache::run(const scenario::Scenario& s,
                               const run::RunOptions& options) const noexcept {
  run::RunResult r;
  try {
    const auto plant = plants_.find(plant_key(s));
    const auto nominal = nominal_.find(s.model.string());
    if (plant == plants_.end() || nominal == nominal_.end()) {
      r.status = run::RunStatus::kError;
      r.cause = "internal: model not prepared";
    } else if (!plant->second.error.empty() || !nominal->second.error.empty()) {
      r.status = run::RunStatus::kError;
      r.cause =
          "model: " + (plant->second.error.empty() ? nominal->second.error : plant->second.error);
    } else {
      r = run::run_scenario(s, plant->second.model, nominal->second.model.platform, options);
    }
  } catch (const std::exception& e) {
    r = run::RunResult{};
    r.status = run::RunStatus::kError;
    r.cause = e.what();
  } catch (...) {
    r = run::RunResult{};
    r.status = run::RunStatus::kError;
    r.cause = "unknown exception";
  }
  return r;
}

void parallel_for(std::size_t count, int jobs, const std::function<void(std::size_t)>& work,
                  const std::atomic<bool>* stop) {
  std::atomic<std::size_t> next{0};
  auto worker = [&] {
    for (;;) {
      if (stop && stop->load()) return;
      const std::size_t i = next.fetch_add(1);
      if (i >= count) return;
      work(i);
    }
  };
  if (jobs <= 1) {
    worker();
    return;
  }
  std::vector<std::thread> pool;
  const std::size_t n = std::min<std::size_t>(static_cast<std::size_t>(jobs), count);
  for (std::size_t t = 0; t < n; ++t) pool.emplace_back(worker);
  for (std::thread& t : pool) t.join();
}

}  // namespace wheeltwin::batch
