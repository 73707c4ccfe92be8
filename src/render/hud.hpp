// Overlays drawn in a tile's own screen areas (never over the scene): the title and HUD text
// above the scene, the legend and the inset plots of tracking errors below it.
#pragma once

#include <mujoco/mujoco.h>

#include <memory>
#include <string>
#include <vector>

#include "scene_decor.hpp"
#include "wheeltwin/render/frame_renderer.hpp"
#include "wheeltwin/render/framing.hpp"
#include "wheeltwin/render/nice_axis.hpp"

namespace wheeltwin::render {

/// A block of HUD text: row titles and values, one row per line.
struct HudText {
  std::string titles, values;
};

/// The HUD of one run in two blocks of four rows (time, law, theta, position error | heading
/// error, speed, yaw rate, torques).
std::vector<HudText> hud_blocks(const HudSample& s);

/// The overlay HUD's table: a header row and one row per run, as columns (run, position
/// error, heading error, speed); each column's text has one line per row.
std::vector<std::string> overlay_hud_columns(const std::vector<std::string>& labels,
                                             const std::vector<HudSample>& runs);

/// Height of the strip above the scene [px] for `rows` rows of HUD text under the title.
int hud_strip_height(const mjrContext& con, int rows);

/// Height of the band at the top of a HUD strip that holds `title` [px] (0 when empty).
int title_band_height(const std::string& title, const mjrContext& con);

/// Draws the title (large type) and the HUD blocks into the strip `r`. With title_kept, the
/// title band is left as it is (the caller puts back the pixels it kept of it).
void draw_hud(const PixelRect& r, const std::string& title, const HudSample& s,
              const mjrContext& con, bool title_kept = false);
/// Draws the title and the overlay HUD table, each run's row with a swatch of its colour
/// (title_kept as for draw_hud).
void draw_overlay_hud(const PixelRect& r, const std::string& title,
                      const std::vector<std::string>& labels, const std::vector<Rgba>& colours,
                      const std::vector<HudSample>& runs, const mjrContext& con,
                      bool title_kept = false);

/// What the legend shows: the ghost and reference colours, each run's trace colour and
/// label, the theta values present on the road.
struct LegendSpec {
  Rgba ghost, reference;
  std::vector<Rgba> runs;
  std::vector<std::string> run_labels;
  std::vector<double> thetas;
};

/// Draws the legend into `r` (left aligned, rows from the top).
void draw_legend(const PixelRect& r, const LegendSpec& spec, const mjrContext& con);

/// Inset plot of one tracking error over time, with fixed (shared) axes, drawn growing from
/// the start to the current time.
class ErrorPlot {
 public:
  ErrorPlot();
  /// Sets the title, the axes and the line colours (at most mjMAXLINE lines).
  void setup(const std::string& title, const NiceAxis& time, const NiceAxis& value,
             const std::vector<Rgba>& colours);
  /// Sets line `line` to the points (t, value) with t <= t_now, at most mjMAXLINEPNT.
  void set_line(int line, const std::vector<double>& t_s, const std::vector<double>& value,
                double t_now);
  /// Draws the plot into `r`.
  void draw(const PixelRect& r, const mjrContext& con);

 private:
  std::unique_ptr<mjvFigure> fig_;
};

}  // namespace wheeltwin::render
