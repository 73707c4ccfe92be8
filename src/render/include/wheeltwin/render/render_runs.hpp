// Videos of one or more runs: MP4 through the ffmpeg command line, or a PNG sequence.
#pragma once

#include <filesystem>
#include <span>

#include "wheeltwin/render/render_options.hpp"
#include "wheeltwin/render/render_profile.hpp"
#include "wheeltwin/render/result.hpp"

namespace wheeltwin::render {

/// Renders the runs in `run_dirs` (each a directory written by `wheeltwin run`) into the MP4
/// `out_mp4` (H.264, yuv420p), one frame per 1/fps, streamed to ffmpeg frame by frame. Two or
/// more runs are tiled side by side or overlaid (options.layout), each labelled. With
/// options.png_only, or with options.png_fallback when ffmpeg is missing or fails to start,
/// frames go to `<out_mp4 without extension>_frames/frame_00000.png ...` instead.
/// Fails with a clear error for a bad run directory, bad options, a missing or failing encoder
/// (its exit status and last stderr lines). A non-null profile gets the time of each stage.
Result render_runs(std::span<const std::filesystem::path> run_dirs,
                   const std::filesystem::path& out_mp4, const RenderOptions& options,
                   RenderProfile* profile = nullptr);

}  // namespace wheeltwin::render
