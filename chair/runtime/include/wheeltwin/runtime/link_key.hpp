// Loading the shared link key from a file that only its owner may read.
#pragma once

#include <string>

#include "wheeltwin/runtime/frame.hpp"

namespace wheeltwin::runtime {

/// Reads a key file: 64 hexadecimal characters (optionally followed by a newline). The file
/// must be a regular file of mode 0600 exactly; anything else is refused. Returns false and
/// sets *error ("<path>: <why>") on failure. Set-up only (allocates).
bool load_key_file(const std::string& path, LinkKey* key, std::string* error);

}  // namespace wheeltwin::runtime
