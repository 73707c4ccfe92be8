// Renders frames of one or more runs off-screen (OSMesa, no X, no GPU) with MuJoCo's
// renderer: the chair from replay.csv, the reference ghost, traces, the road by theta, ramps
// and obstacles, and in their own screen areas the title, HUD, legend and error insets.
#pragma once

#include <cstdint>
#include <memory>
#include <span>
#include <string>

#include "wheeltwin/render/framing.hpp"
#include "wheeltwin/render/render_options.hpp"
#include "wheeltwin/render/render_profile.hpp"
#include "wheeltwin/render/run_record.hpp"

namespace wheeltwin::render {

/// What the HUD shows for one run at one time (units in the names: s, m, rad, m/s, rad/s,
/// N m).
struct HudSample {
  std::string law;  ///< The controller (the law) of the run.
  double t_s = 0, theta_r = 1, theta_l = 1, pos_err_m = 0, e_th_rad = 0;
  double v_mps = 0, ref_v_mps = 0, w_radps = 0, ref_w_radps = 0, tau_r_Nm = 0, tau_l_Nm = 0;
};

/// Off-screen renderer of frames. It owns an OSMesa context made current in the constructing
/// thread: build one per rendering thread and use it only there. Frames are RGBA, rows bottom
/// first (OpenGL order), width x height x 4 bytes, valid until the next render() call.
class FrameRenderer {
 public:
  FrameRenderer();
  ~FrameRenderer();
  FrameRenderer(const FrameRenderer&) = delete;
  FrameRenderer& operator=(const FrameRenderer&) = delete;

  /// Sets up contexts, models, scenes and cameras for `runs` (which must outlive this object).
  /// Returns false with an error (bad size, MJCF that fails to load, replay width that does
  /// not match the model's nq, overlay of different models, OSMesa failure).
  bool init(std::span<const RunRecord> runs, const RenderOptions& options, std::string& error);

  /// First and last time the runs cover [s] (union over the runs, clamped by the options).
  double t_begin_s() const;
  double t_end_s() const;
  /// Number of video frames: one per 1/fps from t_begin_s() to t_end_s() inclusive.
  int frame_count() const;
  /// Time shown by frame k [s].
  double frame_time_s(int k) const;

  /// Renders the frame at time t_s and returns its RGBA pixels, rows bottom first.
  std::span<const std::uint8_t> render(double t_s);

  /// The top-down view of tile `tile` (valid for CameraMode::top_down after init()); its
  /// viewport is the tile's scene area.
  TopView top_view(int tile) const;
  /// The screen areas of tile `tile`.
  TileLayout layout(int tile) const;
  /// The chair extent the top view was fitted for.
  ChairExtent chair(int tile) const;
  /// The title of tile `tile`: the run's --label, else its scenario (overlay: the scenario).
  std::string title(int tile) const;
  /// What the HUD of tile `tile` shows for its first run at t_s [s].
  HudSample hud_sample(int tile, double t_s) const;

  int width() const;
  int height() const;

  /// Adds the time of each later render() to `profile` per stage (null: no profiling).
  void set_profile(RenderProfile* profile) noexcept;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace wheeltwin::render
