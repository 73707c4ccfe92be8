#include "wheeltwin/render/figures.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <functional>
#include <limits>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <vector>

#include "scene_decor.hpp"
#include "wheeltwin/common/child_process.hpp"
#include "wheeltwin/common/timeseries_column_names.hpp"
#include "wheeltwin/render/csv_table.hpp"
#include "wheeltwin/render/run_record.hpp"

namespace wheeltwin::render {

namespace {

namespace column = common::column;

constexpr double kRadToDeg = 57.29577951308232;
// run colours of the figures: the Okabe-Ito palette, as in the videos
constexpr std::array<const char*, 6> kPalette = {"#0072B2", "#E69F00", "#009E73",
                                                 "#CC79A7", "#56B4E9", "#D55E00"};
constexpr const char* kReferenceColour = "#000000";

// a gnuplot single-quoted string
std::string quoted(const std::string& text) {
  std::string out = "'";
  for (char c : text) out += c == '\'' ? std::string("''") : std::string(1, c);
  return out + "'";
}

// gnuplot's value of a named column
std::string gp_column(const std::string& name) {
  return "column(\"" + name + "\")";
}

// `using` clause of two named columns
std::string cols(const std::string& x, const std::string& y) {
  return "using (" + gp_column(x) + "):(" + gp_column(y) + ")";
}

// the header every script starts with
std::string preamble() {
  return "# paths are relative to this script's folder: cd there, then run gnuplot on it\n"
         "set datafile separator ','\nset datafile columnheaders\nset grid\nset key top right\n";
}

// one figure written twice, as NAME.png and NAME.pdf, by running `body` once per terminal
std::string figure(const std::string& name, const std::string& body) {
  std::ostringstream s;
  s << "do for [ext in 'png pdf'] {\n"
    << "  if (ext eq 'png') { set terminal pngcairo size " << kFigureWidth_px << ","
    << kFigureHeight_px << " enhanced font 'sans,11' } else { set terminal pdfcairo size 9in,6in "
    << "enhanced font 'sans,9' }\n"
    << "  set output " << quoted(name + ".") << ".ext\n"
    << body << "  unset output\n}\n";
  return s.str();
}

// gnuplot colour of a road condition, the videos' scale
std::string theta_rgb(double theta) {
  const Rgba c = theta_colour(theta);
  char text[16];
  std::snprintf(text, sizeof text, "#%02x%02x%02x", static_cast<int>(std::lround(255 * c[0])),
                static_cast<int>(std::lround(255 * c[1])),
                static_cast<int>(std::lround(255 * c[2])));
  return text;
}

// a closed polygon object drawn behind the data
std::string polygon(int tag, const std::vector<double>& xy, const std::string& fill, double alpha,
                    bool border) {
  std::ostringstream s;
  s << "set object " << tag << " polygon from ";
  for (std::size_t i = 0; i + 1 < xy.size(); i += 2) s << xy[i] << "," << xy[i + 1] << " to ";
  s << xy[0] << "," << xy[1] << " fc rgb '" << fill << "' fs transparent solid " << alpha
    << (border ? " border lc rgb '#333333'" : " noborder") << " behind\n";
  return s.str();
}

// the road of a run as polygon objects and key entries: base theta in the key, patches by
// theta, ramps and obstacles by their footprints
std::string road_layers(const RunRecord& rec, std::string& keys) {
  std::ostringstream s;
  // the base road fills the plot
  s << "set object 99 rectangle from graph 0,0 to graph 1,1 fc rgb '" << theta_rgb(rec.base_theta)
    << "' fs solid 0.75 noborder behind\n";
  int tag = 100;
  for (const auto& p : rec.patches) s << polygon(tag++, p.xy_m, theta_rgb(p.theta), 0.75, false);
  for (const auto& r : rec.ramps) s << polygon(tag++, r.xy_m, "#9e9480", 0.8, true);
  for (const auto& o : rec.obstacles) s << polygon(tag++, o.xy_m, "#5c544d", 0.9, true);
  std::ostringstream k;
  for (double theta : road_theta_values(rec.base_theta, rec.patches)) {
    char label[64];
    std::snprintf(label, sizeof label, "road theta %g%s", theta,
                  theta == rec.base_theta ? " (base)" : "");
    k << ", keyentry w boxes fc rgb '" << theta_rgb(theta) << "' fs solid 0.75 t " << quoted(label);
  }
  if (!rec.ramps.empty()) k << ", keyentry w boxes fc rgb '#9e9480' fs solid 0.8 t 'ramp'";
  if (!rec.obstacles.empty()) k << ", keyentry w boxes fc rgb '#5c544d' fs solid 0.9 t 'obstacle'";
  keys = k.str();
  return s.str();
}

// x and y ranges around the traces of C and C_r of `table` and the ramps and obstacles of
// `rec`, padded by a chair's size (patches, which may be far larger, are clipped to them)
std::string xy_ranges(const std::vector<const CsvTable*>& tables, const RunRecord& rec) {
  constexpr double kPad_m = 1.0;
  double x0 = 1e300, x1 = -1e300, y0 = 1e300, y1 = -1e300;
  const auto add = [&](double x, double y) {
    if (!std::isfinite(x) || !std::isfinite(y)) return;
    x0 = std::min(x0, x);
    x1 = std::max(x1, x);
    y0 = std::min(y0, y);
    y1 = std::max(y1, y);
  };
  for (const CsvTable* t : tables) {
    const int cx = t->find(column::x_m), cy = t->find(column::y_m), rx = t->find(column::ref_x_m),
              ry = t->find(column::ref_y_m);
    for (std::size_t i = 0; i < t->rows(); ++i) {
      add(t->at(i, cx), t->at(i, cy));
      add(t->at(i, rx), t->at(i, ry));
    }
  }
  for (const auto* list : {&rec.ramps, &rec.obstacles})
    for (const auto& o : *list)
      for (std::size_t k = 0; k + 1 < o.xy_m.size(); k += 2) add(o.xy_m[k], o.xy_m[k + 1]);
  if (x0 > x1) return "";
  std::ostringstream s;
  s << "  set xrange [" << x0 - kPad_m << ":" << x1 + kPad_m << "]\n  set yrange [" << y0 - kPad_m
    << ":" << y1 + kPad_m << "]\n";
  return s.str();
}

// the title of a run's figures: scenario and law
std::string run_title(const RunRecord& rec) {
  const std::string scenario = rec.scenario.empty() ? rec.dir.filename().string() : rec.scenario;
  return rec.controller.empty() ? scenario : scenario + " - " + rec.controller;
}

// reads summary.json and road.json of a run (for titles and the road); timeseries columns
// are checked separately
bool load_meta(const std::filesystem::path& dir, RunRecord& rec) {
  rec.dir = dir;
  std::ifstream in(dir / "summary.json");
  const nlohmann::json s = nlohmann::json::parse(in, nullptr, false);
  if (s.is_object()) {
    if (s.contains("controller") && s["controller"].is_string()) rec.controller = s["controller"];
    if (s.contains("scenario") && s["scenario"].is_object() && s["scenario"].contains("name") &&
        s["scenario"]["name"].is_string())
      rec.scenario = s["scenario"]["name"];
  }
  RunRecord full;
  std::string error;
  if (std::filesystem::exists(dir / "replay.csv") && load_run(dir, full, error)) {
    rec.base_theta = full.base_theta;
    rec.patches = std::move(full.patches);
    rec.ramps = std::move(full.ramps);
    rec.obstacles = std::move(full.obstacles);
  }
  return true;
}

// first missing column of `needed` in a csv header, empty when all are there
bool check_columns(const std::filesystem::path& csv, const std::vector<std::string>& needed,
                   CsvTable& table, std::string& error) {
  if (!read_csv(csv, table, error)) return false;
  for (const auto& c : needed) {
    if (table.find(c) < 0) {
      error = csv.string() + ": missing column " + c;
      return false;
    }
  }
  if (table.rows() == 0) {
    error = csv.string() + ": no data rows";
    return false;
  }
  return true;
}

// writes the script into `folder` and runs gnuplot on it there (its paths are relative)
Result run_script(const std::filesystem::path& folder, const std::string& script_name,
                  const std::string& text, const std::string& gnuplot,
                  const std::vector<std::string>& figures) {
  const auto script = folder / script_name;
  {
    std::ofstream out(script);
    out << text;
    if (!out) return Result::failure(script.string() + ": cannot be written");
  }
  const auto exe = common::find_executable(gnuplot);
  if (exe.empty()) {
    return Result::failure("figures: '" + gnuplot +
                           "' not found on PATH: install Debian's gnuplot-nox (scripts/setup.sh)");
  }
  std::string error;
  if (!common::run_program({std::filesystem::absolute(exe).string(), script_name}, error,
                           std::filesystem::absolute(folder)))
    return Result::failure("figures: " + error + " (script " + script.string() + ")");
  Result r;
  for (const auto& name : figures) {
    for (const char* ext : {".png", ".pdf"}) {
      const auto file = folder / (name + ext);
      if (!std::filesystem::exists(file))
        return Result::failure("figures: gnuplot wrote no " + file.string());
      r.files.push_back(file);
    }
  }
  r.files.push_back(script);
  return r;
}

// a figure name without its extension
std::string stem(const std::filesystem::path& p) {
  return p.stem().string();
}

// the key-value column of a heading [deg] from a column [rad]
std::string degrees(const std::string& col) {
  std::string out = "(";
  out += gp_column(col);
  out += "*" + std::to_string(kRadToDeg) + ")";
  return out;
}

}  // namespace

std::string unit_of_column(const std::string& name) {
  static const std::vector<std::pair<std::string, std::string>> units = {
      {"_mps3", "m/s^3"}, {"_mps2", "m/s^2"}, {"_radps", "rad/s"}, {"_mps", "m/s"}, {"_Nm", "N m"},
      {"_1pm", "1/m"},    {"_deg", "deg"},    {"_rad", "rad"},     {"_pct", "%"},   {"_hz", "Hz"},
      {"_Hz", "Hz"},      {"_J", "J"},        {"_W", "W"},         {"_N", "N"},     {"_kg", "kg"},
      {"_ms", "ms"},      {"_s", "s"},        {"_m", "m"}};
  for (const auto& [suffix, unit] : units) {
    if (name.size() > suffix.size() &&
        name.compare(name.size() - suffix.size(), suffix.size(), suffix) == 0)
      return unit;
  }
  return "-";
}

Result render_figures(const std::filesystem::path& run_dir, const std::string& gnuplot) {
  const auto csv = run_dir / "timeseries.csv";
  const std::vector<std::string> needed = {
      column::t_s,       column::x_m,        column::y_m,         column::th_rad,
      column::ref_x_m,   column::ref_y_m,    column::ref_th_rad,  column::e_x_m,
      column::e_y_m,     column::e_th_rad,   column::pos_err_m,   column::v_mps,
      column::ref_v_mps, column::w_radps,    column::ref_w_radps, column::tau_r_Nm,
      column::tau_l_Nm,  column::slip_r_mps, column::slip_l_mps,  column::fn_r_N,
      column::fn_l_N};
  CsvTable table;
  std::string error;
  if (!check_columns(csv, needed, table, error)) return Result::failure("figures: " + error);
  RunRecord rec;
  load_meta(run_dir, rec);
  const std::string title = run_title(rec);
  const std::string data = quoted("timeseries.csv");
  std::ostringstream s;
  s << preamble();

  // tracking errors vs time (figs. 4.3, 5.3): the controller's error of P, and C's apart
  std::ostringstream errors;
  errors << "  set multiplot layout 2,1 title " << quoted("Tracking errors: " + title)
         << " noenhanced\n"
         << "  set key outside right top\n  set rmargin at screen 0.80\n"
         << "  set ylabel 'error [m]'\n  unset xlabel\n"
         << "  plot " << data << " " << cols(column::t_s, column::e_x_m)
         << " w l lw 2 t 'e_x of P', '' " << cols(column::t_s, column::e_y_m)
         << " w l lw 2 t 'e_y of P', '' "
         << "using (" + gp_column(column::t_s) + "):(sqrt(" + gp_column(column::e_x_m) + "**2+" +
                gp_column(column::e_y_m) +
                "**2)) w l lw 2 "
                "t '|e_P| = |P_r - P|', '' "
         << cols(column::t_s, column::pos_err_m) << " w l lw 1.5 dt 2 t '|C_r - C|'\n"
         << "  set xlabel 'time [s]'\n  set ylabel 'heading error [deg]'\n"
         << "  plot " << data
         << " using (" + gp_column(column::t_s) + "):" << degrees(column::e_th_rad)
         << " w l lw 2 t 'e_{/Symbol q}'\n"
         << "  unset multiplot\n  set rmargin -1\n";
  s << figure("fig_errors", errors.str());

  // speed errors and wheel torques vs time
  std::ostringstream speeds;
  speeds << "  set multiplot layout 3,1 title "
         << quoted("Speed errors and wheel torques: " + title)
         << " noenhanced\n  set key outside right top\n  set rmargin at screen 0.80\n"
         << "  unset xlabel\n  set ylabel 'v_r - v [m/s]'\n"
         << "  plot " << data
         << " using (" + gp_column(column::t_s) + "):(" + gp_column(column::ref_v_mps) + "-" +
                gp_column(column::v_mps) +
                ") w l lw 2 t "
                "'linear speed error'\n"
         << "  set ylabel '{/Symbol w}_r - {/Symbol w} [deg/s]'\n"
         << "  plot " << data
         << " using (" + gp_column(column::t_s) + "):((" + gp_column(column::ref_w_radps) + "-" +
                gp_column(column::w_radps) + ")*"
         << kRadToDeg << ") w l lw 2 t 'yaw rate error'\n"
         << "  set xlabel 'time [s]'\n  set ylabel 'torque [N m]'\n"
         << "  plot " << data << " " << cols(column::t_s, column::tau_r_Nm)
         << " w l lw 2 t '{/Symbol t}_r', '' " << cols(column::t_s, column::tau_l_Nm)
         << " w l lw 2 t '{/Symbol t}_l'\n"
         << "  unset multiplot\n  set rmargin -1\n";
  s << figure("fig_speeds_torques", speeds.str());

  // xy traces with start postures (fig. 4.2) over the road: arrows 0.5 m along the headings
  const int cx = table.find(column::x_m), cy = table.find(column::y_m),
            cth = table.find(column::th_rad);
  const int rx = table.find(column::ref_x_m), ry = table.find(column::ref_y_m),
            rth = table.find(column::ref_th_rad);
  const auto arrow = [&](int tag, int x, int y, int th, const char* colour) {
    std::ostringstream a;
    a << "  set arrow " << tag << " from " << table.at(0, x) << "," << table.at(0, y) << " rto "
      << 0.5 * std::cos(table.at(0, th)) << "," << 0.5 * std::sin(table.at(0, th))
      << " lw 3 lc rgb '" << colour << "' head filled front\n";
    return a.str();
  };
  std::string road_keys;
  const std::string road = road_layers(rec, road_keys);
  std::ostringstream xy;
  xy << "  set title " << quoted("Trajectories of C (arrows: start postures): " + title)
     << " noenhanced\n  set size ratio -1\n  set key outside right top\n"
     << "  set xlabel 'x [m]'\n  set ylabel 'y [m]'\n"
     << xy_ranges({&table}, rec) << arrow(1, cx, cy, cth, kPalette[0])
     << arrow(2, rx, ry, rth, kReferenceColour) << "  plot " << data << " "
     << cols(column::x_m, column::y_m) << " w l lw 2 lc rgb '" << kPalette[0] << "' t 'actual', '' "
     << cols(column::ref_x_m, column::ref_y_m) << " w l lw 2 dt 2 lc rgb '" << kReferenceColour
     << "' t 'reference'" << road_keys << "\n"
     << "  unset arrow\n  set size noratio\n  unset title\n  set autoscale\n";
  s << road << figure("fig_xy", xy.str()) << "unset object\n";

  // slip speeds and normal loads per wheel
  std::ostringstream slip;
  slip << "  set multiplot layout 2,1 title " << quoted("Slip speeds and normal loads: " + title)
       << " noenhanced\n  set key outside right top\n  set rmargin at screen 0.80\n"
       << "  unset xlabel\n  set ylabel 'slip speed [m/s]'\n"
       << "  plot " << data << " " << cols(column::t_s, column::slip_r_mps)
       << " w l lw 2 t 'right', '' " << cols(column::t_s, column::slip_l_mps)
       << " w l lw 2 t 'left'\n"
       << "  set xlabel 'time [s]'\n  set ylabel 'normal load [N]'\n"
       << "  plot " << data << " " << cols(column::t_s, column::fn_r_N)
       << " w l lw 2 t 'right', '' " << cols(column::t_s, column::fn_l_N) << " w l lw 2 t 'left'\n"
       << "  unset multiplot\n  set rmargin -1\n";
  s << figure("fig_slip_loads", slip.str());

  // the EKF's estimates against the truth, when the controller ran it (the est_* columns)
  std::vector<std::string> names = {"fig_errors", "fig_speeds_torques", "fig_xy", "fig_slip_loads"};
  if (table.find("est_v_mps") >= 0) {
    const auto pair = [&](const char* truth, const char* est, const char* label) {
      std::ostringstream p;
      p << data << " " << cols("t_s", truth) << " w l lw 2 t 'true " << label << "', '' "
        << cols("t_s", est) << " w l lw 1.5 dt 2 t 'estimated " << label << "'";
      return p.str();
    };
    // each panel's y range from the truth (a quarter of its span on either side), so that a
    // breakdown's spike of the estimate leaves the true curve readable
    const auto truth_range = [&](const char* a, const char* b) {
      std::ostringstream r;
      r << "  set autoscale y\n  stats " << data << " using (column(\"" << a << "\")) nooutput\n"
        << "  lo = STATS_min\n  hi = STATS_max\n"
        << "  stats " << data << " using (column(\"" << b << "\")) nooutput\n"
        << "  lo = STATS_min < lo ? STATS_min : lo\n  hi = STATS_max > hi ? STATS_max : hi\n"
        << "  pad = 0.25 * (hi - lo) + 1e-3 * (abs(hi) + abs(lo)) + 1e-6\n"
        << "  set yrange [lo - pad : hi + pad]\n";
      return r.str();
    };
    std::ostringstream est;
    est << "  set multiplot layout 5,1 title " << quoted("Estimated and true states: " + title)
        << " noenhanced\n  set key outside right top\n  set rmargin at screen 0.78\n"
        << "  unset xlabel\n  set ylabel 'v [m/s]'\n"
        << truth_range("v_mps", "v_mps") << "  plot " << pair("v_mps", "est_v_mps", "v") << "\n"
        << "  set ylabel '{/Symbol w} [rad/s]'\n"
        << truth_range("w_radps", "w_radps") << "  plot "
        << pair("w_radps", "est_w_radps", "{/Symbol w}") << "\n"
        << "  set ylabel 'normal load [N]'\n"
        << truth_range("fn_r_N", "fn_l_N") << "  plot " << pair("fn_r_N", "est_fn_r_N", "right")
        << ", '' " << cols("t_s", "fn_l_N") << " w l lw 2 t 'true left', '' "
        << cols("t_s", "est_fn_l_N") << " w l lw 1.5 dt 2 t 'estimated left'\n"
        << "  set ylabel 'slip speed [m/s]'\n"
        << truth_range("slip_r_mps", "slip_l_mps") << "  plot "
        << pair("slip_r_mps", "est_slip_r_mps", "right") << ", '' " << cols("t_s", "slip_l_mps")
        << " w l lw 2 t 'true left', '' " << cols("t_s", "est_slip_l_mps")
        << " w l lw 1.5 dt 2 t 'estimated left'\n"
        << "  set xlabel 'time [s]'\n  set ylabel '{/Symbol q} [-]'\n  set yrange [0:*]\n"
        << "  plot " << data
        << " using (column(\"t_s\")):(column(\"est_theta\")-2*column(\"est_theta_sigma\")):"
           "(column(\"est_theta\")+2*column(\"est_theta_sigma\")) w filledcurves fs "
           "transparent solid 0.2 t 'estimate +- 2{/Symbol s}', '' "
        << cols("t_s", "theta_r") << " w l lw 2 t 'true (right tyre)', '' "
        << cols("t_s", "est_theta") << " w l lw 1.5 dt 2 t 'estimated'\n"
        << "  unset multiplot\n  set rmargin -1\n  set autoscale y\n";
    s << figure("fig_estimation", est.str());
    names.push_back("fig_estimation");
  }

  return run_script(run_dir, "figures.gp", s.str(), gnuplot, names);
}

Result render_comparison_figures(std::span<const std::filesystem::path> run_dirs,
                                 const std::vector<std::string>& labels,
                                 const std::filesystem::path& out_dir, const std::string& gnuplot) {
  if (run_dirs.empty()) return Result::failure("figures: no runs to compare");
  std::filesystem::create_directories(out_dir);
  const auto base = std::filesystem::absolute(out_dir);
  std::vector<std::string> data, names;
  std::vector<RunRecord> recs(run_dirs.size());
  std::vector<CsvTable> tables(run_dirs.size());
  for (std::size_t i = 0; i < run_dirs.size(); ++i) {
    CsvTable& table = tables[i];
    std::string error;
    const auto csv = run_dirs[i] / "timeseries.csv";
    if (!check_columns(csv,
                       {column::t_s, column::x_m, column::y_m, column::ref_x_m, column::ref_y_m,
                        column::e_x_m, column::e_y_m, column::e_th_rad, column::v_mps,
                        column::ref_v_mps, column::w_radps, column::ref_w_radps},
                       table, error))
      return Result::failure("figures: " + error);
    load_meta(run_dirs[i], recs[i]);
    data.push_back(
        quoted(std::filesystem::relative(std::filesystem::absolute(csv), base).string()));
    names.push_back(i < labels.size() && !labels[i].empty() ? labels[i] : run_title(recs[i]));
  }
  // one clause per run: `use` with the run's colour, `style` and name + `what`
  const auto series = [&](const std::string& use, const std::string& what, const char* style) {
    std::string out;
    for (std::size_t i = 0; i < data.size(); ++i) {
      out += (i ? ", " : "") + data[i] + " " + use + " w l lw 2 " + style + " lc rgb '" +
             kPalette[i % kPalette.size()] + "' t " + quoted(names[i] + what) + " noenhanced";
    }
    return out;
  };
  std::string title = "Comparison of " + std::to_string(data.size()) + " runs";
  std::ostringstream s;
  s << preamble();

  std::ostringstream errors;
  errors << "  set multiplot layout 2,1 title " << quoted("Tracking errors: " + title) << "\n"
         << "  set key outside right top\n  set rmargin at screen 0.72\n  unset xlabel\n"
         << "  set ylabel '|e_P| [m]'\n"
         << "  plot "
         << series("using (" + gp_column(column::t_s) + "):(sqrt(" + gp_column(column::e_x_m) +
                       "**2+" + gp_column(column::e_y_m) + "**2))",
                   "", "")
         << "\n  set xlabel 'time [s]'\n  set ylabel 'heading error [deg]'\n  plot "
         << series("using (" + gp_column(column::t_s) + "):" + degrees(column::e_th_rad), "", "")
         << "\n"
         << "  unset multiplot\n  set rmargin -1\n";
  s << figure("compare_errors", errors.str());

  std::string road_keys;
  const std::string road = road_layers(recs.front(), road_keys);
  std::vector<const CsvTable*> table_list;
  for (const auto& t : tables) table_list.push_back(&t);
  std::ostringstream xy;
  xy << "  set title " << quoted("Trajectories of C: " + title)
     << "\n  set size ratio -1\n  set key outside right top\n"
     << "  set xlabel 'x [m]'\n  set ylabel 'y [m]'\n"
     << xy_ranges(table_list, recs.front()) << "  plot "
     << series(cols(column::x_m, column::y_m), "", "") << ", "
     << series(cols(column::ref_x_m, column::ref_y_m), " (reference)", "dt 2") << road_keys << "\n"
     << "  set size noratio\n  unset title\n  set autoscale\n";
  s << road << figure("compare_xy", xy.str()) << "unset object\n";

  std::ostringstream speeds;
  speeds << "  set multiplot layout 2,1 title " << quoted("Speeds: " + title) << "\n"
         << "  set key outside right top\n  set rmargin at screen 0.72\n  unset xlabel\n"
         << "  set ylabel 'speed [m/s]'\n  plot "
         << series(cols(column::t_s, column::v_mps), "", "") << ", "
         << series(cols(column::t_s, column::ref_v_mps), " (reference)", "dt 2")
         << "\n  set xlabel 'time [s]'\n  set ylabel 'yaw rate [deg/s]'\n  plot "
         << series("using (" + gp_column(column::t_s) + "):" + degrees(column::w_radps), "", "")
         << ", "
         << series("using (" + gp_column(column::t_s) + "):" + degrees(column::ref_w_radps),
                   " (reference)", "dt 2")
         << "\n  unset multiplot\n  set rmargin -1\n";
  s << figure("compare_speeds", speeds.str());
  return run_script(out_dir, "compare.gp", s.str(), gnuplot,
                    {"compare_errors", "compare_xy", "compare_speeds"});
}

Result render_batch_figure(const std::filesystem::path& results_csv, const std::string& metric,
                           const std::string& parameter, const std::filesystem::path& out_png,
                           const std::string& gnuplot, const std::string& group) {
  CsvTable table;
  std::string error;
  if (!check_columns(results_csv, {metric, parameter}, table, error))
    return Result::failure("batch figure: " + error);
  // the grouping column: given, else the first other swept key
  std::string by = group;
  if (by.empty()) {
    const int first = table.find("sample"), last = table.find("status");
    for (int c = first + 1; first >= 0 && c < last; ++c) {
      if (table.columns[c] != parameter) {
        by = table.columns[c];
        break;
      }
    }
  } else if (table.find(by) < 0) {
    return Result::failure("batch figure: " + results_csv.string() + ": missing column " + by);
  }
  const int status_col = table.find("status");
  const int mc = table.find(metric);
  const int gc = by.empty() ? -1 : table.find(by);
  // the group values, and the lowest metric of the runs that have one (failed runs without
  // a metric are marked there)
  std::vector<double> groups;
  double lowest = std::numeric_limits<double>::infinity();
  for (std::size_t r = 0; r < table.rows(); ++r) {
    if (gc >= 0 && std::isfinite(table.at(r, gc))) groups.push_back(table.at(r, gc));
    if (std::isfinite(table.at(r, mc))) lowest = std::min(lowest, table.at(r, mc));
  }
  std::sort(groups.begin(), groups.end());
  groups.erase(std::unique(groups.begin(), groups.end()), groups.end());
  if (!std::isfinite(lowest)) lowest = 0.0;
  if (groups.empty()) groups.push_back(std::numeric_limits<double>::quiet_NaN());

  // the mean of the ok runs per group and parameter value, as data blocks of the script
  // (gnuplot's smooth unique breaks the line at every run of another group)
  std::vector<std::string> status;
  if (status_col >= 0 && (!read_csv_text_column(results_csv, "status", status, error) ||
                          status.size() != table.rows()))
    return Result::failure("batch figure: " + results_csv.string() + ": unreadable status column");
  const int pc = table.find(parameter);
  std::ostringstream blocks;
  for (std::size_t g = 0; g < groups.size(); ++g) {
    std::map<double, std::pair<double, int>> sums;
    for (std::size_t r = 0; r < table.rows(); ++r) {
      const bool in_group = gc < 0 || !std::isfinite(groups[g]) || table.at(r, gc) == groups[g];
      const bool run_ok = status.empty() || status[r] == "ok";
      if (!in_group || !run_ok || !std::isfinite(table.at(r, mc)) ||
          !std::isfinite(table.at(r, pc)))
        continue;
      auto& [sum, n] = sums[table.at(r, pc)];
      sum += table.at(r, mc);
      ++n;
    }
    // comma-separated with a header row, as the script reads every table
    blocks << "$mean" << g << " << EOD\nparameter,mean\n";
    for (const auto& [px, sn] : sums) blocks << px << "," << sn.first / sn.second << "\n";
    blocks << "EOD\n";
  }

  const auto folder =
      out_png.parent_path().empty() ? std::filesystem::path(".") : out_png.parent_path();
  const auto data = quoted(std::filesystem::relative(std::filesystem::absolute(results_csv),
                                                     std::filesystem::absolute(folder))
                               .string());
  const std::string ok = status_col >= 0 ? "(strcol(\"status\") eq \"ok\")" : std::string("1");
  const std::string m = gp_column(metric);
  const std::string x = "(" + gp_column(parameter) + ")";
  std::ostringstream body;
  body << "  set title "
       << quoted(metric + " vs " + parameter +
                 (by.empty() ? std::string() : " (one line per " + by + ")"))
       << " noenhanced\n"
       << "  set xlabel " << quoted(parameter + " [" + unit_of_column(parameter) + "]")
       << " noenhanced\n  set ylabel " << quoted(metric + " [" + unit_of_column(metric) + "]")
       << " noenhanced\n  set key outside right top noenhanced\n"
       << "  set offsets graph 0.05, graph 0.05, graph 0.08, graph 0.08\n  plot ";
  std::string sep;
  for (std::size_t g = 0; g < groups.size(); ++g) {
    const char* colour = kPalette[g % kPalette.size()];
    char value[64];
    std::snprintf(value, sizeof value, "%.17g", groups[g]);
    const std::string in_group =
        gc >= 0 && std::isfinite(groups[g]) ? "(" + gp_column(by) + " == " + value + ")" : "1";
    char name[128];
    std::snprintf(name, sizeof name, "%s = %g", by.c_str(), groups[g]);
    const std::string label = gc >= 0 ? std::string(name) : std::string("runs");
    body << sep << data << " using " << x << ":((" << ok << " && " << in_group << ") ? " << m
         << " : NaN) w p pt 7 ps 1.2 lc rgb '" << colour << "' t " << quoted(label) << ", $mean"
         << g << " using 1:2 w l lw 2 lc rgb '" << colour << "' t " << quoted(label + " mean");
    sep = ", ";
  }
  const bool any_failed =
      std::any_of(status.begin(), status.end(), [](const std::string& w) { return w != "ok"; });
  if (any_failed) {
    char low[64];
    std::snprintf(low, sizeof low, "%.17g", lowest);
    body << ", " << data << " using " << x << ":(" << ok << " ? NaN : (" << m << " == " << m
         << " ? " << m << " : " << low
         << ")) w p pt 2 ps 2 lw 2 lc rgb '#D55E00' t 'failed run (status not ok)'";
  }
  body << "\n";
  std::ostringstream s;
  s << preamble() << blocks.str() << figure(stem(out_png), body.str());
  auto script = out_png.filename();
  script.replace_extension(".gp");
  Result r = run_script(folder, script.string(), s.str(), gnuplot, {stem(out_png)});
  return r;
}

Result render_plan_figure(const std::filesystem::path& plan_csv,
                          const std::filesystem::path& out_png, const std::string& gnuplot) {
  CsvTable table;
  std::string error;
  const std::vector<std::string> needed = {"t_s",         "s_m",        "x_m",      "y_m",
                                           "heading_rad", "v_mps",      "w_radps",  "curvature_1pm",
                                           "a_long_mps2", "a_lat_mps2", "jerk_mps3"};
  if (!check_columns(plan_csv, needed, table, error))
    return Result::failure("plan figure: " + error);
  const auto folder =
      out_png.parent_path().empty() ? std::filesystem::path(".") : out_png.parent_path();
  const std::string data = quoted(std::filesystem::relative(std::filesystem::absolute(plan_csv),
                                                            std::filesystem::absolute(folder))
                                      .string());
  std::ostringstream body;
  body << "  set multiplot layout 2,2 title 'Planned reference'\n"
       << "  set size ratio -1\n  set xlabel 'x [m]'\n  set ylabel 'y [m]'\n"
       << "  plot " << data << " " << cols("x_m", "y_m")
       << " w l lw 2 t 'path'\n  set size noratio\n"
       << "  set xlabel 's [m]'\n  set ylabel 'speed [m/s]'\n"
       << "  plot " << data << " " << cols("s_m", "v_mps") << " w l lw 2 t 'v'\n"
       << "  set ylabel 'curvature [1/m]'\n"
       << "  plot " << data << " " << cols("s_m", "curvature_1pm") << " w l lw 2 t '{/Symbol k}'\n"
       << "  set ylabel 'acceleration [m/s^2]'\n"
       << "  plot " << data << " " << cols("s_m", "a_long_mps2")
       << " w l lw 2 t 'longitudinal', '' " << cols("s_m", "a_lat_mps2")
       << " w l lw 2 t 'lateral'\n"
       << "  unset multiplot\n  set rmargin -1\n";
  std::ostringstream s;
  s << preamble() << figure(stem(out_png), body.str());
  auto script = out_png.filename();
  script.replace_extension(".gp");
  return run_script(folder, script.string(), s.str(), gnuplot, {stem(out_png)});
}

// the log figure's last panel: the period timing of a runtime log; a twin log (simulated
// time, no timing) shows the estimate's position error against the twin's truth instead
std::string timing_or_truth_panel(const CsvTable& table, const std::string& data) {
  const int step = table.find("step_us");
  bool timed = false;
  for (std::size_t i = 0; i < table.rows() && !timed; ++i) {
    timed = std::isfinite(table.at(i, static_cast<std::size_t>(step)));
  }
  std::ostringstream s;
  if (timed) {
    s << "set ylabel 'time [us]'\n"
      << "plot " << data << " " << cols("t_s", "step_us") << " w l lw 1 t 'step', '' "
      << cols("t_s", "wake_late_us") << " w l lw 1 t 'wake-up lateness'\n";
  } else if (table.find("true_x_m") >= 0 && table.find("true_y_m") >= 0) {
    s << "set ylabel 'estimate - truth [m]'\n"
      << "plot " << data
      << " using (column(\"t_s\")):(column(\"est_x_m\") - column(\"true_x_m\")) w l lw 2 t "
         "'x', '' using (column(\"t_s\")):(column(\"est_y_m\") - column(\"true_y_m\")) w l "
         "lw 2 t 'y'\n";
  } else {
    s << "set ylabel 'position [m]'\n"
      << "plot " << data << " " << cols("t_s", "est_x_m") << " w l lw 2 t 'x', '' "
      << cols("t_s", "est_y_m") << " w l lw 2 t 'y'\n";
  }
  return s.str();
}

namespace {

// a figure of one CSV table's columns: the columns checked, the script beside out_png naming
// the data relative to itself, gnuplot run on body(table, data)
Result plot_csv(const std::filesystem::path& csv, const std::filesystem::path& out_png,
                const std::vector<std::string>& needed, const char* what,
                const std::function<std::string(const CsvTable&, const std::string&)>& body,
                const std::string& gnuplot) {
  CsvTable table;
  std::string error;
  if (!check_columns(csv, needed, table, error))
    return Result::failure(std::string(what) + ": " + error);
  const auto folder = std::filesystem::absolute(out_png).parent_path();
  const std::string data =
      quoted(std::filesystem::relative(std::filesystem::absolute(csv), folder).string());
  std::ostringstream s;
  s << preamble() << figure(stem(out_png), body(table, data));
  auto script = out_png.filename();
  script.replace_extension(".gp");
  return run_script(folder, script.string(), s.str(), gnuplot, {stem(out_png)});
}

// the gnuplot expression of the smallest of several named columns
std::string min_of_columns(const std::vector<std::string>& columns) {
  std::string e = gp_column(columns.front());
  for (std::size_t i = 1; i < columns.size(); ++i) {
    const std::string c = gp_column(columns[i]);
    e = "((" + e + ") < (" + c + ") ? (" + e + ") : (" + c + "))";
  }
  return e;
}

}  // namespace

Result render_log_figure(const std::filesystem::path& log_csv, const std::filesystem::path& out_png,
                         const std::string& gnuplot) {
  const std::vector<std::string> needed = {
      "t_s",         "est_x_m",        "est_y_m",   "ref_x_m",         "ref_y_m",
      "est_v_mps",   "setpoint_v_mps", "cmd_v_mps", "law_torque_r_Nm", "law_torque_l_Nm",
      "torque_r_Nm", "torque_l_Nm",    "step_us",   "wake_late_us"};
  auto body = [](const CsvTable& table, const std::string& data) {
    std::ostringstream b;
    b << "set multiplot layout 2,2 title 'Flight log'\n"
      << "set size ratio -1\nset xlabel 'x [m]'\nset ylabel 'y [m]'\n"
      << "plot " << data << " " << cols("ref_x_m", "ref_y_m") << " w l lw 2 t 'reference', '' "
      << cols("est_x_m", "est_y_m") << " w l lw 2 t 'estimate'\nset size noratio\n"
      << "set xlabel 't [s]'\nset ylabel 'speed [m/s]'\n"
      << "plot " << data << " " << cols("t_s", "cmd_v_mps") << " w l lw 1 t 'host command', '' "
      << cols("t_s", "setpoint_v_mps") << " w l lw 2 t 'setpoint', '' " << cols("t_s", "est_v_mps")
      << " w l lw 2 t 'estimate'\n"
      << "set ylabel 'torque [N m]'\n"
      << "plot " << data << " " << cols("t_s", "law_torque_r_Nm") << " w l lw 1 t 'law right', '' "
      << cols("t_s", "law_torque_l_Nm") << " w l lw 1 t 'law left', '' "
      << cols("t_s", "torque_r_Nm") << " w l lw 2 t 'applied right', '' "
      << cols("t_s", "torque_l_Nm") << " w l lw 2 t 'applied left'\n"
      << timing_or_truth_panel(table, data) << "unset multiplot\n";
    return b.str();
  };
  return plot_csv(log_csv, out_png, needed, "log figure", body, gnuplot);
}

Result render_replay_figure(const std::filesystem::path& compare_csv,
                            const std::filesystem::path& out_png, const std::string& gnuplot) {
  const std::vector<std::string> needed = {"t_s",         "log_x_m",  "log_y_m", "log_v_mps",
                                           "log_w_radps", "sim_x_m",  "sim_y_m", "sim_v_mps",
                                           "sim_w_radps", "pos_err_m"};
  auto body = [](const CsvTable&, const std::string& data) {
    std::ostringstream b;
    b << "set multiplot layout 2,2 title 'Replay: twin vs log'\n"
      << "set size ratio -1\nset xlabel 'x [m]'\nset ylabel 'y [m]'\n"
      << "plot " << data << " " << cols("log_x_m", "log_y_m") << " w l lw 3 t 'log', '' "
      << cols("sim_x_m", "sim_y_m") << " w l lw 1 t 'replay'\nset size noratio\n"
      << "set xlabel 't [s]'\nset ylabel 'speed [m/s]'\n"
      << "plot " << data << " " << cols("t_s", "log_v_mps") << " w l lw 3 t 'log', '' "
      << cols("t_s", "sim_v_mps") << " w l lw 1 t 'replay'\n"
      << "set ylabel 'yaw rate [rad/s]'\n"
      << "plot " << data << " " << cols("t_s", "log_w_radps") << " w l lw 3 t 'log', '' "
      << cols("t_s", "sim_w_radps") << " w l lw 1 t 'replay'\n"
      << "set ylabel 'position error [m]'\n"
      << "plot " << data << " " << cols("t_s", "pos_err_m")
      << " w l lw 2 t '|p_{replay} - p_{log}|'\n"
      << "unset multiplot\n";
    return b.str();
  };
  return plot_csv(compare_csv, out_png, needed, "replay figure", body, gnuplot);
}

Result render_min_series_figure(std::span<const FigureSeries> series,
                                const std::vector<std::string>& columns, const std::string& title,
                                const std::string& y_label, const std::filesystem::path& out_png,
                                const std::string& gnuplot) {
  if (series.empty() || columns.empty())
    return Result::failure("figure " + out_png.string() + ": no series or no columns");
  const std::filesystem::path folder = out_png.parent_path().empty() ? "." : out_png.parent_path();
  for (const FigureSeries& f : series) {
    CsvTable table;
    std::string error;
    if (!check_columns(f.csv, columns, table, error)) return Result::failure("figure: " + error);
  }
  std::ostringstream body;
  body << "  set title " << quoted(title) << " noenhanced\n  set xlabel 't [s]'\n  set ylabel "
       << quoted(y_label) << "\n  plot ";
  for (std::size_t i = 0; i < series.size(); ++i) {
    const std::string rel = std::filesystem::relative(std::filesystem::absolute(series[i].csv),
                                                      std::filesystem::absolute(folder))
                                .string();
    body << (i ? ", \\\n    " : "") << quoted(rel) << " using (column(\"t_s\")):("
         << min_of_columns(columns) << ") w l lw 2 lc rgb '" << kPalette[i % kPalette.size()]
         << "' t " << quoted(series[i].label) << " noenhanced";
  }
  body << "\n";
  std::filesystem::path script = out_png.filename();
  script.replace_extension(".gp");
  return run_script(folder, script.string(), preamble() + figure(stem(out_png), body.str()),
                    gnuplot, {stem(out_png)});
}

Result render_bars_figure(const std::filesystem::path& table_csv, const std::string& label_column,
                          const std::vector<std::string>& value_columns, const std::string& title,
                          const std::string& y_label, const std::filesystem::path& out_png,
                          const std::string& gnuplot) {
  CsvTable table;
  std::string error;
  std::vector<std::string> needed = value_columns;
  if (!check_columns(table_csv, needed, table, error)) return Result::failure("figure: " + error);
  std::vector<std::string> labels;
  if (!read_csv_text_column(table_csv, label_column, labels, error))
    return Result::failure("figure: " + error);
  const std::filesystem::path folder = out_png.parent_path().empty() ? "." : out_png.parent_path();
  const std::string rel = std::filesystem::relative(std::filesystem::absolute(table_csv),
                                                    std::filesystem::absolute(folder))
                              .string();
  std::ostringstream body;
  body << "  set title " << quoted(title) << " noenhanced\n  set ylabel " << quoted(y_label)
       << "\n  set style data histograms\n  set style histogram clustered gap 1\n"
       << "  set style fill solid 0.8 border -1\n  set xtics rotate by -35 noenhanced\n"
       << "  set yrange [0:*]\n  set key outside right top\n  plot ";
  for (std::size_t i = 0; i < value_columns.size(); ++i) {
    body << (i ? ", \\\n    " : "") << quoted(rel) << " using (column(\"" << value_columns[i]
         << "\")):xtic(stringcolumn(\"" << label_column << "\")) lc rgb '"
         << kPalette[i % kPalette.size()] << "' t " << quoted(value_columns[i]) << " noenhanced";
  }
  body << "\n";
  std::filesystem::path script = out_png.filename();
  script.replace_extension(".gp");
  return run_script(folder, script.string(), preamble() + figure(stem(out_png), body.str()),
                    gnuplot, {stem(out_png)});
}

}  // namespace wheeltwin::render
