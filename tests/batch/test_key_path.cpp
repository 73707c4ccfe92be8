// Key paths into YAML documents: what sweeps use to change one scalar.
#include <gtest/gtest.h>

#include "wheeltwin/batch/key_path.hpp"

namespace wheeltwin::batch {
namespace {

TEST(KeyPath, SettingAnExistingScalarKeepsItsLineInTheFile) {
  YAML::Node doc = YAML::Load("name: a\nroad:\n  theta: 1\n");
  EXPECT_EQ(set_scalar(doc, "road.theta", "2.5"), "");
  EXPECT_EQ(doc["road"]["theta"].Scalar(), "2.5");
  EXPECT_EQ(doc["road"]["theta"].Mark().line, 2);
}

TEST(KeyPath, MissingMappingsAreCreated) {
  YAML::Node doc = YAML::Load("name: a\n");
  EXPECT_EQ(set_scalar(doc, "controller.gains.k_x", "3"), "");
  EXPECT_EQ(doc["controller"]["gains"]["k_x"].as<double>(), 3.0);
  EXPECT_EQ(doc["name"].Scalar(), "a");
}

TEST(KeyPath, IndexedSegmentsReachSequenceElements) {
  YAML::Node doc = YAML::Load("road:\n  patches:\n    - {theta: 1}\n    - {theta: 2}\n");
  EXPECT_EQ(set_scalar(doc, "road.patches[1].theta", "4"), "");
  EXPECT_EQ(doc["road"]["patches"][1]["theta"].Scalar(), "4");
  EXPECT_EQ(doc["road"]["patches"][0]["theta"].Scalar(), "1");
  EXPECT_NE(set_scalar(doc, "road.patches[5].theta", "4"), "");
}

TEST(KeyPath, MappingsAndSequencesCannotBeSweptAsScalars) {
  YAML::Node doc = YAML::Load("initial_pose: {x_m: 0, y_m: 0}\n");
  EXPECT_NE(set_scalar(doc, "initial_pose", "1"), "");
  EXPECT_NE(set_scalar(doc, "initial_pose.x_m.deeper", "1"), "");
  EXPECT_FALSE(valid_key_path("road..theta"));
  EXPECT_FALSE(valid_key_path("road.theta[x]"));
  EXPECT_TRUE(valid_key_path("road.patches[0].theta"));
}

}  // namespace
}  // namespace wheeltwin::batch
