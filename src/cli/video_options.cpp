#include "video_options.hpp"

#include <iostream>

#include "wheeltwin/render/figures.hpp"
#include "wheeltwin/render/render_runs.hpp"

namespace wheeltwin::cli {

void add_video_options(CLI::App* cmd, VideoOptions& o) {
  cmd->add_option("--camera", o.camera, "top | chase | fixed")->capture_default_str();
  cmd->add_option("--size", o.size, "Frame size WxH in pixels, both even")->capture_default_str();
  cmd->add_option("--fps", o.fps, "Frames per second of simulated time")->capture_default_str();
  cmd->add_option("--quality", o.quality, "fast | pretty (shadows, reflections, anti-aliasing)")
      ->capture_default_str();
  cmd->add_option("--layout", o.layout, "side_by_side | overlay (several runs)")
      ->capture_default_str();
  cmd->add_option("--label", o.labels, "Label of each run, in order (default: the controller)");
  cmd->add_flag("--png-fallback", o.png_fallback,
                "Write PNG frames when ffmpeg is missing or fails");
  cmd->add_flag("--png-only", o.png_only, "Write PNG frames instead of an MP4");
  cmd->add_option("--from", o.from_s, "First run time to render [s] (default: the start)");
  cmd->add_option("--to", o.to_s, "Last run time to render [s] (default: the end)");
}

bool to_render_options(const VideoOptions& o, render::RenderOptions& out, std::string& error) {
  if (!render::parse_camera(o.camera, out.camera)) {
    error = "--camera " + o.camera + ": must be top, chase or fixed";
    return false;
  }
  if (!render::parse_size(o.size, out.width, out.height) || out.width % 2 || out.height % 2) {
    error = "--size " + o.size + ": must be WxH with both even and positive (H.264 yuv420p)";
    return false;
  }
  // the off-screen buffer and each frame scale with the pixels: 8K UHD (7680x4320) is the cap
  if (out.width > kMaxVideoSide || out.height > kMaxVideoSide ||
      static_cast<long long>(out.width) * out.height > kMaxVideoPixels) {
    error = "--size " + o.size + ": at most 8192 pixels a side and 7680x4320 pixels in all";
    return false;
  }
  if (!(o.fps > 0.0 && o.fps <= 240.0)) {
    error = "--fps " + std::to_string(o.fps) + ": must be in (0, 240]";
    return false;
  }
  if (!render::parse_quality(o.quality, out.quality)) {
    error = "--quality " + o.quality + ": must be fast or pretty";
    return false;
  }
  if (!render::parse_layout(o.layout, out.layout)) {
    error = "--layout " + o.layout + ": must be side_by_side or overlay";
    return false;
  }
  if (o.from_s >= 0.0 && o.to_s >= 0.0 && o.to_s < o.from_s) {
    error = "--to " + std::to_string(o.to_s) + ": must not be before --from " +
            std::to_string(o.from_s);
    return false;
  }
  out.t_begin_s = o.from_s;
  out.t_end_s = o.to_s;
  out.fps = o.fps;
  out.labels = o.labels;
  out.png_fallback = o.png_fallback;
  out.png_only = o.png_only;
  return true;
}

bool render_run_extras(const std::filesystem::path& run_dir, bool figures, bool video,
                       const render::RenderOptions& options, const char* command) {
  bool ok = true;
  if (figures) {
    const render::Result f = render::render_figures(run_dir);
    if (!f) std::cerr << command << ": figures: " << run_dir.string() << ": " << f.error << '\n';
    ok = ok && f.ok;
  }
  if (video) {
    const std::vector<std::filesystem::path> one{run_dir};
    const render::Result v = render::render_runs(one, run_dir / "video.mp4", options);
    if (!v) std::cerr << command << ": video: " << run_dir.string() << ": " << v.error << '\n';
    ok = ok && v.ok;
  }
  return ok;
}

}  // namespace wheeltwin::cli
