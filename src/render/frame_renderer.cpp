#include "wheeltwin/render/frame_renderer.hpp"

#include <GL/gl.h>
#include <mujoco/mujoco.h>

#include <algorithm>
#include <cmath>

#include "camera_rig.hpp"
#include "hud.hpp"
#include "osmesa_context.hpp"
#include "scene_decor.hpp"

namespace wheeltwin::render {

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr std::size_t kMaxTracePoints = 150;  // per trace; older points are decimated
constexpr double kTraceHeight_m = 0.01;
constexpr double kTraceWidth_px = 3.0;
constexpr Rgba kReferenceRed = {0.95f, 0.15f, 0.15f, 1.0f};
constexpr Rgba kGhost = {1.0f, 0.15f, 0.15f, 0.35f};
constexpr std::array<Rgba, 4> kRunColours = {{{0.10f, 0.35f, 1.00f, 1.0f},
                                              {0.10f, 0.70f, 0.20f, 1.0f},
                                              {0.95f, 0.55f, 0.05f, 1.0f},
                                              {0.60f, 0.20f, 0.80f, 1.0f}}};
constexpr Rgba kHeadingErrColour = {0.95f, 0.60f, 0.10f, 1.0f};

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
  std::vector<double> t_s, pos_err_m, e_th_rad;
  Rgba colour{};
  std::string label;
};

