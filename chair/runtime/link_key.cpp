#include "wheeltwin/runtime/link_key.hpp"

#include <fcntl.h>
#include <sodium.h>
#include <sys/stat.h>
#include <unistd.h>

#include <array>
#include <cstdio>

namespace wheeltwin::runtime {

bool load_key_file(const std::string& path, LinkKey* key, std::string* error) {
  // open without following a final symlink nor waiting on a FIFO, then check the file itself
  const int fd = ::open(path.c_str(), O_RDONLY | O_NOFOLLOW | O_NONBLOCK | O_CLOEXEC);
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

  // 64 hex characters, at most one trailing newline, nothing else: a longer file is refused
  // whatever follows the key
  std::array<char, 2 * kKeyBytes + 2> text{};
  const ssize_t n = st.st_size <= static_cast<off_t>(2 * kKeyBytes + 1)
                        ? ::read(fd, text.data(), text.size())
                        : -1;
  ::close(fd);
  std::size_t len = n > 0 ? static_cast<std::size_t>(n) : 0;
  if (len == 2 * kKeyBytes + 1 && text[len - 1] == '\n') --len;
  std::size_t bin_len = 0;
  ensure_sodium();
  if (len != 2 * kKeyBytes ||
      sodium_hex2bin(key->data(), key->size(), text.data(), len, nullptr, &bin_len, nullptr) != 0 ||
      bin_len != kKeyBytes) {
    sodium_memzero(text.data(), text.size());
    *error =
        path + ": key file must hold exactly 64 hexadecimal characters and at most one newline";
    return false;
  }
  sodium_memzero(text.data(), text.size());
  return true;
}

}  // namespace wheeltwin::runtime
