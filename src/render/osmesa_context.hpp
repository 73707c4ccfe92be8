// An OSMesa (software OpenGL, no X, no GPU) context with its own RGBA window buffer.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace wheeltwin::render {

/// An OSMesa context made current in the constructing thread on a width x height RGBA buffer
/// (rows bottom first). One per rendering thread: OpenGL contexts are current per thread.
class OsmesaContext {
 public:
  OsmesaContext() = default;
  ~OsmesaContext();
  OsmesaContext(const OsmesaContext&) = delete;
  OsmesaContext& operator=(const OsmesaContext&) = delete;

  /// Creates the context (24-bit depth, 8-bit stencil) and makes it current; false with an
  /// error when OSMesa refuses.
  bool create(int width, int height, std::string& error);
  /// Waits for OpenGL to finish and returns the window buffer.
  const std::vector<std::uint8_t>& finish();
  /// The window buffer, to patch after finish() (rows bottom first, rgba).
  std::uint8_t* pixels() noexcept { return buffer_.data(); }

 private:
  void* context_ = nullptr;
  std::vector<std::uint8_t> buffer_;
};

}  // namespace wheeltwin::render
