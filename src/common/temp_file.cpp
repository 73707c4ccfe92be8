#include "wheeltwin/common/temp_file.hpp"

#include <unistd.h>

#include <cstdlib>
#include <deque>
#include <fstream>
#include <vector>

namespace wheeltwin::common {

TempFile::~TempFile() {
  if (!path_.empty()) {
    std::error_code ec;
    std::filesystem::remove(path_, ec);
  }
}

bool TempFile::create(const std::string& prefix, std::string& error) {
  std::error_code ec;
  std::filesystem::path dir = std::filesystem::temp_directory_path(ec);
  if (ec) dir = "/tmp";
  std::string name = (dir / (prefix + "XXXXXX")).string();
  std::vector<char> buf(name.begin(), name.end());
  buf.push_back('\0');
  const int fd = ::mkstemp(buf.data());
  if (fd < 0) {
    error = "cannot create a temporary file in " + dir.string();
    return false;
  }
  ::close(fd);
  path_ = buf.data();
  return true;
}

std::string tail_lines(const std::filesystem::path& file, int max_lines) {
  std::ifstream in(file);
  std::deque<std::string> lines;
  for (std::string line; std::getline(in, line);) {
    if (line.empty()) continue;
    lines.push_back(line);
    if (static_cast<int>(lines.size()) > max_lines) lines.pop_front();
  }
  std::string out;
  for (const std::string& l : lines) out += (out.empty() ? "" : " | ") + l;
  return out;
}

}  // namespace wheeltwin::common
