#include "wheeltwin/render/render_options.hpp"

#include <cstdio>

namespace wheeltwin::render {

bool parse_camera(const std::string& text, CameraMode& out) {
  if (text == "top" || text == "top_down") {
    out = CameraMode::top_down;
  } else if (text == "chase") {
    out = CameraMode::chase;
  } else if (text == "fixed") {
    out = CameraMode::fixed;
  } else {
    return false;
  }
  return true;
}

bool parse_quality(const std::string& text, Quality& out) {
  if (text == "fast") {
    out = Quality::fast;
  } else if (text == "pretty") {
    out = Quality::pretty;
  } else {
    return false;
  }
  return true;
}

bool parse_layout(const std::string& text, Layout& out) {
  if (text == "side_by_side") {
    out = Layout::side_by_side;
  } else if (text == "overlay") {
    out = Layout::overlay;
  } else {
    return false;
  }
  return true;
}

bool parse_size(const std::string& text, int& width, int& height) {
  int w = 0;
  int h = 0;
  char tail = 0;
  if (std::sscanf(text.c_str(), "%dx%d%c", &w, &h, &tail) != 2 || w <= 0 || h <= 0) return false;
  width = w;
  height = h;
  return true;
}

}  // namespace wheeltwin::render
