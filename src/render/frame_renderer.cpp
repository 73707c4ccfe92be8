#include "wheeltwin/render/frame_renderer.hpp"

#include <GL/gl.h>
#include <mujoco/mujoco.h>

#include <algorithm>
#include <cmath>

#include "camera_rig.hpp"
#include "hud.hpp"
#include "osmesa_context.hpp"
#include "scene_decor.hpp"
#include "wheeltwin/common/timeseries_column_names.hpp"

namespace wheeltwin::render {

namespace {

namespace column = common::column;

constexpr double kPi = 3.14159265358979323846;
constexpr std::size_t kMaxTracePoints = 150;  // per trace; older points are decimated
constexpr double kTraceHeight_m = 0.01;
constexpr double kTraceLayer_m = 0.006;  // height between the trace lines drawn on each other
constexpr double kTraceWidth_px = 3.0;
constexpr double kOutlineWidth_px = 6.0;  // the dark line under each trace
constexpr double kRunLift_m = 0.004;      // overlay: each further run this much higher
constexpr double kSameGhost_m = 0.01;
constexpr float kOverlayAlpha = 0.75f;  // overlay: opacity of the further runs' chairs     //
                                        // overlay: ghosts closer than this are drawn once
constexpr int kFrameMargin_px = 8;      // free pixels around the fitted region
constexpr double kFloorGrid = 8.0;      // fast: quads per side of a floor plane
// reference: white ghost and path; runs: the Okabe-Ito colour-blind-safe palette (orange,
// sky blue, bluish green, reddish purple), none of them the chair's own colours
constexpr Rgba kReference = {0.97f, 0.97f, 0.97f, 1.0f};
constexpr Rgba kGhost = {0.97f, 0.97f, 0.97f, 0.45f};
constexpr Rgba kTraceOutline = {0.05f, 0.05f, 0.05f, 1.0f};
constexpr std::array<Rgba, 4> kRunColours = {{{0.902f, 0.624f, 0.0f, 1.0f},
                                              {0.337f, 0.706f, 0.914f, 1.0f},
                                              {0.0f, 0.620f, 0.451f, 1.0f},
                                              {0.800f, 0.475f, 0.655f, 1.0f}}};

// interpolates an angle across the +-pi wrap
double interpolate_angle(const CsvTable& t, std::size_t col, std::size_t row, double frac) {
  const double a = t.at(row, col);
  if (frac <= 0.0 || row + 1 >= t.rows()) return a;
  const double diff = std::remainder(t.at(row + 1, col) - a, 2.0 * kPi);
  return a + frac * diff;
}

// one run drawn in a tile: its states, columns and decimated traces
struct RunView {
  const RunRecord* rec = nullptr;
  mjData* d = nullptr;
  mjData* ghost = nullptr;
  int root_adr = 0;           // qpos address of the free joint 'root'
  std::vector<int> quat_adr;  // qpos addresses of quaternions to renormalise
  double d_m = 0.0;           // distance of C ahead of P along the heading
  bool ghost_valid = false;   // the reference pose at the current time is finite
  int c_x, c_y, c_th, c_rx, c_ry, c_rth, c_v, c_w, c_rv, c_rw, c_pe, c_eth, c_tr, c_tl, c_thr,
      c_thl;
  std::vector<std::size_t> trace_rows;
  std::vector<double> trace_ground_m;  // height of the chair's ground at each trace row
  double axle_height_m = 0.0;          // P above the ground at qpos0
  std::vector<double> t_s, pos_err_m, e_th_deg;
  Rgba colour{};
  std::string label;
  double ghost_x = 0, ghost_y = 0, ghost_th = 0;  // the reference pose now
};

// fast: a screen area whose pixels never change, kept from the first frame and put into every
// later one (cheaper than drawing its text again)
struct StaticPatch {
  PixelRect rect;
  std::vector<std::uint8_t> pixels;

