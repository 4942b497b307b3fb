// Situation: sorted unique ids, incremental Zobrist hash, and the goal test.

#include "fabplan/core/situation.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <iterator>
#include <random>
#include <set>
#include <vector>

#include "fabplan/core/planning_problem.hpp"

namespace fabplan {
namespace {

class SituationTest : public ::testing::Test {
 protected:
  void SetUp() override {
    type_ = table_.register_type("fact");
    for (PartIndex p = 0; p < 64; ++p) {
      AttributeKey key;
      key.type = type_;
      key.part_a = p;
      AttributeTraits traits;
      traits.counted = (p % 4) != 3;  // every fourth fact is uncounted
      ids_.push_back(table_.intern(key, traits));
    }
  }
  Situation make(std::vector<AttributeId> ids) const { return Situation(std::move(ids), table_); }

  AttributeTable table_;
  AttributeType type_ = 0;
  std::vector<AttributeId> ids_;
};

TEST_F(SituationTest, ConstructionSortsAndDedupes) {
  const Situation s = make({5, 1, 9, 1, 5, 3, 9});
  const std::vector<AttributeId> expected{1, 3, 5, 9};
  EXPECT_EQ(std::vector<AttributeId>(s.ids().begin(), s.ids().end()), expected);
  EXPECT_EQ(s.size(), 4u);
  EXPECT_EQ(s.hash(), table_.hash(1) ^ table_.hash(3) ^ table_.hash(5) ^ table_.hash(9));
  EXPECT_EQ(s, make({1, 3, 5, 9}));
}

TEST_F(SituationTest, EmptySituation) {
  const Situation a;
  const Situation b = make({});
  EXPECT_EQ(a.size(), 0u);
  EXPECT_EQ(a.hash(), 0u);
  EXPECT_EQ(a, b);
  EXPECT_FALSE(a.contains(0));
}

TEST_F(SituationTest, Contains) {
  const Situation s = make({2, 4, 8});
  EXPECT_TRUE(s.contains(2));
  EXPECT_TRUE(s.contains(4));
  EXPECT_TRUE(s.contains(8));
  EXPECT_FALSE(s.contains(0));
  EXPECT_FALSE(s.contains(3));
  EXPECT_FALSE(s.contains(9));
}

TEST_F(SituationTest, ChangedRemovesAndAdds) {
  const Situation s = make({1, 2, 3});
  const std::vector<AttributeId> rem{2};
  const std::vector<AttributeId> add{7, 0};
  const Situation t = s.changed(rem, add, table_);
  EXPECT_EQ(t, make({0, 1, 3, 7}));
  EXPECT_EQ(t.hash(), make({0, 1, 3, 7}).hash());
  // The original is unchanged.
  EXPECT_EQ(s, make({1, 2, 3}));
}

TEST_F(SituationTest, ChangedNoOps) {
  const Situation s = make({1, 2, 3});
  const std::vector<AttributeId> absent{0, 5, 9};
  const std::vector<AttributeId> present{1, 3};
  const std::vector<AttributeId> none;
  EXPECT_EQ(s.changed(absent, none, table_), s);
  EXPECT_EQ(s.changed(none, present, table_), s);
  EXPECT_EQ(s.changed(absent, present, table_), s);
  EXPECT_EQ(s.changed(absent, present, table_).hash(), s.hash());
  // Duplicates in the deltas.
  const std::vector<AttributeId> dup_rem{2, 2};
  const std::vector<AttributeId> dup_add{6, 6};
  EXPECT_EQ(s.changed(dup_rem, dup_add, table_), make({1, 3, 6}));
}

TEST_F(SituationTest, ChangedRemovesThenAdds) {
  // An id both removed and added is present afterwards.
  const Situation s = make({1, 2, 3});
  const std::vector<AttributeId> both{2, 4};
  const Situation t = s.changed(both, both, table_);
  EXPECT_EQ(t, make({1, 2, 3, 4}));
  EXPECT_EQ(t.hash(), make({1, 2, 3, 4}).hash());
}

TEST_F(SituationTest, ChangedKeepsHashEqualToFromScratch) {
  std::mt19937 rng(20240611u);
  std::uniform_int_distribution<AttributeId> pick(0, static_cast<AttributeId>(ids_.size() - 1));
  std::uniform_int_distribution<int> count(0, 5);
  std::set<AttributeId> reference{3, 10, 20};
  Situation s = make({3, 10, 20});
  for (int step = 0; step < 400; ++step) {
    std::vector<AttributeId> rem;
    std::vector<AttributeId> add;
    // Mix present and absent ids on both sides.
    for (int k = count(rng); k > 0; --k) rem.push_back(pick(rng));
    if (!reference.empty() && step % 2 == 0) rem.push_back(*reference.begin());
    for (int k = count(rng); k > 0; --k) add.push_back(pick(rng));
    if (!reference.empty() && step % 3 == 0) add.push_back(*reference.rbegin());
    for (AttributeId id : rem) reference.erase(id);
    for (AttributeId id : add) reference.insert(id);
    s = s.changed(rem, add, table_);
    const Situation scratch = make(std::vector<AttributeId>(reference.begin(), reference.end()));
    ASSERT_EQ(std::vector<AttributeId>(s.ids().begin(), s.ids().end()),
              std::vector<AttributeId>(reference.begin(), reference.end()))
        << "step " << step;
    ASSERT_EQ(s.hash(), scratch.hash()) << "step " << step;
    ASSERT_EQ(s, scratch) << "step " << step;
    ASSERT_TRUE(std::is_sorted(s.ids().begin(), s.ids().end()));
  }
}

TEST_F(SituationTest, Equality) {
  EXPECT_EQ(make({1, 2}), make({2, 1}));
  EXPECT_FALSE(make({1, 2}) == make({1, 3}));
  EXPECT_FALSE(make({1, 2}) == make({1, 2, 3}));
  EXPECT_FALSE(make({}) == make({0}));
  EXPECT_EQ(SituationHash{}(make({4, 5})), static_cast<std::size_t>(make({5, 4}).hash()));
}

TEST_F(SituationTest, IsGoalAllGoalIdsPresent) {
  const Situation goal = make({0, 1, 2});
  EXPECT_TRUE(is_goal(make({0, 1, 2}), goal, table_));
  EXPECT_FALSE(is_goal(make({0, 1}), goal, table_));
  EXPECT_FALSE(is_goal(make({1, 2}), goal, table_));
  EXPECT_FALSE(is_goal(make({0, 2}), goal, table_));
  EXPECT_FALSE(is_goal(make({}), goal, table_));
  EXPECT_TRUE(is_goal(make({}), make({}), table_));
}

TEST_F(SituationTest, IsGoalAllowsUncountedExtras) {
  const Situation goal = make({0, 1, 2});
  ASSERT_FALSE(table_.traits(3).counted);
  ASSERT_FALSE(table_.traits(7).counted);
  EXPECT_TRUE(is_goal(make({0, 1, 2, 3}), goal, table_));
  EXPECT_TRUE(is_goal(make({0, 1, 2, 3, 7}), goal, table_));
  EXPECT_TRUE(is_goal(make({3}), make({}), table_));
  // Uncounted extras do not hide a missing goal attribute.
  EXPECT_FALSE(is_goal(make({0, 2, 3}), goal, table_));
  EXPECT_FALSE(is_goal(make({0, 1, 3}), goal, table_));
  // An uncounted goal id placed between others.
  const Situation goal2 = make({1, 5});
  EXPECT_TRUE(is_goal(make({1, 3, 5}), goal2, table_));
  EXPECT_FALSE(is_goal(make({1, 3}), goal2, table_));
}

TEST_F(SituationTest, IsGoalRejectsCountedExtras) {
  const Situation goal = make({0, 1, 2});
  ASSERT_TRUE(table_.traits(4).counted);
  EXPECT_FALSE(is_goal(make({0, 1, 2, 4}), goal, table_));
  EXPECT_FALSE(is_goal(make({0, 1, 2, 3, 4}), goal, table_));
  EXPECT_FALSE(is_goal(make({4}), make({}), table_));
}

TEST_F(SituationTest, OccupiedManipulatorsFollowEveryChange) {
  // Two attributes occupy manipulator 3 (a gripper holding two parts), one occupies 5.
  auto occupying = [&](PartIndex part, std::int16_t m) {
    AttributeKey key;
    key.type = type_;
    key.part_a = part;
    key.part_b = 100 + m;
    AttributeTraits traits;
    traits.structural = false;
    traits.occupies = m;
    return table_.intern(key, traits);
  };
  const AttributeId held_a = occupying(1, 3), held_b = occupying(2, 3), held_c = occupying(3, 5);
  const Situation s = make({ids_[0], ids_[1], held_a});
  EXPECT_EQ(s.occupied(), std::uint64_t{1} << 3);
  const Situation both = s.changed({}, std::vector<AttributeId>{held_b, held_c}, table_);
  EXPECT_EQ(both.occupied(), (std::uint64_t{1} << 3) | (std::uint64_t{1} << 5));
  // Letting go of one of the two parts keeps manipulator 3 busy; of both frees it.
  const Situation one = both.changed(std::vector<AttributeId>{held_a}, {}, table_);
  EXPECT_EQ(one.occupied(), (std::uint64_t{1} << 3) | (std::uint64_t{1} << 5));
  const Situation none = one.changed(std::vector<AttributeId>{held_b, held_c}, {}, table_);
  EXPECT_EQ(none.occupied(), 0u);
  EXPECT_EQ(none.occupied(), make(std::vector<AttributeId>(none.ids().begin(), none.ids().end())).occupied());
  // Manipulators beyond the first eight are recounted when an occupant goes: the same answers.
  const AttributeId far_a = occupying(4, 40), far_b = occupying(5, 40);
  const Situation far = none.changed({}, std::vector<AttributeId>{far_a, far_b, held_a}, table_);
  EXPECT_EQ(far.occupied(), (std::uint64_t{1} << 40) | (std::uint64_t{1} << 3));
  const Situation far_one = far.changed(std::vector<AttributeId>{far_a, held_a}, {}, table_);
  EXPECT_EQ(far_one.occupied(), std::uint64_t{1} << 40);
  EXPECT_EQ(far_one.changed(std::vector<AttributeId>{far_b}, {}, table_).occupied(), 0u);
}

// The world and the cost estimate follow the search by these differences: they
// must be exactly the set differences, and give up past the limit.
TEST(IdDifference, MatchesTheSetDifferencesAndRespectsTheLimit) {
  std::mt19937 rng(7);
  std::vector<AttributeId> removed;
  std::vector<AttributeId> added;
  for (int round = 0; round < 2000; ++round) {
    std::set<AttributeId> a;
    std::set<AttributeId> b;
    // A few dozen ids as in the house, up to hundreds as in large structures.
    const bool large = round % 4 == 0;
    const int n = static_cast<int>(rng() % (large ? 600 : 80));
    for (int k = 0; k < n; ++k) {
      const AttributeId id = rng() % (large ? 900 : 120);
      // Mostly in both, as in neighbouring situations; one in `sides` in one of them only.
      const unsigned sides = large ? 100 : 10;
      const unsigned where = rng() % sides;
      if (where != sides - 1) a.insert(id);
      if (where != sides - 2) b.insert(id);
    }
    const std::vector<AttributeId> from(a.begin(), a.end());
    const std::vector<AttributeId> to(b.begin(), b.end());
    std::vector<AttributeId> want_removed;
    std::vector<AttributeId> want_added;
    std::set_difference(from.begin(), from.end(), to.begin(), to.end(), std::back_inserter(want_removed));
    std::set_difference(to.begin(), to.end(), from.begin(), from.end(), std::back_inserter(want_added));
    const std::size_t limit = rng() % 12;
    const bool within = want_removed.size() + want_added.size() <= limit;
    ASSERT_EQ(id_difference(from, to, limit, removed, added), within) << "round " << round;
    if (within) {
      EXPECT_EQ(removed, want_removed) << "round " << round;
      EXPECT_EQ(added, want_added) << "round " << round;
    }
  }
}

}  // namespace
}  // namespace fabplan
