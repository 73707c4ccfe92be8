#include "hud.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <sstream>

namespace wheeltwin::render {
namespace {

constexpr double kDeg = 180.0 / 3.14159265358979323846;
// points per line of the inset plot (at most mjMAXLINEPNT); an inset is at most ~600 px wide
constexpr std::size_t kPlotPoints = 400;
constexpr float kStripGrey = 0.12f;

// width of a text in the normal (or big) font [px], widest line
int text_width(const std::string& text, const mjrContext& con, bool big = false) {
  int best = 0, w = 0;
  for (unsigned char c : text) {
    if (c == '\n') {
      best = std::max(best, w);
      w = 0;
      continue;
    }
    w += big ? con.charWidthBig[c] : con.charWidth[c];
  }
  return std::max(best, w);
}

std::string format(const char* f, double a, double b = 0.0) {
  char text[128];
  std::snprintf(text, sizeof text, f, a, b);
  return text;
}

mjrRect to_mjr(const PixelRect& r) {
  return mjrRect{r.left, r.bottom, r.width, r.height};
}

// text at the top left of `r` (mjr_overlay pads it and shades a box behind it)
void text_at(const mjrRect& r, const std::string& text, const mjrContext& con, bool big = false) {
  mjr_overlay(big ? mjFONT_BIG : mjFONT_NORMAL, mjGRID_TOPLEFT, r, text.c_str(), nullptr, &con);
}

}  // namespace

int title_band_height(const std::string& title, const mjrContext& con) {
  return title.empty() ? 0 : con.charHeightBig + con.charHeight / 2;
}

namespace {

// the strip's background and the title in large type at its top left (kept: the background
// below the title band only); returns the band's height [px]
int draw_title(const PixelRect& r, const std::string& title, const mjrContext& con, bool kept) {
  const int band = title_band_height(title, con);
  if (kept) {
    mjr_rectangle(mjrRect{r.left, r.bottom, r.width, r.height - band}, kStripGrey, kStripGrey,
                  kStripGrey, 1.0f);
    return band;
  }
  mjr_rectangle(to_mjr(r), kStripGrey, kStripGrey, kStripGrey, 1.0f);
  if (!title.empty()) text_at(to_mjr(r), title, con, true);
  return band;
}

}  // namespace

std::vector<HudText> hud_blocks(const HudSample& s) {
  HudText a, b;
  a.titles = "time\nlaw\ntheta right / left\nposition error";
  a.values = format("%.2f s", s.t_s) + "\n" + s.law + "\n" +
             format("%.2f / %.2f", s.theta_r, s.theta_l) + "\n" + format("%.3f m", s.pos_err_m);
  b.titles = "heading error\nspeed / reference\nyaw rate / reference\ntorque right / left";
  b.values = format("%.1f deg", s.e_th_rad * kDeg) + "\n" +
             format("%.2f / %.2f m/s", s.v_mps, s.ref_v_mps) + "\n" +
             format("%.2f / %.2f rad/s", s.w_radps, s.ref_w_radps) + "\n" +
             format("%.1f / %.1f N m", s.tau_r_Nm, s.tau_l_Nm);
  return {a, b};
}

std::vector<std::string> overlay_hud_columns(const std::vector<std::string>& labels,
                                             const std::vector<HudSample>& runs) {
  std::vector<std::string> cols = {"run", "law", "position error", "heading error", "speed"};
  for (std::size_t i = 0; i < runs.size(); ++i) {
    const HudSample& s = runs[i];
    const std::string cells[5] = {
        i < labels.size() ? labels[i] : std::string(), s.law, format("%.3f m", s.pos_err_m),
        format("%.1f deg", s.e_th_rad * kDeg), format("%.2f m/s", s.v_mps)};
    for (int c = 0; c < 5; ++c) cols[c].append(1, '\n').append(cells[c]);
  }
  return cols;
}

int hud_strip_height(const mjrContext& con, int rows) {
  return con.charHeightBig + rows * con.charHeight + 2 * con.charHeight;
}

void draw_hud(const PixelRect& r, const std::string& title, const HudSample& s,
              const mjrContext& con, bool title_kept) {
  const int top = draw_title(r, title, con, title_kept);
  // two blocks side by side under the title
  int left = r.left;
  for (const HudText& block : hud_blocks(s)) {
    const mjrRect area{left, r.bottom, r.left + r.width - left, r.height - top};
    mjr_overlay(mjFONT_NORMAL, mjGRID_TOPLEFT, area, block.titles.c_str(), block.values.c_str(),
                &con);
    left += text_width(block.titles, con) + text_width(block.values, con) + 3 * con.charHeight;
  }
}

void draw_overlay_hud(const PixelRect& r, const std::string& title,
                      const std::vector<std::string>& labels, const std::vector<Rgba>& colours,
                      const std::vector<HudSample>& runs, const mjrContext& con, bool title_kept) {
  const int top = draw_title(r, title, con, title_kept);
  const int swatch = con.charHeight * 2 / 3;
  int left = r.left + swatch + con.charHeight / 2;
  const auto cols = overlay_hud_columns(labels, runs);
  // a swatch of each run's colour before its row (rows under the header row)
  for (std::size_t i = 0; i < runs.size() && i < colours.size(); ++i) {
    const int y = r.bottom + r.height - top - con.charHeight / 2 -
                  static_cast<int>(i + 2) * con.charHeight + (con.charHeight - swatch) / 2;
    mjr_rectangle(mjrRect{r.left + con.charHeight / 3, y, swatch, swatch}, colours[i][0],
                  colours[i][1], colours[i][2], 1.0f);
  }
  for (const std::string& col : cols) {
    mjr_overlay(mjFONT_NORMAL, mjGRID_TOPLEFT, mjrRect{left, r.bottom, r.width, r.height - top},
                col.c_str(), nullptr, &con);
    left += text_width(col, con) + 2 * con.charHeight;
  }
}

void draw_legend(const PixelRect& r, const LegendSpec& spec, const mjrContext& con) {
  mjr_rectangle(to_mjr(r), kStripGrey, kStripGrey, kStripGrey, 1.0f);
  const int row = con.charHeight + con.charHeight / 3;
  const int pad = con.charHeight / 2;
  const int swatch_w = 2 * con.charHeight, swatch_h = con.charHeight * 2 / 3;
  int y = r.bottom + r.height - pad - row;
  const float grey = kStripGrey;
  // one entry: a swatch (a bar, or a thin line) and its text
  const auto entry = [&](int x, const Rgba& c, bool line, const std::string& text) {
    const int h = line ? std::max(3, swatch_h / 3) : swatch_h;
    const int yy = y + (row - h) / 2;
    // blend translucent swatches over the strip's grey, as they show over the road
    const float a = c[3];
    mjr_rectangle(mjrRect{x, yy, swatch_w, h}, a * c[0] + (1 - a) * grey, a * c[1] + (1 - a) * grey,
                  a * c[2] + (1 - a) * grey, 1.0f);
    text_at(mjrRect{x + swatch_w, y - row, r.left + r.width - x - swatch_w, 2 * row}, text, con);
    return x + swatch_w + 2 * pad + text_width(text, con);
  };
  const int x0 = r.left + pad;
  entry(x0, spec.ghost, false, "ghost: reference pose");
  y -= row;
  entry(x0, spec.reference, true, "reference path");
  for (std::size_t i = 0; i < spec.runs.size(); ++i) {
    y -= row;
    const std::string label = i < spec.run_labels.size() && !spec.run_labels[i].empty()
                                  ? "actual path: " + spec.run_labels[i]
                                  : "actual path";
    entry(x0, spec.runs[i], true, label);
  }
  if (spec.thetas.empty()) return;
  // road condition: the values present, in one or two rows
  y -= row;
  text_at(mjrRect{x0 - pad, y - row, r.width, 2 * row}, "road theta (1 dry; larger: slippery)",
          con);
  y -= row;
  int x = x0;
  for (double theta : spec.thetas) {
    const std::string text = format("%g", theta) + "  ";
    if (x + swatch_w + 3 * pad + text_width(text, con) > r.left + r.width) {
      x = x0;
      y -= row;
    }
    x = entry(x, theta_colour(theta), false, text);
  }
}

ErrorPlot::ErrorPlot() : fig_(std::make_unique<mjvFigure>()) {
  mjv_defaultFigure(fig_.get());
}

void ErrorPlot::setup(const std::string& title, const NiceAxis& time, const NiceAxis& value,
                      const std::vector<Rgba>& colours) {
  mjvFigure& f = *fig_;
  mjv_defaultFigure(&f);
  std::snprintf(f.title, sizeof f.title, "%s", title.c_str());
  std::snprintf(f.xlabel, sizeof f.xlabel, "time [s]");
  std::snprintf(f.xformat, sizeof f.xformat, "%s", time.format().c_str());
  std::snprintf(f.yformat, sizeof f.yformat, "%s", value.format().c_str());
  f.flg_legend = 0;
  f.flg_extend = 0;
  f.range[0][0] = static_cast<float>(time.lo);
  f.range[0][1] = static_cast<float>(time.hi);
  f.range[1][0] = static_cast<float>(value.lo);
  f.range[1][1] = static_cast<float>(value.hi);
  f.gridsize[0] = time.count;
  f.gridsize[1] = value.count;
  f.figurergba[0] = f.figurergba[1] = f.figurergba[2] = kStripGrey;
  f.figurergba[3] = 1.0f;
  f.linewidth = 2.0f;
  const int n = std::min(static_cast<int>(colours.size()), mjMAXLINE);
  for (int i = 0; i < n; ++i) std::copy_n(colours[i].data(), 3, f.linergb[i]);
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

void ErrorPlot::draw(const PixelRect& r, const mjrContext& con) {
  mjr_figure(to_mjr(r), fig_.get(), &con);
}

}  // namespace wheeltwin::render
