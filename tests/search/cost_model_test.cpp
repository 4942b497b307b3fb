// PaperCost on tiny hand-built problems: |G \ S| + counted extras, and the
// bottom-up variant that counts only what is connected to a fixpoint.

#include "fabplan/search/cost_model.hpp"

#include <gtest/gtest.h>

#include <random>
#include <vector>

namespace fabplan::search {
namespace {

class CostModelTest : public ::testing::Test {
 protected:
  static constexpr PartIndex kTable = 0;
  static constexpr PartIndex kA = 1;
  static constexpr PartIndex kB = 2;
  static constexpr PartIndex kC = 3;
  static constexpr PartIndex kD = 4;

  void SetUp() override {
    fix_type_ = table_.register_type("fix");
    on_type_ = table_.register_type("on");
    grasp_type_ = table_.register_type("grasp");
    note_type_ = table_.register_type("note");
    AttributeKey k;
    k.type = fix_type_;
    k.part_a = kTable;
    AttributeTraits fixpoint;
    fixpoint.fixpoint = true;
    fix_ = table_.intern(k, fixpoint);
    problem_.attributes = &table_;
    problem_.part_count = 5;
  }

  AttributeId on(PartIndex x, PartIndex y) {
    AttributeKey k;
    k.type = on_type_;
    k.part_a = x;
    k.part_b = y;
    return table_.intern(k);
  }
  AttributeId grasp(PartIndex x) {  // a gripper holds x: counted, not structural
    AttributeKey k;
    k.type = grasp_type_;
    k.part_a = x;
    AttributeTraits t;
    t.structural = false;
    t.occupies = 1;
    return table_.intern(k, t);
  }
  AttributeId note(PartIndex x) {  // a fact the goal does not care about
    AttributeKey k;
    k.type = note_type_;
    k.part_a = x;
    AttributeTraits t;
    t.counted = false;
    return table_.intern(k, t);
  }
  Situation make(std::vector<AttributeId> ids) { return Situation(std::move(ids), table_); }
  void set_goal(std::vector<AttributeId> ids) { problem_.goal = make(std::move(ids)); }

