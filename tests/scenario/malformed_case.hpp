// One malformed scenario and where and why it must be rejected, for the parametrised
// validation suites.
#pragma once

#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "wheeltwin/input/setup_error.hpp"
#include "wheeltwin/scenario/scenario_loader.hpp"

namespace wheeltwin::testing {

struct MalformedCase {
  const char* what;       ///< What is wrong, for the test's messages.
  std::string text;       ///< The scenario as parsed from "case.yaml".
  int line;               ///< Line of the first issue.
  const char* key_path;   ///< Its key path.
  const char* rule_part;  ///< A part of its rule.
};

/// Checks that c.text is rejected with its first issue at c.line and c.key_path, naming the rule.
inline void expect_rejected(const MalformedCase& c) {
  try {
    scenario::parse_scenario(c.text, "case.yaml", std::filesystem::current_path());
    FAIL() << c.what << ": accepted";
  } catch (const input::SetupError& e) {
    ASSERT_FALSE(e.issues().empty());
    const input::Issue& i = e.issues().front();
    EXPECT_EQ(i.file, "case.yaml");
    EXPECT_EQ(i.line, c.line) << e.what();
    EXPECT_EQ(i.key_path, c.key_path) << e.what();
    EXPECT_NE(i.rule.find(c.rule_part), std::string::npos) << e.what();
    EXPECT_EQ(std::string(e.what()).rfind("case.yaml:" + std::to_string(c.line) + ":", 0), 0u)
        << e.what();
  }
}

}  // namespace wheeltwin::testing
