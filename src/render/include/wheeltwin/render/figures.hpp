// PNG figures through gnuplot (Debian's gnuplot-nox, pngcairo terminal), driven by a script
// that is written next to the figures so that a reader can re-run or edit it.
#pragma once

#include <filesystem>
#include <string>

#include "wheeltwin/render/result.hpp"

namespace wheeltwin::render {

/// Size of every figure [px].
inline constexpr int kFigureWidth_px = 1200;
inline constexpr int kFigureHeight_px = 800;

/// Writes the figures of one run into `run_dir` from its timeseries.csv:
/// fig_errors.png (position, x, y and heading errors vs time, dissertation Figs. 4.3/5.3),
/// fig_speeds_torques.png (linear and angular speed errors, wheel torques vs time),
/// fig_xy.png (actual and reference traces of C with start postures, Fig. 4.2),
/// fig_slip_loads.png (slip speeds and normal loads per wheel vs time); the script is
/// figures.gp. `gnuplot` is the executable. Fails naming a missing column, file or a gnuplot
/// error.
Result render_figures(const std::filesystem::path& run_dir, const std::string& gnuplot = "gnuplot");

/// Plots column `metric` against column `parameter` of a batch table `results_csv` into
/// `out_png` (points joined by lines in file order of the sorted parameter).
Result render_batch_figure(const std::filesystem::path& results_csv, const std::string& metric,
                           const std::string& parameter, const std::filesystem::path& out_png,
                           const std::string& gnuplot = "gnuplot");

/// Plots a planner table `plan_csv` (t_s, s_m, x_m, y_m, heading_rad, v_mps, w_radps,
/// curvature_1pm, a_long_mps2, a_lat_mps2, jerk_mps3) into `out_png`: the XY path, speed,
/// curvature and accelerations vs arc length.
Result render_plan_figure(const std::filesystem::path& plan_csv,
                          const std::filesystem::path& out_png,
                          const std::string& gnuplot = "gnuplot");

/// Plots a flight log exported as CSV (`wheeltwin log export`, docs/log-format.md) into
/// `out_png`: the estimated and reference XY paths, body speeds (estimate, supervisor
/// setpoint, host command), wheel torques (the law's and the applied) and the period timing
/// (step time, wake-up lateness) vs time. The script is written beside it (.gp).
Result render_log_figure(const std::filesystem::path& log_csv, const std::filesystem::path& out_png,
                         const std::string& gnuplot = "gnuplot");

}  // namespace wheeltwin::render
