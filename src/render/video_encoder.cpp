#include "video_encoder.hpp"

#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <fstream>
#include <sstream>
#include <vector>

namespace wheeltwin::render {

namespace {

// last lines of a text file, for error messages
std::string tail_of(const std::filesystem::path& file, std::size_t max_lines) {
  std::ifstream in(file);
  std::vector<std::string> lines;
  std::string line;
  while (std::getline(in, line)) {
    if (!line.empty()) lines.push_back(line);
  }
  std::string out;
  const std::size_t first = lines.size() > max_lines ? lines.size() - max_lines : 0;
  for (std::size_t i = first; i < lines.size(); ++i) out += (out.empty() ? "" : " | ") + lines[i];
  return out;
}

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

std::filesystem::path find_executable(const std::string& name) {
  if (name.empty()) return {};
  if (name.find('/') != std::string::npos) {
    return ::access(name.c_str(), X_OK) == 0 ? std::filesystem::path(name)
                                             : std::filesystem::path();
  }
  const char* path = std::getenv("PATH");
  std::stringstream dirs(path != nullptr ? path : "/usr/bin:/bin");
  std::string dir;
  while (std::getline(dirs, dir, ':')) {
    const auto candidate = std::filesystem::path(dir.empty() ? "." : dir) / name;
    if (::access(candidate.c_str(), X_OK) == 0 && !std::filesystem::is_directory(candidate))
      return candidate;
  }
  return {};
}

FfmpegPipe::~FfmpegPipe() {
  std::string ignored;
  if (pid_ > 0) close(ignored);
  if (!log_.empty()) std::filesystem::remove(log_);
}

bool FfmpegPipe::open(const std::filesystem::path& out_mp4, const EncoderSettings& s,
                      std::string& error) {
  if (s.width <= 0 || s.height <= 0 || s.width % 2 != 0 || s.height % 2 != 0) {
    error = "video size " + std::to_string(s.width) + "x" + std::to_string(s.height) +
            ": H.264 in yuv420p needs positive even width and height";
    return false;
  }
  const auto exe = find_executable(s.ffmpeg);
  if (exe.empty()) {
    error = "video encoder '" + s.ffmpeg +
            "' not found on PATH: install Debian's ffmpeg (scripts/setup.sh) or ask for PNG "
            "frames (png_fallback / png_only)";
    return false;
  }
  frame_bytes_ = static_cast<std::size_t>(s.width) * s.height * 4;

  // stderr of the encoder goes to a temporary file, read back on failure
  char log_template[] = "/tmp/wheeltwin_ffmpeg_XXXXXX";
  const int log_fd = mkstemp(log_template);
  if (log_fd < 0) {
    error = "cannot create a temporary file for the encoder's stderr";
    return false;
  }
  log_ = log_template;

  // argument list: raw rgba frames in, bottom row first, h.264 yuv420p out
  char size[32];
  std::snprintf(size, sizeof size, "%dx%d", s.width, s.height);
  char rate[32];
  std::snprintf(rate, sizeof rate, "%.6g", s.fps);
  const std::string crf = std::to_string(s.crf);
  const std::vector<std::string> args = {
      exe.string(), "-hide_banner", "-loglevel", "error",     "-nostdin",   "-y",
      "-f",         "rawvideo",     "-pix_fmt",  "rgba",      "-s",         size,
      "-r",         rate,           "-i",        "pipe:0",    "-vf",        "vflip",
      "-an",        "-c:v",         "libx264",   "-preset",   s.preset,     "-crf",
      crf,          "-pix_fmt",     "yuv420p",   "-movflags", "+faststart", out_mp4.string()};
  std::vector<char*> argv;
  for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);

  int fds[2];
  if (::pipe(fds) != 0) {
    ::close(log_fd);
    error = "cannot create a pipe to the encoder";
    return false;
  }
  pid_ = ::fork();
  if (pid_ == 0) {
    // child: stdin from the pipe, stderr and stdout to the log file
    ::dup2(fds[0], 0);
    ::dup2(log_fd, 1);
    ::dup2(log_fd, 2);
    ::close(fds[0]);
    ::close(fds[1]);
    ::close(log_fd);
    ::execv(argv[0], argv.data());
    std::fprintf(stderr, "exec %s failed: %s\n", argv[0], std::strerror(errno));
    ::_exit(127);
  }
  ::close(fds[0]);
  ::close(log_fd);
  if (pid_ < 0) {
    ::close(fds[1]);
    error = "cannot fork the encoder process";
    return false;
  }
  fd_ = fds[1];
  ::fcntl(fd_, F_SETFD, FD_CLOEXEC);
  // a larger pipe (up to the system's limit, 1 MiB by default) takes a frame in fewer writes
  ::fcntl(fd_, F_SETPIPE_SZ, 1 << 20);
  return true;
}

std::string FfmpegPipe::failure(const std::string& what) {
  // reap the process and quote its exit status and stderr
  int status = 0;
  if (pid_ > 0) {
    if (fd_ >= 0) ::close(fd_);
    fd_ = -1;
    ::waitpid(pid_, &status, 0);
    pid_ = -1;
  }
  std::string text = "ffmpeg " + what;
  if (WIFEXITED(status)) text += ", exit status " + std::to_string(WEXITSTATUS(status));
  if (WIFSIGNALED(status)) text += ", killed by signal " + std::to_string(WTERMSIG(status));
  const std::string tail = tail_of(log_, 4);
  if (!tail.empty()) text += ": " + tail;
  return text;
}

bool FfmpegPipe::write(std::span<const std::uint8_t> rgba, std::string& error) {
  if (fd_ < 0 || rgba.size() != frame_bytes_) {
    error = "video frame of " + std::to_string(rgba.size()) + " bytes, expected " +
            std::to_string(frame_bytes_);
    return false;
  }
  if (write_all(fd_, rgba.data(), rgba.size())) return true;
  error = failure("stopped reading frames");
  return false;
}

bool FfmpegPipe::close(std::string& error) {
  if (pid_ <= 0) return true;
  if (fd_ >= 0) ::close(fd_);
  fd_ = -1;
  int status = 0;
  while (::waitpid(pid_, &status, 0) < 0 && errno == EINTR) {
  }
  pid_ = -1;
  if (WIFEXITED(status) && WEXITSTATUS(status) == 0) return true;
  std::string text = "ffmpeg failed";
  if (WIFEXITED(status)) text += ", exit status " + std::to_string(WEXITSTATUS(status));
  if (WIFSIGNALED(status)) text += ", killed by signal " + std::to_string(WTERMSIG(status));
  const std::string tail = tail_of(log_, 4);
  if (!tail.empty()) text += ": " + tail;
  error = text;
  return false;
}

}  // namespace wheeltwin::render
