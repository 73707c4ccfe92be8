// Strict YAML and bounded input files: duplicate keys, a second document, control characters
// and invalid UTF-8 are located errors; directories, devices, FIFOs and oversized files are
// refused before they are read; hand-written JSON text stays valid whatever a name holds.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "wheeltwin/input/input_file.hpp"
#include "wheeltwin/input/json_text.hpp"
#include "wheeltwin/input/setup_error.hpp"
#include "wheeltwin/input/strict_yaml.hpp"
#include "wheeltwin/scenario/scenario_loader.hpp"

namespace {

namespace fs = std::filesystem;
namespace scenario = wheeltwin::scenario;
namespace input = wheeltwin::input;

const std::string kValid =
    "name: ok\n"
    "duration_s: 2\n"
    "initial_pose: {x_m: 0, y_m: 0, heading_deg: 0}\n"
    "reference: {type: constant, v_mps: 0.5}\n";

input::Issue first_issue(const std::string& text) {
  try {
    scenario::parse_scenario(text, "case.yaml", fs::current_path());
  } catch (const input::SetupError& e) {
    return e.issues().front();
  }
  ADD_FAILURE() << "accepted";
  return {};
}

fs::path scratch(const std::string& name) {
  const fs::path p = fs::path(::testing::TempDir()) / ("wheeltwin_strict_" + name);
  fs::remove_all(p);
  return p;
}

TEST(StrictYaml, DuplicateKeyIsALocatedErrorNotTheFirstValue) {
  const input::Issue i = first_issue(kValid + "duration_s: 9\n");
  EXPECT_EQ(i.line, 5) << i.to_string();
  EXPECT_EQ(i.key_path, "duration_s");
  EXPECT_NE(i.rule.find("duplicate key (first given at line 2)"), std::string::npos);
}

TEST(StrictYaml, DuplicateKeyInsideAFlowMappingIsLocated) {
  const input::Issue i = first_issue(
      "name: ok\nduration_s: 2\ninitial_pose: {x_m: 0, x_m: 1, y_m: 0, heading_deg: "
      "0}\nreference: {type: constant}\n");
  EXPECT_EQ(i.line, 3) << i.to_string();
  EXPECT_EQ(i.key_path, "initial_pose.x_m");
}

TEST(StrictYaml, SecondDocumentIsAnErrorEvenWhenWellFormed) {
  const input::Issue i = first_issue(kValid + "---\nname: other\n");
  EXPECT_EQ(i.line, 5) << i.to_string();
  EXPECT_NE(i.rule.find("second YAML document"), std::string::npos);
}

TEST(StrictYaml, MalformedSecondDocumentIsASyntaxError) {
  const input::Issue i = first_issue(kValid + "---\nname: [unclosed\n");
  EXPECT_GE(i.line, 5) << i.to_string();
  EXPECT_NE(i.rule.find("YAML syntax error"), std::string::npos);
}

TEST(StrictYaml, RawNulByteIsLocatedAtItsLineAndColumn) {
  std::string text = kValid;
  text[text.find("ok")] = '\0';
  const input::Issue i = first_issue(text);
  EXPECT_EQ(i.line, 1);
  EXPECT_EQ(i.column, 7);
  EXPECT_NE(i.rule.find("control character 0x00"), std::string::npos) << i.to_string();
}

TEST(StrictYaml, InvalidUtf8IsLocated) {
  const input::Issue i = first_issue("name: caf\xE9\n" + kValid.substr(kValid.find('\n') + 1));
  EXPECT_EQ(i.line, 1);
  EXPECT_NE(i.rule.find("invalid UTF-8"), std::string::npos) << i.to_string();
}

TEST(StrictYaml, EscapedControlCharacterInANameIsRejectedAtItsKey) {
  const input::Issue i = first_issue("name: \"a\\x01b\"\n" + kValid.substr(kValid.find('\n') + 1));
  EXPECT_EQ(i.line, 1);
  EXPECT_EQ(i.key_path, "name");
  EXPECT_NE(i.rule.find("printable text"), std::string::npos) << i.to_string();
}

TEST(StrictYaml, StringLongerThanTenThousandBytesIsRejectedAtItsKey) {
  const input::Issue i = first_issue("description: " + std::string(10001, 'x') + "\n" + kValid);
  EXPECT_EQ(i.line, 1);
  EXPECT_EQ(i.key_path, "description");
  EXPECT_NE(i.rule.find("at most 10000 bytes"), std::string::npos) << i.to_string();
  EXPECT_NO_THROW(scenario::parse_scenario(
      "description: " + std::string(10000, 'x') + "\n" + kValid, "ok.yaml", fs::current_path()));
}

TEST(StrictYaml, ValidUtf8AndTabsPass) {
  EXPECT_FALSE(input::text_problem("caf\xC3\xA9\t\xE2\x82\xAC\r\n"));
  EXPECT_TRUE(input::text_problem("\xC0\x80"));           // overlong NUL
  EXPECT_TRUE(input::text_problem("\xED\xA0\x80"));       // surrogate
  EXPECT_TRUE(input::text_problem("\xC2\x85x\xC2\x9B"));  // C1 control (NEL alone is allowed)
  EXPECT_FALSE(input::text_problem("\xC2\x85"));
}

TEST(StrictYaml, AliasesExpandingPastTheNodeBoundAreRefused) {
  std::string text = "a: &a [x, x, x, x, x, x, x, x, x, x]\n";
  for (char c = 'b'; c <= 'h'; ++c) {
    text += std::string(1, c) + ": &" + c + " [";
    for (int k = 0; k < 10; ++k) text += std::string(k ? ", *" : "*") + static_cast<char>(c - 1);
    text += "]\n";
  }
  const input::StrictDocument d = input::parse_strict(text);
  ASSERT_FALSE(d.problems.empty());
  EXPECT_NE(d.problems.front().rule.find("more than 1000000 nodes"), std::string::npos);
}

TEST(InputFiles, FifoScenarioIsRefusedWithoutWaitingForAWriter) {
  const fs::path p = scratch("fifo.yaml");
  ASSERT_EQ(::mkfifo(p.c_str(), 0600), 0);
  try {
    scenario::load_scenario(p);
    FAIL() << "a FIFO was read";
  } catch (const input::SetupError& e) {
    EXPECT_NE(std::string(e.what()).find("is a FIFO: must be a regular file"), std::string::npos);
  }
  fs::remove(p);
}

TEST(InputFiles, DeviceAndDirectoryAreRefused) {
  EXPECT_THROW(scenario::load_scenario("/dev/zero"), input::SetupError);
  EXPECT_NE(input::regular_file_problem("/dev/zero", input::kMaxYamlBytes).find("device"),
            std::string::npos);
  EXPECT_NE(
      input::regular_file_problem(::testing::TempDir(), input::kMaxYamlBytes).find("directory"),
      std::string::npos);
}

TEST(InputFiles, YamlOverSixteenMebibytesIsRefusedBeforeReading) {
  const fs::path p = scratch("big.yaml");
  { std::ofstream(p) << "name: x\n"; }
  fs::resize_file(p, (16u << 20) + 1);
  try {
    scenario::load_scenario(p);
    FAIL();
  } catch (const input::SetupError& e) {
    EXPECT_NE(std::string(e.what()).find("must be at most 16 MiB"), std::string::npos) << e.what();
  }
  fs::remove(p);
}

TEST(InputFiles, ModelThatIsADirectoryIsAnErrorAtTheModelKey) {
  const fs::path dir = scratch("model_dir");
  fs::create_directories(dir / "m.xml");
  try {
    scenario::parse_scenario(kValid + "model: m.xml\n", "case.yaml", dir);
    FAIL();
  } catch (const input::SetupError& e) {
    EXPECT_EQ(e.issues().front().line, 5) << e.what();
    EXPECT_EQ(e.issues().front().key_path, "model");
    EXPECT_NE(e.issues().front().rule.find("is a directory"), std::string::npos);
  }
  fs::remove_all(dir);
}

TEST(JsonText, QuotesEscapesAndReplacesWhatJsonCannotHold) {
  EXPECT_EQ(input::json_quoted("plain"), "\"plain\"");
  EXPECT_EQ(input::json_quoted("a\"b\\c"), "\"a\\\"b\\\\c\"");
  EXPECT_EQ(input::json_quoted(std::string("a\0b", 3)), "\"a\\u0000b\"");
  EXPECT_EQ(input::json_quoted("x\xFFy"), "\"x\xEF\xBF\xBDy\"");
  EXPECT_EQ(input::json_quoted("caf\xC3\xA9"), "\"caf\xC3\xA9\"");
  EXPECT_EQ(input::json_number(1.5), "1.5");
  EXPECT_EQ(input::json_number(1.0 / 0.0), "null");
}

}  // namespace
