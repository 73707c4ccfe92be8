#include "wheeltwin/batch/envelope_report.hpp"

#include <cmath>
#include <limits>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>

#include "wheeltwin/run/run_outputs.hpp"

namespace wheeltwin::batch {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

double metric(const ResultRow& r, const std::string& name) {
  for (const auto& [k, v] : r.metrics) {
    if (k == name) return v;
  }
  return kNaN;
}

// running sums of one stratum
struct Sums {
  StratumCounts c;
  double delay_sum = 0, pos_sum = 0, ct_sum = 0;
  int pos_n = 0, ct_n = 0;
};

void add(Sums& s, const ResultRow& r, const EnvelopeBounds& b) {
  StratumCounts& c = s.c;
  ++c.runs;
  if (r.status == "ok") ++c.ok;
  if (r.status == "tipped") ++c.tipped;
  if (r.status == "diverged" || r.status == "error") ++c.diverged;
  if (r.status == "limited" || r.status == "collided" || r.status == "interrupted")
    ++c.other_failed;
  const double slip = metric(r, "slip_over_0p3_s");
  if (std::isfinite(slip) && slip > b.slip_over_s) ++c.slip_over;
  const double feasible = metric(r, "reference_feasible");
  const double pos = metric(r, "max_position_error_from_3s_m");
  const double ct = metric(r, "cross_track_max_m");
  const bool ended = r.status == "ok";
  if (feasible == 1.0) {
    ++c.feasible;
    if (ended && std::isfinite(pos) && pos <= b.feasible_position_m) ++c.feasible_position_ok;
  } else {
    ++c.infeasible;
    if (ended && std::isfinite(ct) && ct <= b.infeasible_cross_track_m)
      ++c.infeasible_cross_track_ok;
  }
  const double delay = metric(r, "reference_delay_s");
  if (std::isfinite(delay)) {
    ++c.delay_reported;
    s.delay_sum += delay;
    c.delay_max_s = std::max(c.delay_max_s, delay);
  }
  if (ended && std::isfinite(pos)) {
    s.pos_sum += pos;
    ++s.pos_n;
  }
  if (ended && std::isfinite(ct)) {
    s.ct_sum += ct;
    ++s.ct_n;
  }
}

StratumCounts finish(const Sums& s) {
  StratumCounts c = s.c;
  c.delay_mean_s = c.delay_reported ? s.delay_sum / c.delay_reported : kNaN;
  if (!c.delay_reported) c.delay_max_s = kNaN;
  c.position_error_mean_m = s.pos_n ? s.pos_sum / s.pos_n : kNaN;
  c.cross_track_mean_m = s.ct_n ? s.ct_sum / s.ct_n : kNaN;
  return c;
}

std::string fmt(double v, const char* f = "%.3f") {
  if (!std::isfinite(v)) return "n/a";
  char buf[32];
  std::snprintf(buf, sizeof buf, f, v);
  return buf;
}

std::string csv_field(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string out = "\"";
  for (char ch : s) out += ch == '"' ? std::string("\"\"") : std::string(1, ch);
  return out + "\"";
}

}  // namespace

std::string stratum_of(const ResultRow& row, const std::vector<std::string>& by) {
  std::string out = row.scenario;
  for (const std::string& key : by) {
    for (const Values* vals : {&row.sweep_values, &row.sample_values}) {
      for (const auto& [k, v] : *vals) {
        if (k == key) out += " " + k + "=" + v;
      }
    }
  }
  return out;
}

std::vector<StratumCounts> classify_envelope(const std::vector<ResultRow>& rows,
                                             const std::string& label,
                                             const std::vector<std::string>& by,
                                             const EnvelopeBounds& bounds) {
  std::vector<Sums> strata;
  std::map<std::string, std::size_t> index;
  Sums all;
  all.c.label = label;
  all.c.stratum = "all";
  for (const ResultRow& r : rows) {
    const std::string key = stratum_of(r, by);
    auto it = index.find(key);
    if (it == index.end()) {
      it = index.emplace(key, strata.size()).first;
      strata.emplace_back();
      strata.back().c.label = label;
      strata.back().c.stratum = key;
    }
    add(strata[it->second], r, bounds);
    add(all, r, bounds);
  }
  std::vector<StratumCounts> out;
  for (const Sums& s : strata) out.push_back(finish(s));
  out.push_back(finish(all));
  return out;
}

