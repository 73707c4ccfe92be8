#include "wheeltwin/render/figures.hpp"

#include <cmath>
#include <fstream>
#include <sstream>
#include <vector>

#include "process.hpp"
#include "video_encoder.hpp"
#include "wheeltwin/render/csv_table.hpp"

namespace wheeltwin::render {

namespace {

// a gnuplot single-quoted string
std::string quoted(const std::string& text) {
  std::string out = "'";
  for (char c : text) out += c == '\'' ? std::string("''") : std::string(1, c);
  return out + "'";
}

// `using` clause of two named columns
std::string cols(const std::string& x, const std::string& y) {
  return "using (column(\"" + x + "\")):(column(\"" + y + "\"))";
}

// the header every script starts with
std::string preamble() {
  std::ostringstream s;
  s << "set datafile separator ','\nset datafile columnheaders\n"
    << "set terminal pngcairo size " << kFigureWidth_px << "," << kFigureHeight_px
    << " enhanced font 'sans,11'\nset grid\nset key top right\n";
  return s.str();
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

// writes the script and runs gnuplot on it
Result run_script(const std::filesystem::path& script, const std::string& text,
                  const std::string& gnuplot, std::vector<std::filesystem::path> outputs) {
  {
    std::ofstream out(script);
    out << text;
    if (!out) return Result::failure(script.string() + ": cannot be written");
  }
  const auto exe = find_executable(gnuplot);
  if (exe.empty()) {
    return Result::failure("figures: '" + gnuplot +
                           "' not found on PATH: install Debian's gnuplot-nox (scripts/setup.sh)");
  }
  std::string error;
  if (!run_program({exe.string(), script.string()}, error))
    return Result::failure("figures: " + error + " (script " + script.string() + ")");
  for (const auto& o : outputs) {
    if (!std::filesystem::exists(o))
      return Result::failure("figures: gnuplot wrote no " + o.string());
  }
  Result r;
  r.files = std::move(outputs);
  r.files.push_back(script);
  return r;
}

}  // namespace

Result render_figures(const std::filesystem::path& run_dir, const std::string& gnuplot) {
  const auto csv = std::filesystem::absolute(run_dir / "timeseries.csv");
  const std::vector<std::string> needed = {
      "t_s",         "x_m",      "y_m",      "th_rad",     "ref_x_m",    "ref_y_m",   "ref_th_rad",
      "e_x_m",       "e_y_m",    "e_th_rad", "pos_err_m",  "v_mps",      "ref_v_mps", "w_radps",
      "ref_w_radps", "tau_r_Nm", "tau_l_Nm", "slip_r_mps", "slip_l_mps", "fn_r_N",    "fn_l_N"};
  CsvTable table;
  std::string error;
  if (!check_columns(csv, needed, table, error)) return Result::failure("figures: " + error);
  const std::string data = quoted(csv.string());
  const auto out = [&](const char* name) { return std::filesystem::absolute(run_dir / name); };
  std::ostringstream s;
  s << preamble();

  // tracking errors vs time (figs. 4.3, 5.3)
  s << "set output " << quoted(out("fig_errors.png").string()) << "\n"
    << "set multiplot layout 2,1 title 'Tracking errors of the axle point P'\n"
    << "set ylabel 'error [m]'\nunset xlabel\n"
    << "plot " << data << " " << cols("t_s", "e_x_m") << " w l lw 2 t 'e_x', '' "
    << cols("t_s", "e_y_m") << " w l lw 2 t 'e_y', '' " << cols("t_s", "pos_err_m")
    << " w l lw 2 t 'position error'\n"
    << "set xlabel 'time [s]'\nset ylabel 'heading error [rad]'\n"
    << "plot " << data << " " << cols("t_s", "e_th_rad") << " w l lw 2 t 'e_{/Symbol q}'\n"
    << "unset multiplot\n";

  // speed errors and wheel torques vs time
  s << "set output " << quoted(out("fig_speeds_torques.png").string()) << "\n"
    << "set multiplot layout 3,1 title 'Speed errors and wheel torques'\nunset xlabel\n"
    << "set ylabel 'v_r - v [m/s]'\n"
    << "plot " << data
    << " using (column(\"t_s\")):(column(\"ref_v_mps\")-column(\"v_mps\")) w l lw 2 t 'linear "
       "speed error'\n"
    << "set ylabel '{/Symbol w}_r - {/Symbol w} [rad/s]'\n"
    << "plot " << data
    << " using (column(\"t_s\")):(column(\"ref_w_radps\")-column(\"w_radps\")) w l lw 2 t 'yaw "
       "rate error'\n"
    << "set xlabel 'time [s]'\nset ylabel 'torque [N m]'\n"
    << "plot " << data << " " << cols("t_s", "tau_r_Nm") << " w l lw 2 t '{/Symbol t}_r', '' "
    << cols("t_s", "tau_l_Nm") << " w l lw 2 t '{/Symbol t}_l'\n"
    << "unset multiplot\n";

  // xy traces with start postures (fig. 4.2): arrows 0.5 m long along the start headings
  const int cx = table.find("x_m"), cy = table.find("y_m"), cth = table.find("th_rad");
  const int rx = table.find("ref_x_m"), ry = table.find("ref_y_m"), rth = table.find("ref_th_rad");
  const auto arrow = [&](int tag, int x, int y, int th, const char* colour) {
    std::ostringstream a;
    a << "set arrow " << tag << " from " << table.at(0, x) << "," << table.at(0, y) << " rto "
      << 0.5 * std::cos(table.at(0, th)) << "," << 0.5 * std::sin(table.at(0, th))
      << " lw 3 lc rgb '" << colour << "' head filled front\n";
    return a.str();
  };
  s << "set output " << quoted(out("fig_xy.png").string()) << "\n"
    << "set title 'Trajectories of C (arrows: start postures)'\nset size ratio -1\n"
    << "set xlabel 'x [m]'\nset ylabel 'y [m]'\n"
    << arrow(1, cx, cy, cth, "#1f4fff") << arrow(2, rx, ry, rth, "#e02020") << "plot " << data
    << " " << cols("x_m", "y_m") << " w l lw 2 lc rgb '#1f4fff' t 'actual', '' "
    << cols("ref_x_m", "ref_y_m") << " w l lw 2 dt 2 lc rgb '#e02020' t 'reference'\n"
    << "unset arrow\nset size noratio\nunset title\n";

  // slip speeds and normal loads per wheel
  s << "set output " << quoted(out("fig_slip_loads.png").string()) << "\n"
    << "set multiplot layout 2,1 title 'Slip speeds and normal loads'\nunset xlabel\n"
    << "set ylabel 'slip speed [m/s]'\n"
    << "plot " << data << " " << cols("t_s", "slip_r_mps") << " w l lw 2 t 'right', '' "
    << cols("t_s", "slip_l_mps") << " w l lw 2 t 'left'\n"
    << "set xlabel 'time [s]'\nset ylabel 'normal load [N]'\n"
    << "plot " << data << " " << cols("t_s", "fn_r_N") << " w l lw 2 t 'right', '' "
    << cols("t_s", "fn_l_N") << " w l lw 2 t 'left'\n"
    << "unset multiplot\n";

  return run_script(run_dir / "figures.gp", s.str(), gnuplot,
                    {out("fig_errors.png"), out("fig_speeds_torques.png"), out("fig_xy.png"),
                     out("fig_slip_loads.png")});
}

Result render_batch_figure(const std::filesystem::path& results_csv, const std::string& metric,
                           const std::string& parameter, const std::filesystem::path& out_png,
                           const std::string& gnuplot) {
  CsvTable table;
  std::string error;
  if (!check_columns(results_csv, {metric, parameter}, table, error))
    return Result::failure("batch figure: " + error);
  const std::string data = quoted(std::filesystem::absolute(results_csv).string());
  const auto out = std::filesystem::absolute(out_png);
  std::ostringstream s;
  s << preamble() << "set output " << quoted(out.string()) << "\n"
    << "set title " << quoted(metric + " vs " + parameter) << " noenhanced\n"
    << "set xlabel " << quoted(parameter) << " noenhanced\nset ylabel " << quoted(metric)
    << " noenhanced\n"
    << "plot " << data << " " << cols(parameter, metric) << " w p pt 7 ps 1.2 t 'runs', '' "
    << cols(parameter, metric) << " smooth unique w l lw 2 t 'mean per value'\n";
  auto script = out;
  script.replace_extension(".gp");
  return run_script(script, s.str(), gnuplot, {out});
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
  const std::string data = quoted(std::filesystem::absolute(plan_csv).string());
  const auto out = std::filesystem::absolute(out_png);
  std::ostringstream s;
  s << preamble() << "set output " << quoted(out.string()) << "\n"
    << "set multiplot layout 2,2 title 'Planned reference'\n"
    << "set size ratio -1\nset xlabel 'x [m]'\nset ylabel 'y [m]'\n"
    << "plot " << data << " " << cols("x_m", "y_m") << " w l lw 2 t 'path'\nset size noratio\n"
    << "set xlabel 's [m]'\nset ylabel 'speed [m/s]'\n"
    << "plot " << data << " " << cols("s_m", "v_mps") << " w l lw 2 t 'v'\n"
    << "set ylabel 'curvature [1/m]'\n"
    << "plot " << data << " " << cols("s_m", "curvature_1pm") << " w l lw 2 t '{/Symbol k}'\n"
    << "set ylabel 'acceleration [m/s^2]'\n"
    << "plot " << data << " " << cols("s_m", "a_long_mps2") << " w l lw 2 t 'longitudinal', '' "
    << cols("s_m", "a_lat_mps2") << " w l lw 2 t 'lateral'\n"
    << "unset multiplot\n";
  auto script = out;
  script.replace_extension(".gp");
  return run_script(script, s.str(), gnuplot, {out});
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

Result render_log_figure(const std::filesystem::path& log_csv, const std::filesystem::path& out_png,
                         const std::string& gnuplot) {
  CsvTable table;
  std::string error;
  const std::vector<std::string> needed = {
      "t_s",         "est_x_m",        "est_y_m",   "ref_x_m",         "ref_y_m",
      "est_v_mps",   "setpoint_v_mps", "cmd_v_mps", "law_torque_r_Nm", "law_torque_l_Nm",
      "torque_r_Nm", "torque_l_Nm",    "step_us",   "wake_late_us"};
  if (!check_columns(log_csv, needed, table, error)) return Result::failure("log figure: " + error);
  const std::string data = quoted(std::filesystem::absolute(log_csv).string());
  const auto out = std::filesystem::absolute(out_png);
  std::ostringstream s;
  s << preamble() << "set output " << quoted(out.string()) << "\n"
    << "set multiplot layout 2,2 title 'Flight log'\n"
    << "set size ratio -1\nset xlabel 'x [m]'\nset ylabel 'y [m]'\n"
    << "plot " << data << " " << cols("ref_x_m", "ref_y_m") << " w l lw 2 t 'reference', '' "
    << cols("est_x_m", "est_y_m") << " w l lw 2 t 'estimate'\nset size noratio\n"
    << "set xlabel 't [s]'\nset ylabel 'speed [m/s]'\n"
    << "plot " << data << " " << cols("t_s", "cmd_v_mps") << " w l lw 1 t 'host command', '' "
    << cols("t_s", "setpoint_v_mps") << " w l lw 2 t 'setpoint', '' " << cols("t_s", "est_v_mps")
    << " w l lw 2 t 'estimate'\n"
    << "set ylabel 'torque [N m]'\n"
    << "plot " << data << " " << cols("t_s", "law_torque_r_Nm") << " w l lw 1 t 'law right', '' "
    << cols("t_s", "law_torque_l_Nm") << " w l lw 1 t 'law left', '' " << cols("t_s", "torque_r_Nm")
    << " w l lw 2 t 'applied right', '' " << cols("t_s", "torque_l_Nm")
    << " w l lw 2 t 'applied left'\n"
    << timing_or_truth_panel(table, data);
  s << "unset multiplot\n";
  auto script = out;
  script.replace_extension(".gp");
  return run_script(script, s.str(), gnuplot, {out});
}

}  // namespace wheeltwin::render
