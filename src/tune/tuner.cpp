#include "wheeltwin/tune/tuner.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <nlohmann/json.hpp>
#include <nlopt.hpp>
#include <stdexcept>

#include "wheeltwin/control/tracking_law.hpp"
#include "wheeltwin/gains/gains_file.hpp"
#include "wheeltwin/run/run_outputs.hpp"

namespace wheeltwin::tune {
namespace {

nlopt::algorithm algorithm_of(const std::string& name) {
  if (name == "bobyqa") return nlopt::LN_BOBYQA;
  if (name == "sbplx") return nlopt::LN_SBPLX;
  if (name == "crs2") return nlopt::GN_CRS2_LM;
  if (name == "isres") return nlopt::GN_ISRES;
  if (name == "esch") return nlopt::GN_ESCH;
  throw std::invalid_argument("unknown algorithm " + name);
}

const char* result_text(nlopt::result r) {
  switch (r) {
    case nlopt::SUCCESS:
      return "success";
    case nlopt::STOPVAL_REACHED:
      return "stopval reached";
    case nlopt::FTOL_REACHED:
      return "ftol reached";
    case nlopt::XTOL_REACHED:
      return "xtol reached";
    case nlopt::MAXEVAL_REACHED:
      return "budget (maxeval) reached";
    case nlopt::MAXTIME_REACHED:
      return "maxtime reached";
    default:
      return "stopped";
  }
}

// the optimiser's state: gains scaled to [0, 1] per bound
struct Problem {
  const TuneSpec* spec;
  const Evaluator* evaluator;
  TuneResult* result;
  const std::function<void(const Evaluation&)>* on_evaluation;

  std::vector<double> gains_of(const std::vector<double>& u) const {
    std::vector<double> g(u.size());
    for (std::size_t i = 0; i < u.size(); ++i) {
      const TunedGain& t = spec->gains[i];
      g[i] = t.min + std::clamp(u[i], 0.0, 1.0) * (t.max - t.min);
    }
    return g;
  }
};

double objective(const std::vector<double>& u, std::vector<double>& grad, void* data) {
  (void)grad;  // derivative-free algorithms only
  auto& p = *static_cast<Problem*>(data);
  Evaluation e;
  e.index = static_cast<int>(p.result->history.size());
  e.gains = p.gains_of(u);
  e.score = p.evaluator->evaluate(e.gains);
  if (e.index == 0 || e.score.objective < p.result->best_objective) {
    p.result->best_objective = e.score.objective;
    p.result->best_gains = e.gains;
  }
  p.result->history.push_back(e);
  if (*p.on_evaluation) (*p.on_evaluation)(e);
  return std::isfinite(e.score.objective) ? e.score.objective : 1e30;
}

std::string num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%.10g", v);
  return buf;
}

// one csv line of cells
std::string csv_line(const std::vector<std::string>& cells) {
  std::string out;
  for (std::size_t i = 0; i < cells.size(); ++i) {
    if (i) out += ',';
    out += cells[i];
  }
  out += '\n';
  return out;
}

nlohmann::json score_json(const SetScore& s) {
  nlohmann::json runs = nlohmann::json::array();
  for (const RunScore& r : s.per_run) {
    runs.push_back({{"run", r.label},
                    {"status", r.status},
                    {"cause", r.cause},
                    {"cost", r.cost},
                    {"rms_position_error_m", r.rms_position_error_m},
                    {"final_position_error_m", r.final_position_error_m}});
  }
  return {{"objective", s.objective},
          {"per_run", runs},
          {"runs", s.runs},
          {"failed", s.failed},
          {"rms_position_error_m", s.rms_position_error_m},
          {"rms_heading_error_rad", s.rms_heading_error_rad},
          {"control_energy_J", s.control_energy_J},
          {"torque_sign_changes_per_s", s.torque_sign_changes_per_s},
          {"torque_saturation_time_s", s.torque_saturation_time_s},
          {"peak_slip_ratio", s.peak_slip_ratio}};
}

std::string score_table(const SetScore& d, const SetScore& t) {
  auto row = [](const char* name, double a, double b) {
    char line[256];
    char change[32] = "-";
    if (a != 0) std::snprintf(change, sizeof(change), "%+.1f %%", 100.0 * (b - a) / std::abs(a));
    std::snprintf(line, sizeof(line), "| %s | %.6g | %.6g | %s |\n", name, a, b, change);
    return std::string(line);
  };
  std::string out = "| metric (mean over runs) | default | tuned | change |\n|---|---|---|---|\n";
  out += row("objective", d.objective, t.objective);
  out += row("failed runs", static_cast<double>(d.failed), static_cast<double>(t.failed));
  out += row("rms position error [m]", d.rms_position_error_m, t.rms_position_error_m);
  out += row("rms heading error [rad]", d.rms_heading_error_rad, t.rms_heading_error_rad);
  out += row("control energy [J]", d.control_energy_J, t.control_energy_J);
  out += row("torque sign changes [1/s]", d.torque_sign_changes_per_s, t.torque_sign_changes_per_s);
  out += row("torque saturation time [s]", d.torque_saturation_time_s, t.torque_saturation_time_s);
  out += row("peak slip ratio [-]", d.peak_slip_ratio, t.peak_slip_ratio);
  return out;
}

// each run with the default and the tuned gains: status, cause, cost, errors
std::string run_table(const SetScore& d, const SetScore& t) {
  std::string out =
      "| run | default: status | cost | rms / final position error [m] | tuned: status | cost "
      "| rms / final position error [m] |\n|---|---|---|---|---|---|---|\n";
  auto cells = [](const RunScore& r) {
    char line[160];
    std::snprintf(line, sizeof(line), " %s | %.4g | %.3g / %.3g |", r.status.c_str(), r.cost,
                  r.rms_position_error_m, r.final_position_error_m);
    return std::string(line);
  };
  for (std::size_t i = 0; i < d.per_run.size() && i < t.per_run.size(); ++i)
    out += "| " + d.per_run[i].label + " |" + cells(d.per_run[i]) + cells(t.per_run[i]) + "\n";
  // failure causes in full, below the table
  std::string causes;
  for (const SetScore* s : {&d, &t}) {
    for (const RunScore& r : s->per_run) {
      if (r.cause.empty()) continue;
      causes += std::string("* ") + (s == &d ? "default" : "tuned") + ", " + r.label + ": " +
                r.status + ": " + r.cause + "\n";
    }
  }
  if (!causes.empty()) out += "\nFailed runs:\n\n" + causes;
  return out;
}

}  // namespace

