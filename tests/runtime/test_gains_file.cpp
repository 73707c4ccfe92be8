// The gains file format shared by the twin and the runtime: what it writes reads back to the
// very same numbers, and every malformed file is refused at its line.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "wheeltwin/gains/gains_file.hpp"
#include "wheeltwin/testing/error_message.hpp"

namespace wheeltwin::gains {
namespace {

// the message of the input::SetupError that parsing text throws ("" when none)
std::string error_of(const std::string& text) {
  return testing::error_message<input::SetupError>([&] { parse_gains_document(text, "g.yaml"); });
}

TEST(GainsFile, WhatIsWrittenReadsBackBitIdentical) {
  const std::vector<GainValue> written{
      {"k_x", 0.1}, {"k_y", 1.0 / 3.0}, {"k_th", 99.99999999999999}, {"feedforward", 5e-324}};
  const std::string text = format_gains_document("kanayama", written, "tuned\nby a test");
  EXPECT_EQ(text.rfind("# tuned\n# by a test\nlaw: kanayama\ngains:\n", 0), 0u) << text;
  const GainsDocument doc = parse_gains_document(text, "g.yaml");
  EXPECT_EQ(doc.law, "kanayama");
  EXPECT_EQ(doc.law_line, 3);
  ASSERT_EQ(doc.gains.size(), written.size());
  for (std::size_t i = 0; i < written.size(); ++i) {
    EXPECT_EQ(doc.gains[i].name, written[i].name);
    EXPECT_EQ(doc.gains[i].value, written[i].value) << written[i].name;  // bit-identical
  }
}

TEST(GainsFile, MalformedFilesAreRefusedAtTheirLine) {
  EXPECT_EQ(error_of("law: kanayama\ngains: {k_x: .nan}\n"),
            "g.yaml:2:14: gains.k_x = .nan: must be a finite number");
  EXPECT_EQ(error_of("law: kanayama\ngains:\n  k_x: 1\n  k_x: 2\n"),
            "g.yaml:4:3: gains.k_x: duplicate key (first given at line 3)");
  EXPECT_EQ(error_of("law: kanayama\ngains: [1, 2]\n"),
            "g.yaml:2:8: gains = <sequence>: must be a mapping of gain name to number");
  EXPECT_EQ(error_of("law: pid\ngains: {}\n").rfind("g.yaml:1:6: law = pid: unknown law (", 0), 0u);
  EXPECT_EQ(error_of("law: kanayama\ngains: {}\nnote: x\n"),
            "g.yaml:3:1: note: unknown key (law, gains)");
  EXPECT_EQ(error_of("- 1\n"),
            "g.yaml:1:1: <document> = <sequence>: a gains file is a mapping with law: and gains:");
}

TEST(GainsFile, GainsOfAnotherLawAreRefusedAtTheLawLine) {
  const GainsDocument doc = parse_gains_document("\nlaw: sliding_mode\ngains: {}\n", "g.yaml");
  try {
    require_law(doc, "kanayama", "the test's law");
    ADD_FAILURE() << "another law accepted";
  } catch (const input::SetupError& e) {
    EXPECT_EQ(std::string(e.what()),
              "g.yaml:2:6: law = sliding_mode: these gains belong to law sliding_mode, but the "
              "test's law is kanayama: gains of another law cannot be loaded");
  }
  EXPECT_NO_THROW(require_law(doc, "sliding_mode", "the test's law"));
}

}  // namespace
}  // namespace wheeltwin::gains
