#include "encoder_thread.hpp"

#include <algorithm>

namespace wheeltwin::render {

EncoderThread::EncoderThread(FfmpegPipe& pipe) : pipe_(pipe), thread_([this] { run(); }) {}

EncoderThread::~EncoderThread() {
  std::string ignored;
  drain(ignored);
}

void EncoderThread::run() {
  std::unique_lock lock(mutex_);
  for (;;) {
    changed_.wait(lock, [this] { return has_waiting_ || stop_; });
    if (!has_waiting_) return;
    std::swap(waiting_, writing_);
    has_waiting_ = false;
    changed_.notify_all();
    // the write runs unlocked: the renderer fills the other buffer meanwhile
    lock.unlock();
    std::string error;
    const bool ok = pipe_.write(writing_, error);
    lock.lock();
    if (!ok) {
      error_ = error;
      has_waiting_ = false;
      changed_.notify_all();
      return;
    }
  }
}

bool EncoderThread::submit(std::span<const std::uint8_t> frame, std::string& error) {
  std::unique_lock lock(mutex_);
  changed_.wait(lock, [this] { return !has_waiting_ || !error_.empty(); });
  if (!error_.empty()) {
    error = error_;
    return false;
  }
  waiting_.assign(frame.begin(), frame.end());
  has_waiting_ = true;
  changed_.notify_all();
  return true;
}

bool EncoderThread::drain(std::string& error) {
  {
    std::lock_guard lock(mutex_);
    stop_ = true;
    changed_.notify_all();
  }
  if (thread_.joinable()) thread_.join();
  if (error_.empty()) return true;
  error = error_;
  return false;
}

}  // namespace wheeltwin::render
