#include "batch/compare.hpp"

#include <cmath>
#include <cstdio>
#include <map>
#include <tuple>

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

  // sums over pairs ok on both sides, per metric in A's order
  std::vector<std::string> names;
  std::map<std::string, std::tuple<double, double, int>> sums;
  std::size_t paired = 0;
  for (const ResultRow& ra : a.rows) {
    const auto it = rows_b.find(Key{ra.scenario, ra.point, ra.sample});
    if (it == rows_b.end()) continue;
    ++paired;
    const ResultRow& rb = *it->second;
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
  std::string out;
  char line[512];
  std::snprintf(line, sizeof(line), "A = %s: %zu runs, %zu failed\nB = %s: %zu runs, %zu failed\n",
                label_a.c_str(), a.rows.size(), failed(a), label_b.c_str(), b.rows.size(),
                failed(b));
  out += line;
  std::snprintf(line, sizeof(line), "%zu runs paired by (scenario, point, sample)\n\n", paired);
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
