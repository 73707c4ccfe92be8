#include "wheeltwin/identify/identify_report.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>

#include "wheeltwin/run/run_outputs.hpp"

namespace wheeltwin::identify {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

json number(double v) {
  return std::isfinite(v) ? json(v) : json(nullptr);
}

std::string fmt(double v, const char* f = "%.6g") {
  if (!std::isfinite(v)) return "-";
  char b[64];
  std::snprintf(b, sizeof b, f, v);
  return b;
}

const ParamResult* fitted_param(const FitResult& f, const std::string& name) {
  for (const ParamResult& p : f.params)
    if (p.def.name == name && p.identifiable) return &p;
  return nullptr;
}

json params_json(const FitResult& f, double confidence) {
  json out = json::object();
  for (const ParamResult& p : f.params) {
    json j = {{"unit", p.def.unit},
              {"key", p.def.key},
              {"nominal", p.nominal},
              {"identifiable", p.identifiable},
              {"confidence", confidence}};
    if (p.identifiable) {
      j["value"] = p.value;
      j["sd"] = number(p.sd);
      j["interval"] = {number(p.lower), number(p.upper)};
    } else {
      j["value"] = nullptr;
      j["why"] = p.why;
    }
    out[p.def.name] = j;
  }
  return out;
}

// the scenario keys of the fitted plant
std::string overlay_yaml(const FitResult& f, bool tyre) {
  std::string y =
      "# wheeltwin identify: the calibrated twin. Merge these keys into a scenario (or use\n"
      "# them as a sweep's base): plant keys as they are, road.tyre the fitted tyre file.\n";
  std::string plant;
  auto add = [&](const char* key, double v) {
    plant += std::string("  ") + key + ": " + fmt(v, "%.9g") + "\n";
  };
  if (const ParamResult* p = fitted_param(f, "occupant_mass")) add("occupant_kg", p->value);
  if (const ParamResult* p = fitted_param(f, "inertia_scale")) add("inertia_scale", p->value);
  if (const ParamResult* p = fitted_param(f, "motor_constant"))
    add("motor_constant_scale", p->value / p->nominal);
  if (const ParamResult* p = fitted_param(f, "wheel_damping")) add("wheel_damping_Nms", p->value);
  if (!plant.empty()) y += "plant:\n" + plant;
  if (tyre) y += "road:\n  tyre: tyre.yaml   # relative to this folder: give its path\n";
  return y;
}

std::string tyre_yaml(const scenario::TyreSpec& t) {
  const control::lugre::Params& l = t.lugre.longitudinal;
  std::string y = "name: " + t.name +
                  "_identified\nsource: >\n  Fitted by wheeltwin identify "
                  "from flight logs (report.html beside this file), starting from " +
                  t.name + ".\nlugre:\n";
  auto add = [&](const char* k, double v) {
    y += std::string("  ") + k + ": " + fmt(v, "%.9g") + "\n";
  };
  add("sigma0_per_m", l.sigma0_per_m);
  add("sigma1_s_per_m", l.sigma1_s_per_m);
  add("sigma2_s_per_m", l.sigma2_s_per_m);
  add("mu_c", l.mu_c);
  add("mu_s", std::max(l.mu_s, l.mu_c));
  add("v_s_mps", l.v_s_mps);
  add("sigma0_lat_per_m", t.lugre.sigma0_lat_per_m);
  add("sigma1_lat_s_per_m", t.lugre.sigma1_lat_s_per_m);
  add("sigma2_lat_s_per_m", t.lugre.sigma2_lat_s_per_m);
  add("bore_radius_m", t.bore_radius_m);
  y += "relaxation:\n";
  y += "  carcass_stiffness_N_per_m: " + fmt(t.carcass_stiffness_N_per_m, "%.9g") + "\n";
  y += "  slip_stiffness_N: " + fmt(t.slip_stiffness_N, "%.9g") + "\n";
  y += "  min_speed_mps: " + fmt(t.relaxation_min_speed_mps, "%.9g") + "\n";
  return y;
}

// one SVG panel: series of (t, y) in colours, with the axis range in text
std::string svg_panel(const std::string& title, const std::vector<double>& t,
                      const std::vector<std::vector<double>>& series,
                      const std::vector<std::string>& colours) {
  const double W = 300, H = 120, L = 40, B = 18;
  double y0 = INFINITY, y1 = -INFINITY;
  for (const auto& s : series)
    for (double v : s)
      if (std::isfinite(v)) y0 = std::min(y0, v), y1 = std::max(y1, v);
  if (!(y1 > y0)) y0 -= 1e-3, y1 += 1e-3;
  const double t0 = t.empty() ? 0 : t.front(), t1 = t.empty() ? 1 : std::max(t.back(), t0 + 1e-9);
  std::string out = "<svg width=\"" + fmt(W + L) + "\" height=\"" + fmt(H + B) +
                    "\" xmlns=\"http://www.w3.org/2000/svg\"><rect x=\"" + fmt(L) +
                    "\" y=\"0\" width=\"" + fmt(W) + "\" height=\"" + fmt(H) +
                    "\" fill=\"none\" stroke=\"#999\"/>";
  out += "<text x=\"" + fmt(L + 4) + "\" y=\"12\" font-size=\"10\">" + title + "</text>";
  out += "<text x=\"0\" y=\"10\" font-size=\"9\">" + fmt(y1, "%.3g") + "</text><text x=\"0\" y=\"" +
         fmt(H) + "\" font-size=\"9\">" + fmt(y0, "%.3g") + "</text>";
  out += "<text x=\"" + fmt(L) + "\" y=\"" + fmt(H + 14) +
         "\" font-size=\"9\">t = " + fmt(t0, "%.1f") + " s</text><text x=\"" + fmt(L + W - 50) +
         "\" y=\"" + fmt(H + 14) + "\" font-size=\"9\">" + fmt(t1, "%.1f") + " s</text>";
  for (std::size_t k = 0; k < series.size(); ++k) {
    out += "<polyline fill=\"none\" stroke-width=\"1.2\" stroke=\"" + colours[k] + "\" points=\"";
    for (std::size_t i = 0; i < t.size() && i < series[k].size(); ++i) {
      if (!std::isfinite(series[k][i])) continue;
      out += fmt(L + W * (t[i] - t0) / (t1 - t0), "%.1f") + "," +
             fmt(H - H * (series[k][i] - y0) / (y1 - y0), "%.1f") + " ";
    }
    out += "\"/>";
  }
  return out + "</svg>";
}

std::string html_escape(const std::string& s) {
  std::string o;
  for (char c : s) {
    if (c == '<')
      o += "&lt;";
    else if (c == '>')
      o += "&gt;";
    else if (c == '&')
      o += "&amp;";
    else
      o += c;
  }
  return o;
}

}  // namespace

