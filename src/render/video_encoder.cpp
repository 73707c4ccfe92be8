#include "video_encoder.hpp"

#include <fcntl.h>
#include <signal.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <ctime>
#include <vector>

namespace wheeltwin::render {

namespace {

// writes all bytes with SIGPIPE blocked in this thread, so a dead encoder gives EPIPE
bool write_all(int fd, const std::uint8_t* data, std::size_t n) {
  sigset_t pipe_set;
  sigset_t old_set;
  sigemptyset(&pipe_set);
  sigaddset(&pipe_set, SIGPIPE);
  pthread_sigmask(SIG_BLOCK, &pipe_set, &old_set);
  bool ok = true;
  while (n > 0) {
    const ssize_t w = ::write(fd, data, n);
    if (w < 0) {
      if (errno == EINTR) continue;
      ok = false;
      break;
    }
    data += w;
    n -= static_cast<std::size_t>(w);
  }
  // discard a SIGPIPE raised by this write before restoring the mask
  if (!ok && errno == EPIPE) {
    const timespec zero{0, 0};
    sigtimedwait(&pipe_set, nullptr, &zero);
  }
  pthread_sigmask(SIG_SETMASK, &old_set, nullptr);
  return ok;
}

}  // namespace

FfmpegPipe::~FfmpegPipe() {
  std::string ignored;
  if (child_) close(ignored);
}

bool FfmpegPipe::open(const std::filesystem::path& out_mp4, const EncoderSettings& s,
                      std::string& error) {
  if (s.width <= 0 || s.height <= 0 || s.width % 2 != 0 || s.height % 2 != 0) {
    error = "video size " + std::to_string(s.width) + "x" + std::to_string(s.height) +
            ": H.264 in yuv420p needs positive even width and height";
    return false;
  }
  const auto exe = common::find_executable(s.ffmpeg);
  if (exe.empty()) {
    error = "video encoder '" + s.ffmpeg +
            "' not found on PATH: install Debian's ffmpeg (scripts/setup.sh) or ask for PNG "
            "frames (png_fallback / png_only)";
    return false;
  }
  frame_bytes_ = static_cast<std::size_t>(s.width) * s.height * 4;

  // stderr of the encoder goes to a temporary file, read back on failure
  if (!log_.create("wheeltwin_ffmpeg_", error)) return false;

  // argument list: raw rgba frames in, bottom row first, h.264 yuv420p out
  char size[32];
  std::snprintf(size, sizeof size, "%dx%d", s.width, s.height);
  char rate[32];
  std::snprintf(rate, sizeof rate, "%.6g", s.fps);
  const std::string crf = std::to_string(s.crf);
  const std::vector<std::string> args = {
      "-hide_banner",  "-loglevel", "error", "-nostdin", "-y",      "-f",        "rawvideo",
      "-pix_fmt",      "rgba",      "-s",    size,       "-r",      rate,        "-i",
      "pipe:0",        "-vf",       "vflip", "-an",      "-c:v",    "libx264",   "-preset",
      s.preset,        "-crf",      crf,     "-pix_fmt", "yuv420p", "-movflags", "+faststart",
      out_mp4.string()};
  std::string spawn_error;
  child_ = common::ChildProcess::spawn(exe, args, {log_.path(), true, false, {}}, spawn_error);
  if (!child_) {
    error = "cannot start the encoder: " + spawn_error;
    return false;
  }
  // a larger pipe (up to the system's limit, 1 MiB by default) takes a frame in fewer writes
  ::fcntl(child_->stdin_fd(), F_SETPIPE_SZ, 1 << 20);
  return true;
}

// the encoder's exit status and the last lines of its stderr
std::string FfmpegPipe::ended(const std::string& text) {
  child_->wait();
  std::string out = child_->failure_text(text, log_.path());
  child_.reset();
  return out;
}

bool FfmpegPipe::write(std::span<const std::uint8_t> rgba, std::string& error) {
  if (!child_ || child_->stdin_fd() < 0 || rgba.size() != frame_bytes_) {
    error = "video frame of " + std::to_string(rgba.size()) + " bytes, expected " +
            std::to_string(frame_bytes_);
    return false;
  }
  if (write_all(child_->stdin_fd(), rgba.data(), rgba.size())) return true;
  error = ended("ffmpeg stopped reading frames");
  return false;
}

bool FfmpegPipe::close(std::string& error) {
  if (!child_) return true;
  child_->wait();
  if (child_->exit_status() == 0) {
    child_.reset();
    return true;
  }
  error = ended("ffmpeg failed");
  return false;
}

}  // namespace wheeltwin::render
