// The local reset inputs of the runtime: a named pipe and a GPIO value file, polled once per
// period, and their configuration keys.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "wheeltwin/runtime/local_reset.hpp"
#include "wheeltwin/runtime/runtime_config.hpp"
#include "wheeltwin/testing/alloc_counter.hpp"

namespace wheeltwin::runtime {
namespace {

namespace fs = std::filesystem;

// a fresh scratch folder per test
struct LocalReset : ::testing::Test {
  void SetUp() override {
    dir = fs::temp_directory_path() /
          ("wheeltwin_reset_" + std::to_string(::getpid()) + "_" +
           ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir);
    fs::create_directories(dir);
  }
  void TearDown() override { fs::remove_all(dir); }

  std::unique_ptr<LocalResetInput> open(const LocalResetConfig& c) {
    std::string error;
    auto in = LocalResetInput::open(c, &error);
    EXPECT_TRUE(in) << error;
    return in;
  }
  static void write_to(const fs::path& p, const std::string& text) {
    const int fd = ::open(p.c_str(), O_WRONLY | O_NONBLOCK);
    ASSERT_GE(fd, 0) << p;
    ASSERT_EQ(::write(fd, text.data(), text.size()), static_cast<ssize_t>(text.size()));
    ::close(fd);
  }
  static void set_value(const fs::path& p, const char* v) { std::ofstream(p) << v << "\n"; }

  fs::path dir;
};

TEST_F(LocalReset, FifoIsCreatedAndEachResetLineIsOnePress) {
  LocalResetConfig c;
  c.fifo = (dir / "reset").string();
  const auto in = open(c);
  ASSERT_TRUE(in);
  struct stat st {};
  ASSERT_EQ(::stat(c.fifo.c_str(), &st), 0);
  EXPECT_TRUE(S_ISFIFO(st.st_mode));
  EXPECT_EQ(st.st_mode & 0777, 0620u);
  EXPECT_FALSE(in->poll());

  // a writer that opens, writes and closes (echo reset > FIFO), twice
  write_to(c.fifo, "reset\n");
  EXPECT_TRUE(in->poll());
  EXPECT_FALSE(in->poll());
  write_to(c.fifo, "reset\r\n");
  EXPECT_TRUE(in->poll());
  EXPECT_FALSE(in->poll());
}

TEST_F(LocalReset, FifoIgnoresOtherLinesAndWaitsForTheLineEnd) {
  LocalResetConfig c;
  c.fifo = (dir / "reset").string();
  const auto in = open(c);
  ASSERT_TRUE(in);
  write_to(c.fifo, "resetx\nres");
  EXPECT_FALSE(in->poll());
  write_to(c.fifo, "et");
  EXPECT_FALSE(in->poll());
  write_to(c.fifo, "\n" + std::string(100, 'r') + "reset\n");
  EXPECT_TRUE(in->poll());
  EXPECT_EQ(in->ignored_lines(), 2u);
}

TEST_F(LocalReset, GpioPressIsTheEdgeToActiveAndAButtonHeldAtStartUpIsNotAPress) {
  const fs::path value = dir / "value";
  set_value(value, "1");
  LocalResetConfig c;
  c.gpio_value = value.string();
  const auto in = open(c);
  ASSERT_TRUE(in);
  EXPECT_FALSE(in->poll());  // held since start-up
  set_value(value, "0");
  EXPECT_FALSE(in->poll());
  set_value(value, "1");
  EXPECT_TRUE(in->poll());
  EXPECT_FALSE(in->poll());  // still held: one press
  set_value(value, "0");
  EXPECT_FALSE(in->poll());
}

TEST_F(LocalReset, ActiveLowGpioPressesOnZero) {
  const fs::path value = dir / "value";
  set_value(value, "1");
  LocalResetConfig c;
  c.gpio_value = value.string();
  c.gpio_active_low = true;
  const auto in = open(c);
  ASSERT_TRUE(in);
  EXPECT_FALSE(in->poll());
  set_value(value, "0");
  EXPECT_TRUE(in->poll());
}

TEST_F(LocalReset, UnusablePathsAreErrorsNamingKeyAndPath) {
  std::string error;
  LocalResetConfig c;
  c.fifo = (dir / "missing" / "reset").string();
  EXPECT_FALSE(LocalResetInput::open(c, &error));
  EXPECT_NE(error.find("local_reset.fifo = " + c.fifo + ": cannot create"), std::string::npos)
      << error;

  set_value(dir / "plain", "x");
  c.fifo = (dir / "plain").string();
  EXPECT_FALSE(LocalResetInput::open(c, &error));
  EXPECT_NE(error.find("is not a named pipe"), std::string::npos) << error;

  LocalResetConfig g;
  g.gpio_value = (dir / "plain").string();
  EXPECT_FALSE(LocalResetInput::open(g, &error));
  EXPECT_NE(error.find("local_reset.gpio_value = " + g.gpio_value), std::string::npos) << error;
}

TEST_F(LocalReset, PollingBothInputsAllocatesNothing) {
  const fs::path value = dir / "value";
  set_value(value, "0");
  LocalResetConfig c;
  c.fifo = (dir / "reset").string();
  c.gpio_value = value.string();
  const auto in = open(c);
  ASSERT_TRUE(in);
  int presses = 0;
  std::uint64_t allocations = 0;
  for (int i = 0; i < 100; ++i) {
    // the writers may allocate; the polls (one control period each) must not
    write_to(c.fifo, i % 2 ? "reset\n" : "other\n");
    set_value(value, i % 3 ? "0" : "1");
    const wheeltwin::testing::AllocationCounter counter;
    presses += in->poll() ? 1 : 0;
    allocations += counter.count();
  }
  EXPECT_EQ(allocations, 0u);
  EXPECT_EQ(presses, 67);  // 50 reset lines, and 17 of the 34 GPIO edges in periods without one
}

TEST(LocalResetConfig, SectionIsReadAndCheckedAtFileLine) {
  const RuntimeConfig c = parse_config(
      "local_reset:\n  console: false\n  fifo: /run/wheeltwin/reset\n"
      "  gpio_value: /sys/class/gpio/gpio17/value\n  gpio_active_low: true\n",
      "chair.yaml");
  EXPECT_FALSE(c.local_reset.console);
  EXPECT_EQ(c.local_reset.fifo, "/run/wheeltwin/reset");
  EXPECT_EQ(c.local_reset.gpio_value, "/sys/class/gpio/gpio17/value");
  EXPECT_TRUE(c.local_reset.gpio_active_low);
  EXPECT_TRUE(parse_config("", "(defaults)").local_reset.console);

  std::string error;
  try {
    parse_config("local_reset:\n  console: maybe\n", "chair.yaml");
  } catch (const input::SetupError& e) {
    error = e.what();
  }
  EXPECT_EQ(error, "chair.yaml:2:12: local_reset.console = maybe: must be true or false");
  try {
    parse_config("local_reset:\n  button: 3\n", "chair.yaml");
  } catch (const input::SetupError& e) {
    error = e.what();
  }
  EXPECT_EQ(error, "chair.yaml:2:3: local_reset.button = button: unknown key");
}

}  // namespace
}  // namespace wheeltwin::runtime
