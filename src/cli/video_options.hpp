// Command-line options of a video rendering, shared by `render`, `run --video` and
// `batch --video`.
#pragma once

#include <CLI/CLI.hpp>
#include <filesystem>
#include <memory>
#include <string>

#include "wheeltwin/render/render_options.hpp"

namespace wheeltwin::cli {

/// Largest frame side [pixels] and frame area (8K UHD, 7680x4320) [pixels].
inline constexpr int kMaxVideoSide = 8192;
inline constexpr long long kMaxVideoPixels = 7680LL * 4320LL;

/// The raw option text, parsed by to_render_options() after CLI parsing.
struct VideoOptions {
  std::string camera = "top";
  std::string size = "1280x720";
  double fps = 30.0;
  std::string quality = "fast";
  std::string layout = "side_by_side";
  std::vector<std::string> labels;
  bool png_fallback = false;
  bool png_only = false;
  double from_s = -1.0;  ///< First time to render [s]; negative: the run's first.
  double to_s = -1.0;    ///< Last time to render [s]; negative: the run's last.
};

/// Adds --camera, --size, --fps, --quality, --layout, --label, --png-fallback, --png-only,
/// --from, --to.
void add_video_options(CLI::App* cmd, VideoOptions& o);

/// Checks and converts; on a bad value writes "option: value: rule" to error and returns false.
bool to_render_options(const VideoOptions& o, render::RenderOptions& out, std::string& error);

/// Writes a run folder's figures and/or DIR/video.mp4 from its saved files; prints failures
/// prefixed by command. Returns false when any rendering failed.
bool render_run_extras(const std::filesystem::path& run_dir, bool figures, bool video,
                       const render::RenderOptions& options, const char* command);

}  // namespace wheeltwin::cli
