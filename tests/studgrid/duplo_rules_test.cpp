// The DUPLO world model and the pick / place rules on small hand-made scenes.

#include <gtest/gtest.h>

#include "fabplan/search/search_config.hpp"
#include "fabplan/studgrid/grip_rules.hpp"
#include "fabplan/studgrid/scatter.hpp"
#include "fabplan/studgrid/solve.hpp"
#include "structure_builder.hpp"

namespace fabplan::studgrid {
namespace {

using testing::BrickSpec;

BrickSpec b22(int i, int j, int level, int colour = 14) { return {"3437.dat", colour, GridPose{i, j, level, 0}}; }
BrickSpec b24(int i, int j, int level, int rot = 0, int colour = 14) {
  return {"3011.dat", colour, GridPose{i, j, level, rot}};
}

// A problem whose goal is `goal` and whose scene is `scene`; the world is loaded with the initial situation.
struct Fixture {
  Layout scene;
  Layout goal;
  std::unique_ptr<StudGridProblem> problem;
  Fixture(const std::vector<BrickSpec>& scene_bricks, const std::vector<BrickSpec>& goal_bricks)
      : scene(testing::scene_of(scene_bricks)), goal(testing::goal_of(goal_bricks, scene.plate)) {
    problem = std::make_unique<StudGridProblem>(goal, scene, StudGridOptions{});
    world().load(problem->problem().initial);
  }
  StudGridWorld& world() { return *problem->context().world; }
  FingerGeometry fingers() const { return problem->context().fingers; }
};

TEST(StudGridWorld, LoadsScenePoses) {
  Fixture f({b22(3, 3, 0), b24(10, 10, 0, 1), b22(10, 11, 2)}, {});
  EXPECT_EQ(f.world().state(1), PartState::kStanding);
  EXPECT_EQ(f.world().pose(1), (GridPose{3, 3, 0, 0}));
  EXPECT_EQ(f.world().pose(2), (GridPose{10, 10, 0, 1}));
  EXPECT_EQ(f.world().pose(3), (GridPose{10, 11, 2, 0}));
  const Box b = f.world().box(2);
  EXPECT_EQ(b.ex, 2);
  EXPECT_EQ(b.ez, 4);
}

TEST(GripRules, CoveredPartCannotBePicked) {
  Fixture f({b24(10, 10, 0), b22(10, 10, 2)}, {});
  EXPECT_FALSE(pick_axis(f.world(), f.fingers(), 1, 0));
  EXPECT_FALSE(pick_axis(f.world(), f.fingers(), 1, 1));
  EXPECT_TRUE(pick_axis(f.world(), f.fingers(), 2, 0));
}

TEST(GripRules, FingerStripsMustBeFree) {
  // Neighbours left and right (along X) of the middle brick: only jaws along Z fit.
  Fixture f({b22(8, 10, 0), b22(10, 10, 0), b22(12, 10, 0)}, {});
  const auto axis = pick_axis(f.world(), f.fingers(), 2, 0);
  ASSERT_TRUE(axis);
  EXPECT_EQ(*axis, 1);
  // A brick one level up beside the strip still blocks it: strips are checked at every level above.
  Fixture g({b22(10, 10, 0), b22(12, 12, 0), b24(12, 10, 2, 1)}, {});
  EXPECT_EQ(pick_axis(g.world(), g.fingers(), 1, 0), std::optional<int>(1));
}

TEST(GripRules, HousingMustPassOverTheNeighbours) {
  // A 2x2 brick on the plate gripped along X: the WSG 50 housing (146 mm along the jaws)
  // reaches 4.6 cells to each side, its underside 101.6 mm up (level 10).
  const Box brick{10, 10, 2, 2, 0, 2};
  const FingerGeometry fingers;
  OccupancyGrid grid(24, 24);
  grid.add(Box{15, 10, 1, 1, 0, 10});  // a column beside it along X, up to level 9: below the housing
  EXPECT_TRUE(housing_clear(grid, fingers, brick, 0));
  EXPECT_TRUE(fingers_fit(grid, fingers, brick, 0));
  grid.add(Box{15, 10, 1, 1, 10, 1});  // one level more: the housing would hit it
  EXPECT_FALSE(housing_clear(grid, fingers, brick, 0));
  EXPECT_FALSE(fingers_fit(grid, fingers, brick, 0));
  EXPECT_TRUE(grid.finger_strips_free(brick, 0, 1));    // the fingers alone would fit
  EXPECT_TRUE(housing_clear(grid, fingers, brick, 1));  // across, the housing is 50 mm wide
  grid.add(Box{16, 10, 1, 1, 0, 40});                   // beyond its reach along X: no matter
  EXPECT_TRUE(housing_clear(grid, fingers, brick, 1));
}

TEST(GripRules, JawsCannotSpanALongBrick) {
  // 2x10 is 160 mm long: the WSG 50 opens 110 mm, so only jaws across it work.
  Fixture f({{"2291.dat", 4, GridPose{5, 5, 0, 0}}}, {});
  EXPECT_FALSE(pick_axis(f.world(), f.fingers(), 1, 0));
  EXPECT_EQ(pick_axis(f.world(), f.fingers(), 1, 1), std::optional<int>(1));
}

TEST(GripRules, PartHangingUnderAnotherKeepsTheOtherDown) {
  // A bridge over two pillars, a part hanging under the bridge's overhang:
  // lifting the bridge would drop the hanging part... it cannot even be
  // lifted, since the hanging part holds on to it from below. The left pillar
  // can be lifted only if the bridge stays up through the right one.
  Fixture f({b22(10, 10, 0), b22(14, 10, 0), {"2300.dat", 14, GridPose{9, 10, 2, 0}}}, {});
  EXPECT_FALSE(pick_axis(f.world(), f.fingers(), 1, 1));  // covered by the bridge
  EXPECT_TRUE(pick_axis(f.world(), f.fingers(), 3, 1));   // the bridge itself
}

TEST(GripRules, PlaceNeedsSupportAndFreeCells) {
  Fixture f({b22(3, 3, 0), b22(10, 10, 0)}, {b22(10, 10, 0), b22(10, 10, 2)});
  StudGridWorld& w = f.world();
  // Lift part 1 out of the grid to ask place questions about it.
  w.grid().remove(w.box(1));
  EXPECT_TRUE(place_axis(w, f.fingers(), 1, 0, GridPose{10, 10, 2, 0}));   // on top of part 2
  EXPECT_FALSE(place_axis(w, f.fingers(), 1, 0, GridPose{10, 10, 0, 0}));  // taken
  EXPECT_FALSE(place_axis(w, f.fingers(), 1, 0, GridPose{15, 15, 2, 0}));  // floating
  // On the stud-less corner cell only... a 2x2 at (0,0) still covers three studs.
  EXPECT_TRUE(place_axis(w, f.fingers(), 1, 0, GridPose{0, 0, 0, 0}));
  w.grid().add(w.box(1));
}

TEST(StudGridProblem, SceneBrickAlreadyInPlaceFillsItsGoalSlot) {
  // Two interchangeable yellow 2x2: the second scene brick already stands at the goal pose.
  Fixture f({b22(3, 3, 0), b22(10, 10, 0)}, {b22(10, 10, 0)});
  const StudGridParts& parts = f.problem->parts();
  EXPECT_EQ(parts.parts[2].goal_slot, 0);
  EXPECT_EQ(parts.parts[1].goal_slot, -1);
  const auto run = plan_stud_grid(f.goal, f.scene, *search::find_config("fast"), search::SearchLimits{});
  EXPECT_EQ(run.plan.status, PlanStatus::kSolved);
  EXPECT_TRUE(run.plan.steps.empty());
}

TEST(StudGridProblem, MissingPartsAreReportedBeforeSearching) {
  Fixture f({b22(3, 3, 0)}, {b22(10, 10, 0), b24(10, 10, 2, 0, 4)});
  ASSERT_TRUE(f.problem->infeasible());
  EXPECT_NE(f.problem->infeasible()->find("1 x red 2x4 brick"), std::string::npos) << *f.problem->infeasible();
}

TEST(StudGridProblem, ClosedRingNamesItsBricks) {
  // Four 2x4 in a pinwheel around a 2x2 hole: whichever goes in last has a
  // neighbour beside one face on each axis.
  const std::vector<BrickSpec> ring = {b24(10, 10, 0, 0), b24(14, 10, 0, 1), b24(12, 14, 0, 0), b24(10, 12, 0, 1)};
  const std::vector<BrickSpec> scene = {b24(1, 1, 0), b24(1, 4, 0), b24(1, 7, 0), b24(1, 19, 0)};
  Fixture f(scene, ring);
  ASSERT_TRUE(f.problem->infeasible());
  const std::string& why = *f.problem->infeasible();
  for (const char* line : {"goal line 3 ", "goal line 4 ", "goal line 5 ", "goal line 6 "}) {
    EXPECT_NE(why.find(line), std::string::npos) << why;
  }
}

TEST(StudGridProblem, RingWithRoomForFingersIsFeasible) {
  // Eight 2x2 around a 2x2 hole: the middle ones can be gripped across the hole.
  std::vector<BrickSpec> ring;
  for (int k = 0; k < 3; ++k) {
    ring.push_back(b22(10 + 2 * k, 10, 0));
    ring.push_back(b22(10 + 2 * k, 14, 0));
  }
  ring.push_back(b22(10, 12, 0));
  ring.push_back(b22(14, 12, 0));
  std::vector<BrickSpec> scene;
  for (int k = 0; k < 8; ++k) scene.push_back(b22(1 + 3 * (k % 4), 1 + 3 * (k / 4), 0));
  Fixture f(scene, ring);
  EXPECT_FALSE(f.problem->infeasible());
  const auto run = plan_stud_grid(f.goal, f.scene, *search::find_config("fast"), search::SearchLimits{});
  EXPECT_EQ(run.plan.status, PlanStatus::kSolved);
  EXPECT_EQ(run.plan.steps.size(), 16u);
}

TEST(DeadlockPrediction, DiamondTopOnOneSideIsPruned) {
  // The paper's "C": yellow on the plate, red on its left, green on red. Blue
  // can then never go in, so placing green there is a deadlock.
  const std::vector<BrickSpec> diamond = {b22(11, 11, 0), b22(10, 11, 2, 4), b22(12, 11, 2, 1), b22(11, 11, 4, 2)};
  const std::vector<BrickSpec> scene = {b22(2, 2, 0), b22(2, 6, 0, 4), b22(2, 10, 0, 1), b22(2, 14, 0, 2)};
  Fixture f(scene, diamond);
  ASSERT_FALSE(f.problem->infeasible());
  const AssemblyOrderCheck& check = f.problem->order_check();
  std::vector<char> built(5, 0);
  EXPECT_TRUE(check.can_complete(built));
  built[1] = built[2] = 1;  // yellow and red
  EXPECT_TRUE(check.can_complete(built));
  built[4] = 1;  // and green on top
  const std::vector<PartIndex> stuck = check.stuck_parts(built);
  ASSERT_EQ(stuck.size(), 1u);
  EXPECT_EQ(stuck[0], 3);  // blue
}

TEST(Scatter, DeterministicAndKeepsItsDistances) {
  Fixture f({}, {b22(11, 11, 0), b24(11, 11, 2)});
  const auto a = scatter_scene(f.goal, 7, false);
  const auto b = scatter_scene(f.goal, 7, false);
  ASSERT_EQ(a.size(), 3u);
  for (std::size_t k = 0; k < a.size(); ++k) {
    EXPECT_EQ(a[k].position, b[k].position);
    EXPECT_EQ(a[k].matrix, b[k].matrix);
  }
  const Layout scene = make_scene_layout(LdrawModel{"s", a}, testing::test_catalogue());
  for (const Brick& brick : scene.bricks) {
    const Box box = box_of(*brick.shape, brick.pose);
    EXPECT_EQ(box.level, 0);
    // At least one free cell between the brick and the goal footprint (cells 11..14 x 11..12).
    const bool apart = box.i + box.ex < 11 || box.i > 15 || box.j + box.ez < 11 || box.j > 13;
    EXPECT_TRUE(apart) << "brick at " << box.i << "," << box.j;
  }
  EXPECT_NE(scatter_scene(f.goal, 8, false)[1].position, a[1].position);
}

}  // namespace
}  // namespace fabplan::studgrid
