// Shards split a plan into disjoint, complete shares; merge puts them back together and
// detects gaps and duplicates.
#include <gtest/gtest.h>

#include <cstdlib>
#include <set>

#include "wheeltwin/batch/merge.hpp"
#include "wheeltwin/batch/shard.hpp"

namespace wheeltwin::batch {
namespace {

TEST(Shard, SharesAreDisjointAndCoverThePlan) {
  for (int n = 1; n <= 5; ++n) {
    std::multiset<std::size_t> all;
    for (int k = 0; k < n; ++k)
      for (std::size_t i : shard_indices(11, Shard{k, n})) all.insert(i);
    EXPECT_EQ(all.size(), 11u);
    for (std::size_t i = 0; i < 11; ++i) EXPECT_EQ(all.count(i), 1u);
  }
}

TEST(Shard, ParsesKOverNAndRejectsOthers) {
  const Shard s = parse_shard("2/4");
  EXPECT_EQ(s.index, 2);
  EXPECT_EQ(s.count, 4);
  for (const char* bad : {"4/4", "-1/4", "1/0", "1", "a/b", "1/4x"})
    EXPECT_THROW(parse_shard(bad), std::invalid_argument) << bad;
  EXPECT_EQ(results_stem(Shard{0, 1}), "results");
  EXPECT_EQ(results_stem(Shard{1, 4}), "results.shard-1-of-4");
}

TEST(Shard, SlurmArrayVariablesGiveTheShare) {
  ::setenv("SLURM_ARRAY_TASK_ID", "7", 1);
  ::setenv("SLURM_ARRAY_TASK_MIN", "5", 1);
  ::setenv("SLURM_ARRAY_TASK_COUNT", "4", 1);
  const auto s = shard_from_environment();
  ASSERT_TRUE(s.has_value());
  EXPECT_EQ(s->index, 2);
  EXPECT_EQ(s->count, 4);
  ::setenv("SLURM_ARRAY_TASK_ID", "9", 1);
  EXPECT_THROW(shard_from_environment(), std::invalid_argument);
  ::unsetenv("SLURM_ARRAY_TASK_ID");
  ::unsetenv("SLURM_ARRAY_TASK_MIN");
  ::unsetenv("SLURM_ARRAY_TASK_COUNT");
  EXPECT_FALSE(shard_from_environment().has_value());
}

ResultRow row(const std::string& id) {
  ResultRow r;
  r.id = id;
  r.status = "ok";
  r.metrics = {{"m", 1.0}};
  return r;
}

TEST(Merge, ShardsMergeInPlanOrder) {
  ResultsSet a, b;
  a.plan = b.plan = {"r0", "r1", "r2"};
  a.rows = {row("r0"), row("r2")};
  b.rows = {row("r1")};
  const MergeOutcome m = merge_results({b, a});
  ASSERT_EQ(m.merged.rows.size(), 3u);
  EXPECT_EQ(m.merged.rows[0].id, "r0");
  EXPECT_EQ(m.merged.rows[1].id, "r1");
  EXPECT_EQ(m.merged.rows[2].id, "r2");
  EXPECT_TRUE(m.duplicates.empty());
  EXPECT_TRUE(m.missing.empty());
}

TEST(Merge, GapsAndDuplicatesAreDetected) {
  ResultsSet a, b;
  a.plan = b.plan = {"r0", "r1", "r2"};
  a.rows = {row("r0"), row("r1")};
  b.rows = {row("r1"), row("x9")};
  const MergeOutcome m = merge_results({a, b});
  EXPECT_EQ(m.duplicates, std::vector<std::string>{"r1"});
  EXPECT_EQ(m.missing, std::vector<std::string>{"r2"});
  EXPECT_EQ(m.unknown, std::vector<std::string>{"x9"});
  EXPECT_EQ(m.merged.rows.size(), 2u);
}

TEST(Merge, SetsOfDifferentPlansAreRefused) {
  ResultsSet a, b;
  a.plan = {"r0"};
  b.plan = {"r1"};
  EXPECT_THROW(merge_results({a, b}), std::runtime_error);
}

}  // namespace
}  // namespace wheeltwin::batch
