// The runtime's inputs: its configuration is strict YAML read from a regular file of bounded
// size, every error is located, and the key file holds exactly 64 hexadecimal characters.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>

#include "wheeltwin/runtime/link_key.hpp"
#include "wheeltwin/runtime/runtime_config.hpp"
#include "wheeltwin/testing/error_message.hpp"

namespace wheeltwin::runtime {
namespace {

namespace fs = std::filesystem;

// the message of the input::SetupError that parsing text throws ("" when none)
std::string error_of(const std::string& text) {
  return testing::error_message<input::SetupError>([&] { parse_config(text, "chair.yaml"); });
}

std::string load_error(const std::string& path) {
  try {
    load_config(path);
  } catch (const input::SetupError& e) {
    return e.what();
  }
  return "";
}

fs::path scratch(const std::string& name) {
  const fs::path p = fs::path(::testing::TempDir()) / ("wheeltwin_rt_inputs_" + name);
  fs::remove_all(p);
  return p;
}

TEST(RuntimeInputs, DuplicateKeyIsALocatedErrorNotTheFirstValue) {
  EXPECT_EQ(error_of("safety:\n  obstacle_stop_m: 1\n  obstacle_stop_m: 0.1\n"),
            "chair.yaml:3:3: safety.obstacle_stop_m = ?: duplicate key (first given at line 2)");
}

TEST(RuntimeInputs, SecondDocumentAndNulAreLocatedErrors) {
  EXPECT_EQ(error_of("loop: {rate_hz: 200}\n---\nloop: {rate_hz: 10}\n"),
            "chair.yaml:2:1: <document> = ?: a second YAML document: a file holds exactly one");
  EXPECT_EQ(error_of(std::string("loop: {rate_hz: 2\0", 18) + "00}\n"),
            "chair.yaml:1:18: <document> = ?: control character 0x00 (YAML text must be "
            "printable)");
}

TEST(RuntimeInputs, FractionalKeyIdIsRejectedAtItsKey) {
  EXPECT_EQ(error_of("link:\n  key_id: 1.5\n"),
            "chair.yaml:2:11: link.key_id = 1.5: must be a whole number");
}

TEST(RuntimeInputs, BadHostIsRejectedAtItsKey) {
  EXPECT_EQ(error_of("link:\n  host: {peer_host: localhost}\n"),
            "chair.yaml:2:21: link.host.peer_host = localhost: must be a dotted IPv4 address, "
            "e.g. 127.0.0.1");
}

TEST(RuntimeInputs, KeyFileLocationIsRecordedForItsErrors) {
  const RuntimeConfig c = parse_config("link:\n  key_file: /no/such/key\n", "chair.yaml");
  EXPECT_EQ(c.key_file_location, "chair.yaml:2:13");
}

TEST(RuntimeInputs, DeviceFifoAndDirectoryAreRefusedAtOnce) {
  EXPECT_EQ(load_error("/dev/zero"),
            "/dev/zero:0:0: (file) = /dev/zero: is a device: must be a regular file");
  const fs::path fifo = scratch("config_fifo");
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  EXPECT_NE(load_error(fifo.string()).find("is a FIFO: must be a regular file"), std::string::npos);
  RuntimeConfig c;
  try {
    apply_gains_file(fifo.string(), &c);
    ADD_FAILURE() << "a FIFO gains file was read";
  } catch (const input::SetupError& e) {
    EXPECT_NE(std::string(e.what()).find("is a FIFO"), std::string::npos) << e.what();
  }
  fs::remove(fifo);
  EXPECT_NE(load_error(::testing::TempDir()).find("is a directory"), std::string::npos);
}

void write_key(const fs::path& p, const std::string& text) {
  fs::remove(p);
  { std::ofstream(p, std::ios::binary) << text; }
  ::chmod(p.c_str(), 0600);
}

TEST(RuntimeInputs, KeyFileIsExactly64HexCharactersAndAtMostOneNewline) {
  const fs::path p = scratch("key");
  const std::string hex(64, 'a');
  LinkKey key{};
  std::string err;
  write_key(p, hex);
  EXPECT_TRUE(load_key_file(p.string(), &key, &err)) << err;
  write_key(p, hex + "\n");
  EXPECT_TRUE(load_key_file(p.string(), &key, &err)) << err;
  for (const std::string& bad :
       {hex + "\n\n", hex + "\r\n", hex + "\n" + std::string(100, '\n') + "garbage", hex + "0",
        hex.substr(1)}) {
    write_key(p, bad);
    EXPECT_FALSE(load_key_file(p.string(), &key, &err)) << bad.size() << " bytes accepted";
    EXPECT_NE(err.find("exactly 64 hexadecimal characters"), std::string::npos)
        << "[" << err << "]";
  }
  fs::remove(p);
}

TEST(RuntimeInputs, FifoKeyFileIsRefusedWithoutWaitingForAWriter) {
  const fs::path p = scratch("key_fifo");
  ASSERT_EQ(::mkfifo(p.c_str(), 0600), 0);
  LinkKey key{};
  std::string err;
  EXPECT_FALSE(load_key_file(p.string(), &key, &err));
  EXPECT_NE(err.find("not a regular file"), std::string::npos) << err;
  fs::remove(p);
}

}  // namespace
}  // namespace wheeltwin::runtime
