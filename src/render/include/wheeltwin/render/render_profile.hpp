// Where the time of a video goes: process CPU time (every thread of the renderer, the
// rasteriser's included) and wall time per stage, summed over the frames. For bench_render.
#pragma once

#include <array>

namespace wheeltwin::render {

/// The stages of one video frame.
enum class RenderStage {
  scene,     ///< Poses, mjv_updateScene and the decor (road, ghosts, traces).
  draw,      ///< mjr_render of the scene, finished (the rasteriser included).
  hud,       ///< Title, HUD, legend and insets, finished.
  readback,  ///< The frame's pixels made ready for the encoder.
  encode,    ///< Handing the frame to the encoder (the pipe write, or the PNG).
};
inline constexpr int kRenderStages = 5;

/// Stage names, in the order of RenderStage.
inline constexpr std::array<const char*, kRenderStages> kRenderStageNames = {"scene", "draw", "hud",
                                                                             "readback", "encode"};

/// Sums per stage. A renderer given one finishes the GL pipeline after each stage, so that the
/// rasteriser's work is counted where it was queued (slightly slower than without).
struct RenderProfile {
  std::array<double, kRenderStages> cpu_s{};   ///< Process CPU time [s].
  std::array<double, kRenderStages> wall_s{};  ///< Wall time [s].
  int frames = 0;
};

/// Adds the time from its construction to stop() (or its end) to one stage of a profile
/// (nothing when the profile is null).
class StageTimer {
 public:
  StageTimer(RenderProfile* profile, RenderStage stage) noexcept;
  ~StageTimer() { stop(); }
  StageTimer(const StageTimer&) = delete;
  StageTimer& operator=(const StageTimer&) = delete;
  void stop() noexcept;

 private:
  RenderProfile* profile_;
  int stage_;
  double cpu0_ = 0, wall0_ = 0;
};

}  // namespace wheeltwin::render
