// The mutation suite: mutants of every bundled scenario, tuning file, tyre file and
// chair/config/chair.yaml (deleted keys, swapped types, non-finite and extreme numbers, long
// strings, anchors and aliases, duplicate keys, extra documents, invalid UTF-8, NUL bytes,
// truncation, byte flips), each loaded as `validate` loads it; a share of the accepted scenarios is
// run. It checks invariants, not outputs:
//  * loading ends within its budget, accepted or rejected, and every message is located
//    (file:line with line >= 1); no other exception escapes;
//  * an accepted scenario runs within its budget to a documented status;
//  * its JSON files parse strictly, its CSV files hold only finite numbers or empty cells;
//  * no run is `ok` with a non-finite metric or an expectation window outside the run.
//   mutation_suite SOURCE_DIR MUTANTS RUNS [SEED]
// Prints the counts; exits 1 on any violation (each one printed with its mutant kept).
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <random>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "wheeltwin/batch/referenced_files.hpp"
#include "wheeltwin/batch/run_plan.hpp"
#include "wheeltwin/gains/gains_file.hpp"
#include "wheeltwin/input/input_file.hpp"
#include "wheeltwin/input/setup_error.hpp"
#include "wheeltwin/run/run_outputs.hpp"
#include "wheeltwin/run/run_scenario.hpp"
#include "wheeltwin/runtime/runtime_config.hpp"
#include "wheeltwin/scenario/road_loader.hpp"
#include "wheeltwin/tune/tune_spec.hpp"

