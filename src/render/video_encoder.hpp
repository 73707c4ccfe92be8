// Video output: raw frames streamed through a pipe to Debian's ffmpeg command line, or a
// numbered PNG sequence.
//
// Why the ffmpeg CLI and not libavcodec: the CLI's options are stable across ffmpeg
// releases while libavcodec's API changes with each major version (send/receive, channel
// layouts, deprecated fields), the H.264 + yuv420p + faststart recipe is one documented
// command line, colour conversion and flipping run in the encoder's own process (a second
// core while we render the next frame), and an encoder crash cannot take the renderer down.
// The cost is a process spawn per video and a pipe copy per frame, small next to rendering.
#pragma once

#include <cstdint>
#include <filesystem>
#include <memory>
#include <span>
#include <string>

#include "wheeltwin/common/child_process.hpp"
#include "wheeltwin/common/temp_file.hpp"

namespace wheeltwin::render {

/// Settings of an H.264 encoding.
struct EncoderSettings {
  int width = 0;                    ///< Frame width [px], even.
  int height = 0;                   ///< Frame height [px], even.
  double fps = 30.0;                ///< Frame rate [1/s].
  std::string preset = "veryfast";  ///< x264 preset.
  int crf = 23;                     ///< x264 constant rate factor (lower is better).
  std::string ffmpeg = "ffmpeg";    ///< Executable, looked up on PATH when it has no slash.
};

/// An ffmpeg process fed raw RGBA frames (rows bottom first) on its standard input, writing
/// an H.264 yuv420p MP4. Its stderr goes to a temporary file that is quoted on failure.
class FfmpegPipe {
 public:
  FfmpegPipe() = default;
  ~FfmpegPipe();
  FfmpegPipe(const FfmpegPipe&) = delete;
  FfmpegPipe& operator=(const FfmpegPipe&) = delete;

  /// Starts ffmpeg; false with an error when the executable is missing or cannot start, or
  /// the size is odd.
  bool open(const std::filesystem::path& out_mp4, const EncoderSettings& settings,
            std::string& error);
  /// Writes one frame of width x height x 4 bytes; false with an error (exit status and
  /// stderr tail) when ffmpeg has died.
  bool write(std::span<const std::uint8_t> rgba, std::string& error);
  /// Closes the pipe and waits; false with an error when ffmpeg exits non-zero.
  bool close(std::string& error);

 private:
  std::string ended(const std::string& text);
  std::unique_ptr<common::ChildProcess> child_;
  common::TempFile log_;
  std::size_t frame_bytes_ = 0;
};

}  // namespace wheeltwin::render
