#include "wheeltwin/runtime/link_key.hpp"

#include <fcntl.h>
#include <sodium.h>
#include <sys/stat.h>
#include <unistd.h>

#include <array>
#include <cstdio>

namespace wheeltwin::runtime {

bool load_key_file(const std::string& path, LinkKey* key, std::string* error) {
  // open without following a final symlink, then check the opened file itself
  const int fd = ::open(path.c_str(), O_RDONLY | O_NOFOLLOW | O_CLOEXEC);
  if (fd < 0) {
    *error = path + ": cannot open key file";
    return false;
  }
  struct stat st {};
  if (::fstat(fd, &st) != 0 || !S_ISREG(st.st_mode)) {
    ::close(fd);
    *error = path + ": key file is not a regular file";
    return false;
  }
  if ((st.st_mode & 07777) != 0600) {
    ::close(fd);
    char mode[8];
    std::snprintf(mode, sizeof mode, "%04o", static_cast<unsigned>(st.st_mode & 07777));
    *error = path + ": key file has mode " + mode + ", must be 0600";
    return false;
  }

  // 64 hex characters, an optional trailing newline, nothing else
  std::array<char, 80> text{};
  const ssize_t n = ::read(fd, text.data(), text.size());
  ::close(fd);
  std::size_t len = n > 0 ? static_cast<std::size_t>(n) : 0;
  while (len > 0 && (text[len - 1] == '\n' || text[len - 1] == '\r')) --len;
  std::size_t bin_len = 0;
  ensure_sodium();
  if (len != 2 * kKeyBytes ||
      sodium_hex2bin(key->data(), key->size(), text.data(), len, nullptr, &bin_len, nullptr) != 0 ||
      bin_len != kKeyBytes) {
    sodium_memzero(text.data(), text.size());
    *error = path + ": key file must hold 64 hexadecimal characters";
    return false;
  }
  sodium_memzero(text.data(), text.size());
  return true;
}

}  // namespace wheeltwin::runtime
