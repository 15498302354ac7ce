// Run seeds are splitmix64's outputs; shards partition the indices.
#include "bench/mc/seeds.h"

#include <gtest/gtest.h>

#include <set>

#include "reasoning/error.h"

namespace pegaso::mc {
namespace {

TEST(RunSeed, IsSplitmix64StartedAtTheSeed) {
  // splitmix64's published outputs from state 0.
  EXPECT_EQ(runSeed(0, 0), 0xe220a8397b1dcdafULL);
  EXPECT_EQ(runSeed(0, 1), 0x6e789e6aa1b965f4ULL);
  EXPECT_EQ(runSeed(0, 2), 0x06c45d188009454fULL);
}

TEST(RunSeed, DependsOnSeedAndIndex) {
  std::set<uint64_t> seen;
  for (uint64_t s : {1ULL, 2ULL, 7ULL})
    for (int64_t i = 0; i < 1000; ++i) seen.insert(runSeed(s, i));
  EXPECT_EQ(seen.size(), 3000u);
  EXPECT_EQ(runSeed(7, 5), runSeed(7, 5));
}

TEST(Shard, ParsesKOfN) {
  EXPECT_EQ(parseShard("2/3", "--shard"), (Shard{2, 3}));
  EXPECT_EQ(parseShard("1/1", "--shard"), Shard{});
  EXPECT_EQ(parseShard("2/3", "--shard").text(), "2/3");
}

TEST(Shard, RefusesWhatIsNotKOfN) {
  for (const char* bad : {"", "3", "0/3", "4/3", "a/b", "1/", "/2", "-1/2", "1/2/3", "1 /2",
                          "1/99999999999999999999"}) {
    try {
      parseShard(bad, "--shard");
      ADD_FAILURE() << bad;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("--shard: expected K/N"), std::string::npos) << bad;
    }
  }
}

TEST(Shard, TheShardsOfAnMcPartitionItsIndices) {
  EXPECT_EQ(shardIndices(10, {2, 3}), (std::vector<int64_t>{1, 4, 7}));
  EXPECT_EQ(shardIndices(10, {1, 1}).size(), 10u);
  std::vector<int> count(11, 0);
  for (int64_t k = 1; k <= 4; ++k)
    for (int64_t i : shardIndices(11, {k, 4})) {
      EXPECT_TRUE((Shard{k, 4}).holds(i));
      ++count[i];
    }
  for (int c : count) EXPECT_EQ(c, 1);
  EXPECT_TRUE(shardIndices(2, {3, 3}).empty());
}

}  // namespace
}  // namespace pegaso::mc