  // keeps the area of frame (rgba, frame_width wide) the first time, restores it afterwards
  void copy(int frame_width, std::uint8_t* frame) {
    if (rect.width <= 0 || rect.height <= 0) return;
    const std::size_t row_bytes = static_cast<std::size_t>(rect.width) * 4;
    const bool keep = pixels.empty();
    if (keep) pixels.resize(row_bytes * rect.height);
    for (int y = 0; y < rect.height; ++y) {
      std::uint8_t* line =
          frame + (static_cast<std::size_t>(y + rect.bottom) * frame_width + rect.left) * 4;
      std::uint8_t* kept = pixels.data() + y * row_bytes;
      if (keep) {
        std::copy_n(line, row_bytes, kept);
      } else {
        std::copy_n(kept, row_bytes, line);
      }
    }
  }
};

// a viewport with its own model, scene, context and camera
struct Tile {
  mjModel* m = nullptr;
  mjvScene scn{};
  mjrContext con{};
  mjvOption opt{};
  mjvCamera cam{};
  mjrRect rect{};
  TileLayout layout;  // screen areas, frame coordinates
  TopView view;
  ChairExtent chair;
  FloorLight light;
  std::vector<RunView> runs;
  RoadGeoms road;
  double base_theta = 1.0;
  LegendSpec legend;
  std::string title;
  int occupant_body = -1;  // left out of the reference ghost (-1: the model has none)
  // fast: the title band and the legend, drawn once and copied into later frames (they never
  // change)
  StaticPatch title_patch, legend_patch;
  ErrorPlot pos_plot, heading_plot;

