#include "wheeltwin/batch/compare.hpp"

#include <cmath>
#include <cstdio>
#include <map>
#include <stdexcept>
#include <tuple>
#include <utility>

namespace wheeltwin::batch {

std::string compare_table(const ResultsSet& a, const ResultsSet& b, const std::string& label_a,
                          const std::string& label_b) {
  using Key = std::tuple<std::string, int, int>;
  std::map<Key, const ResultRow*> rows_b;
  for (const ResultRow& r : b.rows) rows_b.emplace(Key{r.scenario, r.point, r.sample}, &r);
  auto failed = [](const ResultsSet& s) {
    std::size_t n = 0;
    for (const ResultRow& r : s.rows) n += r.status != "ok";
    return n;
  };
  auto met = [](const ResultsSet& s) {
    std::size_t n = 0;
    for (const ResultRow& r : s.rows) n += r.expectations_met;
    return n;
  };
  auto percent = [](std::size_t n, std::size_t of) { return of > 0 ? 100.0 * n / of : 0.0; };

  // sums over pairs ok on both sides, per metric in A's order
  std::vector<std::string> names;
  std::map<std::string, std::tuple<double, double, int>> sums;
  std::size_t paired = 0, paired_met_a = 0, paired_met_b = 0;
  for (const ResultRow& ra : a.rows) {
    const auto it = rows_b.find(Key{ra.scenario, ra.point, ra.sample});
    if (it == rows_b.end()) continue;
    ++paired;
    const ResultRow& rb = *it->second;
    paired_met_a += ra.expectations_met;
    paired_met_b += rb.expectations_met;
    if (ra.status != "ok" || rb.status != "ok") continue;
    for (const auto& [name, va] : ra.metrics) {
      for (const auto& [name_b, vb] : rb.metrics) {
        if (name_b != name || !std::isfinite(va) || !std::isfinite(vb)) continue;
        auto [s, inserted] = sums.emplace(name, std::tuple<double, double, int>{0.0, 0.0, 0});
        if (inserted) names.push_back(name);
        std::get<0>(s->second) += va;
        std::get<1>(s->second) += vb;
        ++std::get<2>(s->second);
      }
    }
  }
  if (paired == 0) {
    throw std::runtime_error("compare: no run of " + label_a + " (" +
                             std::to_string(a.rows.size()) + " runs) pairs with one of " + label_b +
                             " (" + std::to_string(b.rows.size()) +
                             " runs): runs pair by (scenario name, sweep point, sample)");
  }
  std::string out;
  char line[1024];
  for (const auto& [name, set] : {std::pair{&label_a, &a}, std::pair{&label_b, &b}}) {
    std::snprintf(line, sizeof(line),
                  "%s = %s: %zu runs, %zu failed, %zu met expectations (%.1f %%)\n",
                  name == &label_a ? "A" : "B", name->c_str(), set->rows.size(), failed(*set),
                  met(*set), percent(met(*set), set->rows.size()));
    out += line;
  }
  std::snprintf(line, sizeof(line),
                "%zu runs paired by (scenario, point, sample); expectations met on the pairs: "
                "A %zu (%.1f %%), B %zu (%.1f %%)\n\n",
                paired, paired_met_a, percent(paired_met_a, paired), paired_met_b,
                percent(paired_met_b, paired));
  out += line;
  std::snprintf(line, sizeof(line), "%-30s %6s %14s %14s %14s %9s\n", "metric (mean)", "runs", "A",
                "B", "B - A", "change");
  out += line;
  for (const std::string& n : names) {
    const auto [sa, sb, count] = sums.at(n);
    const double ma = sa / count, mb = sb / count;
    char change[32];
    if (ma != 0.0)
      std::snprintf(change, sizeof(change), "%+8.1f%%", 100.0 * (mb - ma) / std::abs(ma));
    else
      std::snprintf(change, sizeof(change), "%9s", "-");
    std::snprintf(line, sizeof(line), "%-30s %6d %14.6g %14.6g %+14.6g %9s\n", n.c_str(), count, ma,
                  mb, mb - ma, change);
    out += line;
  }
  return out;
}

}  // namespace wheeltwin::batch