  AttributeTable table_;
  PlanningProblem problem_;
  AttributeType fix_type_ = 0, on_type_ = 0, grasp_type_ = 0, note_type_ = 0;
  AttributeId fix_ = 0;
};

TEST_F(CostModelTest, WithoutBottomUpCountsMissingGoalsAndCountedExtras) {
  set_goal({fix_, on(kA, kTable), on(kB, kA)});
  const PaperCost cost(problem_, false);
  EXPECT_FALSE(cost.bottom_up());
  EXPECT_EQ(cost(problem_.goal), 0);
  EXPECT_EQ(cost(make({})), 3);
  EXPECT_EQ(cost(make({fix_})), 2);
  EXPECT_EQ(cost(make({fix_, on(kA, kTable)})), 1);
  EXPECT_EQ(cost(make({fix_, on(kA, kTable), grasp(kB)})),
            2);  // a grasp is a counted extra
  EXPECT_EQ(cost(make({fix_, on(kA, kTable), on(kB, kA), note(kC)})),
            0);  // uncounted extra
  EXPECT_EQ(cost(make({fix_, on(kA, kTable), on(kB, kA), on(kC, kD)})),
            1);  // unanchored, still counted
  EXPECT_EQ(cost(make({fix_, on(kC, kTable), on(kA, kC), on(kB, kA)})), 3);
  EXPECT_EQ(cost(make({on(kB, kTable), on(kA, kB)})), 5);
}

TEST_F(CostModelTest, WithoutBottomUpMatchesSetFormulaOnRandomSituations) {
  std::vector<AttributeId> all{fix_, note(kA), note(kB), grasp(kA), grasp(kC)};
  for (PartIndex x = 1; x < 5; ++x) {
    for (PartIndex y = 0; y < 5; ++y) {
      if (x != y) all.push_back(on(x, y));
    }
  }
  set_goal({fix_, on(kA, kTable), on(kB, kA), on(kC, kB), note(kD)});
  const PaperCost cost(problem_, false);
  std::mt19937 rng(12345u);
  std::bernoulli_distribution take(0.3);
  for (int trial = 0; trial < 300; ++trial) {
    std::vector<AttributeId> ids;
    for (AttributeId id : all) {
      if (take(rng)) ids.push_back(id);
    }
    const Situation s = make(ids);
    int expected = 0;
    for (AttributeId g : problem_.goal.ids()) expected += s.contains(g) ? 0 : 1;
    for (AttributeId id : s.ids()) {
      if (!problem_.goal.contains(id) && table_.traits(id).counted) ++expected;
    }
    ASSERT_EQ(cost(s), expected) << "trial " << trial;
    ASSERT_EQ(cost(s) == 0, is_goal(s, problem_.goal, table_)) << "trial " << trial;
  }
}

TEST_F(CostModelTest, BottomUpGoalIsZero) {
  set_goal({fix_, on(kA, kTable), on(kB, kA)});
  const PaperCost cost(problem_, true);
  EXPECT_TRUE(cost.bottom_up());
  EXPECT_EQ(cost(problem_.goal), 0);
  EXPECT_EQ(cost(make({fix_, on(kA, kTable), on(kB, kA), note(kC)})), 0);
}

TEST_F(CostModelTest, BottomUpCountsGoalAttributesConnectedThroughGoalAttributes) {
  set_goal({fix_, on(kA, kTable), on(kB, kA), on(kC, kB)});
  const PaperCost cost(problem_, true);
  // Connected chain from the fixpoint: all count as done.
  EXPECT_EQ(cost(make({fix_, on(kA, kTable), on(kB, kA)})), 1);
  // b is on a, but a is held: on(b, a) is established but not connected.
  EXPECT_EQ(cost(make({fix_, on(kB, kA), grasp(kA)})), 3);
  // c on b while b is held: on(a, table) counts, on(c, b) does not.
  EXPECT_EQ(cost(make({fix_, on(kA, kTable), on(kC, kB), grasp(kB)})), 2);
  // Without the fixpoint nothing is anchored.
  EXPECT_EQ(cost(make({on(kA, kTable), on(kB, kA), on(kC, kB)})), 4);
}

TEST_F(CostModelTest, BottomUpIgnoresConnectionsThroughNonGoalAttributes) {
  set_goal({fix_, on(kA, kTable), on(kB, kA)});
  const PaperCost bottom_up(problem_, true);
  const PaperCost plain(problem_, false);
  // a stands on c (not wanted), c on the table (not wanted): on(b, a) is
  // connected to the fixpoint in S, but not through goal attributes.
  const Situation s = make({fix_, on(kC, kTable), on(kA, kC), on(kB, kA)});
  EXPECT_EQ(bottom_up(s), 3 - 1 + 2);
  EXPECT_EQ(plain(s), 1 + 2);
}

TEST_F(CostModelTest, BottomUpDoesNotCountAGraspAsToRemove) {
  set_goal({fix_, on(kA, kTable), on(kB, kA)});
  const PaperCost bottom_up(problem_, true);
  const PaperCost plain(problem_, false);
  const Situation s = make({fix_, on(kA, kTable), on(kB, kA), grasp(kC)});
  EXPECT_EQ(bottom_up(s), 0);
  EXPECT_EQ(plain(s), 1);
  EXPECT_FALSE(is_goal(s, problem_.goal, table_));
}

TEST_F(CostModelTest, BottomUpDoesNotCountUnanchoredExtras) {
  set_goal({fix_, on(kA, kTable), on(kB, kA)});
  const PaperCost bottom_up(problem_, true);
  const PaperCost plain(problem_, false);
  // c on d, and d stands on nothing: not connected to a fixpoint in S.
  const Situation floating = make({fix_, on(kA, kTable), on(kB, kA), on(kC, kD)});
  EXPECT_EQ(bottom_up(floating), 0);
  EXPECT_EQ(plain(floating), 1);
  // Once d stands on the table, both extras count.
  const Situation anchored = make({fix_, on(kA, kTable), on(kB, kA), on(kC, kD), on(kD, kTable)});
  EXPECT_EQ(bottom_up(anchored), 2);
  // Anchored through a goal attribute also counts: c on b.
  EXPECT_EQ(bottom_up(make({fix_, on(kA, kTable), on(kB, kA), on(kC, kB)})), 1);
}

TEST_F(CostModelTest, AttributesInternedAfterConstructionAreNotGoals) {
  set_goal({fix_, on(kA, kTable)});
  const PaperCost bottom_up(problem_, true);
  const PaperCost plain(problem_, false);
  const AttributeId late = on(kD, kTable);  // interned after the cost models were built
  ASSERT_GT(late, on(kA, kTable));
  const Situation s = make({fix_, on(kA, kTable), late});
  EXPECT_EQ(plain(s), 1);
  EXPECT_EQ(bottom_up(s), 1);
}

TEST_F(CostModelTest, BottomUpWithAPartlessAttribute) {
  // An attribute about no part (AttributeKey's default part_a) ties nothing
  // to a fixpoint: it counts as done as soon as it holds.
  AttributeKey k;
  k.type = table_.register_type("global");  // part_a = part_b = kNoPart
  const AttributeId global = table_.intern(k);
  set_goal({fix_, on(kA, kTable), global});
  const PaperCost cost(problem_, true);
  EXPECT_EQ(cost(problem_.goal), 0);
  EXPECT_EQ(cost(make({fix_, on(kA, kTable)})), 1);
}

TEST_F(CostModelTest, BottomUpEstimateOfTheGoalIsZero) {
  // A goal that wants a non-structural attribute (the product left in a
  // gripper) or a structure not tied to a fixpoint: bottom-up preference cannot
  // apply to those, and the estimate at the goal is 0.
  set_goal({fix_, on(kA, kTable), grasp(kB), on(kC, kD)});
  ASSERT_TRUE(is_goal(problem_.goal, problem_.goal, table_));
  const PaperCost cost(problem_, true);
  EXPECT_EQ(cost(problem_.goal), 0);
}

TEST_F(CostModelTest, BottomUpFollowsChangingSituationsAsFromScratch) {
  // The estimate follows the situations it is asked about by their
  // differences; check_incremental compares each answer with one computed
  // from scratch. Random walks of small steps, with jumps and repeats.
  std::vector<AttributeId> all{fix_, note(kA), note(kB), grasp(kA), grasp(kC)};
  for (PartIndex x = 0; x < 5; ++x) {
    for (PartIndex y = 0; y < 5; ++y) {
      if (x != y) all.push_back(on(x, y));
    }
  }
  set_goal({fix_, on(kA, kTable), on(kB, kA), on(kC, kB), on(kD, kC), note(kD)});
  PaperCost::check_incremental = true;
  const PaperCost cost(problem_, true);
  std::mt19937 rng(777u);
  std::uniform_int_distribution<std::size_t> pick(0, all.size() - 1);
  std::bernoulli_distribution jump(0.05);
  std::vector<char> in(all.size(), 0);
  for (int step = 0; step < 3000; ++step) {
    if (jump(rng)) {
      for (auto& f : in) f = static_cast<char>(rng() % 3 == 0);
    } else {
      const std::size_t k = pick(rng);
      in[k] = static_cast<char>(!in[k]);
    }
    std::vector<AttributeId> ids;
    for (std::size_t k = 0; k < all.size(); ++k) {
      if (in[k]) ids.push_back(all[k]);
    }
    EXPECT_NO_THROW((void)cost(make(ids))) << "step " << step;
  }
  PaperCost::check_incremental = false;
}

}  // namespace
}  // namespace fabplan::search