  ~Tile() {
    for (auto& r : runs) {
      if (r.d != nullptr) mj_deleteData(r.d);
      if (r.ghost != nullptr) mj_deleteData(r.ghost);
    }
    mjr_freeContext(&con);
    mjv_freeScene(&scn);
    if (m != nullptr) mj_deleteModel(m);
  }
};

// poses the run's mjData at time t from replay.csv (linear, quaternions renormalised)
void pose_run(const mjModel* m, RunView& r, double t) {
  const CsvTable& rp = r.rec->replay;
  std::size_t row;
  double frac;
  locate_time(rp, t, row, frac);
  for (int i = 0; i < m->nq; ++i) r.d->qpos[i] = interpolate(rp, i + 1, row, frac);
  for (int a : r.quat_adr) mju_normalize4(r.d->qpos + a);
  mj_kinematics(m, r.d);
  mj_comPos(m, r.d);
  mj_camlight(m, r.d);
}

// poses the ghost at the reference posture: the actual state moved so that its axle point
// lies d behind C_r along the reference heading and turned by the heading difference
void pose_ghost(const mjModel* m, RunView& r, double ref_x, double ref_y, double ref_th,
                double th) {
  mju_copy(r.ghost->qpos, r.d->qpos, m->nq);
  mjtNum* pos = r.ghost->qpos + r.root_adr;
  pos[0] = ref_x - r.d_m * std::cos(ref_th);
  pos[1] = ref_y - r.d_m * std::sin(ref_th);
  mjtNum turn[4];
  const mjtNum z_axis[3] = {0, 0, 1};
  mju_axisAngle2Quat(turn, z_axis, ref_th - th);
  mju_mulQuat(pos + 3, turn, r.d->qpos + r.root_adr + 3);
  mj_kinematics(m, r.ghost);
}

// plane geoms drawn as at most kFloorGrid x kFloorGrid quads
void coarsen_floor_grid(mjModel* m) {
  for (int g = 0; g < m->ngeom; ++g) {
    if (m->geom_type[g] != mjGEOM_PLANE) continue;
    mjtNum* size = m->geom_size + 3 * g;
    size[2] = std::max(size[2], 2.0 * std::max(size[0], size[1]) / kFloorGrid);
  }
}

// the free joint named root, else the first free joint; -1 when none
int find_root_joint(const mjModel* m) {
  const int id = mj_name2id(m, mjOBJ_JOINT, "root");
  if (id >= 0 && m->jnt_type[id] == mjJNT_FREE) return id;
  for (int j = 0; j < m->njnt; ++j) {
    if (m->jnt_type[j] == mjJNT_FREE) return j;
  }
  return -1;
}

// height of the ground under the chair at time t [m]: its axle point's height above the
// height it has on the floor (ramps lift it; traces are drawn on it)
double ground_height(const RunView& r, double t) {
  std::size_t row;
  double frac;
  locate_time(r.rec->replay, t, row, frac);
  const double z = interpolate(r.rec->replay, r.root_adr + 3, row, frac) - r.axle_height_m;
  return std::isfinite(z) ? std::max(z, 0.0) : 0.0;
}

// columns, quaternion addresses, d and decimated traces of one run
bool prepare_run(const mjModel* m, const RunRecord& rec, RunView& r, std::string& error) {
  r.rec = &rec;
  if (static_cast<int>(rec.replay.cols()) - 1 != m->nq) {
    error = (rec.dir / "replay.csv").string() + ": " + std::to_string(rec.replay.cols() - 1) +
            " qpos columns, model " + rec.model.string() + " has nq = " + std::to_string(m->nq);
    return false;
  }
  const int root = find_root_joint(m);
  if (root < 0) {
    error = rec.model.string() + ": no free joint 'root' (the chair's chassis)";
    return false;
  }
  r.root_adr = m->jnt_qposadr[root];
  for (int j = 0; j < m->njnt; ++j) {
    if (m->jnt_type[j] == mjJNT_FREE) r.quat_adr.push_back(m->jnt_qposadr[j] + 3);
    if (m->jnt_type[j] == mjJNT_BALL) r.quat_adr.push_back(m->jnt_qposadr[j]);
  }
  const CsvTable& ts = rec.timeseries;
  r.c_x = ts.find(column::x_m);
  r.c_y = ts.find(column::y_m);
  r.c_th = ts.find(column::th_rad);
  r.c_rx = ts.find(column::ref_x_m);
  r.c_ry = ts.find(column::ref_y_m);
  r.c_rth = ts.find(column::ref_th_rad);
  r.c_v = ts.find(column::v_mps);
  r.c_w = ts.find(column::w_radps);
  r.c_rv = ts.find(column::ref_v_mps);
  r.c_rw = ts.find(column::ref_w_radps);
  r.c_pe = ts.find(column::pos_err_m);
  r.c_eth = ts.find(column::e_th_rad);
  r.c_tr = ts.find(column::tau_r_Nm);
  r.c_tl = ts.find(column::tau_l_Nm);
  r.c_thr = ts.find(column::theta_r);
  r.c_thl = ts.find(column::theta_l);

  // d: mean offset of C (time series) ahead of P (replay root) along the heading
  const std::size_t n = ts.rows();
  const std::size_t step = std::max<std::size_t>(1, n / 50);
  double sum = 0.0;
  int count = 0;
  for (std::size_t i = 0; i < n; i += step) {
    std::size_t row;
    double frac;
    locate_time(rec.replay, ts.at(i, 0), row, frac);
    const double px = interpolate(rec.replay, r.root_adr + 1, row, frac);
    const double py = interpolate(rec.replay, r.root_adr + 2, row, frac);
    const double th = ts.at(i, r.c_th);
    const double di = (ts.at(i, r.c_x) - px) * std::cos(th) + (ts.at(i, r.c_y) - py) * std::sin(th);
    if (std::isfinite(di)) {
      sum += di;
      ++count;
    }
  }
  r.d_m = count > 0 ? sum / count : 0.0;

  // decimated trace rows and plot series
  const std::size_t tstep = std::max<std::size_t>(1, (n + kMaxTracePoints - 1) / kMaxTracePoints);
  r.axle_height_m = m->qpos0[r.root_adr + 2];
  for (std::size_t i = 0; i < n; i += tstep) {
    r.trace_rows.push_back(i);
    r.trace_ground_m.push_back(ground_height(r, ts.at(i, 0)));
  }
  for (std::size_t i = 0; i < n; ++i) {
    r.t_s.push_back(ts.at(i, 0));
    r.pos_err_m.push_back(ts.at(i, r.c_pe));
    r.e_th_deg.push_back(ts.at(i, r.c_eth) * 180.0 / kPi);
  }
  r.d = mj_makeData(m);
  r.ghost = mj_makeData(m);
  return true;
}

// trace of columns (cx, cy) up to time t, ending at the interpolated current point
void add_trace(const RunView& r, int cx, int cy, double t, double z, const Rgba& rgba,
               double width_px, mjvScene& scn) {
  const CsvTable& ts = r.rec->timeseries;
  double prev[3] = {0, 0, z};
  bool have_prev = false;
  for (std::size_t k = 0; k < r.trace_rows.size(); ++k) {
    const std::size_t i = r.trace_rows[k];
    if (ts.at(i, 0) > t) break;
    const double p[3] = {ts.at(i, cx), ts.at(i, cy), z + r.trace_ground_m[k]};
    if (have_prev && !add_line(prev, p, rgba, width_px, scn)) return;
    mju_copy3(prev, p);
    have_prev = true;
  }
  std::size_t row;
  double frac;
  locate_time(ts, t, row, frac);
  const double now[3] = {interpolate(ts, cx, row, frac), interpolate(ts, cy, row, frac),
                         z + ground_height(r, t)};
  if (have_prev) add_line(prev, now, rgba, width_px, scn);
}

HudSample sample_hud(const RunView& r, double t) {
  const CsvTable& ts = r.rec->timeseries;
  std::size_t row;
  double frac;
  locate_time(ts, t, row, frac);
  const auto v = [&](int c) { return interpolate(ts, c, row, frac); };
  HudSample s;
  s.law = r.rec->controller.empty() ? "(unknown law)" : r.rec->controller;
  s.t_s = t;
  s.theta_r = v(r.c_thr);
  s.theta_l = v(r.c_thl);
  s.pos_err_m = v(r.c_pe);
  s.e_th_rad = v(r.c_eth);
  s.v_mps = v(r.c_v);
  s.ref_v_mps = v(r.c_rv);
  s.w_radps = v(r.c_w);
  s.ref_w_radps = v(r.c_rw);
  s.tau_r_Nm = v(r.c_tr);
  s.tau_l_Nm = v(r.c_tl);
  return s;
}

}  // namespace

struct FrameRenderer::Impl {
  OsmesaContext gl;
  RenderOptions options;
  std::vector<std::unique_ptr<Tile>> tiles;
  double t0 = 0.0, t1 = 0.0;
  bool pretty = false;
  bool overlay = false;
  std::vector<std::uint8_t> composite;  // pretty: tiles read back and assembled, rgba
  std::vector<std::uint8_t> tile_rgb;   // pretty: one tile read back, rgb
  RenderProfile* profile = nullptr;
};

namespace {

// pretty: reads the resolved multisampled tile back into its place in the composite frame
void copy_tile(Tile& t, int frame_width, std::vector<std::uint8_t>& tile_rgb,
               std::vector<std::uint8_t>& composite) {
  const mjrRect local{0, 0, t.rect.width, t.rect.height};
  mjr_readPixels(tile_rgb.data(), nullptr, local, &t.con);
  for (int y = 0; y < t.rect.height; ++y) {
    const std::uint8_t* src = tile_rgb.data() + static_cast<std::size_t>(y) * t.rect.width * 3;
    std::uint8_t* dst =
        composite.data() +
        (static_cast<std::size_t>(y + t.rect.bottom) * frame_width + t.rect.left) * 4;
    for (int x = 0; x < t.rect.width; ++x) {
      dst[4 * x] = src[3 * x];
      dst[4 * x + 1] = src[3 * x + 1];
      dst[4 * x + 2] = src[3 * x + 2];
      dst[4 * x + 3] = 255;
    }
  }
}

}  // namespace

FrameRenderer::FrameRenderer() : impl_(std::make_unique<Impl>()) {}
FrameRenderer::~FrameRenderer() {
  impl_->tiles.clear();
}

bool FrameRenderer::init(std::span<const RunRecord> runs, const RenderOptions& options,
                         std::string& error) {
  Impl& s = *impl_;
  s.options = options;
  s.pretty = options.quality == Quality::pretty;
  s.overlay = options.layout == Layout::overlay && runs.size() > 1;
  if (runs.empty()) {
    error = "render: no runs given";
    return false;
  }
  if (options.width <= 0 || options.height <= 0 || options.width % 2 || options.height % 2) {
    error = "render: size " + std::to_string(options.width) + "x" + std::to_string(options.height) +
            " must be positive and even (H.264 yuv420p)";
    return false;
  }
  if (!(options.fps > 0.0)) {
    error = "render: fps = " + std::to_string(options.fps) + ": must be > 0";
    return false;
  }
  if (!s.gl.create(options.width, options.height, error)) return false;
  if (s.pretty) {
    s.composite.assign(static_cast<std::size_t>(options.width) * options.height * 4, 0);
    s.tile_rgb.assign(static_cast<std::size_t>(options.width) * options.height * 3, 0);
  }

  // time span: union of the runs, clamped by the options
  s.t0 = 1e300;
  s.t1 = -1e300;
  for (const auto& r : runs) {
    s.t0 = std::min(s.t0, r.timeseries.at(0, 0));
    s.t1 = std::max(s.t1, r.timeseries.at(r.timeseries.rows() - 1, 0));
  }
  if (options.t_begin_s >= 0.0) s.t0 = std::max(s.t0, options.t_begin_s);
  if (options.t_end_s >= 0.0) s.t1 = std::min(s.t1, options.t_end_s);
  if (s.t1 < s.t0) s.t1 = s.t0;

  // tiles: one per run side by side, or one holding every run
  const int ntiles = s.overlay ? 1 : static_cast<int>(runs.size());
  const int tile_w = (options.width / ntiles) & ~1;
  for (int k = 0; k < ntiles; ++k) {
    auto tile = std::make_unique<Tile>();
    Tile& t = *tile;
    s.tiles.push_back(std::move(tile));
    const RunRecord& first = runs[k];
    char err[1000] = "";
    t.m = mj_loadXML(first.model.c_str(), nullptr, err, sizeof err);
    if (t.m == nullptr) {
      error = "render: model " + first.model.string() + " of run " + first.dir.string() +
              " does not load: " + err;
      return false;
    }
    t.rect = mjrRect{k * tile_w, 0, k + 1 == ntiles ? options.width - k * tile_w : tile_w,
                     options.height};
    // off-screen buffer of one tile (pretty renders there, fast into the window buffer)
    t.m->vis.global.offwidth = t.rect.width;
    t.m->vis.global.offheight = t.rect.height;
    t.m->vis.quality.offsamples = s.pretty ? 4 : 0;
    t.m->vis.quality.shadowsize = s.pretty ? 2048 : 256;
    t.occupant_body = mj_name2id(t.m, mjOBJ_BODY, "occupant");
    // fast: coarser spheres, capsules and cylinders (MuJoCo's defaults are 28 x 16), and
    // floor planes as a few large quads (MuJoCo grids them at their size[2] spacing, up to
    // 200 x 200 quads, for lighting only: the floor is drawn unlit and unshadowed here)
    if (!s.pretty) {
      t.m->vis.quality.numslices = 14;
      t.m->vis.quality.numstacks = 8;
      coarsen_floor_grid(t.m);
    }

    // the runs of this tile
    const std::size_t r_begin = s.overlay ? 0 : k;
    const std::size_t r_end = s.overlay ? runs.size() : k + 1;
    for (std::size_t i = r_begin; i < r_end; ++i) {
      RunView r;
      if (!prepare_run(t.m, runs[i], r, error)) {
        if (r.d != nullptr) mj_deleteData(r.d);
        if (s.overlay) error += " (overlay needs runs of one model; use side_by_side)";
        return false;
      }
      r.colour = kRunColours[i % kRunColours.size()];
      r.label = i < options.labels.size() && !options.labels[i].empty() ? options.labels[i]
                : !runs[i].scenario.empty()                             ? runs[i].scenario
                                            : runs[i].dir.filename().string();
      t.runs.push_back(std::move(r));
    }
    const int root = find_root_joint(t.m);
    t.chair = chair_extent(t.m, t.m->jnt_bodyid[root]);
    t.light = floor_light(t.m);
    t.base_theta = first.base_theta;
    build_road_geoms(first.patches, first.ramps, first.obstacles, t.light, t.road);

    // scene, options, context
    const int maxgeom = t.m->ngeom * (2 * static_cast<int>(t.runs.size()) + 1) +
                        static_cast<int>(t.road.geoms.size()) +
                        static_cast<int>(t.runs.size() * 4 * kMaxTracePoints) + 1000;
    mjv_defaultScene(&t.scn);
    mjv_makeScene(t.m, &t.scn, maxgeom);
    t.scn.flags[mjRND_SHADOW] = s.pretty;
    t.scn.flags[mjRND_REFLECTION] = s.pretty;
    t.scn.flags[mjRND_SKYBOX] = s.pretty;
    mjv_defaultOption(&t.opt);
    mjr_defaultContext(&t.con);
    mjr_makeContext(t.m, &t.con, options.height > 800 ? mjFONTSCALE_150 : mjFONTSCALE_100);
    // fast: textures filtered bilinearly without mipmaps; llvmpipe's trilinear filtering of
    // the floor costs about 13 % of the frame (bench_render, interleaved runs)
    if (!s.pretty) {
      for (int i = 0; i < t.con.ntexture; ++i) {
        if (t.con.textureType[i] != mjTEXTURE_2D) continue;
        glBindTexture(GL_TEXTURE_2D, t.con.texture[i]);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
      }
    }
    if (s.pretty && t.con.offFBO == 0) {
      error = "render: the off-screen framebuffer could not be created";
      return false;
    }

    // screen areas: the hud rows above the scene (a header and a row per run in overlay)
    const int rows = s.overlay ? 1 + static_cast<int>(t.runs.size()) : 4;
    t.layout = layout_tile(PixelRect{t.rect.left, t.rect.bottom, t.rect.width, t.rect.height},
                           options.hud, hud_strip_height(t.con, rows));
    const RunView& lead = t.runs.front();
    t.title =
        s.overlay ? (first.scenario.empty() ? std::string("overlay") : first.scenario) : lead.label;

    // legend: ghost, reference, the runs' traces, the theta values on the road
    t.legend.ghost = kGhost;
    t.legend.reference = kReference;
    for (const auto& r : t.runs) {
      t.legend.runs.push_back(r.colour);
      t.legend.run_labels.push_back(s.overlay ? r.label : std::string());
    }
    t.legend.thetas = road_theta_values(first.base_theta, first.patches);
  }

  // the region every tile frames: all runs' traces of C (the chair within |d| of them), and
  // the ramps and obstacles, shared by the tiles so that they compare
  std::vector<double> path, extra;
  double reach = 0.0, extra_top = 0.0;
  for (const auto& tile : s.tiles) {
    for (const auto& r : tile->runs) {
      const CsvTable& ts = r.rec->timeseries;
      reach = std::max(reach, std::abs(r.d_m));
      for (std::size_t i = 0; i < ts.rows(); ++i) {
        path.insert(path.end(),
                    {ts.at(i, r.c_x), ts.at(i, r.c_y), ts.at(i, r.c_rx), ts.at(i, r.c_ry)});
      }
      for (const auto* list : {&r.rec->ramps, &r.rec->obstacles}) {
        for (const auto& o : *list) {
          extra.insert(extra.end(), o.xy_m.begin(), o.xy_m.end());
          extra_top = std::max(extra_top, o.height_m + o.length_m * std::sin(o.angle_rad));
        }
      }
    }
  }
  // shared inset axes: time, position error from 0, heading error [deg]
  double pe_max = 0.0, eth_min = 0.0, eth_max = 0.0;
  for (const auto& tile : s.tiles) {
    for (const auto& r : tile->runs) {
      for (std::size_t i = 0; i < r.t_s.size(); ++i) {
        if (r.t_s[i] < s.t0 || r.t_s[i] > s.t1) continue;
        if (std::isfinite(r.pos_err_m[i])) pe_max = std::max(pe_max, r.pos_err_m[i]);
        if (std::isfinite(r.e_th_deg[i])) {
          eth_min = std::min(eth_min, r.e_th_deg[i]);
          eth_max = std::max(eth_max, r.e_th_deg[i]);
        }
      }
    }
  }
  const NiceAxis time_axis = nice_axis(s.t0, s.t1, 6, 1.0);
  const NiceAxis pos_axis = nice_axis(0.0, pe_max, 5, 0.01);
  const NiceAxis heading_axis = nice_axis(eth_min, eth_max, 5, 1.0);

  for (auto& tile : s.tiles) {
    Tile& t = *tile;
    // the top view fitted to the scene area; the other cameras start from it
    t.view = fit_top_view(path, reach, t.chair, extra, extra_top, t.layout.scene,
                          t.m->vis.global.fovy, kFrameMargin_px);
    setup_camera(t.m, options.camera, t.view, options.fixed_camera, t.cam);
    std::vector<Rgba> colours;
    for (const auto& r : t.runs) colours.push_back(r.colour);
    t.pos_plot.setup("position error |C - C_r| [m]", time_axis, pos_axis, colours);
    t.heading_plot.setup("heading error [deg]", time_axis, heading_axis, colours);
  }
  return true;
}

double FrameRenderer::t_begin_s() const {
  return impl_->t0;
}
double FrameRenderer::t_end_s() const {
  return impl_->t1;
}
int FrameRenderer::frame_count() const {
  return static_cast<int>(std::floor((impl_->t1 - impl_->t0) * impl_->options.fps + 1e-9)) + 1;
}
double FrameRenderer::frame_time_s(int k) const {
  return std::min(impl_->t0 + k / impl_->options.fps, impl_->t1);
}
int FrameRenderer::width() const {
  return impl_->options.width;
}
int FrameRenderer::height() const {
  return impl_->options.height;
}
TopView FrameRenderer::top_view(int tile) const {
  return impl_->tiles.at(tile)->view;
}
TileLayout FrameRenderer::layout(int tile) const {
  return impl_->tiles.at(tile)->layout;
}
ChairExtent FrameRenderer::chair(int tile) const {
  return impl_->tiles.at(tile)->chair;
}
std::string FrameRenderer::title(int tile) const {
  return impl_->tiles.at(tile)->title;
}
HudSample FrameRenderer::hud_sample(int tile, double t_s) const {
  return sample_hud(impl_->tiles.at(tile)->runs.front(), t_s);
}

void FrameRenderer::set_profile(RenderProfile* profile) noexcept {
  impl_->profile = profile;
}

std::span<const std::uint8_t> FrameRenderer::render(double t_s) {
  Impl& s = *impl_;
  // profiling: the GL pipeline finished at the end of each stage
  const auto finish = [&s] {
    if (s.profile != nullptr) glFinish();
  };
  for (auto& tile : s.tiles) {
    Tile& t = *tile;
    const mjModel* m = t.m;
    StageTimer scene_timer(s.profile, RenderStage::scene);

    // poses of every run and of its reference ghost
    for (auto& r : t.runs) {
      pose_run(m, r, t_s);
      const CsvTable& ts = r.rec->timeseries;
      std::size_t row;
      double frac;
      locate_time(ts, t_s, row, frac);
      const double ref_x = interpolate(ts, r.c_rx, row, frac);
      const double ref_y = interpolate(ts, r.c_ry, row, frac);
      const double ref_th = interpolate_angle(ts, r.c_rth, row, frac);
      const double th = interpolate_angle(ts, r.c_th, row, frac);
      r.ghost_valid = std::isfinite(ref_x) && std::isfinite(ref_y) && std::isfinite(ref_th) &&
                      std::isfinite(th);
      if (r.ghost_valid) pose_ghost(m, r, ref_x, ref_y, ref_th, th);
      r.ghost_x = ref_x;
      r.ghost_y = ref_y;
      r.ghost_th = ref_th;
    }
    if (s.options.camera == CameraMode::chase) {
      const RunView& r = t.runs.front();
      const CsvTable& ts = r.rec->timeseries;
      std::size_t row;
      double frac;
      locate_time(ts, t_s, row, frac);
      follow_chair(interpolate(ts, r.c_x, row, frac), interpolate(ts, r.c_y, row, frac),
                   interpolate_angle(ts, r.c_th, row, frac), t.cam);
    }

    // scene: the first run with the world (the floor coloured by the base theta), the other
    // runs tinted and lifted a little, the ghosts (one per distinct reference pose), the road,
    // the traces on dark outlines
    mjv_updateScene(m, t.runs.front().d, &t.opt, nullptr, &t.cam, mjCAT_ALL, &t.scn);
    colour_floor(m, t.base_theta, t.light, 0, t.scn);
    for (std::size_t i = 1; i < t.runs.size(); ++i) {
      const int first = t.scn.ngeom;
      mjv_addGeoms(m, t.runs[i].d, &t.opt, nullptr, mjCAT_DYNAMIC, &t.scn);
      // translucent, so that a chair on the same spot does not hide the first run's
      const Rgba& c = t.runs[i].colour;
      tint_geoms(first, Rgba{c[0], c[1], c[2], kOverlayAlpha}, 0.5f, t.scn);
      lift_geoms(first, kRunLift_m * static_cast<double>(i), t.scn);
    }
    for (std::size_t i = 0; i < t.runs.size(); ++i) {
      RunView& r = t.runs[i];
      if (!r.ghost_valid) continue;
      bool drawn = false;
      for (std::size_t j = 0; j < i; ++j) {
        const RunView& o = t.runs[j];
        drawn = drawn || (o.ghost_valid &&
                          std::hypot(o.ghost_x - r.ghost_x, o.ghost_y - r.ghost_y) < kSameGhost_m &&
                          std::abs(std::remainder(o.ghost_th - r.ghost_th, 2 * kPi)) < 0.01);
      }
      if (drawn) continue;
      const int first = t.scn.ngeom;
      mjv_addGeoms(m, r.ghost, &t.opt, nullptr, mjCAT_DYNAMIC, &t.scn);
      // the ghost is the chair alone: the occupant's rounded shapes cost more than they show
      if (t.occupant_body >= 0) drop_body_geoms(m, t.occupant_body, first, t.scn);
      tint_geoms(first, kGhost, 1.0f, t.scn);
      lift_geoms(first, kRunLift_m * static_cast<double>(t.runs.size() + i), t.scn);
    }
    append_road(t.road, t_s, t.scn);
    for (std::size_t i = 0; i < t.runs.size(); ++i) {
      const RunView& r = t.runs[i];
      // layers far enough apart (kTraceLayer_m) not to z-fight in oblique views either
      const double z = kTraceHeight_m + 4 * kTraceLayer_m * static_cast<double>(i);
      add_trace(r, r.c_rx, r.c_ry, t_s, z, kTraceOutline, kOutlineWidth_px, t.scn);
      add_trace(r, r.c_rx, r.c_ry, t_s, z + kTraceLayer_m, kReference, kTraceWidth_px, t.scn);
      add_trace(r, r.c_x, r.c_y, t_s, z + 2 * kTraceLayer_m, kTraceOutline, kOutlineWidth_px,
                t.scn);
      add_trace(r, r.c_x, r.c_y, t_s, z + 3 * kTraceLayer_m, r.colour, kTraceWidth_px, t.scn);
    }

    scene_timer.stop();

    // render the scene into its area of the window buffer (fast) or of the multisampled
    // off-screen buffer (pretty, tile-local coordinates)
    const int dx = s.pretty ? -t.rect.left : 0;
    const auto local = [dx](PixelRect r) {
      r.left += dx;
      return r;
    };
    mjr_setBuffer(s.pretty ? mjFB_OFFSCREEN : mjFB_WINDOW, &t.con);
    const PixelRect a = local(t.layout.scene);
    StageTimer draw_timer(s.profile, RenderStage::draw);
    mjr_render(mjrRect{a.left, a.bottom, a.width, a.height}, &t.scn, &t.con);
    finish();
    draw_timer.stop();
    StageTimer hud_timer(s.profile, RenderStage::hud);
    if (s.options.hud) {
      // the strips: title and hud above, legend and the two error plots below (fast: the
      // title and the legend as kept from the first frame)
      const bool keep_title = !s.pretty && !t.title_patch.pixels.empty();
      std::vector<HudSample> samples;
      for (const auto& r : t.runs) samples.push_back(sample_hud(r, t_s));
      if (s.overlay) {
        std::vector<std::string> labels;
        std::vector<Rgba> colours;
        for (const auto& r : t.runs) {
          labels.push_back(r.label);
          colours.push_back(r.colour);
        }
        draw_overlay_hud(local(t.layout.hud), t.title, labels, colours, samples, t.con, keep_title);
      } else {
        draw_hud(local(t.layout.hud), t.title, samples.front(), t.con, keep_title);
      }
      const PixelRect hud = t.layout.hud;
      const int band = title_band_height(t.title, t.con);
      t.title_patch.rect = PixelRect{hud.left, hud.bottom + hud.height - band, hud.width, band};
      const PixelRect in = local(t.layout.insets);
      if (in.height > 0) {
        const int legend_w = std::min(in.width * 38 / 100, 26 * t.con.charHeight);
        const int plot_w = (in.width - legend_w) / 2;
        t.legend_patch.rect = PixelRect{in.left, in.bottom, legend_w, in.height};
        if (s.pretty || t.legend_patch.pixels.empty()) {
          draw_legend(t.legend_patch.rect, t.legend, t.con);
        }
        int line = 0;
        for (const auto& r : t.runs) {
          t.pos_plot.set_line(line, r.t_s, r.pos_err_m, t_s);
          t.heading_plot.set_line(line++, r.t_s, r.e_th_deg, t_s);
        }
        t.pos_plot.draw(PixelRect{in.left + legend_w, in.bottom, plot_w, in.height}, t.con);
        t.heading_plot.draw(PixelRect{in.left + legend_w + plot_w, in.bottom,
                                      in.width - legend_w - plot_w, in.height},
                            t.con);
      }
    }
    finish();
    hud_timer.stop();
    StageTimer readback_timer(s.profile, RenderStage::readback);
    if (s.pretty) copy_tile(t, s.options.width, s.tile_rgb, s.composite);
  }
  StageTimer readback_timer(s.profile, RenderStage::readback);
  if (s.profile != nullptr) ++s.profile->frames;
  if (s.pretty) return {s.composite.data(), s.composite.size()};
  const auto& buffer = s.gl.finish();
  for (auto& tile : s.tiles) {
    for (StaticPatch* p : {&tile->title_patch, &tile->legend_patch}) {
      p->copy(s.options.width, s.gl.pixels());
    }
  }
  return {buffer.data(), buffer.size()};
}

}  // namespace wheeltwin::render
