#include "wheeltwin/batch/results.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <map>
#include <stdexcept>

#include "wheeltwin/common/lossless_number.hpp"
#include "wheeltwin/input/setup_error.hpp"
#include "wheeltwin/run/run_outputs.hpp"
#include "wheeltwin/run/summary_metrics.hpp"

namespace wheeltwin::batch {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// wall-clock metrics differ between identical runs: not part of the results
bool deterministic_metric(const std::string& name) {
  const run::SummaryMetric* m = run::find_summary_metric(name.c_str());
  return m == nullptr || !m->wall_clock;
}

// a csv cell: the lossless text, empty for NaN and infinities
std::string number_text(double v) {
  return std::isfinite(v) ? common::lossless_text(v) : std::string();
}

std::string csv_field(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string out = "\"";
  for (char c : s) {
    if (c == '"') out += '"';
    out += c;
  }
  return out + "\"";
}

// appends ",text" (two appends: GCC 12 warns falsely on "," + std::string)
void field(std::string& out, const std::string& text) {
  out += ',';
  out += text;
}

json num(double v) {
  return std::isfinite(v) ? json(v) : json();
}

json values_json(const Values& v) {
  json a = json::array();
  for (const auto& [k, x] : v) a.push_back(json::array({k, x}));
  return a;
}

Values values_from(const json& a) {
  Values v;
  for (const auto& e : a) v.emplace_back(e.at(0).get<std::string>(), e.at(1).get<std::string>());
  return v;
}

// value keys of all rows in order of first appearance
std::vector<std::string> value_keys(const std::vector<ResultRow>& rows) {
  std::vector<std::string> keys;
  auto add = [&keys](const Values& vals) {
    for (const auto& kv : vals)
      if (std::find(keys.begin(), keys.end(), kv.first) == keys.end()) keys.push_back(kv.first);
  };
  for (const ResultRow& r : rows) {
    add(r.sweep_values);
    add(r.sample_values);
  }
  return keys;
}

std::vector<std::string> metric_keys(const std::vector<ResultRow>& rows) {
  std::vector<std::string> keys;
  for (const ResultRow& r : rows)
    for (const auto& kv : r.metrics)
      if (std::find(keys.begin(), keys.end(), kv.first) == keys.end()) keys.push_back(kv.first);
  return keys;
}

double metric_of(const ResultRow& r, const std::string& name) {
  for (const auto& [k, v] : r.metrics)
    if (k == name) return v;
  return kNaN;
}

std::string value_of(const ResultRow& r, const std::string& key) {
  for (const Values* vals : {&r.sweep_values, &r.sample_values})
    for (const auto& [k, v] : *vals)
      if (k == key) return v;
  return "";
}

}  // namespace

ResultRow row_from_summary(const RunSpec& spec, const json& summary) {
  ResultRow row;
  row.id = spec.id;
  row.file = spec.file;
  row.scenario = spec.scenario.name;
  row.point = spec.point;
  row.sample = spec.sample;
  row.sweep_values = spec.sweep_values;
  row.sample_values = spec.sample_values;
  row.status = summary.value("status", "error");
  row.cause = summary.value("cause", "");
  const auto met = summary.find("expectations_met");
  row.expectations_met = met != summary.end() && met->is_boolean() && met->get<bool>();
  // failed_expectations from the checks themselves (summaries of older runs lack the key)
  if (const auto checks = summary.find("expectations");
      checks != summary.end() && checks->is_array()) {
    for (const json& c : *checks) {
      if (c.value("pass", true)) continue;
      row.failed_expectations +=
          (row.failed_expectations.empty() ? "" : ", ") + c.value("name", std::string("?"));
    }
  }
  if (summary.contains("metrics")) {
    for (const auto& [name, v] : summary.at("metrics").items()) {
      if (!deterministic_metric(name)) continue;
      row.metrics.emplace_back(name, v.is_number() ? v.get<double>() : kNaN);
    }
  }
  return row;
}

