// Planning the case-study models and checking every plan with the project's
// own checker: the planner and the checker are separate implementations of
// the same rules.

#include <gtest/gtest.h>

#include "fabplan/plan/plan_checker.hpp"
#include "fabplan/search/search_config.hpp"
#include "fabplan/sim/plan_file.hpp"
#include "fabplan/studgrid/scatter.hpp"
#include "fabplan/studgrid/solve.hpp"
#include "test_paths.hpp"

namespace fabplan::sim {

using plan::check_plan;
using plan::CheckOptions;
using plan::CheckResult;

namespace {

const std::string kExamples = std::string(fabplan::test_paths::kSourceDir) + "/examples/duplo/";

const studgrid::PartCatalogue& catalogue() {
  static const studgrid::PartCatalogue c = studgrid::PartCatalogue::builtin();
  return c;
}

struct Model {
  studgrid::Layout scene;
  studgrid::Layout goal;
};

Model load(const std::string& name) {
  Model m;
  m.scene = studgrid::make_scene_layout(studgrid::read_ldraw_file(kExamples + name + "-scene.ldr"), catalogue());
  m.goal = studgrid::make_goal_layout(studgrid::read_ldraw_file(kExamples + name + ".ldr"), catalogue(), m.scene.plate);
  return m;
}

CheckResult plan_and_check(const Model& m, const std::string& config, studgrid::StudGridPlan* out = nullptr) {
  const auto run = studgrid::plan_stud_grid(m.goal, m.scene, *search::find_config(config), search::SearchLimits{});
  EXPECT_EQ(run.plan.status, studgrid::PlanStatus::kSolved) << run.plan.reason;
  const plan::PlanDocument plan =
      make_plan_document(*run.problem, run.plan, PlanFileInfo{"goal.ldr", "scene.ldr", {}, 0, {}});
  CheckOptions options;
  options.single_grasp = true;
  if (out) *out = run.plan;
  return check_plan(m.goal, m.scene, plan, catalogue(), options);
}

class CaseStudy : public ::testing::TestWithParam<std::tuple<std::string, std::string, int>> {};

TEST_P(CaseStudy, PlansAreValidAndAsLongAsThePapers) {
  const auto& [name, config, steps] = GetParam();
  studgrid::StudGridPlan plan;
  const CheckResult r = plan_and_check(load(name), config, &plan);
  EXPECT_TRUE(r.valid) << r.message;
  EXPECT_EQ(r.steps, steps);
  EXPECT_EQ(r.picks * 2, steps);
  EXPECT_GT(plan.stats.expanded, 0u);
  EXPECT_GE(plan.stats.generated, plan.stats.expanded - 1);
}

INSTANTIATE_TEST_SUITE_P(Models, CaseStudy,
                         ::testing::Values(std::make_tuple("house", "fast", 52), std::make_tuple("house", "paper", 52),
                                           std::make_tuple("diamond", "fast", 8),
                                           std::make_tuple("diamond", "paper", 8)));

TEST(CaseStudy, FastHouseExpandsAboutThePlanLength) {
  studgrid::StudGridPlan plan;
  ASSERT_TRUE(plan_and_check(load("house"), "fast", &plan).valid);
  EXPECT_LE(plan.stats.expanded, 60u);  // the bound (the paper needed 368)
}

TEST(CaseStudy, ScatteredHousesGiveValidPlans) {
  const Model base = load("house");
  for (std::uint64_t seed = 1; seed <= 25; ++seed) {
    Model m;
    m.goal = base.goal;
    const std::string text = studgrid::write_ldraw(studgrid::scatter_scene(base.goal, seed, false), "scatter");
    m.scene = studgrid::make_scene_layout(studgrid::parse_ldraw(text, "scatter.ldr"), catalogue());
    for (const char* config : {"fast", "paper"}) {
      const CheckResult r = plan_and_check(m, config);
      EXPECT_TRUE(r.valid) << "seed " << seed << " " << config << ": " << r.message;
      EXPECT_EQ(r.steps, 52) << "seed " << seed << " " << config;
    }
  }
}

TEST(CaseStudy, LimitsStopTheSearchWithAResult) {
  const Model m = load("house");
  search::SearchLimits limits;
  limits.max_states = 5;
  const auto run = studgrid::plan_stud_grid(m.goal, m.scene, *search::find_config("paper"), limits);
  EXPECT_EQ(run.plan.status, studgrid::PlanStatus::kLimitReached);
  EXPECT_NE(run.plan.reason.find("max-states"), std::string::npos) << run.plan.reason;
  EXPECT_EQ(run.plan.stats.expanded, 5u);
}

}  // namespace
}  // namespace fabplan::sim
