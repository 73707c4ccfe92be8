// Overlaps rendering and encoding: frames handed over are written to the encoder by a thread
// of their own while the next frame renders (one frame in flight, one waiting).
#pragma once

#include <condition_variable>
#include <cstdint>
#include <mutex>
#include <span>
#include <string>
#include <thread>
#include <vector>

#include "video_encoder.hpp"

namespace wheeltwin::render {

class EncoderThread {
 public:
  /// Starts the writer thread on an open pipe (which must outlive this object).
  explicit EncoderThread(FfmpegPipe& pipe);
  /// Drains and joins.
  ~EncoderThread();
  EncoderThread(const EncoderThread&) = delete;
  EncoderThread& operator=(const EncoderThread&) = delete;

  /// Copies frame for the writer, waiting while the frame before it still waits. False with
  /// the error of an earlier write (the encoder stopped reading).
  bool submit(std::span<const std::uint8_t> frame, std::string& error);
  /// Waits until every frame handed over is written; false with the first write error.
  bool drain(std::string& error);

 private:
  void run();

  FfmpegPipe& pipe_;
  std::mutex mutex_;
  std::condition_variable changed_;
  std::vector<std::uint8_t> waiting_, writing_;
  bool has_waiting_ = false, stop_ = false;
  std::string error_;
  std::thread thread_;
};

}  // namespace wheeltwin::render