TuneResult tune(const TuneSpec& spec, int jobs,
                const std::function<void(const Evaluation&)>& on_evaluation) {
  TuneResult result;
  std::vector<std::string> names;
  for (const TunedGain& g : spec.gains) names.push_back(g.name);
  const Evaluator tuning(spec.tuning, names, spec.weights, jobs);

  // the default: every scenario's own gains
  const auto& first = spec.tuning.runs.front().scenario.controller.gains;
  const auto law = control::make_law(spec.law);
  for (const TunedGain& g : spec.gains) {
    const auto it = first.find(g.name);
    result.default_gains.push_back(
        it != first.end() ? it->second
                          : control::find_gain(law->gain_specs(), g.name)->default_value);
  }
  result.default_tuning = tuning.evaluate({});

  // the search in scaled coordinates, seeded for the stochastic algorithms
  const auto n = static_cast<unsigned>(spec.gains.size());
  nlopt::opt opt(algorithm_of(spec.algorithm), n);
  opt.set_lower_bounds(std::vector<double>(n, 0.0));
  opt.set_upper_bounds(std::vector<double>(n, 1.0));
  opt.set_maxeval(spec.budget);
  opt.set_xtol_rel(1e-4);
  nlopt::srand(static_cast<unsigned long>(spec.seed));
  if (spec.algorithm == "bobyqa" || spec.algorithm == "sbplx") opt.set_initial_step(0.15);
  Problem problem{&spec, &tuning, &result, &on_evaluation};
  opt.set_min_objective(objective, &problem);
  std::vector<double> u(n);
  for (unsigned i = 0; i < n; ++i) {
    const TunedGain& g = spec.gains[i];
    u[i] = (g.start - g.min) / (g.max - g.min);
  }
  double f = 0;
  try {
    result.stop_reason = result_text(opt.optimize(u, f));
  } catch (const std::exception& e) {
    result.stop_reason = std::string("nlopt: ") + e.what();
  }
  if (result.history.empty()) {
    result.best_gains = result.default_gains;
    result.best_objective = result.default_tuning.objective;
  }
  result.tuned_tuning = tuning.evaluate(result.best_gains);

  // the held-out set: default and tuned, never searched on
  if (!spec.held_out.runs.empty()) {
    const Evaluator held(spec.held_out, names, spec.weights, jobs);
    result.default_held_out = held.evaluate({});
    result.tuned_held_out = held.evaluate(result.best_gains);
  }
  return result;
}

