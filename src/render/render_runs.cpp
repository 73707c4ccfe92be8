#include "wheeltwin/render/render_runs.hpp"

#include <cstdio>
#include <optional>
#include <vector>

#include "encoder_thread.hpp"
#include "png_writer.hpp"
#include "video_encoder.hpp"
#include "wheeltwin/render/frame_renderer.hpp"

namespace wheeltwin::render {

namespace {

// the folder of the PNG sequence that replaces out_mp4
std::filesystem::path png_folder(const std::filesystem::path& out_mp4) {
  auto folder = out_mp4;
  folder.replace_extension();
  return folder.string() + "_frames";
}

}  // namespace

Result render_runs(std::span<const std::filesystem::path> run_dirs,
                   const std::filesystem::path& out_mp4, const RenderOptions& options,
                   RenderProfile* profile) {
  if (run_dirs.empty()) return Result::failure("render: no run directories given");

  // runs and renderer
  std::vector<RunRecord> runs(run_dirs.size());
  std::string error;
  for (std::size_t i = 0; i < run_dirs.size(); ++i) {
    if (!load_run(run_dirs[i], runs[i], error)) return Result::failure("render: " + error);
  }
  FrameRenderer renderer;
  if (!renderer.init(runs, options, error)) return Result::failure(error);
  renderer.set_profile(profile);

  // output: ffmpeg, or png frames when asked or when the encoder cannot start
  if (!out_mp4.parent_path().empty()) std::filesystem::create_directories(out_mp4.parent_path());
  EncoderSettings settings;
  settings.width = options.width;
  settings.height = options.height;
  settings.fps = options.fps;
  settings.preset = options.quality == Quality::pretty ? "medium" : "ultrafast";
  settings.crf = options.quality == Quality::pretty ? 18 : 23;
  settings.ffmpeg = options.ffmpeg;
  Result result;
  FfmpegPipe pipe;
  bool use_png = options.png_only;
  if (!use_png && !pipe.open(out_mp4, settings, error)) {
    if (!options.png_fallback) return Result::failure("render: " + error);
    result.note = "PNG frames instead of MP4: " + error;
    use_png = true;
  }
  const auto folder = png_folder(out_mp4);
  if (use_png) std::filesystem::create_directories(folder);

  // frames streamed one at a time, the encoder fed by a thread of its own
  const int n = renderer.frame_count();
  std::optional<EncoderThread> encoder;
  if (!use_png) encoder.emplace(pipe);
  for (int k = 0; k < n; ++k) {
    const auto frame = renderer.render(renderer.frame_time_s(k));
    const StageTimer encode_timer(profile, RenderStage::encode);
    if (use_png) {
      char name[32];
      std::snprintf(name, sizeof name, "frame_%05d.png", k);
      if (!write_png(folder / name, frame, options.width, options.height, error))
        return Result::failure("render: " + error);
    } else if (!encoder->submit(frame, error)) {
      return Result::failure("render: frame " + std::to_string(k) + ": " + error);
    }
  }
  if (use_png) {
    result.files.push_back(folder);
    return result;
  }
  if (!encoder->drain(error)) return Result::failure("render: " + error);
  if (!pipe.close(error)) return Result::failure("render: " + error);
  result.files.push_back(out_mp4);
  return result;
}

}  // namespace wheeltwin::render