// a viewport with its own model, scene, context and camera
struct Tile {
  mjModel* m = nullptr;
  mjvScene scn{};
  mjrContext con{};
  mjvOption opt{};
  mjvCamera cam{};
  mjrRect rect{};
  TopView view;
  std::vector<RunView> runs;
  RoadGeoms road;
  bool has_road = false;
  int occupant_body = -1;  // left out of the reference ghost (-1: the model has none)
  ErrorPlot plot;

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

// the free joint named root, else the first free joint; -1 when none
int find_root_joint(const mjModel* m) {
  const int id = mj_name2id(m, mjOBJ_JOINT, "root");
  if (id >= 0 && m->jnt_type[id] == mjJNT_FREE) return id;
  for (int j = 0; j < m->njnt; ++j) {
    if (m->jnt_type[j] == mjJNT_FREE) return j;
  }
  return -1;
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
  r.c_x = ts.find("x_m");
  r.c_y = ts.find("y_m");
  r.c_th = ts.find("th_rad");
  r.c_rx = ts.find("ref_x_m");
  r.c_ry = ts.find("ref_y_m");
  r.c_rth = ts.find("ref_th_rad");
  r.c_v = ts.find("v_mps");
  r.c_w = ts.find("w_radps");
  r.c_rv = ts.find("ref_v_mps");
  r.c_rw = ts.find("ref_w_radps");
  r.c_pe = ts.find("pos_err_m");
  r.c_eth = ts.find("e_th_rad");
  r.c_tr = ts.find("tau_r_Nm");
  r.c_tl = ts.find("tau_l_Nm");
  r.c_thr = ts.find("theta_r");
  r.c_thl = ts.find("theta_l");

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
  for (std::size_t i = 0; i < n; i += tstep) r.trace_rows.push_back(i);
  for (std::size_t i = 0; i < n; ++i) {
    r.t_s.push_back(ts.at(i, 0));
    r.pos_err_m.push_back(ts.at(i, r.c_pe));
    r.e_th_rad.push_back(ts.at(i, r.c_eth));
  }
  r.d = mj_makeData(m);
  r.ghost = mj_makeData(m);
  return true;
}

// trace of columns (cx, cy) up to time t, ending at the interpolated current point
void add_trace(const RunView& r, int cx, int cy, double t, double z, const Rgba& rgba,
               mjvScene& scn) {
  const CsvTable& ts = r.rec->timeseries;
  double prev[3] = {0, 0, z};
  bool have_prev = false;
  for (std::size_t i : r.trace_rows) {
    if (ts.at(i, 0) > t) break;
    const double p[3] = {ts.at(i, cx), ts.at(i, cy), z};
    if (have_prev && !add_line(prev, p, rgba, kTraceWidth_px, scn)) return;
    mju_copy3(prev, p);
    have_prev = true;
  }
  std::size_t row;
  double frac;
  locate_time(ts, t, row, frac);
  const double now[3] = {interpolate(ts, cx, row, frac), interpolate(ts, cy, row, frac), z};
  if (have_prev) add_line(prev, now, rgba, kTraceWidth_px, scn);
}

HudSample sample_hud(const RunView& r, double t) {
  const CsvTable& ts = r.rec->timeseries;
  std::size_t row;
  double frac;
  locate_time(ts, t, row, frac);
  const auto v = [&](int c) { return interpolate(ts, c, row, frac); };
  HudSample s;
  s.label = r.label;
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

  // floor region of everything drawn, shared by all tiles so that they compare
  Bounds2 bounds;
  for (const auto& r : runs) {
    const CsvTable& ts = r.timeseries;
    const int cx = ts.find("x_m"), cy = ts.find("y_m"), rx = ts.find("ref_x_m"),
              ry = ts.find("ref_y_m");
    for (std::size_t i = 0; i < ts.rows(); ++i) {
      bounds.add(ts.at(i, cx), ts.at(i, cy));
      bounds.add(ts.at(i, rx), ts.at(i, ry));
    }
    for (const auto& p : r.patches) {
      for (std::size_t k = 0; k + 1 < p.xy_m.size(); k += 2) bounds.add(p.xy_m[k], p.xy_m[k + 1]);
    }
  }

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
    // fast: coarser spheres, capsules and cylinders (MuJoCo's defaults are 28 x 16)
    if (!s.pretty) {
      t.m->vis.quality.numslices = 14;
      t.m->vis.quality.numstacks = 8;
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
      r.colour = kRunColours[(s.overlay ? i : 0) % kRunColours.size()];
      r.label = i < options.labels.size()     ? options.labels[i]
                : !runs[i].controller.empty() ? runs[i].controller
                                              : runs[i].dir.filename().string();
      t.runs.push_back(std::move(r));
    }
    build_road_geoms(first.patches, first.ramps, first.obstacles, t.road);
    t.has_road = !first.patches.empty();

    // scene, options, context and camera
    const int maxgeom = t.m->ngeom * (2 * static_cast<int>(t.runs.size()) + 1) +
                        static_cast<int>(t.road.geoms.size()) +
                        static_cast<int>(t.runs.size() * 2 * kMaxTracePoints) + 1000;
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
    const double aspect = static_cast<double>(t.rect.width) / t.rect.height;
    t.view = setup_camera(t.m, options.camera, bounds, aspect, options.fixed_camera, t.cam);

    // inset plot lines: position and heading error of each run
    std::vector<std::string> names;
    std::vector<Rgba> colours;
    for (const auto& r : t.runs) {
      const std::string prefix = s.overlay ? r.label + " " : "";
      names.push_back(prefix + "pos err [m]");
      names.push_back(prefix + "heading err [rad]");
      colours.push_back(r.colour);
      colours.push_back(s.overlay
                            ? Rgba{r.colour[0] * 0.6f, r.colour[1] * 0.6f, r.colour[2] * 0.6f, 1.0f}
                            : kHeadingErrColour);
    }
    t.plot.setup(s.t0, s.t1, names, colours);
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

std::span<const std::uint8_t> FrameRenderer::render(double t_s) {
  Impl& s = *impl_;
  for (auto& tile : s.tiles) {
    Tile& t = *tile;
    const mjModel* m = t.m;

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

    // scene: the first run with the world, the other runs tinted, ghosts, road, traces
    mjv_updateScene(m, t.runs.front().d, &t.opt, nullptr, &t.cam, mjCAT_ALL, &t.scn);
    for (std::size_t i = 1; i < t.runs.size(); ++i) {
      const int first = t.scn.ngeom;
      mjv_addGeoms(m, t.runs[i].d, &t.opt, nullptr, mjCAT_DYNAMIC, &t.scn);
      tint_geoms(first, t.runs[i].colour, 0.5f, t.scn);
    }
    for (auto& r : t.runs) {
      if (!r.ghost_valid) continue;
      const int first = t.scn.ngeom;
      mjv_addGeoms(m, r.ghost, &t.opt, nullptr, mjCAT_DYNAMIC, &t.scn);
      // the ghost is the chair alone: the occupant's rounded shapes cost more than they show
      if (t.occupant_body >= 0) drop_body_geoms(m, t.occupant_body, first, t.scn);
      tint_geoms(first, kGhost, 1.0f, t.scn);
    }
    append_road(t.road, t_s, t.scn);
    for (const auto& r : t.runs) {
      add_trace(r, r.c_rx, r.c_ry, t_s, kTraceHeight_m, kReferenceRed, t.scn);
      add_trace(r, r.c_x, r.c_y, t_s, kTraceHeight_m + 0.002, r.colour, t.scn);
    }

    // render into the window buffer (fast) or the multisampled off-screen buffer (pretty)
    const mjrRect local = s.pretty ? mjrRect{0, 0, t.rect.width, t.rect.height} : t.rect;
    mjr_setBuffer(s.pretty ? mjFB_OFFSCREEN : mjFB_WINDOW, &t.con);
    mjr_render(local, &t.scn, &t.con);

    // overlays: hud, labels, legend, inset plot
    if (s.options.hud) {
      if (s.overlay) {
        std::vector<HudSample> samples;
        for (const auto& r : t.runs) samples.push_back(sample_hud(r, t_s));
        draw_overlay_hud(local, samples, t.con);
      } else {
        draw_hud(local, sample_hud(t.runs.front(), t_s), t.con);
        if (s.tiles.size() > 1) draw_label(local, t.runs.front().label, t.con);
      }
      if (t.has_road) draw_road_legend(local, t.con);
      int line = 0;
      for (const auto& r : t.runs) {
        t.plot.set_line(line++, r.t_s, r.pos_err_m, t_s);
        t.plot.set_line(line++, r.t_s, r.e_th_rad, t_s);
      }
      const int pw = std::max(160, local.width * 35 / 100);
      const int ph = std::max(120, local.height * 30 / 100);
      t.plot.draw(mjrRect{local.left + local.width - pw, local.bottom, pw, ph}, t.con);
    }
    if (s.pretty) copy_tile(t, s.options.width, s.tile_rgb, s.composite);
  }
  if (s.pretty) return {s.composite.data(), s.composite.size()};
  const auto& buffer = s.gl.finish();
  return {buffer.data(), buffer.size()};
}

}  // namespace wheeltwin::render