std::vector<PointAggregate> aggregate_points(const std::vector<ResultRow>& rows) {
  std::vector<PointAggregate> out;
  std::map<std::pair<std::string, int>, std::size_t> index;
  const std::vector<std::string> names = metric_keys(rows);
  std::vector<std::vector<int>> counts;
  for (const ResultRow& r : rows) {
    const auto key = std::make_pair(r.file, r.point);
    auto it = index.find(key);
    if (it == index.end()) {
      PointAggregate p;
      p.file = r.file;
      p.scenario = r.scenario;
      p.point = r.point;
      p.sweep_values = r.sweep_values;
      p.metric_names = names;
      p.mean.assign(names.size(), 0.0);
      p.max.assign(names.size(), -std::numeric_limits<double>::infinity());
      counts.emplace_back(names.size(), 0);
      it = index.emplace(key, out.size()).first;
      out.push_back(std::move(p));
    }
    PointAggregate& p = out[it->second];
    ++p.runs;
    if (r.status != "ok") continue;
    ++p.ok;
    p.expectations_met += r.expectations_met;
    for (std::size_t m = 0; m < names.size(); ++m) {
      const double v = metric_of(r, names[m]);
      if (!std::isfinite(v)) continue;
      p.mean[m] += v;
      p.max[m] = std::max(p.max[m], v);
      ++counts[it->second][m];
    }
  }
  for (std::size_t i = 0; i < out.size(); ++i) {
    for (std::size_t m = 0; m < names.size(); ++m) {
      const int n = counts[i][m];
      out[i].mean[m] = n > 0 ? out[i].mean[m] / n : kNaN;
      if (n == 0) out[i].max[m] = kNaN;
    }
  }
  return out;
}

std::string results_csv(const std::vector<ResultRow>& rows) {
  const auto vkeys = value_keys(rows);
  const auto mkeys = metric_keys(rows);
  std::string out = "id,file,scenario,point,sample";
  for (const auto& k : vkeys) field(out, csv_field(k));
  out += ",status,cause,expectations_met,failed_expectations";
  for (const auto& k : mkeys) field(out, k);
  out += '\n';
  for (const ResultRow& r : rows) {
    out += csv_field(r.id);
    field(out, csv_field(r.file));
    field(out, csv_field(r.scenario));
    field(out, std::to_string(r.point));
    field(out, std::to_string(r.sample));
    for (const auto& k : vkeys) field(out, csv_field(value_of(r, k)));
    field(out, r.status);
    field(out, csv_field(r.cause));
    field(out, r.expectations_met ? "true" : "false");
    field(out, csv_field(r.failed_expectations));
    for (const auto& k : mkeys) field(out, number_text(metric_of(r, k)));
    out += '\n';
  }
  return out;
}

std::string points_csv(const std::vector<PointAggregate>& points) {
  std::vector<std::string> vkeys;
  for (const auto& p : points)
    for (const auto& kv : p.sweep_values)
      if (std::find(vkeys.begin(), vkeys.end(), kv.first) == vkeys.end()) vkeys.push_back(kv.first);
  const std::vector<std::string> names =
      points.empty() ? std::vector<std::string>{} : points.front().metric_names;
  std::string out = "file,scenario,point";
  for (const auto& k : vkeys) field(out, csv_field(k));
  out += ",runs,ok,expectations_met,expectations_pass_rate";
  for (const auto& n : names) {
    field(out, "mean_" + n);
    field(out, "max_" + n);
  }
  out += '\n';
  for (const auto& p : points) {
    out += csv_field(p.file);
    field(out, csv_field(p.scenario));
    field(out, std::to_string(p.point));
    for (const auto& k : vkeys) {
      std::string v;
      for (const auto& kv : p.sweep_values)
        if (kv.first == k) v = kv.second;
      field(out, csv_field(v));
    }
    field(out, std::to_string(p.runs));
    field(out, std::to_string(p.ok));
    field(out, std::to_string(p.expectations_met));
    field(out, number_text(p.runs > 0 ? static_cast<double>(p.expectations_met) / p.runs : kNaN));
    for (std::size_t m = 0; m < names.size(); ++m) {
      field(out, number_text(p.mean[m]));
      field(out, number_text(p.max[m]));
    }
    out += '\n';
  }
  return out;
}

