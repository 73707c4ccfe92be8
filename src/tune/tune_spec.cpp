#include "wheeltwin/tune/tune_spec.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>

#include "wheeltwin/control/tracking_law.hpp"
#include "wheeltwin/input/input_file.hpp"
#include "wheeltwin/scenario/yaml_reader.hpp"

namespace wheeltwin::tune {
namespace {

namespace fs = std::filesystem;
using scenario::IssueLog;
using scenario::MapReader;

// a list of paths (or one path), relative to the tuning file
std::vector<fs::path> read_paths(MapReader& r, const std::string& key, const fs::path& base,
                                 bool required) {
  std::vector<fs::path> out;
  if (!r.has(key)) {
    if (required) r.missing(key, "is required: scenario files or folders");
    r.node(key);
    return out;
  }
  const YAML::Node n = r.node(key);
  auto add = [&](const YAML::Node& v) {
    if (!v.IsScalar()) {
      r.log().add(v, key, "must be a path or a list of paths");
      return;
    }
    const fs::path p = base / v.Scalar();
    std::error_code ec;
    const std::string bad = fs::is_directory(p, ec)
                                ? std::string()
                                : input::regular_file_problem(p, input::kMaxYamlBytes);
    if (!bad.empty()) {
      r.log().add(
          v, key,
          (bad == "no such file" ? "no such file or folder" : bad) + " (" + p.string() + ")");
      return;
    }
    out.push_back(p);
  };
  if (n.IsSequence()) {
    for (const YAML::Node& v : n) add(v);
  } else {
    add(n);
  }
  return out;
}

}  // namespace

const std::vector<std::string>& algorithm_names() {
  static const std::vector<std::string> names{"bobyqa", "sbplx", "crs2", "isres", "esch"};
  return names;
}

TuneSpec load_tune_spec(const fs::path& path) {
  const std::string label = path.string();
  const YAML::Node root = scenario::load_document_file(path);
  IssueLog log(label);
  TuneSpec t;
  t.file = path;
  const fs::path base = path.parent_path();
  MapReader r(root, "", log);
  t.name = r.required_string("name");
  const auto tuning_paths = read_paths(r, "scenarios", base, true);
  const auto held_paths = read_paths(r, "held_out", base, false);
  const YAML::Node gains = r.node("gains");
  {
    MapReader o(r.node("objective"), "objective", log);
    const auto w = scenario::in_range(0.0, 1e6);
    ObjectiveWeights& ow = t.weights;
    ow.position_rms = o.number("position_rms", ow.position_rms, w);
    ow.heading_rms = o.number("heading_rms", ow.heading_rms, w);
    ow.energy = o.number("energy", ow.energy, w);
    ow.chattering = o.number("chattering", ow.chattering, w);
    ow.saturation = o.number("saturation", ow.saturation, w);
    ow.divergence = o.number("divergence", ow.divergence, w);
    o.done();
  }
  t.algorithm = r.string("algorithm", t.algorithm, algorithm_names());
  t.budget = static_cast<int>(r.number("budget", t.budget, scenario::in_range(1, 100000)));
  t.seed = r.unsigned_integer("seed", 0);
  r.done();
  log.throw_if_any();

  // the sets: their law fixes which gains exist
  t.tuning = batch::make_plan(tuning_paths);
  if (!held_paths.empty()) t.held_out = batch::make_plan(held_paths);
  if (t.tuning.runs.empty()) {
    log.add(root["scenarios"], "scenarios", "expands to no run");
    log.throw_if_any();
  }
  t.law = t.tuning.runs.front().scenario.controller.type;
  for (const batch::RunSpec& s : t.tuning.runs) {
    if (s.scenario.controller.type != t.law) {
      log.add(root["scenarios"], "scenarios",
              "every tuning scenario must use one law (" + t.law + " and " +
                  s.scenario.controller.type + " found)");
      log.throw_if_any();
    }
  }
  const auto law = control::make_law(t.law);
  if (!gains.IsMap() || gains.size() == 0) {
    log.add(gains, "gains", "must map gain names of " + t.law + " to {min, max[, start]}");
    log.throw_if_any();
  }
  for (const auto& kv : gains) {
    const std::string name = kv.first.Scalar();
    const std::string where = "gains." + name;
    const control::GainSpec* spec = law ? control::find_gain(law->gain_specs(), name) : nullptr;
    if (!spec) {
      std::string known;
      for (const auto& g : law->gain_specs())
        known += (known.empty() ? "" : ", ") + std::string(g.name);
      log.add(kv.first, where, "is not a gain of " + t.law + " (" + known + ")");
      continue;
    }
    MapReader g(kv.second, where, log);
    TunedGain tg;
    tg.name = name;
    const auto in_spec = scenario::in_range(spec->min_value, spec->max_value);
    tg.min = g.required_number("min", in_spec);
    tg.max = g.required_number("max", in_spec);
    const auto& first = t.tuning.runs.front().scenario.controller.gains;
    const auto it = first.find(name);
    const double fallback = it != first.end() ? it->second : spec->default_value;
    tg.start = g.number("start", fallback, in_spec);
    g.done();
    if (tg.max <= tg.min) {
      log.add(kv.second, where, "needs min < max");
      continue;
    }
    tg.start = std::clamp(tg.start, tg.min, tg.max);
    t.gains.push_back(tg);
  }
  if (t.algorithm == "bobyqa" && t.gains.size() < 2)
    log.add(root["algorithm"], "algorithm", "bobyqa needs at least two tuned gains");
  log.throw_if_any();
  return t;
}

}  // namespace wheeltwin::tune
