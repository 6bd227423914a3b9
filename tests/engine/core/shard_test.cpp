// graspscope: tests/engine/core/shard_test.cpp — `--shard I/N`: parsing and the balancing rule.
#include "engine/core/shard.h"

#include <gtest/gtest.h>

#include <numeric>

#include "engine/core/error.h"

namespace graspscope {
namespace {

TEST(Shard, ParsesZeroBasedIOfN) {
  const ShardSpec s = parseShard("2/3");
  EXPECT_EQ(s.index, 2);
  EXPECT_EQ(s.count, 3);
  EXPECT_EQ(s.text(), "2/3");
  EXPECT_EQ(s.fileStem(), "shard-2-of-3");
  EXPECT_EQ(parseShard("0/1").count, 1);
}

TEST(Shard, RefusesWhatIsNotAShardOfN) {
  for (const char* bad :
       {"3/3", "1", "1/0", "-1/3", "+1/3", " 1/3", "1/3x", "a/b", "1/1000000", ""})
    EXPECT_THROW(parseShard(bad), Error) << bad;
  try {
    parseShard("3/3");
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("numbered from 0"), std::string::npos) << e.what();
  }
}

// Contiguous blocks in order, disjoint, covering everything, sizes differing by at most one.
TEST(Shard, BlocksPartitionTheItemsInOrderAndBalanced) {
  for (std::size_t total : {0u, 1u, 5u, 6u, 7u, 97280u})
    for (int n : {1, 2, 3, 7, 10, 100}) {
      std::size_t next = 0, smallest = total, largest = 0;
      for (int i = 0; i < n; ++i) {
        const auto [first, end] = ShardSpec{i, n}.block(total);
        EXPECT_EQ(first, next) << total << " " << i << "/" << n;
        EXPECT_LE(first, end);
        smallest = std::min(smallest, end - first);
        largest = std::max(largest, end - first);
        next = end;
      }
      EXPECT_EQ(next, total);
      EXPECT_LE(largest - smallest, 1u) << total << " over " << n;
    }
}

TEST(Shard, PickTakesTheShardsBlock) {
  std::vector<int> items(7);
  std::iota(items.begin(), items.end(), 10);
  EXPECT_EQ(ShardSpec({0, 3}).pick(items), (std::vector<int>{10, 11}));
  EXPECT_EQ(ShardSpec({1, 3}).pick(items), (std::vector<int>{12, 13}));
  EXPECT_EQ(ShardSpec({2, 3}).pick(items), (std::vector<int>{14, 15, 16}));
  EXPECT_TRUE(ShardSpec({0, 3}).pick(std::vector<int>{5}).empty());
  EXPECT_TRUE(ShardSpec({2, 3}).owns(0, 1));
}

}  // namespace
}  // namespace graspscope
