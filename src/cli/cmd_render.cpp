#include <filesystem>
#include <iostream>

#include "commands.hpp"
#include "exit_codes.hpp"
#include "video_options.hpp"
#include "wheeltwin/render/figures.hpp"
#include "wheeltwin/render/render_runs.hpp"

namespace wheeltwin::cli {

Action add_render(CLI::App& app) {
  struct Options {
    std::vector<std::string> runs;
    std::string out;
    bool figures = false;
    std::string figures_dir;
    VideoOptions video;
  };
  auto o = std::make_shared<Options>();
  auto* cmd = app.add_subcommand(
      "render",
      "Render saved runs to an MP4 (several runs: side by side or overlaid) and/or figures");
  cmd->add_option("RUN_DIR", o->runs, "Run folders written by `wheeltwin run`")
      ->required()
      ->check(CLI::ExistingDirectory);
  cmd->add_option("--out", o->out, "Output video FILE.mp4");
  cmd->add_flag("--figures", o->figures,
                "Write the figures (PNG and PDF) of each run into its folder; with several runs "
                "also figures overlaying them (see --figures-dir)");
  cmd->add_option("--figures-dir", o->figures_dir,
                  "Folder of the overlay figures of several runs (default: compare_figures, or "
                  "<video name>_figures next to --out)");
  add_video_options(cmd, o->video);
  return [o] {
    if (o->out.empty() && !o->figures) {
      std::cerr << "render: give --out FILE.mp4 and/or --figures\n";
      return kExitInvalidInput;
    }
    if (!o->video.labels.empty() && o->video.labels.size() != o->runs.size()) {
      std::cerr << "render: --label given " << o->video.labels.size() << " times for "
                << o->runs.size() << " runs: give one label per RUN_DIR, in order, or none\n";
      return kExitInvalidInput;
    }
    render::RenderOptions ro;
    std::string error;
    if (!to_render_options(o->video, ro, error)) {
      std::cerr << "render: " << error << '\n';
      return kExitInvalidInput;
    }
    int code = kExitOk;
    if (o->figures) {
      for (const std::string& dir : o->runs) {
        const render::Result r = render::render_figures(dir);
        if (!r) {
          std::cerr << "render: " << dir << ": " << r.error << '\n';
          code = kExitInternal;
        }
      }
      if (o->runs.size() > 1) {
        std::filesystem::path folder = o->figures_dir;
        if (folder.empty() && !o->out.empty()) {
          folder = std::filesystem::path(o->out);
          folder.replace_extension();
          folder += "_figures";
        }
        if (folder.empty()) folder = "compare_figures";
        const std::vector<std::filesystem::path> dirs(o->runs.begin(), o->runs.end());
        const render::Result r = render::render_comparison_figures(dirs, ro.labels, folder);
        if (!r) {
          std::cerr << "render: " << r.error << '\n';
          code = kExitInternal;
        } else {
          std::cout << "wrote " << folder.string() << "/compare_*.png, .pdf\n";
        }
      }
    }
    if (!o->out.empty()) {
      const std::vector<std::filesystem::path> dirs(o->runs.begin(), o->runs.end());
      const render::Result r = render::render_runs(dirs, o->out, ro);
      if (!r) {
        std::cerr << "render: " << r.error << '\n';
        return kExitInternal;
      }
      if (!r.note.empty()) std::cerr << "render: " << r.note << '\n';
      for (const auto& f : r.files) std::cout << "wrote " << f.string() << '\n';
    }
    return code;
  };
}

}  // namespace wheeltwin::cli
