#include "wheeltwin/runtime/log_writer.hpp"

#include <fcntl.h>
#include <pthread.h>
#include <sched.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>

namespace wheeltwin::runtime::flightlog {
namespace {

namespace fs = std::filesystem;

void append(std::vector<std::uint8_t>* out, const void* p, std::size_t n) {
  if (n == 0) return;
  const std::size_t at = out->size();
  out->resize(at + n);
  std::memcpy(out->data() + at, p, n);
}
void append_u8(std::vector<std::uint8_t>* out, std::uint8_t v) {
  out->push_back(v);
}
void append_u16(std::vector<std::uint8_t>* out, std::uint16_t v) {
  std::uint8_t b[2];
  put_u16(b, v);
  append(out, b, 2);
}
void append_u32(std::vector<std::uint8_t>* out, std::uint32_t v) {
  std::uint8_t b[4];
  put_u32(b, v);
  append(out, b, 4);
}

}  // namespace

std::vector<std::uint8_t> encode_header(const std::vector<LogMeta>& meta,
                                        const std::vector<ChannelSpec>& channels) {
  std::vector<std::uint8_t> h;
  append(&h, kMagic.data(), kMagic.size());
  append_u16(&h, kFormatVersion);
  append_u16(&h, 0);  // flags
  append_u32(&h, 0);  // header bytes, patched below
  append_u32(&h, static_cast<std::uint32_t>(meta.size()));
  for (const LogMeta& m : meta) {
    append_u16(&h, static_cast<std::uint16_t>(std::min<std::size_t>(m.key.size(), 0xFFFF)));
    append(&h, m.key.data(), std::min<std::size_t>(m.key.size(), 0xFFFF));
    append_u32(&h, static_cast<std::uint32_t>(m.value.size()));
    append(&h, m.value.data(), m.value.size());
  }
  append_u32(&h, static_cast<std::uint32_t>(channels.size()));
  for (const ChannelSpec& c : channels) {
    append_u8(&h, static_cast<std::uint8_t>(c.type));
    append_u8(&h, static_cast<std::uint8_t>(std::min<std::size_t>(c.name.size(), 255)));
    append(&h, c.name.data(), std::min<std::size_t>(c.name.size(), 255));
    append_u8(&h, static_cast<std::uint8_t>(std::min<std::size_t>(c.unit.size(), 255)));
    append(&h, c.unit.data(), std::min<std::size_t>(c.unit.size(), 255));
  }
  append_u32(&h, static_cast<std::uint32_t>(payload_bytes(channels)));
  put_u32(h.data() + 12, static_cast<std::uint32_t>(h.size() + 4));
  append_u32(&h, crc32(h.data(), h.size()));
  return h;
}

std::size_t payload_bytes(const std::vector<ChannelSpec>& channels) noexcept {
  std::size_t n = 0;
  for (const ChannelSpec& c : channels) n += type_size(c.type);
  return n;
}

LogWriter::~LogWriter() {
  close();
}

bool LogWriter::open(const std::string& target, std::vector<LogMeta> meta,
                     std::vector<ChannelSpec> channels, const WriterOptions& options,
                     std::string* error) {
  close();
  for (const ChannelSpec& c : channels) {
    if (!valid_type(static_cast<std::uint8_t>(c.type)) || c.name.empty() || c.name.size() > 255 ||
        c.unit.size() > 255) {
      *error = "flight log: channel '" + c.name + "': invalid name, unit or type";
      return false;
    }
  }
  meta_ = std::move(meta);
  channels_ = std::move(channels);
  options_ = options;
  payload_bytes_ = flightlog::payload_bytes(channels_);

  // where the files go: a directory gets a time-stamped name, a file path is used as given
  std::error_code ec;
  const bool dir = (!target.empty() && target.back() == '/') || fs::is_directory(target, ec);
  fs::path first;
  if (dir) {
    fs::create_directories(target, ec);
    if (ec) {
      *error = "flight log: " + target + ": cannot create the directory: " + ec.message();
      return false;
    }
    first = fs::path(target) / ("flight-" + utc_time("%Y%m%dT%H%M%SZ") + ".wtlog");
    for (int k = 2; fs::exists(first, ec); ++k) {
      first = fs::path(target) /
              ("flight-" + utc_time("%Y%m%dT%H%M%SZ") + "-run" + std::to_string(k) + ".wtlog");
    }
  } else {
    first = target;
  }
  base_dir_ = first.parent_path().string();
  stem_ = first.stem().string();
  ext_ = first.extension().string();

  ring_.allocate(std::max<std::size_t>(options_.ring_records, 2), 8 + payload_bytes_);
  scratch_.assign(8 + payload_bytes_, 0);
  frame_.assign(kRecordOverhead + std::max<std::size_t>(payload_bytes_, 16), 0);
  out_.clear();
  out_.reserve(1 << 16);
  next_seq_ = 0;
  last_seq_ = 0;
  lost_logged_ = 0;
  written_.store(0);
  lost_.store(0);
  failed_.store(false);
  stop_.store(false);
  segment_ = 0;
  error_.clear();
  {
    std::lock_guard<std::mutex> lock(files_mutex_);
    files_.clear();
  }
  if (!start_file(error)) return false;
  open_ = true;
  thread_ = std::thread([this] { run(); });
  return true;
}

bool LogWriter::push(const std::uint8_t* payload) noexcept {
  if (!open_) return false;
  put_u64(scratch_.data(), next_seq_++);
  std::memcpy(scratch_.data() + 8, payload, payload_bytes_);
  if (ring_.push(scratch_.data())) return true;
  lost_.fetch_add(1, std::memory_order_relaxed);
  return false;
}

void LogWriter::close() {
  if (!open_) return;
  stop_.store(true);
  if (thread_.joinable()) thread_.join();
  open_ = false;
}

std::vector<std::string> LogWriter::files() const {
  std::lock_guard<std::mutex> lock(files_mutex_);
  return {files_.begin(), files_.end()};
}

std::string LogWriter::write_error() const {
  std::lock_guard<std::mutex> lock(files_mutex_);
  return error_;
}

std::string LogWriter::segment_path(int index) const {
  std::string name = stem_;
  if (index > 0) {
    char buf[16];
    std::snprintf(buf, sizeof buf, "-%04d", index);
    name += buf;
  }
  return (fs::path(base_dir_) / (name + ext_)).string();
}

void LogWriter::fail(const std::string& what) noexcept {
  if (failed_.exchange(true)) return;
  std::lock_guard<std::mutex> lock(files_mutex_);
  error_ = what;
}

bool LogWriter::start_file(std::string* error) {
  const std::string path = segment_path(segment_);
  fd_ = ::open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd_ < 0) {
    const std::string e = "flight log: " + path + ": cannot be created: " + std::strerror(errno);
    if (error != nullptr) *error = e;
    fail(e);
    return false;
  }
  // each file is readable on its own: the full header, with its place in the series
  std::vector<LogMeta> meta = meta_;
  meta.push_back({"segment", std::to_string(segment_)});
  meta.push_back({"first_seq", std::to_string(last_seq_ + (segment_ > 0 ? 1 : 0))});
  const std::vector<std::uint8_t> header = encode_header(meta, channels_);
  file_bytes_ = 0;
  append(&out_, header.data(), header.size());
  file_bytes_ += header.size();
  flush();
  {
    std::lock_guard<std::mutex> lock(files_mutex_);
    files_.push_back(path);
    // the size cap over all files: the oldest go first
    while (options_.max_files > 0 && static_cast<int>(files_.size()) > options_.max_files) {
      ::unlink(files_.front().c_str());
      files_.pop_front();
    }
  }
  return true;
}

