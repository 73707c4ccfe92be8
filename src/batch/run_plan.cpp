#include "wheeltwin/batch/run_plan.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <stdexcept>

#include "wheeltwin/batch/key_path.hpp"
#include "wheeltwin/common/lossless_number.hpp"
#include "wheeltwin/common/sampler.hpp"
#include "wheeltwin/input/input_file.hpp"
#include "wheeltwin/input/setup_error.hpp"
#include "wheeltwin/scenario/scenario_loader.hpp"
#include "wheeltwin/scenario/yaml_reader.hpp"

namespace wheeltwin::batch {
namespace {

namespace fs = std::filesystem;
using scenario::IssueLog;

// one swept key: its values and where it was written
struct AxisKey {
  std::string path;
  std::vector<std::string> values;
  YAML::Mark mark;
};

// an axis of the product: one key, or a zipped group advancing together
struct Axis {
  std::vector<AxisKey> keys;
  std::size_t size() const { return keys.empty() ? 0 : keys.front().values.size(); }
};

// a Monte Carlo distribution of one key
struct Distribution {
  std::string path;
  std::string kind;  // uniform | normal | choice
  double a = 0, b = 0;
  bool clamp = false;
  double lo = 0, hi = 0;
  std::vector<std::string> choices;
  YAML::Mark mark;
};

struct MonteCarlo {
  bool present = false;
  std::uint64_t seed = 0;
  int count = 0;
  std::vector<Distribution> vary;
};

bool read_number(const YAML::Node& n, double& out) {
  if (!n.IsScalar()) return false;
  try {
    out = n.as<double>();
  } catch (const YAML::Exception&) {
    return false;
  }
  return std::isfinite(out);
}

// values of one key: a list of scalars, or a range {from, to, step|count}
bool read_values(const YAML::Node& n, const std::string& path, IssueLog& log,
                 std::vector<std::string>& out) {
  if (n.IsSequence()) {
    if (n.size() == 0) {
      log.add(n, path, "needs at least one value");
      return false;
    }
    for (const YAML::Node& v : n) {
      if (!v.IsScalar()) {
        log.add(v, path, "sweep values must be scalars");
        return false;
      }
      out.push_back(v.Scalar());
    }
    return true;
  }
  if (n.IsMap()) {
    double from = 0, to = 0, step = 0, count = 0;
    const bool has_step = n["step"].IsDefined(), has_count = n["count"].IsDefined();
    for (const auto& kv : n) {
      const std::string k = kv.first.Scalar();
      if (k != "from" && k != "to" && k != "step" && k != "count") {
        log.add(kv.first, path + "." + k, "unknown key (a range has from, to and step or count)");
        return false;
      }
    }
    if (!read_number(n["from"], from) || !read_number(n["to"], to) || has_step == has_count) {
      log.add(n, path, "a range needs numbers from, to and exactly one of step or count");
      return false;
    }
    if (has_step) {
      if (!read_number(n["step"], step) || step == 0 || (to - from) / step < 0) {
        log.add(n["step"], path + ".step", "must be a number that leads from `from` to `to`");
        return false;
      }
      const double span = (to - from) / step;
      if (span > static_cast<double>(kMaxRunsPerFile)) {
        log.add(n["step"], path + ".step", "gives too many values");
        return false;
      }
      const auto k_max = static_cast<long>(std::floor(span + 1e-9));
      for (long k = 0; k <= k_max; ++k)
        out.push_back(common::lossless_text(from + static_cast<double>(k) * step));
      return true;
    }
    if (!read_number(n["count"], count) || count < 1 || count != std::floor(count) ||
        count > static_cast<double>(kMaxRunsPerFile)) {
      log.add(n["count"], path + ".count", "must be a whole number >= 1");
      return false;
    }
    const auto c = static_cast<long>(count);
    for (long k = 0; k < c; ++k) {
      const double f = c == 1 ? 0.0 : static_cast<double>(k) / static_cast<double>(c - 1);
      out.push_back(common::lossless_text(k + 1 == c ? to : from + f * (to - from)));
    }
    return true;
  }
  log.add(n, path, "must be a list of values or a range {from, to, step | count}");
  return false;
}

std::vector<Axis> read_sweep(const YAML::Node& sweep, IssueLog& log) {
  std::vector<Axis> axes;
  if (!sweep.IsMap()) {
    log.add(sweep, "sweep", "must be a mapping of key paths to values");
    return axes;
  }
  for (const auto& kv : sweep) {
    const std::string key = kv.first.Scalar();
    if (key == "zip") {
      if (!kv.second.IsSequence()) {
        log.add(kv.second, "sweep.zip",
                "must be a list of groups (mappings of key paths to lists)");
        continue;
      }
      for (std::size_t g = 0; g < kv.second.size(); ++g) {
        const YAML::Node group = kv.second[g];
        const std::string gpath = "sweep.zip[" + std::to_string(g) + "]";
        if (!group.IsMap() || group.size() == 0) {
          log.add(group, gpath, "must be a mapping of key paths to equally long lists");
          continue;
        }
        Axis axis;
        for (const auto& member : group) {
          AxisKey ak{member.first.Scalar(), {}, member.second.Mark()};
          if (!valid_key_path(ak.path)) {
            log.add(member.first, gpath + "." + ak.path, "is not a key path");
            continue;
          }
          if (!read_values(member.second, gpath + "." + ak.path, log, ak.values)) continue;
          if (!axis.keys.empty() && ak.values.size() != axis.size()) {
            log.add(member.second, gpath + "." + ak.path,
                    "has " + std::to_string(ak.values.size()) + " values, the group's first key " +
                        std::to_string(axis.size()) + ": zipped lists must be equally long");
            continue;
          }
          axis.keys.push_back(std::move(ak));
        }
        if (!axis.keys.empty()) axes.push_back(std::move(axis));
      }
      continue;
    }
    AxisKey ak{key, {}, kv.second.Mark()};
    if (!valid_key_path(key)) {
      log.add(kv.first, "sweep." + key, "is not a key path (keys joined by '.', like road.theta)");
      continue;
    }
    if (read_values(kv.second, "sweep." + key, log, ak.values))
      axes.push_back(Axis{{std::move(ak)}});
  }
  return axes;
}

MonteCarlo read_monte_carlo(const YAML::Node& mc_node, IssueLog& log) {
  MonteCarlo mc;
  mc.present = true;
  scenario::MapReader r(mc_node, "monte_carlo", log);
  mc.seed = r.unsigned_integer("seed", 0);
  mc.count = static_cast<int>(r.required_number("count", scenario::in_range(1, 1e6)));
  const YAML::Node vary = r.node("vary");
  r.done();
  if (!vary.IsMap() || vary.size() == 0) {
    log.add(vary, "monte_carlo.vary", "must map key paths to distributions");
    return mc;
  }
  for (const auto& kv : vary) {
    Distribution d;
    d.path = kv.first.Scalar();
    d.mark = kv.second.Mark();
    const std::string where = "monte_carlo.vary." + d.path;
    if (!valid_key_path(d.path)) {
      log.add(kv.first, where, "is not a key path");
      continue;
    }
    const YAML::Node spec = kv.second;
    const char* rule =
        "must be {uniform: [min, max]}, {normal: [mean, std], clamp: [lo, hi]} or "
        "{choice: [values...]}";
    if (!spec.IsMap()) {
      log.add(spec, where, rule);
      continue;
    }
    bool ok = true;
    for (const auto& e : spec) {
      const std::string k = e.first.Scalar();
      if (k == "uniform" || k == "normal" || k == "choice") {
        if (!d.kind.empty()) ok = false;
        d.kind = k;
      } else if (k != "clamp") {
        ok = false;
      }
    }
    if (!ok || d.kind.empty()) {
      log.add(spec, where, rule);
      continue;
    }
    const YAML::Node args = spec[d.kind];
    if (d.kind == "choice") {
      if (!read_values(args, where + ".choice", log, d.choices)) continue;
    } else if (!args.IsSequence() || args.size() != 2 || !read_number(args[0], d.a) ||
               !read_number(args[1], d.b) || (d.kind == "uniform" ? d.b < d.a : d.b < 0)) {
      log.add(args, where + "." + d.kind,
              d.kind == "uniform" ? "must be [min, max] with min <= max"
                                  : "must be [mean, std] with std >= 0");
      continue;
    }
    if (spec["clamp"].IsDefined()) {
      const YAML::Node c = spec["clamp"];
      if (d.kind != "normal" || !c.IsSequence() || c.size() != 2 || !read_number(c[0], d.lo) ||
          !read_number(c[1], d.hi) || d.hi < d.lo) {
        log.add(c, where + ".clamp", "must be [lo, hi] with lo <= hi (normal only)");
        continue;
      }
      d.clamp = true;
    }
    mc.vary.push_back(std::move(d));
  }
  return mc;
}

// the values of sample k: one draw per key in file order
Values draw(const MonteCarlo& mc, int k) {
  Values out;
  common::Sampler rng(mc.seed, static_cast<std::uint64_t>(k));
  for (const Distribution& d : mc.vary) {
    if (d.kind == "choice") {
      const auto i =
          static_cast<std::size_t>(rng.uniform01() * static_cast<double>(d.choices.size()));
      out.emplace_back(d.path, d.choices[std::min(i, d.choices.size() - 1)]);
    } else if (d.kind == "uniform") {
      out.emplace_back(d.path, common::lossless_text(d.a + (d.b - d.a) * rng.uniform01()));
    } else {
      double v = d.a + d.b * rng.normal();
      if (d.clamp) v = std::clamp(v, d.lo, d.hi);
      out.emplace_back(d.path, common::lossless_text(v));
    }
  }
  return out;
}

std::string read_text(const fs::path& file) {
  return input::read_input_file(file, input::kMaxYamlBytes);
}

// true when a and b are the same issues (place, key, value and rule), in the same order
bool same_issues(const std::vector<input::Issue>& a, const std::vector<input::Issue>& b) {
  return std::equal(a.begin(), a.end(), b.begin(), b.end(),
                    [](const input::Issue& x, const input::Issue& y) {
                      return x.line == y.line && x.column == y.column && x.key_path == y.key_path &&
                             x.value == y.value && x.rule == y.rule;
                    });
}

std::string id_of(const scenario::Scenario& s) {
  std::string name;
  for (char c : s.name) {
    const bool keep =
        std::isalnum(static_cast<unsigned char>(c)) || c == '.' || c == '_' || c == '-';
    name += keep ? c : '_';
  }
  if (name.empty()) name = "run";
  return name + "-" + s.source_sha256.substr(0, 12);
}

}  // namespace

std::string describe(const Values& values) {
  std::string out;
  for (const auto& [k, v] : values) out += (out.empty() ? "" : ", ") + k + "=" + v;
  return out;
}

std::vector<fs::path> collect_scenario_files(const std::vector<fs::path>& inputs) {
  std::vector<fs::path> files;
  for (const fs::path& in : inputs) {
    if (fs::is_directory(in)) {
      std::vector<fs::path> found;
      for (const auto& e : fs::directory_iterator(in)) {
        const auto ext = e.path().extension();
        if (e.is_regular_file() && (ext == ".yaml" || ext == ".yml")) found.push_back(e.path());
      }
      std::sort(found.begin(), found.end());
      files.insert(files.end(), found.begin(), found.end());
    } else if (fs::is_regular_file(in)) {
      files.push_back(in);
    } else if (fs::exists(in)) {
      throw input::SetupError(in.string(), input::regular_file_problem(in, input::kMaxYamlBytes));
    } else {
      throw input::SetupError(in.string(), "no such scenario file or folder");
    }
  }
  return files;
}

std::vector<RunSpec> expand_file(const fs::path& file, const Values& overrides,
                                 ExpandStats* stats) {
  ExpandStats local;
  ExpandStats& work = stats ? *stats : local;
  const std::string label = file.string();
  const std::string text = read_text(file);
  YAML::Node root = scenario::load_document(text, label);
  ++work.documents_parsed;

  // the families: sweep axes and Monte Carlo distributions
  IssueLog log(label);
  std::vector<Axis> axes;
  MonteCarlo mc;
  if (root.IsMap()) {
    if (root["sweep"].IsDefined()) axes = read_sweep(root["sweep"], log);
    if (root["monte_carlo"].IsDefined()) mc = read_monte_carlo(root["monte_carlo"], log);
  }
  log.throw_if_any();
  std::size_t n_points = 1;
  for (const Axis& a : axes) {
    n_points *= a.size();
    if (n_points > kMaxRunsPerFile) {
      log.add_at(root["sweep"].Mark(), "sweep", "", "expands to more than 1000000 points");
      log.throw_if_any();
    }
  }
  const int n_samples = mc.present ? mc.count : 1;
  if (static_cast<double>(n_points) * n_samples > static_cast<double>(kMaxRunsPerFile)) {
    log.add_at(root["monte_carlo"]["count"].Mark(), "monte_carlo.count", std::to_string(n_samples),
               "sweep points x samples = " + std::to_string(n_points) + " x " +
                   std::to_string(n_samples) + ": at most 1000000 runs per file");
    log.throw_if_any();
  }

  // the base scenario (the file without its families), checked once: a run that fails with
  // its very issues fails for the file's own reason, and so would every other run
  const bool family = !axes.empty() || mc.present;
  if (root.IsMap()) {
    root.remove("sweep");
    root.remove("monte_carlo");
  }
  std::vector<input::Issue> base_issues;
  if (family) {
    ++work.scenarios_checked;
    try {
      (void)scenario::parse_scenario_node(root, label, file.parent_path(), "");
    } catch (const input::SetupError& e) {
      base_issues = e.issues();
    }
  }

  // every (point, sample): the first takes the parsed document, the others a fresh parse of
  // the text (that keeps the original marks)
  std::vector<RunSpec> runs;
  std::vector<input::Issue> issues;
  bool first = true;
  for (std::size_t p = 0; p < n_points; ++p) {
    Values point;
    std::map<std::string, YAML::Mark> marks;
    // decode p into one index per axis (first axis outermost)
    std::vector<std::size_t> idx(axes.size());
    std::size_t rest = p;
    for (std::size_t a = axes.size(); a-- > 0;) {
      idx[a] = rest % axes[a].size();
      rest /= axes[a].size();
    }
    for (std::size_t a = 0; a < axes.size(); ++a) {
      for (const AxisKey& k : axes[a].keys) {
        point.emplace_back(k.path, k.values[idx[a]]);
        marks[k.path] = k.mark;
      }
    }
    for (const Distribution& d : mc.vary) marks[d.path] = d.mark;

    for (int k = 0; k < n_samples; ++k) {
      RunSpec spec;
      spec.file = label;
      spec.point = static_cast<int>(p);
      spec.sample = mc.present ? k : -1;
      spec.sweep_values = point;
      spec.sweep_values.insert(spec.sweep_values.end(), overrides.begin(), overrides.end());
      if (mc.present) spec.sample_values = draw(mc, k);
      YAML::Node doc = root;
      if (!first) {
        doc = YAML::Load(text);
        ++work.documents_parsed;
        if (doc.IsMap()) {
          doc.remove("sweep");
          doc.remove("monte_carlo");
        }
      }
      first = false;
      const std::string where =
          " (sweep point " + std::to_string(p) +
          (mc.present ? ", sample " + std::to_string(k) : "") + ": " + describe(spec.sweep_values) +
          (spec.sample_values.empty()
               ? ""
               : (spec.sweep_values.empty() ? "" : ", ") + describe(spec.sample_values)) +
          ")";
      IssueLog set_log(label);
      for (const Values* vals : {&spec.sweep_values, &spec.sample_values}) {
        for (const auto& [key, value] : *vals) {
          const std::string why = set_scalar(doc, key, value);
          if (!why.empty()) {
            const bool set = !marks.count(key);
            set_log.add_at(marks[key], key, value, why + (set ? " (--set)" : where));
          }
        }
      }
      try {
        set_log.throw_if_any();
        ++work.scenarios_checked;
        spec.scenario =
            scenario::parse_scenario_node(doc, label, file.parent_path(), YAML::Dump(doc));
      } catch (const input::SetupError& e) {
        const bool base_error = !base_issues.empty() && same_issues(e.issues(), base_issues);
        // issues at values that did not exist in the file: locate them at the sweep entry
        for (input::Issue i : e.issues()) {
          const auto m = marks.find(i.key_path);
          if (!i.exact && m != marks.end()) {
            i.line = m->second.line + 1;
            i.column = m->second.column + 1;
            i.exact = true;
          }
          if (n_points > 1 || mc.present) i.rule += where;
          issues.push_back(std::move(i));
        }
        if (base_error || issues.size() > 50) throw input::SetupError(issues);
        continue;
      }
      spec.id = id_of(spec.scenario);
      runs.push_back(std::move(spec));
    }
  }
  if (!issues.empty()) throw input::SetupError(issues);
  return runs;
}

std::string parse_override(const std::string& text, Values& overrides) {
  const auto eq = text.find('=');
  if (eq == std::string::npos || eq == 0 || eq + 1 == text.size())
    return "--set " + text + ": expected KEY=VALUE, e.g. controller.traction.enabled=false";
  const std::string key = text.substr(0, eq);
  if (!valid_key_path(key))
    return "--set " + text + ": '" + key + "' is no key path (segments of [A-Za-z0-9_], [index])";
  overrides.emplace_back(key, text.substr(eq + 1));
  return "";
}

RunPlan make_plan(const std::vector<fs::path>& inputs, const Values& overrides) {
  RunPlan plan;
  std::set<std::string> seen;
  std::vector<input::Issue> issues;
  for (const fs::path& f : collect_scenario_files(inputs)) {
    std::vector<RunSpec> runs;
    try {
      runs = expand_file(f, overrides);
    } catch (const input::SetupError& e) {
      issues.insert(issues.end(), e.issues().begin(), e.issues().end());
      continue;
    }
    for (RunSpec& r : runs) {
      if (!seen.insert(r.id).second) {
        plan.duplicates.push_back(r.id);
        continue;
      }
      plan.runs.push_back(std::move(r));
    }
  }
  if (!issues.empty()) throw input::SetupError(issues);
  return plan;
}

}  // namespace wheeltwin::batch
