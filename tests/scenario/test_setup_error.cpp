// The one set-up error: how an issue is worded, and that the loaders of scenarios, gains files
// and input files all throw it.
#include <gtest/gtest.h>

#include <string>

#include "wheeltwin/gains/gains_file.hpp"
#include "wheeltwin/input/input_file.hpp"
#include "wheeltwin/input/setup_error.hpp"
#include "wheeltwin/scenario/scenario_loader.hpp"

namespace {

namespace input = wheeltwin::input;

TEST(SetupError, LocatedIssueReadsFileLineColumnKeyValueRule) {
  const input::Issue i{"s.yaml", 4, 9, "road.contact", "ice", "must be one of: mujoco, lugre"};
  EXPECT_EQ(i.to_string(), "s.yaml:4:9: road.contact = ice: must be one of: mujoco, lugre");
}

TEST(SetupError, MissingValueLeavesOutTheEqualsSign) {
  const input::Issue i{"s.yaml", 1, 1, "duration_s", "", "is required"};
  EXPECT_EQ(i.to_string(), "s.yaml:1:1: duration_s: is required");
}

TEST(SetupError, IssueOfTheWholeFileReadsFileRule) {
  const input::SetupError e("/dev/zero", "is a device: must be a regular file");
  EXPECT_STREQ(e.what(), "/dev/zero: is a device: must be a regular file");
  EXPECT_EQ(e.rule(), "is a device: must be a regular file");
}

TEST(SetupError, WhatListsEveryIssueOneALine) {
  const input::SetupError e({input::Issue{"a.yaml", 2, 3, "x", "1", "must be > 1"},
                             input::Issue{"a.yaml", 5, 1, "y", "", "unknown key"}});
  EXPECT_STREQ(e.what(), "a.yaml:2:3: x = 1: must be > 1\na.yaml:5:1: y: unknown key");
  EXPECT_EQ(e.issues().size(), 2u);
}

TEST(SetupError, ScenarioGainsAndInputFileReadersThrowTheOneType) {
  EXPECT_THROW(wheeltwin::scenario::parse_scenario("duration_s: -1\n", "s.yaml", "."),
               input::SetupError);
  EXPECT_THROW(wheeltwin::gains::parse_gains_document("law: nope\ngains: {}\n", "g.yaml"),
               input::SetupError);
  EXPECT_THROW(wheeltwin::input::read_input_file("/dev/zero", 1024), input::SetupError);
}

}  // namespace