void write_envelope_report(const std::vector<StratumCounts>& counts, const EnvelopeBounds& b,
                           const std::filesystem::path& dir) {
  std::ostringstream csv, md;
  nlohmann::json j = nlohmann::json::array();
  csv << "label,stratum,runs,ok,tipped,diverged,other_failed,slip_over,feasible,"
         "feasible_position_ok,infeasible,infeasible_cross_track_ok,delay_reported,delay_mean_s,"
         "delay_max_s,position_error_mean_m,cross_track_mean_m,met,tipped_pct,diverged_pct,"
         "slip_over_pct,feasible_position_missed_pct,infeasible_cross_track_missed_pct,row_label\n";
  md << "Bounds: |slip| > 0.3 m/s for at most " << fmt(b.slip_over_s, "%.2f")
     << " s; feasible references: position error from 3 s <= " << fmt(b.feasible_position_m, "%.2f")
     << " m; others: cross-track error <= " << fmt(b.infeasible_cross_track_m, "%.2f")
     << " m.\n\n| batch | stratum | runs | tipped | diverged | other failed | slip > 0.3 m/s "
        "> bound | feasible (pos. ok) | infeasible (path ok) | delay mean / max [s] | mean pos. "
        "err. from 3 s [m] | mean max cross-track [m] | met |\n"
        "|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (const StratumCounts& c : counts) {
    const auto pct = [&](int n) { return c.runs ? 100.0 * n / c.runs : 0.0; };
    csv << csv_field(c.label) << ',' << csv_field(c.stratum) << ',' << c.runs << ',' << c.ok << ','
        << c.tipped << ',' << c.diverged << ',' << c.other_failed << ',' << c.slip_over << ','
        << c.feasible << ',' << c.feasible_position_ok << ',' << c.infeasible << ','
        << c.infeasible_cross_track_ok << ',' << c.delay_reported << ',' << fmt(c.delay_mean_s)
        << ',' << fmt(c.delay_max_s) << ',' << fmt(c.position_error_mean_m) << ','
        << fmt(c.cross_track_mean_m) << ',' << (c.met() ? 1 : 0) << ','
        << fmt(pct(c.tipped), "%.1f") << ',' << fmt(pct(c.diverged), "%.1f") << ','
        << fmt(pct(c.slip_over), "%.1f") << ','
        << fmt(pct(c.feasible - c.feasible_position_ok), "%.1f") << ','
        << fmt(pct(c.infeasible - c.infeasible_cross_track_ok), "%.1f") << ','
        << csv_field(c.label.empty() ? c.stratum : c.label + ": " + c.stratum) << '\n';
    md << "| " << c.label << " | " << c.stratum << " | " << c.runs << " | " << c.tipped << " | "
       << c.diverged << " | " << c.other_failed << " | " << c.slip_over << " | " << c.feasible
       << " (" << c.feasible_position_ok << ") | " << c.infeasible << " ("
       << c.infeasible_cross_track_ok << ") | "
       << (c.delay_reported ? fmt(c.delay_mean_s, "%.2f") + " / " + fmt(c.delay_max_s, "%.2f")
                            : std::string("not reported"))
       << " | " << fmt(c.position_error_mean_m) << " | " << fmt(c.cross_track_mean_m) << " | "
       << (c.met() ? "yes" : "no") << " |\n";
    j.push_back({{"label", c.label},
                 {"stratum", c.stratum},
                 {"runs", c.runs},
                 {"ok", c.ok},
                 {"tipped", c.tipped},
                 {"diverged", c.diverged},
                 {"other_failed", c.other_failed},
                 {"slip_over", c.slip_over},
                 {"feasible", c.feasible},
                 {"feasible_position_ok", c.feasible_position_ok},
                 {"infeasible", c.infeasible},
                 {"infeasible_cross_track_ok", c.infeasible_cross_track_ok},
                 {"delay_reported", c.delay_reported},
                 {"delay_mean_s", std::isfinite(c.delay_mean_s) ? nlohmann::json(c.delay_mean_s)
                                                                : nlohmann::json()},
                 {"delay_max_s",
                  std::isfinite(c.delay_max_s) ? nlohmann::json(c.delay_max_s) : nlohmann::json()},
                 {"met", c.met()}});
  }
  run::write_file_atomic(dir / "envelope.csv", csv.str());
  run::write_file_atomic(dir / "envelope.md", md.str());
  run::write_file_atomic(dir / "envelope.json", j.dump(2) + "\n");
}

}  // namespace wheeltwin::batch