void write_identify_outputs(const fs::path& dir, const FitResult& f,
                            const std::vector<FitLog>& logs, const ReportContext& c) {
  fs::create_directories(dir);
  const double conf = c.options.confidence;
  // params.json and the overlay
  bool tyre = false;
  scenario::TyreSpec t = c.tyre ? *c.tyre : scenario::TyreSpec{};
  for (const ParamResult& p : f.params) {
    if (!p.identifiable) continue;
    if (p.def.name == "mu_s") t.lugre.longitudinal.mu_s = p.value, tyre = true;
    if (p.def.name == "mu_c") t.lugre.longitudinal.mu_c = p.value, tyre = true;
    if (p.def.name == "v_s") t.lugre.longitudinal.v_s_mps = p.value, tyre = true;
    if (p.def.name == "sigma0") {
      t.lugre.sigma0_lat_per_m *= p.value / t.lugre.longitudinal.sigma0_per_m;
      t.lugre.longitudinal.sigma0_per_m = p.value;
      tyre = true;
    }
  }
  tyre = tyre && c.tyre != nullptr;
  json derived = json::object();
  for (const Derived& d : c.derived) {
    derived[d.name] = {{"unit", d.unit},
                       {"nominal", number(d.nominal)},
                       {"value", number(d.value)},
                       {"sd", number(d.sd)},
                       {"interval", {number(d.lower), number(d.upper)}}};
  }
  json params = {{"params", params_json(f, conf)}, {"derived", derived}, {"logs", c.logs}};
  run::write_file_atomic(dir / "params.json", params.dump(2) + "\n");
  run::write_file_atomic(dir / "overlay.yaml", overlay_yaml(f, tyre));
  if (tyre) run::write_file_atomic(dir / "tyre.yaml", tyre_yaml(t));

  // report.json
  json rep = params;
  rep["options"] = {{"segment_s", c.options.segment_s},
                    {"stride", c.options.stride},
                    {"warmup_s", c.options.warmup_s},
                    {"threads", c.options.threads},
                    {"confidence", conf},
                    {"rank_tolerance", c.options.rank_tolerance}};
  rep["fit"] = {{"cost_initial", f.cost_initial},
                {"cost_final", f.cost_final},
                {"iterations", f.iterations},
                {"converged", f.converged},
                {"termination", f.termination},
                {"residuals", f.residuals},
                {"residual_sigma", f.residual_sigma},
                {"autocorrelation", f.autocorrelation},
                {"variance_inflation", f.variance_inflation},
                {"singular_values_relative", f.singular_values},
                {"wall_s", f.wall_s}};
  json ch = json::object();
  for (int k = 0; k < kResidualChannels; ++k)
    ch[kResidualNames[k]] = {{"scale", f.scales[k]},
                             {"rms_nominal", number(f.rms_nominal[k])},
                             {"rms_fitted", number(f.rms_fitted[k])}};
  rep["channels"] = ch;
  std::vector<std::string> ident;
  for (const ParamResult& p : f.params)
    if (p.identifiable) ident.push_back(p.def.name);
  json corr = json::array();
  for (Eigen::Index a = 0; a < f.correlation.rows(); ++a) {
    json row = json::array();
    for (Eigen::Index b = 0; b < f.correlation.cols(); ++b)
      row.push_back(number(f.correlation(a, b)));
    corr.push_back(row);
  }
  rep["correlation"] = {{"params", ident}, {"matrix", corr}};
  json segs = json::array();
  for (const SegmentTrace& s : f.segments) {
    const FitLog& l = logs[s.seg.log];
    const int tc = l.data.channel("t_s");
    segs.push_back({{"log", l.name},
                    {"t0_s", l.data.at(s.seg.k0, tc)},
                    {"t1_s", l.data.at(s.seg.k1 - 1, tc)},
                    {"pos_rms_nominal_m", number(s.pos_rms_nominal_m)},
                    {"pos_rms_fitted_m", number(s.pos_rms_fitted_m)}});
  }
  rep["segments"] = segs;
  json ho = json::array();
  double hn = 0, hf = 0;
  long hc = 0;
  for (const HoldoutSegment& h : c.holdout) {
    ho.push_back({{"log", h.log},
                  {"t0_s", h.t0_s},
                  {"t1_s", h.t1_s},
                  {"pos_rms_nominal_m", number(h.pos_rms_nominal_m)},
                  {"pos_rms_fitted_m", number(h.pos_rms_fitted_m)}});
    if (std::isfinite(h.pos_rms_nominal_m) && std::isfinite(h.pos_rms_fitted_m)) {
      hn += h.pos_rms_nominal_m * h.pos_rms_nominal_m;
      hf += h.pos_rms_fitted_m * h.pos_rms_fitted_m;
      ++hc;
    }
  }
  const double hold_n = hc ? std::sqrt(hn / hc) : NAN, hold_f = hc ? std::sqrt(hf / hc) : NAN;
  rep["holdout"] = {{"logs", c.holdout_logs},
                    {"segment_s", c.holdout_segment_s},
                    {"segments", ho},
                    {"pos_rms_nominal_m", number(hold_n)},
                    {"pos_rms_fitted_m", number(hold_f)},
                    {"improvement", number(hold_n / hold_f)}};
  std::vector<std::string> warn = f.warnings;
  for (const FitLog& l : logs) warn.insert(warn.end(), l.warnings.begin(), l.warnings.end());
  rep["warnings"] = warn;
  run::write_file_atomic(dir / "report.json",
                         rep.dump(2, ' ', false, json::error_handler_t::replace) + "\n");

  // report.html
  std::string h =
      "<!DOCTYPE html><html><head><meta charset=\"utf-8\"><title>wheeltwin identify</title>"
      "<style>body{font-family:sans-serif;max-width:1100px;margin:auto}table{border-collapse:"
      "collapse}td,th{border:1px solid #ccc;padding:3px 8px;text-align:right}"
      ".seg{display:inline-block;margin:4px}</style></head><body><h1>Calibration of the twin "
      "from flight logs</h1>";
  h += "<p>Logs: " + html_escape([&] {
         std::string s;
         for (const std::string& l : c.logs) s += (s.empty() ? "" : ", ") + l;
         return s;
       }()) +
       ". Multiple shooting over " + std::to_string(f.segments.size()) + " segments of " +
       fmt(c.options.segment_s) + " s (each replayed open loop from its logged state), " +
       std::to_string(f.residuals) + " residuals, " + std::to_string(f.iterations) +
       " iterations, " + fmt(f.wall_s, "%.1f") + " s. " + html_escape(f.termination) + "</p>";
  h += "<h2>Parameters</h2><table><tr><th>parameter</th><th>nominal</th><th>fitted</th><th>sd</th>"
       "<th>" +
       fmt(100 * conf, "%.0f") + " % interval</th><th>unit</th><th>key</th></tr>";
  for (const ParamResult& p : f.params) {
    h += "<tr><td style=\"text-align:left\">" + p.def.name + "</td><td>" + fmt(p.nominal) + "</td>";
    if (p.identifiable) {
      h += "<td>" + fmt(p.value) + "</td><td>" + fmt(p.sd, "%.3g") + "</td><td>[" + fmt(p.lower) +
           ", " + fmt(p.upper) + "]</td>";
    } else {
      h += "<td colspan=\"3\" style=\"text-align:left\">not identifiable: " + html_escape(p.why) +
           "</td>";
    }
    h += "<td>" + p.def.unit + "</td><td style=\"text-align:left\">" + p.def.key + "</td></tr>";
  }
  for (const Derived& d : c.derived)
    h += "<tr><td style=\"text-align:left\">" + d.name + " (derived)</td><td>" + fmt(d.nominal) +
         "</td><td>" + fmt(d.value) + "</td><td>" + fmt(d.sd, "%.3g") + "</td><td>[" +
         fmt(d.lower) + ", " + fmt(d.upper) + "]</td><td>" + d.unit + "</td><td></td></tr>";
  h +=
      "</table><p>Intervals: the covariance sigma^2 (J<sup>T</sup>J)<sup>-1</sup> at the solution, "
      "sigma^2 the residual variance (" +
      fmt(f.residual_sigma, "%.3g") +
      "^2 in noise-scale units), inflated by (1 + rho)/(1 - rho) = " +
      fmt(f.variance_inflation, "%.3g") +
      " for the residuals' lag-1 autocorrelation rho = " + fmt(f.autocorrelation, "%.3g") +
      ". Relative singular values of the scaled Jacobian: ";
  for (double s : f.singular_values) h += fmt(s, "%.2g") + " ";
  h += "</p><h2>Residuals per channel</h2><table><tr><th>channel</th><th>noise scale</th><th>RMS "
       "nominal</th><th>RMS fitted</th></tr>";
  for (int k = 0; k < kResidualChannels; ++k)
    h += "<tr><td style=\"text-align:left\">" + std::string(kResidualNames[k]) + "</td><td>" +
         fmt(f.scales[k], "%.3g") + "</td><td>" + fmt(f.rms_nominal[k], "%.4g") + "</td><td>" +
         fmt(f.rms_fitted[k], "%.4g") + "</td></tr>";
  h += "</table>";
  if (!c.holdout.empty()) {
    h += "<h2>Held-out logs</h2><p>RMS position error over " + fmt(c.holdout_segment_s) +
         " s segments, each replayed open loop from its logged state: nominal " +
         fmt(hold_n, "%.4g") + " m, calibrated " + fmt(hold_f, "%.4g") + " m (" +
         fmt(hold_n / hold_f, "%.3g") +
         "x).</p><table><tr><th>log</th><th>t0 [s]</th><th>t1 "
         "[s]</th><th>nominal [m]</th><th>calibrated [m]</th></tr>";
    for (const HoldoutSegment& s : c.holdout)
      h += "<tr><td style=\"text-align:left\">" + html_escape(s.log) + "</td><td>" +
           fmt(s.t0_s, "%.1f") + "</td><td>" + fmt(s.t1_s, "%.1f") + "</td><td>" +
           fmt(s.pos_rms_nominal_m, "%.4g") + "</td><td>" + fmt(s.pos_rms_fitted_m, "%.4g") +
           "</td></tr>";
    h += "</table>";
  }
  if (!warn.empty()) {
    h += "<h2>Warnings</h2><ul>";
    for (const std::string& w : warn) h += "<li>" + html_escape(w) + "</li>";
    h += "</ul>";
  }
  h += "<h2>Fit against the log, per segment</h2><p>Black: the log; grey: the nominal twin; "
       "red: the calibrated twin.</p>";
  const std::vector<std::string> col = {"#000", "#aaa", "#d22"};
  for (const SegmentTrace& s : f.segments) {
    const FitLog& l = logs[s.seg.log];
    h += "<div class=\"seg\"><b>" + html_escape(l.name) + "</b> records " +
         std::to_string(s.seg.k0) + "-" + std::to_string(s.seg.k1) + ": position RMS " +
         fmt(s.pos_rms_nominal_m, "%.3g") + " m nominal, " + fmt(s.pos_rms_fitted_m, "%.3g") +
         " m fitted<br>";
    for (int k : {3, 4, 5, 7}) {
      std::vector<double> a, b, d;
      for (std::size_t i = 0; i < s.fitted.sim.size(); ++i) {
        a.push_back(s.fitted.logged[i][k]);
        b.push_back(i < s.nominal.sim.size() ? s.nominal.sim[i][k] : NAN);
        d.push_back(s.fitted.sim[i][k]);
      }
      if (std::none_of(a.begin(), a.end(), [](double v) { return std::isfinite(v); })) continue;
      h += svg_panel(kResidualNames[k], s.fitted.t_s, {a, b, d}, col);
    }
    h += "</div>";
  }
  h += "</body></html>\n";
  run::write_file_atomic(dir / "report.html", h);
}

}  // namespace wheeltwin::identify
