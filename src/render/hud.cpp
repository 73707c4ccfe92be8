#include "hud.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>

namespace wheeltwin::render {
namespace {
// points per line of the inset plot (at most mjMAXLINEPNT); the inset is about 450 px wide
constexpr std::size_t kPlotPoints = 400;
}  // namespace

void draw_hud(const mjrRect& rect, const HudSample& s, const mjrContext& con) {
  char values[512];
  std::snprintf(values, sizeof values,
                "%.2f s\n%s\n%.2f / %.2f\n%.3f m\n%.1f deg\n%.2f / %.2f m/s\n%.2f / %.2f rad/s\n"
                "%.1f / %.1f Nm",
                s.t_s, s.label.c_str(), s.theta_r, s.theta_l, s.pos_err_m,
                s.e_th_rad * 180.0 / 3.14159265358979323846, s.v_mps, s.ref_v_mps, s.w_radps,
                s.ref_w_radps, s.tau_r_Nm, s.tau_l_Nm);
  mjr_overlay(mjFONT_NORMAL, mjGRID_TOPLEFT, rect,
              "time\ncontroller\ntheta right / left\nposition error\nheading error\n"
              "speed / reference\nyaw rate / reference\ntorque right / left",
              values, &con);
}

void draw_overlay_hud(const mjrRect& rect, const std::vector<HudSample>& runs,
                      const mjrContext& con) {
  std::string titles = "time";
  char line[256];
  std::snprintf(line, sizeof line, "%.2f s", runs.empty() ? 0.0 : runs[0].t_s);
  std::string values = line;
  for (const auto& s : runs) {
    titles += "\n" + s.label;
    std::snprintf(line, sizeof line, "\n%.3f m  %.1f deg  %.2f m/s", s.pos_err_m,
                  s.e_th_rad * 180.0 / 3.14159265358979323846, s.v_mps);
    values += line;
  }
  mjr_overlay(mjFONT_NORMAL, mjGRID_TOPLEFT, rect, titles.c_str(), values.c_str(), &con);
}

void draw_label(const mjrRect& rect, const std::string& text, const mjrContext& con) {
  mjr_overlay(mjFONT_BIG, mjGRID_TOPRIGHT, rect, text.c_str(), nullptr, &con);
}

void draw_road_legend(const mjrRect& rect, const mjrContext& con) {
  // swatches stacked upwards from the bottom left, each name in a strip to its right
  const int row = con.charHeight + con.charHeight / 2;
  const int swatch = con.charHeight;
  const int pad = con.charHeight / 2;
  const int n = static_cast<int>(kRoadLegend.size());
  mjr_rectangle(mjrRect{rect.left, rect.bottom, 9 * con.charHeight, n * row + 2 * pad}, 0.1f, 0.1f,
                0.1f, 0.6f);
  for (int i = 0; i < n; ++i) {
    const Rgba c = theta_colour(kRoadLegend[i].theta);
    const int y = rect.bottom + pad + (n - 1 - i) * row;
    mjr_rectangle(mjrRect{rect.left + pad, y, swatch, swatch}, c[0], c[1], c[2], 1.0f);
    mjr_overlay(mjFONT_NORMAL, mjGRID_BOTTOMLEFT,
                mjrRect{rect.left + swatch, y - row / 2, 12 * con.charHeight, row + pad},
                kRoadLegend[i].name, nullptr, &con);
  }
}

ErrorPlot::ErrorPlot() : fig_(std::make_unique<mjvFigure>()) {
  mjv_defaultFigure(fig_.get());
}

void ErrorPlot::setup(double t_begin_s, double t_end_s, const std::vector<std::string>& names,
                      const std::vector<Rgba>& colours) {
  mjvFigure& f = *fig_;
  mjv_defaultFigure(&f);
  std::snprintf(f.title, sizeof f.title, "tracking errors");
  std::snprintf(f.xlabel, sizeof f.xlabel, "time [s]");
  std::snprintf(f.xformat, sizeof f.xformat, "%%.0f");
  std::snprintf(f.yformat, sizeof f.yformat, "%%.2f");
  f.flg_legend = 1;
  f.flg_extend = 1;
  f.range[0][0] = static_cast<float>(t_begin_s);
  f.range[0][1] = static_cast<float>(std::max(t_end_s, t_begin_s + 1e-3));
  f.range[1][0] = 0.0f;
  f.range[1][1] = 0.0f;
  f.figurergba[3] = 0.6f;
  f.gridsize[0] = 5;
  f.gridsize[1] = 5;
  const int n = std::min(static_cast<int>(names.size()), mjMAXLINE);
  for (int i = 0; i < n; ++i) {
    std::snprintf(f.linename[i], sizeof f.linename[i], "%s", names[i].c_str());
    if (i < static_cast<int>(colours.size())) std::copy_n(colours[i].data(), 3, f.linergb[i]);
  }
}

void ErrorPlot::set_line(int line, const std::vector<double>& t_s, const std::vector<double>& value,
                         double t_now) {
  if (line < 0 || line >= mjMAXLINE) return;
  mjvFigure& f = *fig_;
  int count = 0;
  // points up to the current time, decimated to about one per pixel of the inset
  const std::size_t n = std::min(t_s.size(), value.size());
  const std::size_t step = std::max<std::size_t>(1, (n + kPlotPoints - 1) / kPlotPoints);
  for (std::size_t i = 0; i < n && count < mjMAXLINEPNT; i += step) {
    if (t_s[i] > t_now) break;
    if (!std::isfinite(value[i])) continue;
    f.linedata[line][2 * count] = static_cast<float>(t_s[i]);
    f.linedata[line][2 * count + 1] = static_cast<float>(value[i]);
    ++count;
  }
  f.linepnt[line] = count;
}

void ErrorPlot::draw(const mjrRect& rect, const mjrContext& con) {
  mjr_figure(rect, fig_.get(), &con);
}

}  // namespace wheeltwin::render
