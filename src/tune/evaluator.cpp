#include "wheeltwin/tune/evaluator.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>

namespace wheeltwin::tune {
namespace {

double finite_or_zero(double v) {
  return std::isfinite(v) ? v : 0.0;
}

// the run's file stem and its sweep and sample values, as batch lists them
std::string run_label(const batch::RunSpec& spec) {
  std::string label = std::filesystem::path(spec.file).stem().string();
  for (const batch::Values* values : {&spec.sweep_values, &spec.sample_values}) {
    if (values->empty()) continue;
    label += ' ';
    label += batch::describe(*values);
  }
  return label;
}

}  // namespace

bool not_worse(const SetScore& def, const SetScore& tuned) noexcept {
  return tuned.objective <= def.objective && tuned.failed <= def.failed;
}

double run_cost(const run::RunResult& r, const ObjectiveWeights& w) {
  const run::Metrics& m = r.metrics;
  double cost = w.position_rms * finite_or_zero(m.rms_position_error_m) +
                w.heading_rms * finite_or_zero(m.rms_heading_error_rad) +
                w.energy * finite_or_zero(m.control_energy_J) +
                w.chattering * finite_or_zero(m.torque_sign_changes_per_s) +
                w.saturation * finite_or_zero(m.torque_saturation_time_s);
  if (r.status != run::RunStatus::kOk) cost += w.divergence;
  return cost;
}

Evaluator::Evaluator(const batch::RunPlan& plan, std::vector<std::string> names,
                     ObjectiveWeights weights, int jobs)
    : plan_(plan), names_(std::move(names)), weights_(weights), jobs_(jobs) {
  std::vector<const scenario::Scenario*> scenarios;
  for (const batch::RunSpec& r : plan_.runs) scenarios.push_back(&r.scenario);
  models_.prepare(scenarios);
}

SetScore Evaluator::evaluate(const std::vector<double>& gains) const {
  const std::size_t n = plan_.runs.size();
  std::vector<double> cost(n, 0.0);
  std::vector<run::Metrics> metrics(n);
  std::vector<char> failed(n, 0);
  std::vector<RunScore> per_run(n);
  batch::parallel_for(n, jobs_, [&](std::size_t i) {
    scenario::Scenario s = plan_.runs[i].scenario;
    for (std::size_t g = 0; g < gains.size() && g < names_.size(); ++g)
      s.controller.gains[names_[g]] = gains[g];
    const run::RunResult r = models_.run(s);
    cost[i] = run_cost(r, weights_);
    metrics[i] = r.metrics;
    failed[i] = r.status != run::RunStatus::kOk;
    per_run[i] = {run_label(plan_.runs[i]),       run::to_string(r.status),        r.cause, cost[i],
                  r.metrics.rms_position_error_m, r.metrics.final_position_error_m};
  });
  // means in run order: the same sums whatever the thread count
  SetScore out;
  out.runs = n;
  out.per_run = std::move(per_run);
  for (std::size_t i = 0; i < n; ++i) {
    const run::Metrics& m = metrics[i];
    out.objective += cost[i];
    out.failed += failed[i];
    out.rms_position_error_m += finite_or_zero(m.rms_position_error_m);
    out.rms_heading_error_rad += finite_or_zero(m.rms_heading_error_rad);
    out.control_energy_J += finite_or_zero(m.control_energy_J);
    out.torque_sign_changes_per_s += finite_or_zero(m.torque_sign_changes_per_s);
    out.torque_saturation_time_s += finite_or_zero(m.torque_saturation_time_s);
    out.peak_slip_ratio +=
        std::max(finite_or_zero(m.peak_slip_ratio_r), finite_or_zero(m.peak_slip_ratio_l));
  }
  if (n > 0) {
    const double k = 1.0 / static_cast<double>(n);
    for (double* v : {&out.objective, &out.rms_position_error_m, &out.rms_heading_error_rad,
                      &out.control_energy_J, &out.torque_sign_changes_per_s,
                      &out.torque_saturation_time_s, &out.peak_slip_ratio})
      *v *= k;
  }
  return out;
}

}  // namespace wheeltwin::tune
