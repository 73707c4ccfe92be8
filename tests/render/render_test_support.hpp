// Helpers of the rendering tests: temporary folders, PNG headers, ffprobe and pixel search.
#pragma once

#include <unistd.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <span>
#include <string>

namespace wheeltwin::render::test_support {

/// A fresh folder under the system temp dir, removed at the end of the test.
struct TempDir {
  std::filesystem::path path;
  explicit TempDir(const std::string& name) {
    path = std::filesystem::temp_directory_path() /
           ("wheeltwin_render_" + name + "_" + std::to_string(::getpid()));
    std::filesystem::remove_all(path);
    std::filesystem::create_directories(path);
  }
  ~TempDir() { std::filesystem::remove_all(path); }
};

/// Width and height from a PNG's IHDR chunk; false when the file is not a PNG.
inline bool png_size(const std::filesystem::path& file, int& width, int& height) {
  std::ifstream in(file, std::ios::binary);
  unsigned char h[24] = {};
  in.read(reinterpret_cast<char*>(h), sizeof h);
  if (!in || h[0] != 0x89 || h[1] != 'P' || h[2] != 'N' || h[3] != 'G') return false;
  width = (h[16] << 24) | (h[17] << 16) | (h[18] << 8) | h[19];
  height = (h[20] << 24) | (h[21] << 16) | (h[22] << 8) | h[23];
  return true;
}

/// ffprobe's JSON for the first video stream (counted frames) and the container duration.
inline nlohmann::json probe(const std::filesystem::path& video) {
  const std::string cmd =
      "ffprobe -v error -select_streams v:0 -count_frames -show_entries "
      "stream=codec_name,width,height,pix_fmt,nb_read_frames:format=duration -of json '" +
      video.string() + "'";
  std::FILE* p = ::popen(cmd.c_str(), "r");
  std::string out;
  char buf[4096];
  while (p != nullptr && std::fgets(buf, sizeof buf, p) != nullptr) out += buf;
  if (p != nullptr) ::pclose(p);
  return nlohmann::json::parse(out, nullptr, false);
}

/// Centroid [px] and count of the pixels of an RGBA frame (rows bottom first) that are
/// strongly green: the synthetic chassis colour. Restricted to columns [x0, x1).
struct Blob {
  double x = 0, y = 0;
  int count = 0;
};
inline Blob green_blob(std::span<const std::uint8_t> rgba, int width, int height, int x0 = 0,
                       int x1 = -1) {
  if (x1 < 0) x1 = width;
  Blob b;
  for (int y = 0; y < height; ++y) {
    for (int x = x0; x < x1; ++x) {
      const std::uint8_t* p = rgba.data() + 4 * (static_cast<std::size_t>(y) * width + x);
      if (p[1] > 120 && p[0] < 0.5 * p[1] && p[2] < 0.5 * p[1]) {
        b.x += x;
        b.y += y;
        ++b.count;
      }
    }
  }
  if (b.count > 0) {
    b.x /= b.count;
    b.y /= b.count;
  }
  return b;
}

}  // namespace wheeltwin::render::test_support
