#include "fabplan/search/situation_index.hpp"

#include <gtest/gtest.h>

#include <cstdint>
#include <vector>

namespace fabplan::search {
namespace {

// Nodes stand for situations by a value; equal values are the same situation.
struct Fixture {
  std::vector<int> value_of;  // by node
  SituationIndex index;
  std::pair<SituationIndex::Node, bool> add(std::uint64_t hash, int value) {
    const auto node = static_cast<SituationIndex::Node>(value_of.size());
    value_of.push_back(value);
    const auto result = index.insert(hash, node, [&](SituationIndex::Node n) { return value_of[n] == value; });
    if (!result.second) value_of.pop_back();
    return result;
  }
};

TEST(SituationIndexTest, FindsWhatItHoldsAcrossGrowth) {
  Fixture f;
  for (int v = 0; v < 5000; ++v) {
    const auto [node, inserted] = f.add(0x9e3779b97f4a7c15ull * static_cast<std::uint64_t>(v + 1), v);
    ASSERT_TRUE(inserted);
    EXPECT_EQ(node, static_cast<SituationIndex::Node>(v));
  }
  EXPECT_EQ(f.index.size(), 5000u);
  EXPECT_GE(f.index.memory_bytes(), 2 * 5000 * sizeof(std::uint64_t));  // 8-byte slots, at most half full
  for (int v = 0; v < 5000; v += 7) {
    const auto [node, inserted] = f.add(0x9e3779b97f4a7c15ull * static_cast<std::uint64_t>(v + 1), v);
    EXPECT_FALSE(inserted);
    EXPECT_EQ(node, static_cast<SituationIndex::Node>(v));
  }
  EXPECT_EQ(f.index.size(), 5000u);
}

TEST(SituationIndexTest, EqualHashesOfDifferentSituationsAreKeptApart) {
  Fixture f;
  // Every hash the same: each probe walks past the others and asks `same` for each.
  for (int v = 0; v < 100; ++v) EXPECT_TRUE(f.add(42, v).second);
  EXPECT_EQ(f.add(42, 37).first, 37u);
  EXPECT_FALSE(f.add(42, 37).second);
  // Hashes that differ in their high 32 bits are other situations, whatever `same` would say;
  // below them `same` decides.
  EXPECT_TRUE(f.add(42 + (std::uint64_t{1} << 32), 37).second);
  EXPECT_FALSE(f.add(43, 37).second);
  EXPECT_EQ(f.index.size(), 101u);
}

}  // namespace
}  // namespace fabplan::search
