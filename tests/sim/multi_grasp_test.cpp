// Multi grasp (paper, experiments #3 and #4): a pick lifts the gripped brick
// with everything still connected to it, and a sub-assembly moves whole.
// Every plan is replayed by the project's checker without the single-grasp rule.

#include <gtest/gtest.h>

#include "fabplan/plan/plan_checker.hpp"
#include "fabplan/search/search_config.hpp"
#include "fabplan/sim/plan_file.hpp"
#include "fabplan/studgrid/grip_rules.hpp"
#include "fabplan/studgrid/solve.hpp"
#include "test_paths.hpp"

namespace fabplan::sim {

using plan::check_plan;
using plan::CheckOptions;
using plan::CheckResult;

namespace {

const studgrid::PartCatalogue& catalogue() {
  static const studgrid::PartCatalogue c = studgrid::PartCatalogue::builtin();
  return c;
}

constexpr const char* kPlate = "1 71 0 0 0 1 0 0 0 1 0 0 0 1 4268.dat\n";

// A 2x2 brick of colour c with its minimum corner at stud cell (i, j) of the
// plate's centre frame and its bottom at `level`.
std::string brick2x2(int colour, int x, int level, int z) {
  return "1 " + std::to_string(colour) + " " + std::to_string(x) + " " + std::to_string(-48 - 24 * level) + " " +
         std::to_string(z) + " 1 0 0 0 1 0 0 0 1 3437.dat\n";
}

struct Case {
  studgrid::Layout goal;
  studgrid::Layout scene;
};

Case make_case(const std::string& goal_text, const std::string& scene_text) {
  Case c;
  c.scene = studgrid::make_scene_layout(studgrid::parse_ldraw(scene_text, "scene.ldr"), catalogue());
  c.goal = studgrid::make_goal_layout(studgrid::parse_ldraw(goal_text, "goal.ldr"), catalogue(), c.scene.plate);
  return c;
}

struct Outcome {
  studgrid::StudGridPlan plan;
  CheckResult single;  // the checker with the single-grasp rule
  CheckResult multi;   // and without it
};

Outcome plan_case(const Case& c, const std::string& config, bool multi) {
  studgrid::StudGridOptions options;
  options.multi_grasp = multi;
  const auto run =
      studgrid::plan_stud_grid(c.goal, c.scene, *search::find_config(config), search::SearchLimits{}, options);
  Outcome o;
  o.plan = run.plan;
  const plan::PlanDocument plan =
      make_plan_document(*run.problem, run.plan, PlanFileInfo{"goal.ldr", "scene.ldr", {}, 0, {}});
  CheckOptions strict;
  strict.single_grasp = true;
  o.single = check_plan(c.goal, c.scene, plan, catalogue(), strict);
  o.multi = check_plan(c.goal, c.scene, plan, catalogue(), CheckOptions{});
  return o;
}

// A two-brick tower stands in the scene; the goal wants it elsewhere.
Case tower_case() {
  const std::string goal = std::string(kPlate) + brick2x2(4, 0, 0, 0) + brick2x2(1, 0, 2, 0);
  const std::string scene = std::string(kPlate) + brick2x2(4, -240, 0, -240) + brick2x2(1, -240, 2, -240);
  return make_case(goal, scene);
}

TEST(MultiGrasp, MovesAStandingTowerWhole) {
  const Outcome o = plan_case(tower_case(), "paper", true);
  ASSERT_EQ(o.plan.status, studgrid::PlanStatus::kSolved) << o.plan.reason;
  EXPECT_TRUE(o.multi.valid) << o.multi.message;
  ASSERT_EQ(o.plan.steps.size(), 2u);  // pick the red brick with the blue one on it, place both
  EXPECT_EQ(o.plan.steps[0].parts.size(), 2u);
  EXPECT_EQ(o.plan.steps[1].poses.size(), 2u);
  EXPECT_TRUE(o.plan.steps[1].to_goal);
  EXPECT_FALSE(o.single.valid);  // the single-grasp rule sees two parts come up
}

TEST(MultiGrasp, SingleGraspTakesTheTowerApart) {
  const Outcome o = plan_case(tower_case(), "paper", false);
  ASSERT_EQ(o.plan.status, studgrid::PlanStatus::kSolved) << o.plan.reason;
  EXPECT_TRUE(o.single.valid) << o.single.message;
  EXPECT_GE(o.plan.steps.size(), 6u);  // blue aside, red to its goal, blue on top
}

// A 2x4 bridge on two 2x2 pillars: lifting a pillar would lift the bridge,
// and with it the other pillar, which stands on the plate.
Case bridge_case() {
  const std::string bridge = "1 14 0 -96 0 1 0 0 0 1 0 0 0 1 3011.dat\n";  // along x over both pillars
  const std::string text = std::string(kPlate) + brick2x2(4, -40, 0, 0) + brick2x2(1, 40, 0, 0) + bridge;
  return make_case(text, text);
}

TEST(MultiGrasp, APickThatWouldTearTheStructureIsNotOffered) {
  const Case c = bridge_case();
  studgrid::StudGridOptions options;
  options.multi_grasp = true;
  studgrid::StudGridProblem problem(c.goal, c.scene, options);
  studgrid::StudGridWorld& world = *problem.context().world;
  world.load(problem.problem().initial);
  std::vector<PartIndex> lifted;
  EXPECT_FALSE(world.lifted_with(1, lifted));  // a pillar: the bridge brings the other pillar
  lifted.clear();
  ASSERT_TRUE(world.lifted_with(3, lifted));  // the bridge lets go of both pillars
  EXPECT_EQ(lifted, std::vector<PartIndex>{3});
  EXPECT_FALSE(studgrid::lift_axis(world, problem.context().fingers, 1, 0, lifted).has_value());
}

TEST(MultiGrasp, HouseAndDiamondPlansAreValidInBothConfigurations) {
  const std::string dir = std::string(fabplan::test_paths::kSourceDir) + "/examples/duplo/";
  for (const char* name : {"house", "diamond"}) {
    Case c;
    c.scene = studgrid::make_scene_layout(studgrid::read_ldraw_file(dir + name + "-scene.ldr"), catalogue());
    c.goal = studgrid::make_goal_layout(studgrid::read_ldraw_file(dir + name + ".ldr"), catalogue(), c.scene.plate);
    for (const char* config : {"fast", "paper"}) {
      const Outcome o = plan_case(c, config, true);
      ASSERT_EQ(o.plan.status, studgrid::PlanStatus::kSolved) << name << " " << config << ": " << o.plan.reason;
      EXPECT_TRUE(o.multi.valid) << name << " " << config << ": " << o.multi.message;
    }
  }
}

TEST(MultiGrasp, WithoutBottomUpTheDiamondIsBuiltAsideAndMovedWhole) {
  // The paper's experiment #4 on the diamond: its cost estimate rewards goal
  // placements anywhere, so the bricks go onto the yellow one where it lies,
  // and the finished sub-assembly goes to the goal in one move.
  const std::string dir = std::string(fabplan::test_paths::kSourceDir) + "/examples/duplo/";
  Case c;
  c.scene = studgrid::make_scene_layout(studgrid::read_ldraw_file(dir + "diamond-scene.ldr"), catalogue());
  c.goal = studgrid::make_goal_layout(studgrid::read_ldraw_file(dir + "diamond.ldr"), catalogue(), c.scene.plate);
  studgrid::StudGridOptions options;
  options.multi_grasp = true;
  search::SearchConfig config = *search::find_config("paper");
  config.bottom_up = false;
  const auto run = studgrid::plan_stud_grid(c.goal, c.scene, config, search::SearchLimits{}, options);
  ASSERT_EQ(run.plan.status, studgrid::PlanStatus::kSolved) << run.plan.reason;
  const plan::PlanDocument plan =
      make_plan_document(*run.problem, run.plan, PlanFileInfo{"goal.ldr", "scene.ldr", {}, 0, {}});
  const CheckResult r = check_plan(c.goal, c.scene, plan, catalogue(), CheckOptions{});
  EXPECT_TRUE(r.valid) << r.message;
  std::size_t most = 0;
  for (const studgrid::StudGridStep& s : run.plan.steps) most = std::max(most, s.parts.size());
  EXPECT_EQ(most, 4u);
  EXPECT_EQ(run.plan.steps.size(), 8u);
}

}  // namespace
}  // namespace fabplan::sim
