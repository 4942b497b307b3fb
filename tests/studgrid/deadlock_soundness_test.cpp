// Deadlock prediction must be sound: on many small random structures, the
// search with it finds a plan exactly when the search without it does.

#include <gtest/gtest.h>

#include <cstdio>

#include "fabplan/plan/plan_checker.hpp"
#include "fabplan/search/best_first_search.hpp"
#include "fabplan/search/search_config.hpp"
#include "fabplan/sim/plan_file.hpp"
#include "fabplan/studgrid/scatter.hpp"
#include "fabplan/studgrid/solve.hpp"
#include "structure_builder.hpp"

namespace fabplan::studgrid {
namespace {

using testing::BrickSpec;

// Bricks dropped one by one at random cells of an area x area patch, each
// landing on whatever is highest under it (overhangs included), so every
// structure stands; small patches crowd the bricks so fingers get blocked.
std::vector<BrickSpec> random_structure(SplitMix64& rng, int bricks, int area) {
  std::vector<BrickSpec> out;
  std::vector<Box> boxes;
  const PartCatalogue& cat = testing::test_catalogue();
  const int colours[] = {4, 14, 1, 2};
  for (int k = 0; k < bricks; ++k) {
    BrickSpec b;
    b.part = rng.below(2) ? "3011.dat" : "3437.dat";
    b.colour = colours[rng.below(4)];
    const PartShape& shape = *cat.find(b.part);
    b.pose.rot = static_cast<int>(rng.below(2)) % shape.symmetry_period();
    const Extent e = footprint_extent(shape, b.pose.rot);
    // Mostly on even cells, so bricks pack edge to edge and box each other in.
    const int step = rng.below(8) ? 2 : 1;
    b.pose.i = 9 + step * static_cast<int>(rng.below(static_cast<std::uint64_t>((area - e.x) / step + 1)));
    b.pose.j = 9 + step * static_cast<int>(rng.below(static_cast<std::uint64_t>((area - e.z) / step + 1)));
    Box box = box_of(shape, b.pose);
    int level = 0;
    for (const Box& o : boxes) {
      if (o.overlaps_footprint(box)) level = std::max(level, o.top());
    }
    b.pose.level = level;
    box.level = level;
    boxes.push_back(box);
    out.push_back(b);
  }
  return out;
}

// Layer by layer: a few tries per level to put a brick edge to edge with the
// others, on something (or on the plate). Dense layers box bricks in, the way
// rings and "C" shapes do.
std::vector<BrickSpec> random_layers(SplitMix64& rng, int area) {
  std::vector<BrickSpec> out;
  std::vector<Box> boxes;
  const PartCatalogue& cat = testing::test_catalogue();
  const int colours[] = {4, 14, 1, 2};
  for (int level = 0; level < 6; level += 2) {
    const int tries = 4 + static_cast<int>(rng.below(8));
    for (int t = 0; t < tries; ++t) {
      BrickSpec b;
      b.part = rng.below(3) ? "3437.dat" : "3011.dat";
      b.colour = colours[rng.below(4)];
      const PartShape& shape = *cat.find(b.part);
      b.pose.rot = static_cast<int>(rng.below(2)) % shape.symmetry_period();
      const Extent e = footprint_extent(shape, b.pose.rot);
      b.pose.i = 9 + 2 * static_cast<int>(rng.below(static_cast<std::uint64_t>((area - e.x) / 2 + 1)));
      b.pose.j = 9 + 2 * static_cast<int>(rng.below(static_cast<std::uint64_t>((area - e.z) / 2 + 1)));
      b.pose.level = level;
      const Box box = box_of(shape, b.pose);
      bool free = true;
      bool held = level == 0;
      for (const Box& o : boxes) {
        if (o.overlaps_footprint(box) && o.top() > box.level) free = false;  // taken, or a gap below it
        if (o.overlaps_footprint(box) && o.top() == box.level) held = true;
      }
      if (!free || !held) continue;
      boxes.push_back(box);
      out.push_back(b);
    }
  }
  return out;
}

struct Verdicts {
  PlanStatus with_prediction;
  PlanStatus without_prediction;
  PlanStatus fast;
};

Verdicts solve_both_ways(const Layout& goal, const Layout& scene, bool set_aside) {
  search::SearchLimits limits;
  limits.max_states = 400000;
  search::SearchConfig pruned = *search::find_config("paper");
  search::SearchConfig unpruned = pruned;
  unpruned.deadlock_prediction = false;
  StudGridOptions options;
  options.set_aside = set_aside;
  Verdicts v;
  const PlanRun with = plan_stud_grid(goal, scene, pruned, limits, options);
  const PlanRun fast = plan_stud_grid(goal, scene, *search::find_config("fast"), limits, options);
  v.with_prediction = with.plan.status;
  v.fast = fast.plan.status;
  // Every plan found is checked by the project's own replay checker.
  for (const PlanRun* run : {&with, &fast}) {
    if (run->plan.status != PlanStatus::kSolved) continue;
    const plan::PlanDocument document =
        sim::make_plan_document(*run->problem, run->plan, sim::PlanFileInfo{"goal", "scene", {}, 0, {}});
    plan::CheckOptions check;
    check.single_grasp = true;
    const plan::CheckResult r = plan::check_plan(goal, scene, document, testing::test_catalogue(), check);
    EXPECT_TRUE(r.valid) << r.message;
  }
  // Without prediction, and without the up-front feasibility check either: the
  // plain search is the reference.
  StudGridProblem problem(goal, scene, options);
  const auto result = search::best_first_search(problem.problem(), unpruned, limits);
  v.without_prediction = result.status == search::SearchStatus::kSolved   ? PlanStatus::kSolved
                         : result.status == search::SearchStatus::kNoPlan ? PlanStatus::kNoPlan
                                                                          : PlanStatus::kLimitReached;
  return v;
}

// Compares the verdicts on `count` random structures of up to `max_bricks`
// bricks; returns how many were solvable.
int compare_on_random_structures(int count, int max_bricks, bool set_aside, std::uint64_t seed0) {
  SplitMix64 rng(seed0);
  int structures = 0;
  int solvable = 0;
  for (int seed = 1; structures < count; ++seed) {
    const int bricks = 3 + static_cast<int>(rng.below(static_cast<std::uint64_t>(max_bricks - 2)));
    const int area = rng.below(3) ? 4 : 6;
    const std::vector<BrickSpec> goal_bricks =
        seed % 2 ? random_structure(rng, bricks, area) : random_layers(rng, area);
    if (goal_bricks.empty() || static_cast<int>(goal_bricks.size()) > max_bricks + 2) continue;
    const Layout plate_only = testing::scene_of({});
    const Layout goal = testing::goal_of(goal_bricks, plate_only.plate);
    const auto scene_parts = scatter_scene(goal, static_cast<std::uint64_t>(seed), false);
    const Layout scene =
        make_scene_layout(parse_ldraw(write_ldraw(scene_parts, "scene"), "scene.ldr"), testing::test_catalogue());
    const Verdicts v = solve_both_ways(goal, scene, set_aside);
    EXPECT_NE(v.without_prediction, PlanStatus::kLimitReached) << "structure " << seed;
    EXPECT_EQ(v.with_prediction, v.without_prediction) << "structure " << seed << ":\n"
                                                       << testing::structure_text(goal_bricks);
    EXPECT_EQ(v.fast, v.without_prediction) << "structure " << seed << " (fast):\n"
                                            << testing::structure_text(goal_bricks);
    ++structures;
    solvable += v.without_prediction == PlanStatus::kSolved;
  }
  std::printf("%d of %d random structures solvable (set-aside %s)\n", solvable, structures, set_aside ? "on" : "off");
  return solvable;
}

TEST(DeadlockSoundness, PrunedAndUnprunedSearchAgreeOnRandomStructures) {
  // Goal-only placements (the paper's place skill): 240 structures of 3 to 8 bricks.
  const int solvable = compare_on_random_structures(240, 8, false, 20261215);
  // Both outcomes must be well represented, or the comparison proves little.
  EXPECT_GT(solvable, 40);
  EXPECT_LT(solvable, 220);
}

TEST(DeadlockSoundness, AgreesWithSetAsidePlacesToo) {
  // Parts may also wait aside: a larger state space, so smaller structures.
  const int solvable = compare_on_random_structures(60, 6, true, 777);
  EXPECT_GT(solvable, 10);
  EXPECT_LT(solvable, 58);
}

}  // namespace
}  // namespace fabplan::studgrid