namespace {

namespace fs = std::filesystem;
using namespace wheeltwin;

enum class Kind { kScenario, kTuning, kGains, kTyre, kConfig };

struct Source {
  fs::path file;  // the original
  fs::path dir;   // where its mutants are written (in the mirrored tree)
  Kind kind;
  std::string text;
};

// the budget of one load (a base, and a share per run a sweep or Monte Carlo file expands
// to) and of one run [s]
constexpr double kLoadBudget_s = 15.0;
constexpr double kLoadBudgetPerRun_s = 0.02;
constexpr double kRunBudget_s = 120.0;

const std::set<std::string> kStatuses = {"ok",      "diverged", "tipped",     "error",
                                         "limited", "collided", "interrupted"};

std::string read(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::vector<std::string> split_lines(const std::string& text) {
  std::vector<std::string> out;
  std::size_t start = 0;
  while (start < text.size()) {
    std::size_t end = text.find('\n', start);
    if (end == std::string::npos) end = text.size();
    out.push_back(text.substr(start, end - start));
    start = end + 1;
  }
  return out;
}

std::string join_lines(const std::vector<std::string>& lines) {
  std::string out;
  for (const std::string& l : lines) out += l + "\n";
  return out;
}

// the mutation operators; each returns the mutated text
class Mutator {
 public:
  explicit Mutator(std::uint64_t seed) : rng_(seed) {}

  static const std::vector<std::string>& kinds() {
    static const std::vector<std::string> k = {
        "delete_key", "swap_type",  "non_finite",    "extreme_number", "long_string",
        "alias",      "alias_bomb", "duplicate_key", "extra_document", "invalid_utf8",
        "nul_byte",   "truncate",   "byte_flip",     "swap_values",    "control_char"};
    return k;
  }

  std::string mutate(const std::string& text, const std::string& kind) {
    std::vector<std::string> lines = split_lines(text);
    const std::vector<std::size_t> keyed = key_lines(lines);
    if (kind == "delete_key" && !keyed.empty()) {
      lines.erase(lines.begin() + static_cast<long>(pick(keyed)));
    } else if (kind == "swap_type" && !keyed.empty()) {
      static const char* kValues[] = {"[1, 2]", "{a: 1}", "abc", "~", "true", "\"\"", "[]", "{}"};
      set_value(lines[pick(keyed)], kValues[below(8)]);
    } else if (kind == "non_finite" && !keyed.empty()) {
      static const char* kValues[] = {".nan",   ".inf",   "-.inf", "1e308",
                                      "-1e308", "1e-308", ".NaN",  "+.inf"};
      set_number(lines, keyed, kValues[below(8)]);
    } else if (kind == "extreme_number" && !keyed.empty()) {
      static const char* kValues[] = {"0", "-1", "1e9", "-1e9", "4294967297", "1e6", "-0", "1e-9"};
      set_number(lines, keyed, kValues[below(8)]);
    } else if (kind == "long_string" && !keyed.empty()) {
      set_value(lines[pick(keyed)], std::string(20000 + below(80000), 'x'));
    } else if (kind == "alias" && keyed.size() >= 2) {
      // the value of one key given to another through an anchor and an alias
      const std::size_t a = pick(keyed), b = pick(keyed);
      const std::string v = value_of(lines[a]);
      if (!v.empty()) {
        set_value(lines[a], "&m " + v);
        if (b > a) set_value(lines[b], "*m");
      }
    } else if (kind == "alias_bomb") {
      lines.push_back("bomb0: &b0 [x, x, x, x, x, x, x, x, x, x]");
      for (int i = 1; i < 9; ++i) {
        std::string l = "bomb" + std::to_string(i) + ": &b" + std::to_string(i) + " [";
        for (int k = 0; k < 10; ++k) l += (k ? ", *b" : "*b") + std::to_string(i - 1);
        lines.push_back(l + "]");
      }
    } else if (kind == "duplicate_key" && !keyed.empty()) {
      const std::size_t at = pick(keyed);
      lines.insert(lines.begin() + static_cast<long>(at) + 1, lines[at]);
    } else if (kind == "extra_document") {
      static const char* kDocs[] = {"---\nname: second\n", "---\n[unclosed\n", "---\n",
                                    "...\n---\na: 1\n"};
      return text + kDocs[below(4)];
    } else if (kind == "invalid_utf8" && !text.empty()) {
      static const char* kBytes[] = {"\xFF", "\xC3", "\xED\xA0\x80", "\xC0\x80", "\xF8\x88"};
      std::string out = text;
      return out.insert(below(out.size()), kBytes[below(5)]);
    } else if (kind == "nul_byte" && !text.empty()) {
      std::string out = text;
      return out.insert(below(out.size()), std::string(1, '\0'));
    } else if (kind == "control_char" && !keyed.empty()) {
      // an escaped control character inside a quoted value
      static const char* kEsc[] = {"\\0", "\\x01", "\\e", "\\x7f", "\\u0085", "\\x9b"};
      set_value(lines[pick(keyed)], std::string("\"a") + kEsc[below(6)] + "b\"");
    } else if (kind == "truncate" && !text.empty()) {
      return text.substr(0, below(text.size()));
    } else if (kind == "byte_flip" && !text.empty()) {
      std::string out = text;
      const int flips = 1 + static_cast<int>(below(4));
      for (int i = 0; i < flips; ++i) out[below(out.size())] ^= static_cast<char>(1 << below(8));
      return out;
    } else if (kind == "swap_values" && keyed.size() >= 2) {
      const std::size_t a = pick(keyed), b = pick(keyed);
      const std::string va = value_of(lines[a]), vb = value_of(lines[b]);
      set_value(lines[a], vb);
      set_value(lines[b], va);
    }
    return join_lines(lines);
  }

 private:
  std::size_t below(std::size_t n) { return n == 0 ? 0 : rng_() % n; }
  std::size_t pick(const std::vector<std::size_t>& v) { return v[below(v.size())]; }

  // lines holding "key: value" (block style, not comments)
  static std::vector<std::size_t> key_lines(const std::vector<std::string>& lines) {
    std::vector<std::size_t> out;
    for (std::size_t i = 0; i < lines.size(); ++i) {
      const std::string& l = lines[i];
      const std::size_t c = l.find(": ");
      const std::size_t first = l.find_first_not_of(" -");
      if (c != std::string::npos && first != std::string::npos && l[first] != '#' && first < c) {
        out.push_back(i);
      }
    }
    return out;
  }

  static std::string value_of(const std::string& line) {
    const std::size_t c = line.find(": ");
    return c == std::string::npos ? "" : line.substr(c + 2);
  }

  static void set_value(std::string& line, const std::string& v) {
    const std::size_t c = line.find(": ");
    if (c != std::string::npos) line = line.substr(0, c + 2) + v;
  }

  // a number of a line replaced: inside a flow mapping or list when there is one
  void set_number(std::vector<std::string>& lines, const std::vector<std::size_t>& keyed,
                  const std::string& v) {
    std::string& line = lines[pick(keyed)];
    static const std::regex number(R"([-+]?[0-9]+(\.[0-9]*)?([eE][-+]?[0-9]+)?)");
    std::vector<std::pair<std::size_t, std::size_t>> at;
    const std::size_t c = line.find(": ");
    for (auto it = std::sregex_iterator(line.begin() + static_cast<long>(c), line.end(), number);
         it != std::sregex_iterator(); ++it) {
      at.emplace_back(static_cast<std::size_t>(it->position()) + c,
                      static_cast<std::size_t>(it->length()));
    }
    if (at.empty()) {
      set_value(line, v);
      return;
    }
    const auto [pos, len] = at[below(at.size())];
    line.replace(pos, len, v);
  }

  std::mt19937_64 rng_;
};

// "file:line:column:" with line >= 1 at the start of every line of a message
bool located(const std::string& message) {
  static const std::regex loc(R"(^[^\n]*?:([0-9]+):[0-9]+: )");
  std::istringstream in(message);
  std::string line;
  bool any = false;
  while (std::getline(in, line)) {
    std::smatch m;
    if (!std::regex_search(line, m, loc) || std::stoi(m[1]) < 1) return false;
    any = true;
  }
  return any;
}

bool all_issues_located(const input::SetupError& e) {
  for (const input::Issue& i : e.issues()) {
    if (i.line < 1) return false;
  }
  return !e.issues().empty();
}

// every cell of a CSV after its header: empty or a finite number
std::string csv_problem(const fs::path& file) {
  std::ifstream in(file);
  std::string line;
  if (!std::getline(in, line)) return file.filename().string() + ": no header";
  long row = 1;
  while (std::getline(in, line)) {
    ++row;
    std::size_t start = 0;
    while (start <= line.size()) {
      std::size_t end = line.find(',', start);
      if (end == std::string::npos) end = line.size();
      const std::string cell = line.substr(start, end - start);
      if (!cell.empty()) {
        char* stop = nullptr;
        const double v = std::strtod(cell.c_str(), &stop);
        if (*stop != '\0' || !std::isfinite(v)) {
          return file.filename().string() + " row " + std::to_string(row) + ": cell '" + cell +
                 "' is not a finite number";
        }
      }
      start = end + 1;
    }
  }
  return "";
}

std::string run_problem(const scenario::Scenario& s, const fs::path& dir) {
  const run::RunResult r = run::run_scenario(s);
  if (r.wall_time_s > kRunBudget_s) return "run took " + std::to_string(r.wall_time_s) + " s";
  run::write_run_outputs(dir, s, r);
  nlohmann::json summary;
  try {
    summary = nlohmann::json::parse(read(dir / "summary.json"));
    if (!nlohmann::json::parse(read(dir / "road.json")).is_object())
      return "road.json: not an object";
  } catch (const std::exception& e) {
    return std::string("JSON does not parse: ") + e.what();
  }
  const std::string status = summary.value("status", "");
  if (!kStatuses.count(status)) return "undocumented status '" + status + "'";
  for (const char* csv : {"timeseries.csv", "replay.csv"}) {
    if (const std::string p = csv_problem(dir / csv); !p.empty()) return p;
  }
  if (status == "ok") {
    for (const char* m : {"rms_position_error_m", "max_position_error_m", "rms_heading_error_rad",
                          "control_energy_J", "peak_torque_Nm"}) {
      if (!summary["metrics"][m].is_number()) return std::string("ok with metric ") + m + " null";
    }
    const double t_end = summary["metrics"]["sim_time_s"].get<double>();
    for (const auto& c : summary["expectations"]) {
      if (!(c["from_s"].get<double>() < t_end)) return "ok with a vacuous expectation window";
    }
  }
  return "";
}

// a mirror of the source tree where mutants sit beside the files they reference
fs::path make_workspace(const fs::path& root, std::vector<Source>& sources) {
  const fs::path ws =
      fs::temp_directory_path() / ("wheeltwin_mutants_" + std::to_string(::getpid()));
  fs::remove_all(ws);
  fs::create_directories(ws);
  fs::create_directory_symlink(root / "models", ws / "models");
  fs::create_directories(ws / "chair");
  fs::create_directory_symlink(root / "chair" / "config", ws / "chair" / "config");
  for (const auto& sub : fs::directory_iterator(root / "scenarios")) {
    if (!sub.is_directory()) continue;
    const fs::path mirror = ws / "scenarios" / sub.path().filename();
    fs::create_directories(mirror);
    for (const auto& e : fs::directory_iterator(sub.path())) {
      fs::create_symlink(e.path(), mirror / e.path().filename());
    }
  }
  fs::create_directories(ws / "tyres");
  fs::create_directories(ws / "configs");
  auto add = [&](const fs::path& f, const fs::path& dir, Kind k) {
    sources.push_back({f, dir, k, read(f)});
  };
  for (const auto& e : fs::recursive_directory_iterator(root / "scenarios")) {
    if (e.path().extension() != ".yaml") continue;
    const fs::path rel = fs::relative(e.path().parent_path(), root);
    // tuning specifications sit in scenarios/tuning/, the gains files they write in its gains/
    const fs::path folder = e.path().parent_path().filename();
    const bool tuning = folder == "tuning";
    const bool gains =
        folder == "gains" && e.path().parent_path().parent_path().filename() == "tuning";
    add(e.path(), ws / rel, tuning ? Kind::kTuning : gains ? Kind::kGains : Kind::kScenario);
  }
  for (const auto& e : fs::directory_iterator(root / "models" / "tyres")) {
    if (e.path().extension() == ".yaml") add(e.path(), ws / "tyres", Kind::kTyre);
  }
  add(root / "chair" / "config" / "chair.yaml", ws / "configs", Kind::kConfig);
  std::sort(sources.begin(), sources.end(),
            [](const Source& a, const Source& b) { return a.file < b.file; });
  return ws;
}

struct Tally {
  long mutants = 0, accepted = 0, rejected = 0, runs = 0, violations = 0;
  double slowest_load_s = 0.0, slowest_run_s = 0.0;
  std::string slowest_load_what;     // the mutant that loaded slowest: "N (kind of file)"
  double slowest_rejection_s = 0.0;  // the slowest load that ended in a rejection
  std::string slowest_rejection_what;
  std::map<std::string, long> by_kind, by_status;
  std::map<Kind, long> by_source;
};

}  // namespace

int main(int argc, char** argv) {
  if (argc < 4) {
    std::fprintf(stderr, "usage: mutation_suite SOURCE_DIR MUTANTS RUNS [SEED]\n");
    return 2;
  }
  const fs::path root = argv[1];
  const long count = std::atol(argv[2]);
  const long max_runs = std::atol(argv[3]);
  const std::uint64_t seed = argc > 4 ? std::strtoull(argv[4], nullptr, 10) : 1;
  std::vector<Source> sources;
  const fs::path ws = make_workspace(root, sources);
  Mutator mutator(seed);
  Tally t;
  const auto& kinds = Mutator::kinds();
  for (long k = 0; k < count; ++k) {
    const Source& src = sources[static_cast<std::size_t>(k) % sources.size()];
    const std::string kind =
        kinds[static_cast<std::size_t>(k / static_cast<long>(sources.size())) % kinds.size()];
    const fs::path file = src.dir / ("mutant_" + std::to_string(k) + ".yaml");
    { std::ofstream(file, std::ios::binary) << mutator.mutate(src.text, kind); }
    ++t.mutants;
    ++t.by_kind[kind];
    ++t.by_source[src.kind];

    std::string violation;
    bool accepted = false;
    const scenario::Scenario* to_run = nullptr;
    batch::RunPlan plan;
    const auto t0 = std::chrono::steady_clock::now();
    try {
      if (src.kind == Kind::kScenario) {
        plan = batch::make_plan({file});
        const std::vector<std::string> errors = batch::referenced_file_errors(plan);
        for (const std::string& e : errors) {
          if (!located(e)) violation = "unlocated message: " + e;
        }
        accepted = errors.empty();
        if (accepted && !plan.runs.empty() &&
            plan.runs.front().scenario.deploy.mode != scenario::DeployMode::kHil) {
          to_run = &plan.runs.front().scenario;
        }
      } else if (src.kind == Kind::kTuning) {
        tune::load_tune_spec(file);
        accepted = true;
      } else if (src.kind == Kind::kGains) {
        gains::load_gains_file(file);
        accepted = true;
      } else if (src.kind == Kind::kTyre) {
        scenario::load_tyre(file);
        accepted = true;
      } else {
        runtime::load_config(file.string());
        accepted = true;
      }
    } catch (const input::SetupError& e) {
      if (!all_issues_located(e)) violation = std::string("unlocated issue: ") + e.what();
    } catch (const std::exception& e) {
      violation = std::string("unexpected exception: ") + e.what();
    }
    const double load_s =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const std::string what =
        std::to_string(k) + " (" + kind + " of " + src.file.filename().string() + ")";
    if (load_s > t.slowest_load_s) {
      t.slowest_load_s = load_s;
      t.slowest_load_what = what;
    }
    if (!accepted && load_s > t.slowest_rejection_s) {
      t.slowest_rejection_s = load_s;
      t.slowest_rejection_what = what;
    }
    const double budget_s =
        kLoadBudget_s + kLoadBudgetPerRun_s * static_cast<double>(plan.runs.size());
    if (load_s > budget_s) {
      violation = "loading took " + std::to_string(load_s) + " s (budget " +
                  std::to_string(budget_s) + " s for " + std::to_string(plan.runs.size()) +
                  " runs)";
    }
    (accepted ? t.accepted : t.rejected)++;

    if (violation.empty() && to_run && t.runs < max_runs) {
      ++t.runs;
      const auto r0 = std::chrono::steady_clock::now();
      try {
        violation = run_problem(*to_run, ws / "runs" / std::to_string(k));
      } catch (const std::exception& e) {
        violation = std::string("run threw: ") + e.what();
      }
      t.slowest_run_s =
          std::max(t.slowest_run_s,
                   std::chrono::duration<double>(std::chrono::steady_clock::now() - r0).count());
      if (violation.empty()) {
        const nlohmann::json s =
            nlohmann::json::parse(read(ws / "runs" / std::to_string(k) / "summary.json"));
        ++t.by_status[s.value("status", "")];
      }
    }
    if (!violation.empty()) {
      ++t.violations;
      std::printf("VIOLATION mutant %ld (%s of %s, kept at %s): %s\n", k, kind.c_str(),
                  src.file.string().c_str(), file.string().c_str(),
                  violation.substr(0, 2000).c_str());
    } else {
      fs::remove(file);
    }
  }
  std::printf(
      "mutation suite: %ld mutants of %zu files (seed %llu): %ld accepted, %ld rejected, "
      "%ld runs, %ld invariant violations\n",
      t.mutants, sources.size(), static_cast<unsigned long long>(seed), t.accepted, t.rejected,
      t.runs, t.violations);
  std::printf("  by source: %ld scenario, %ld tuning, %ld gains, %ld tyre, %ld runtime config\n",
              t.by_source[Kind::kScenario], t.by_source[Kind::kTuning], t.by_source[Kind::kGains],
              t.by_source[Kind::kTyre], t.by_source[Kind::kConfig]);
  std::printf("  by mutation:");
  for (const auto& [k, n] : t.by_kind) std::printf(" %s %ld", k.c_str(), n);
  std::printf("\n  run statuses:");
  for (const auto& [k, n] : t.by_status) std::printf(" %s %ld", k.c_str(), n);
  std::printf(
      "\n  slowest load %.3f s (mutant %s; budget %.0f s + %.2f s per run), slowest rejection "
      "%.3f s (mutant %s), slowest run %.2f s (budget %.0f s)\n",
      t.slowest_load_s, t.slowest_load_what.c_str(), kLoadBudget_s, kLoadBudgetPerRun_s,
      t.slowest_rejection_s, t.slowest_rejection_what.c_str(), t.slowest_run_s, kRunBudget_s);
  if (t.violations == 0) fs::remove_all(ws);
  return t.violations == 0 ? 0 : 1;
}
