// Options of a video rendering: camera, size, frame rate, quality preset, layout and output.
#pragma once

#include <string>
#include <vector>

namespace wheeltwin::render {

/// Camera of a rendering.
enum class CameraMode {
  top_down,  ///< Orthographic-looking view from above, fitted to all traces and road patches.
  chase,     ///< Behind the chair, following its position and heading.
  fixed,     ///< A model camera named by RenderOptions::fixed_camera, else an oblique fixed view.
};

/// Quality preset. `fast`: no shadows, reflections, skybox or anti-aliasing, textures without
/// mipmaps, x264 "ultrafast".
/// `pretty`: shadows, floor reflections, skybox, 4x multisample anti-aliasing, x264 "medium".
enum class Quality { fast, pretty };

/// How several runs share a frame: tiled viewports next to each other, or all chairs in one
/// scene (overlay needs runs of the same model).
enum class Layout { side_by_side, overlay };

/// Parses "top"/"top_down", "chase", "fixed"; false on anything else.
bool parse_camera(const std::string& text, CameraMode& out);
/// Parses "fast" or "pretty"; false on anything else.
bool parse_quality(const std::string& text, Quality& out);
/// Parses "side_by_side" or "overlay"; false on anything else.
bool parse_layout(const std::string& text, Layout& out);
/// Parses "WxH" (e.g. "1280x720") into positive integers; false on anything else.
bool parse_size(const std::string& text, int& width, int& height);

/// Options of render_runs(). Width and height are of the whole frame in pixels and must be
/// even (H.264 in yuv420p); side-by-side tiles split the width evenly.
struct RenderOptions {
  CameraMode camera = CameraMode::top_down;
  int width = 1280;   ///< Frame width [px], even.
  int height = 720;   ///< Frame height [px], even.
  double fps = 30.0;  ///< Video frame rate [1/s]; frames sample the run every 1/fps.
  Quality quality = Quality::fast;
  Layout layout = Layout::side_by_side;
  std::vector<std::string> labels;  ///< One label per run; empty: the controller name.
  bool png_fallback = false;        ///< When ffmpeg is missing or fails to start, write PNG frames.
  bool png_only = false;            ///< Write a PNG sequence instead of an MP4, without ffmpeg.
  std::string ffmpeg = "ffmpeg";    ///< Encoder executable (looked up on PATH without a slash).
  std::string fixed_camera;         ///< Model camera name for CameraMode::fixed; empty: oblique.
  bool hud = true;                  ///< Draw the text overlay and the inset error plot.
  double t_begin_s = -1.0;          ///< First time to render [s]; negative: the run's first.
  double t_end_s = -1.0;            ///< Last time to render [s]; negative: the run's last.
};

}  // namespace wheeltwin::render
