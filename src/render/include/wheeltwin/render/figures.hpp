// Figures through gnuplot (Debian's gnuplot-nox, pngcairo and pdfcairo terminals), driven by
// a script written next to the figures with paths relative to its folder, so that a reader
// can re-run it (`cd FOLDER && gnuplot SCRIPT.gp`) or edit it.
#pragma once

#include <filesystem>
#include <span>
#include <string>
#include <vector>

#include "wheeltwin/render/result.hpp"

namespace wheeltwin::render {

/// Size of every PNG figure [px] (the PDF has the same aspect).
inline constexpr int kFigureWidth_px = 1200;
inline constexpr int kFigureHeight_px = 800;

/// Writes the figures of one run into `run_dir` from its timeseries.csv, each as .png and
/// .pdf, titled with the scenario and the law (summary.json):
/// fig_errors (e_x, e_y and |e_P| of the axle point P, |C - C_r| as its own curve, heading
/// error [deg] vs time, dissertation Figs. 4.3/5.3),
/// fig_speeds_torques (linear and angular speed errors, wheel torques vs time),
/// fig_xy (actual and reference traces of C with start postures over the road patches, ramps
/// and obstacles of road.json, Fig. 4.2),
/// fig_slip_loads (slip speeds and normal loads per wheel vs time); the script is
/// figures.gp. `gnuplot` is the executable. Fails naming a missing column, file or a gnuplot
/// error.
Result render_figures(const std::filesystem::path& run_dir, const std::string& gnuplot = "gnuplot");

/// Writes figures that overlay several runs into `out_dir` (created), each as .png and .pdf:
/// compare_errors (|e_P| and heading error [deg] of every run vs time), compare_xy (every
/// run's trace of C and reference over the first run's road), compare_speeds (speed and yaw
/// rate of every run and the references); the script is compare.gp. `labels` names the runs
/// in order (missing or empty: the run's scenario and law).
Result render_comparison_figures(std::span<const std::filesystem::path> run_dirs,
                                 const std::vector<std::string>& labels,
                                 const std::filesystem::path& out_dir,
                                 const std::string& gnuplot = "gnuplot");

/// Plots column `metric` against column `parameter` of a batch table `results_csv` into
/// `out_png` (and the .pdf beside it): one series per value of the column `group` (empty: the
/// first other swept key, i.e. the first other column between "sample" and "status"; none:
/// one series), points of ok runs joined by their mean per parameter value, runs whose status
/// is not ok marked with red crosses (at the lowest ok value when they have no metric). Axes
/// are labelled with the units their column names carry.
Result render_batch_figure(const std::filesystem::path& results_csv, const std::string& metric,
                           const std::string& parameter, const std::filesystem::path& out_png,
                           const std::string& gnuplot = "gnuplot", const std::string& group = {});

/// The unit a column name carries in its suffix ("rms_pos_err_m" -> "m", "v_mps" -> "m/s",
/// "tau_Nm" -> "N m"), "-" when none is known.
std::string unit_of_column(const std::string& name);

/// Plots a planner table `plan_csv` (t_s, s_m, x_m, y_m, heading_rad, v_mps, w_radps,
/// curvature_1pm, a_long_mps2, a_lat_mps2, jerk_mps3) into `out_png` (and the .pdf beside it):
/// the XY path, speed, curvature and accelerations vs arc length.
Result render_plan_figure(const std::filesystem::path& plan_csv,
                          const std::filesystem::path& out_png,
                          const std::string& gnuplot = "gnuplot");

/// Plots a flight log exported as CSV (`wheeltwin log export`, docs/log-format.md) into
/// `out_png`: the estimated and reference XY paths, body speeds (estimate, supervisor
/// setpoint, host command), wheel torques (the law's and the applied) and the period timing
/// (step time, wake-up lateness) vs time. The script is written beside it (.gp).
Result render_log_figure(const std::filesystem::path& log_csv, const std::filesystem::path& out_png,
                         const std::string& gnuplot = "gnuplot");

/// Plots a replay's comparison `replay_compare.csv` (`wheeltwin replay`, docs/log-format.md)
/// into `out_png`: the logged and replayed XY paths, speeds, yaw rates and the position error
/// vs time. The script is written beside it (.gp).
Result render_replay_figure(const std::filesystem::path& compare_csv,
                            const std::filesystem::path& out_png,
                            const std::string& gnuplot = "gnuplot");
/// One curve of a figure over time: a CSV with a t_s column, and its legend label.
struct FigureSeries {
  std::filesystem::path csv;
  std::string label;
};

/// Plots, for each series, the smallest of `columns` at each row against t_s into `out_png`
/// (and the .pdf beside it; script: out_png's stem + .gp, paths relative to its folder), e.g.
/// the lowest wheel load of several runs. Fails naming a missing file or column.
Result render_min_series_figure(std::span<const FigureSeries> series,
                                const std::vector<std::string>& columns, const std::string& title,
                                const std::string& y_label, const std::filesystem::path& out_png,
                                const std::string& gnuplot = "gnuplot");

/// A clustered bar chart of `value_columns` of `table_csv`, one cluster per row labelled by its
/// text column `label_column`, into `out_png` (.pdf and .gp beside it).
Result render_bars_figure(const std::filesystem::path& table_csv, const std::string& label_column,
                          const std::vector<std::string>& value_columns, const std::string& title,
                          const std::string& y_label, const std::filesystem::path& out_png,
                          const std::string& gnuplot = "gnuplot");

}  // namespace wheeltwin::render
