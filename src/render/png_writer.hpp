// PNG files from RGBA frames through libpng.
#pragma once

#include <cstdint>
#include <filesystem>
#include <span>
#include <string>

namespace wheeltwin::render {

/// Writes an RGBA image (width x height x 4 bytes, rows bottom first as OpenGL gives them)
/// to an 8-bit RGB PNG, top row first. False with an error naming the file on failure.
bool write_png(const std::filesystem::path& path, std::span<const std::uint8_t> rgba, int width,
               int height, std::string& error);

}  // namespace wheeltwin::render