void write_tune_outputs(const std::filesystem::path& dir, const TuneSpec& spec,
                        const TuneResult& result) {
  std::filesystem::create_directories(dir);
  // history.csv: every evaluation
  std::vector<std::string> cols{"evaluation", "objective"};
  for (const TunedGain& g : spec.gains) cols.push_back(g.name);
  for (const char* c :
       {"runs", "failed", "rms_position_error_m", "rms_heading_error_rad", "control_energy_J",
        "torque_sign_changes_per_s", "torque_saturation_time_s", "peak_slip_ratio"})
    cols.emplace_back(c);
  std::string h = csv_line(cols);
  for (const Evaluation& e : result.history) {
    const SetScore& s = e.score;
    std::vector<std::string> v{std::to_string(e.index), num(s.objective)};
    for (double g : e.gains) v.push_back(num(g));
    for (const std::string& x :
         {std::to_string(s.runs), std::to_string(s.failed), num(s.rms_position_error_m),
          num(s.rms_heading_error_rad), num(s.control_energy_J), num(s.torque_sign_changes_per_s),
          num(s.torque_saturation_time_s), num(s.peak_slip_ratio)})
      v.push_back(x);
    h += csv_line(v);
  }
  run::write_file_atomic(dir / "history.csv", h);

  // best_gains.yaml in the one gains format: a scenario's controller.gains file, and the
  // runtime's --gains or controller.gains
  std::vector<gains::GainValue> best;
  for (std::size_t i = 0; i < spec.gains.size(); ++i)
    best.push_back({spec.gains[i].name, result.best_gains[i]});
  const std::string g = gains::format_gains_document(
      spec.law, best,
      spec.law + " gains tuned by `wheeltwin tune " + spec.file.string() + "`\n(" + spec.algorithm +
          ", seed " + std::to_string(spec.seed) + "): objective " + num(result.best_objective) +
          ", default " + num(result.default_tuning.objective));
  run::write_file_atomic(dir / "best_gains.yaml", g);

  // report: default vs tuned on the tuning and held-out sets
  const SetScore& dt = result.default_tuning;
  const SetScore& tt = result.tuned_tuning;
  const double improvement = dt.objective > 0 ? 1.0 - tt.objective / dt.objective : 0.0;
  const bool held = result.default_held_out.runs > 0;
  const bool held_ok = !held || not_worse(result.default_held_out, result.tuned_held_out);
  std::string r = "# Tuning report: " + spec.name + "\n\n";
  r += "Law `" + spec.law + "`, algorithm " + spec.algorithm + ", budget " +
       std::to_string(spec.budget) + " evaluations (" + std::to_string(result.history.size()) +
       " done, " + result.stop_reason + "), seed " + std::to_string(spec.seed) + "; tuning set " +
       std::to_string(dt.runs) + " runs, held-out set " +
       std::to_string(result.default_held_out.runs) + " runs.\n\n";
  r += "| gain | min | max | default | tuned |\n|---|---|---|---|---|\n";
  for (std::size_t i = 0; i < spec.gains.size(); ++i) {
    r += "| ";
    r += spec.gains[i].name + " | " + num(spec.gains[i].min) + " | " + num(spec.gains[i].max) +
         " | " + num(result.default_gains[i]) + " | " + num(result.best_gains[i]) + " |\n";
  }
  r += "\n## Tuning set\n\n";
  r += score_table(dt, tt) + "\n" + run_table(dt, tt);
  if (held) {
    r += "\n## Held-out set\n\n";
    r += score_table(result.default_held_out, result.tuned_held_out) + "\n" +
         run_table(result.default_held_out, result.tuned_held_out);
  }
  char verdict[512];
  std::snprintf(
      verdict, sizeof(verdict),
      "\n## Verdict\n\nObjective improved by %.1f %% on the tuning set (target >= 20 %%): "
      "%s. Held-out set: %s.\n",
      100.0 * improvement, improvement >= 0.2 ? "met" : "NOT met",
      !held     ? "none given"
      : held_ok ? "not worse (objective and failed runs)"
                : "WORSE than the default (higher objective or more failed runs)");
  r += verdict;
  run::write_file_atomic(dir / "report.md", r);

  nlohmann::json j;
  j["name"] = spec.name;
  j["law"] = spec.law;
  j["algorithm"] = spec.algorithm;
  j["seed"] = spec.seed;
  j["evaluations"] = result.history.size();
  j["stop_reason"] = result.stop_reason;
  nlohmann::json gains = nlohmann::json::object();
  for (std::size_t i = 0; i < spec.gains.size(); ++i)
    gains[spec.gains[i].name] = {{"default", result.default_gains[i]},
                                 {"tuned", result.best_gains[i]}};
  j["gains"] = gains;
  j["tuning"] = {
      {"default", score_json(dt)}, {"tuned", score_json(tt)}, {"improvement", improvement}};
  if (held)
    j["held_out"] = {{"default", score_json(result.default_held_out)},
                     {"tuned", score_json(result.tuned_held_out)}};
  j["target_met"] = improvement >= 0.2 && held_ok;
  run::write_file_atomic(dir / "report.json",
                         j.dump(2, ' ', false, nlohmann::json::error_handler_t::replace) + "\n");
}

}  // namespace wheeltwin::tune
