// Overlays drawn over a rendered tile: the HUD text, run labels, the road legend and the
// inset plot of tracking errors (mjvFigure + mjr_figure).
#pragma once

#include <mujoco/mujoco.h>

#include <memory>
#include <string>
#include <vector>

#include "scene_decor.hpp"

namespace wheeltwin::render {

/// What the HUD shows for one run at one time.
struct HudSample {
  std::string label;
  double t_s = 0, theta_r = 1, theta_l = 1, pos_err_m = 0, e_th_rad = 0;
  double v_mps = 0, ref_v_mps = 0, w_radps = 0, ref_w_radps = 0, tau_r_Nm = 0, tau_l_Nm = 0;
};

/// Draws the HUD text of one run (top left of `rect`).
void draw_hud(const mjrRect& rect, const HudSample& s, const mjrContext& con);
/// Draws a compact HUD with one line per run for an overlay (top left of `rect`).
void draw_overlay_hud(const mjrRect& rect, const std::vector<HudSample>& runs,
                      const mjrContext& con);
/// Draws a label in large type at the top right of `rect`.
void draw_label(const mjrRect& rect, const std::string& text, const mjrContext& con);
/// Draws the road-condition legend at the bottom left of `rect`.
void draw_road_legend(const mjrRect& rect, const mjrContext& con);

/// Inset plot of tracking errors over time: position error [m] and heading error [rad] of
/// each run, drawn growing from t_begin to the current time over a fixed time axis.
class ErrorPlot {
 public:
  ErrorPlot();
  /// Sets the time axis and the line names (at most mjMAXLINE).
  void setup(double t_begin_s, double t_end_s, const std::vector<std::string>& names,
             const std::vector<Rgba>& colours);
  /// Sets line `line` to the points (t, value) with t <= t_now, at most mjMAXLINEPNT.
  void set_line(int line, const std::vector<double>& t_s, const std::vector<double>& value,
                double t_now);
  /// Draws the plot into `rect`.
  void draw(const mjrRect& rect, const mjrContext& con);

 private:
  std::unique_ptr<mjvFigure> fig_;
};

}  // namespace wheeltwin::render