json results_json(const ResultsSet& set) {
  json j;
  j["format"] = "wheeltwin-batch-results/1";
  j["shard"] = {{"index", set.shard_index}, {"count", set.shard_count}};
  j["plan"] = set.plan;
  json runs = json::array();
  for (const ResultRow& r : set.rows) {
    json m = json::object();
    for (const auto& [k, v] : r.metrics) m[k] = num(v);
    runs.push_back({{"id", r.id},
                    {"file", r.file},
                    {"scenario", r.scenario},
                    {"point", r.point},
                    {"sample", r.sample},
                    {"sweep", values_json(r.sweep_values)},
                    {"sample_values", values_json(r.sample_values)},
                    {"status", r.status},
                    {"cause", r.cause},
                    {"expectations_met", r.expectations_met},
                    {"failed_expectations", r.failed_expectations},
                    {"metrics", m}});
  }
  j["runs"] = runs;
  json points = json::array();
  for (const PointAggregate& p : aggregate_points(set.rows)) {
    json mean = json::object(), max = json::object();
    for (std::size_t m = 0; m < p.metric_names.size(); ++m) {
      mean[p.metric_names[m]] = num(p.mean[m]);
      max[p.metric_names[m]] = num(p.max[m]);
    }
    points.push_back({{"file", p.file},
                      {"scenario", p.scenario},
                      {"point", p.point},
                      {"sweep", values_json(p.sweep_values)},
                      {"runs", p.runs},
                      {"ok", p.ok},
                      {"expectations_met", p.expectations_met},
                      {"mean", mean},
                      {"max", max}});
  }
  j["points"] = points;
  return j;
}

std::string check_figure_columns(const RunPlan& plan, const std::string& metric,
                                 const std::string& parameter) {
  // the metric columns of a run's row, from the summary of an empty run
  ResultRow empty = row_from_summary(RunSpec{}, run::summary_json({}, {}));
  std::vector<std::string> metrics;
  for (const auto& kv : empty.metrics) metrics.push_back(kv.first);
  std::vector<ResultRow> rows;
  for (const RunSpec& r : plan.runs) rows.push_back(row_from_summary(r, json::object()));
  std::vector<std::string> params{"point", "sample"};
  for (const std::string& k : value_keys(rows)) params.push_back(k);
  auto list = [](const std::vector<std::string>& names) {
    std::string s;
    for (const std::string& n : names) s += (s.empty() ? "" : ", ") + n;
    return s;
  };
  std::string out;
  if (std::find(metrics.begin(), metrics.end(), metric) == metrics.end())
    out = "unknown metric " + metric + " (metrics: " + list(metrics) + ")";
  if (std::find(params.begin(), params.end(), parameter) == params.end()) {
    out +=
        (out.empty() ? "" : "; ") + ("unknown parameter " + parameter +
                                     " (the batch's swept and sampled keys: " + list(params) + ")");
  }
  return out;
}

ResultsSet read_results_json(const fs::path& path) {
  std::ifstream in(path);
  if (!in) throw input::SetupError(path.string(), "cannot open results file");
  json j;
  try {
    j = json::parse(in);
  } catch (const json::exception& e) {
    throw input::SetupError(path.string(), std::string("not valid JSON: ") + e.what());
  }
  if (j.value("format", "") != "wheeltwin-batch-results/1")
    throw input::SetupError(path.string(), "not a wheeltwin batch results file");
  ResultsSet set;
  try {
    set.plan = j.at("plan").get<std::vector<std::string>>();
    set.shard_index = j.at("shard").at("index").get<int>();
    set.shard_count = j.at("shard").at("count").get<int>();
    for (const json& r : j.at("runs")) {
      ResultRow row;
      row.id = r.at("id").get<std::string>();
      row.file = r.at("file").get<std::string>();
      row.scenario = r.at("scenario").get<std::string>();
      row.point = r.at("point").get<int>();
      row.sample = r.at("sample").get<int>();
      row.sweep_values = values_from(r.at("sweep"));
      row.sample_values = values_from(r.at("sample_values"));
      row.status = r.at("status").get<std::string>();
      row.cause = r.at("cause").get<std::string>();
      row.expectations_met = r.at("expectations_met").get<bool>();
      row.failed_expectations = r.value("failed_expectations", std::string());
      for (const auto& [k, v] : r.at("metrics").items())
        row.metrics.emplace_back(k, v.is_number() ? v.get<double>() : kNaN);
      set.rows.push_back(std::move(row));
    }
  } catch (const json::exception& e) {
    throw input::SetupError(path.string(), std::string("malformed results file: ") + e.what());
  }
  return set;
}

void write_results(const fs::path& dir, const std::string& stem, const ResultsSet& set) {
  fs::create_directories(dir);
  std::string points_stem = "points";
  if (stem.rfind("results", 0) == 0) points_stem += stem.substr(7);
  run::write_file_atomic(dir / (points_stem + ".csv"), points_csv(aggregate_points(set.rows)));
  run::write_file_atomic(dir / (stem + ".csv"), results_csv(set.rows));
  run::write_file_atomic(
      dir / (stem + ".json"),
      results_json(set).dump(1, ' ', false, nlohmann::json::error_handler_t::replace) + "\n");
}

}  // namespace wheeltwin::batch
