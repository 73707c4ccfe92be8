// Input files: every file the tools read is a regular file of bounded size, checked before it
// is opened for reading, so that a directory, a device (/dev/zero) or a FIFO is refused at
// once instead of hanging or filling memory.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>

namespace wheeltwin::input {

/// Largest YAML file read (scenarios, tuning files, tyre files, runtime configuration) [bytes].
inline constexpr std::uintmax_t kMaxYamlBytes = 16u << 20;
/// Largest MJCF model file [bytes].
inline constexpr std::uintmax_t kMaxModelBytes = 16u << 20;
/// Largest mesh file (STL, OBJ) [bytes].
inline constexpr std::uintmax_t kMaxMeshBytes = 256u << 20;

/// Why path cannot be read as an input of at most max_bytes, e.g. "is a directory: must be a
/// regular file"; empty when it can. Does not open the file.
std::string regular_file_problem(const std::filesystem::path& path, std::uintmax_t max_bytes);

/// The whole content of path, a regular file of at most max_bytes. The file is opened without
/// blocking and checked on the opened descriptor; throws input::SetupError otherwise, an
/// issue of the whole file: what() is "path: rule", rule() e.g. "is a FIFO: must be a regular
/// file".
std::string read_input_file(const std::filesystem::path& path, std::uintmax_t max_bytes);

/// "16 MiB", "512 bytes": a limit for messages.
std::string size_text(std::uintmax_t bytes);

}  // namespace wheeltwin::input
