// The world model loads a situation by applying its difference to the one
// loaded before, and the bottom-up cost estimate follows the situations it
// is asked about the same way. With the check_incremental switches every load
// and every estimate is compared with one from scratch; these searches cover picks, places, sub-assemblies,
// feeders, several grippers and the jumps of A* between distant situations.

#include <gtest/gtest.h>

#include "fabplan/cell/robot_gripper_module.hpp"
#include "fabplan/search/cost_model.hpp"
#include "fabplan/search/search_config.hpp"
#include "fabplan/studgrid/scatter.hpp"
#include "fabplan/studgrid/solve.hpp"
#include "fabplan/studgrid/structure_generators.hpp"
#include "test_paths.hpp"

namespace fabplan::studgrid {
namespace {

const PartCatalogue& catalogue() {
  static const PartCatalogue c = PartCatalogue::builtin();
  return c;
}

struct CheckedLoads : ::testing::Test {
  void SetUp() override { StudGridWorld::check_incremental = search::PaperCost::check_incremental = true; }
  void TearDown() override { StudGridWorld::check_incremental = search::PaperCost::check_incremental = false; }
};

Layout house_goal(const Layout& scene) {
  return make_goal_layout(read_ldraw_file(std::string(fabplan::test_paths::kSourceDir) + "/examples/duplo/house.ldr"),
                          catalogue(), scene.plate);
}

Layout scattered(const Layout& goal, std::uint64_t seed, bool anywhere) {
  return make_scene_layout(parse_ldraw(write_ldraw(scatter_scene(goal, seed, anywhere), "s"), "s.ldr"), catalogue());
}

void plan(const Layout& goal, const Layout& scene, const std::string& config_name, StudGridOptions options,
          std::uint64_t max_states, bool bottom_up = true) {
  search::SearchConfig config = *search::find_config(config_name);
  config.bottom_up = bottom_up;
  search::SearchLimits limits;
  if (max_states > 0) limits.max_states = max_states;
  const PlanRun run = plan_stud_grid(goal, scene, config, limits, std::move(options));  // throws on a difference
  EXPECT_EQ(run.plan.status, max_states > 0 ? PlanStatus::kLimitReached : PlanStatus::kSolved) << run.plan.reason;
  EXPECT_GT(run.plan.stats.expanded, 40u);
}

TEST_F(CheckedLoads, HouseInBothConfigurationsAndScatteredScenes) {
  const Layout scene = make_scene_layout(
      read_ldraw_file(std::string(fabplan::test_paths::kSourceDir) + "/examples/duplo/house-scene.ldr"), catalogue());
  const Layout goal = house_goal(scene);
  plan(goal, scene, "fast", {}, 0);
  plan(goal, scene, "paper", {}, 0);
  for (std::uint64_t seed = 1; seed <= 4; ++seed) {
    plan(goal, scattered(goal, seed, false), "paper", {}, 0);
    plan(goal, scattered(goal, seed, true), "fast", {}, 0);
  }
}

TEST_F(CheckedLoads, MultiGraspWithoutBottomUpJumpsBetweenSubAssemblies) {
  const Layout scene = make_scene_layout(
      read_ldraw_file(std::string(fabplan::test_paths::kSourceDir) + "/examples/duplo/house-scene.ldr"), catalogue());
  const Layout goal = house_goal(scene);
  StudGridOptions multi;
  multi.multi_grasp = true;
  plan(goal, scattered(goal, 1, false), "paper", multi, 3000, false);
  plan(goal, scattered(goal, 2, false), "paper", multi, 0, true);
}

TEST_F(CheckedLoads, TwoGrippersAndFeeders) {
  const Layout scene = make_scene_layout(
      read_ldraw_file(std::string(fabplan::test_paths::kSourceDir) + "/examples/duplo/house-scene.ldr"), catalogue());
  const Layout goal = house_goal(scene);
  StudGridOptions two;
  two.cell = cell::default_cell(2);
  plan(goal, scene, "paper", two, 0);
  const Layout plate_only =
      make_scene_layout(LdrawModel{"empty", {generate_structure(StructureKind::kWalls, 0).front()}}, catalogue());
  for (StructureKind kind : all_structure_kinds()) {
    const std::string text = write_ldraw(generate_structure(kind, 60), "scale");
    const Layout wall = make_goal_layout(parse_ldraw(text, "scale.ldr"), catalogue(), plate_only.plate);
    StudGridOptions fed;
    fed.feeders = feeders_for(wall);
    plan(wall, plate_only, "fast", fed, 0);
  }
}

}  // namespace
}  // namespace fabplan::studgrid
