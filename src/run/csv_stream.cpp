#include "wheeltwin/run/csv_stream.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>
#include <system_error>

namespace wheeltwin::run {

namespace {

constexpr std::size_t kFlushBytes = 1 << 18;           // written out past this
constexpr std::size_t kBufferBytes = kFlushBytes * 2;  // a line never outgrows the rest

}  // namespace

CsvStream::CsvStream(std::filesystem::path path)
    : path_(std::move(path)), tmp_(path_.string() + ".tmp." + std::to_string(::getpid())) {
  fd_ = ::open(tmp_.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd_ < 0) {
    throw std::runtime_error(tmp_.string() + ": cannot open for writing: " + std::strerror(errno));
  }
  buffer_.reserve(kBufferBytes);
}

CsvStream::~CsvStream() {
  if (fd_ >= 0) ::close(fd_);
  if (!finished_) ::unlink(tmp_.c_str());
}

void CsvStream::flush() noexcept {
  const char* p = buffer_.data();
  std::size_t n = buffer_.size();
  while (n > 0 && errno_ == 0) {
    const ssize_t w = ::write(fd_, p, n);
    if (w < 0) {
      if (errno == EINTR) continue;
      errno_ = errno;
      break;
    }
    p += w;
    n -= static_cast<std::size_t>(w);
  }
  buffer_.clear();
}

void CsvStream::commit_line() noexcept {
  if (buffer_.size() >= kFlushBytes) flush();
}

void CsvStream::finish(const std::filesystem::path& dir) {
  if (finished_) return;
  flush();
  if (errno_ == 0 && ::close(fd_) != 0) errno_ = errno;
  fd_ = -1;
  if (errno_ != 0) {
    throw std::runtime_error(tmp_.string() + ": write failed: " + std::strerror(errno_));
  }
  const std::filesystem::path target = dir / path_.filename();
  std::error_code ec;
  std::filesystem::rename(tmp_, target, ec);
  if (ec) throw std::runtime_error(target.string() + ": cannot rename into place: " + ec.message());
  finished_ = true;
}

}  // namespace wheeltwin::run