void LogWriter::end_file() noexcept {
  flush();
  if (fd_ >= 0) {
    ::fdatasync(fd_);
    ::close(fd_);
    fd_ = -1;
  }
}

void LogWriter::flush() noexcept {
  std::size_t done = 0;
  while (fd_ >= 0 && done < out_.size()) {
    const ssize_t n = ::write(fd_, out_.data() + done, out_.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      fail(std::string("flight log: write failed: ") + std::strerror(errno));
      break;
    }
    done += static_cast<std::size_t>(n);
  }
  out_.clear();
}

void LogWriter::emit(RecordKind kind, std::uint64_t seq, const std::uint8_t* payload,
                     std::size_t bytes) noexcept {
  const std::size_t n = kRecordOverhead + bytes;
  const double cap = options_.max_file_mb * 1024.0 * 1024.0;
  if (kind != RecordKind::kEnd && options_.max_file_mb > 0 &&
      static_cast<double>(file_bytes_ + n) > cap && file_bytes_ > 0) {
    // rotate: this file ends cleanly, the next begins with its own header
    std::uint8_t end[16];
    put_u64(end, written_.load());
    put_u64(end + 8, lost_.load());
    frame_record(RecordKind::kEnd, last_seq_, end, 16, frame_.data());
    append(&out_, frame_.data(), kRecordOverhead + 16);
    end_file();
    ++segment_;
    if (!start_file(nullptr)) return;
  }
  frame_record(kind, seq, payload, bytes, frame_.data());
  append(&out_, frame_.data(), n);
  file_bytes_ += n;
  if (out_.size() >= (1u << 16)) flush();
}

void LogWriter::run() noexcept {
  // below the control loop: a thread started from a SCHED_FIFO thread would inherit its
  // policy and compete with the loop for the CPU
  sched_param normal{};
  pthread_setschedparam(pthread_self(), SCHED_OTHER, &normal);
  using clock = std::chrono::steady_clock;
  auto last_sync = clock::now();
  for (;;) {
    const bool stopping = stop_.load();
    // drain what the producer queued
    while (const std::uint8_t* slot = ring_.front()) {
      const std::uint64_t seq = get_u64(slot);
      if (failed_.load()) {
        lost_.fetch_add(1);
      } else {
        last_seq_ = seq;
        emit(RecordKind::kData, seq, slot + 8, payload_bytes_);
        written_.fetch_add(1);
      }
      ring_.pop();
    }
    // records the ring refused: their running total goes into the log
    const std::uint64_t lost = lost_.load();
    if (lost != lost_logged_ && !failed_.load()) {
      std::uint8_t p[8];
      put_u64(p, lost);
      emit(RecordKind::kLost, last_seq_, p, 8);
      lost_logged_ = lost;
    }
    flush();
    if (stopping) break;
    if (clock::now() - last_sync >= std::chrono::duration<double>(options_.sync_interval_s)) {
      if (fd_ >= 0) ::fdatasync(fd_);
      last_sync = clock::now();
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  // clean close: the totals, then the file is synced and closed
  if (!failed_.load() && fd_ >= 0) {
    std::uint8_t end[16];
    put_u64(end, written_.load());
    put_u64(end + 8, lost_.load());
    emit(RecordKind::kEnd, last_seq_, end, 16);
  }
  end_file();
}

}  // namespace wheeltwin::runtime::flightlog
