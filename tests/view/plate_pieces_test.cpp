// The viewer's model of a scene on several base plates: the region as the plate, and each plate
// listed to be drawn; one plate gives the model it always did.

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <string>

#include "fabplan/search/search_config.hpp"
#include "fabplan/sim/plan_file.hpp"
#include "fabplan/studgrid/layout.hpp"
#include "fabplan/studgrid/ldraw.hpp"
#include "fabplan/studgrid/solve.hpp"
#include "fabplan/view/view_model.hpp"

namespace fabplan::view {
namespace {

const studgrid::PartCatalogue& catalogue() {
  static const studgrid::PartCatalogue c = studgrid::PartCatalogue::builtin();
  return c;
}

const std::string kPlates = "1 71 0 0 0 1 0 0 0 1 0 0 0 1 4268.dat\n1 71 960 0 0 1 0 0 0 1 0 0 0 1 4268.dat\n";

nlohmann::json view_of(const std::string& plates) {
  const studgrid::Layout scene = studgrid::make_scene_layout(
      studgrid::parse_ldraw("0 s\n" + plates + "1 4 -200 -48 0 1 0 0 0 1 0 0 0 1 3437.dat\n", "s.ldr"), catalogue());
  const studgrid::Layout goal = studgrid::make_goal_layout(
      studgrid::parse_ldraw("0 g\n" + plates + "1 4 200 -48 0 1 0 0 0 1 0 0 0 1 3437.dat\n", "g.ldr"), catalogue(),
      scene.plate);
  const auto run = studgrid::plan_stud_grid(goal, scene, *search::find_config("fast"), search::SearchLimits{});
  EXPECT_EQ(run.plan.status, studgrid::PlanStatus::kSolved);
  const plan::PlanDocument plan =
      sim::make_plan_document(*run.problem, run.plan, sim::PlanFileInfo{"g.ldr", "s.ldr", {}, 0, {}});
  ViewInput in;
  in.goal = &goal;
  in.scene = &scene;
  in.catalogue = &catalogue();
  return make_view_model(plan, in);
}

TEST(ViewModel, EachBasePlateIsListedToBeDrawn) {
  const nlohmann::json model = view_of(kPlates);
  const nlohmann::json& plate = model["plate"];
  EXPECT_EQ(plate["nx"], 48);
  EXPECT_EQ(plate["position"], nlohmann::json::array({480, 0, 0}));
  ASSERT_EQ(plate["pieces"].size(), 2u);
  EXPECT_EQ(plate["pieces"][1]["i0"], 24);
  EXPECT_EQ(plate["pieces"][1]["nx"], 24);
  EXPECT_EQ(plate["pieces"][1]["position"], nlohmann::json::array({960, 0, 0}));
  EXPECT_EQ(plate["pieces"][1]["part"], "4268.dat");
}

TEST(ViewModel, OnePlateHasNoListOfPlates) {
  const nlohmann::json model = view_of("1 71 0 0 0 1 0 0 0 1 0 0 0 1 4268.dat\n");
  EXPECT_FALSE(model["plate"].contains("pieces"));
  EXPECT_EQ(model["plate"]["nx"], 24);
}

}  // namespace
}  // namespace fabplan::view
