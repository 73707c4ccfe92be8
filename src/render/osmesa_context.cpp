#include "osmesa_context.hpp"

#include <GL/osmesa.h>

namespace wheeltwin::render {

OsmesaContext::~OsmesaContext() {
  if (context_ != nullptr) OSMesaDestroyContext(static_cast<OSMesaContext>(context_));
}

bool OsmesaContext::create(int width, int height, std::string& error) {
  // rgba, 24-bit depth, 8-bit stencil (mujoco's shadows and reflections need both)
  OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, nullptr);
  if (ctx == nullptr) {
    error = "OSMesaCreateContextExt failed (is libosmesa6 installed?)";
    return false;
  }
  context_ = ctx;
  buffer_.assign(static_cast<std::size_t>(width) * height * 4, 0);
  if (!OSMesaMakeCurrent(ctx, buffer_.data(), GL_UNSIGNED_BYTE, width, height)) {
    error = "OSMesaMakeCurrent failed for " + std::to_string(width) + "x" + std::to_string(height);
    return false;
  }
  return true;
}

const std::vector<std::uint8_t>& OsmesaContext::finish() {
  glFinish();
  return buffer_;
}

}  // namespace wheeltwin::render
