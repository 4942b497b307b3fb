// The viewer's model and the building instructions drawn from it: grid boxes
// from LDraw poses, the painter's order of the pictures, and one picture per
// placement with the right bricks new, built and still to come.

#include "view/instructions.hpp"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <regex>

#include "duplo/duplo_plan.hpp"
#include "plan/plan_writer.hpp"
#include "search/search_config.hpp"
#include "sim/plan_file.hpp"
#include "test_paths.hpp"
#include "view/view_model.hpp"

namespace fabplan::view {
namespace {

const std::string kExamples = std::string(fabplan::test_paths::kSourceDir) + "/examples/duplo/";

const duplo::PartCatalogue& catalogue() {
  static const duplo::PartCatalogue c = duplo::PartCatalogue::builtin();
  return c;
}

struct Planned {
  duplo::Layout scene;
  duplo::Layout goal;
  plan::PlanDocument plan;
  nlohmann::json model;
};

Planned plan_model(const std::string& name) {
  Planned p;
  p.scene = duplo::make_scene_layout(duplo::read_ldraw_file(kExamples + name + "-scene.ldr"), catalogue());
  p.goal = duplo::make_goal_layout(duplo::read_ldraw_file(kExamples + name + ".ldr"), catalogue(), p.scene.plate);
  const auto run = duplo::plan_duplo(p.goal, p.scene, *search::find_config("fast"), search::SearchLimits{});
  EXPECT_EQ(run.plan.status, duplo::PlanStatus::kSolved);
  p.plan =
      sim::make_plan_document(*run.problem, run.plan, sim::PlanFileInfo{name + ".ldr", name + "-scene.ldr", {}, 0, {}});
  ViewInput in;
  in.goal = &p.goal;
  in.scene = &p.scene;
  in.catalogue = &catalogue();
  p.model = make_view_model(p.plan, in);
  return p;
}

std::size_t count(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (std::size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

TEST(ViewModel, HoldsTheSceneTheGoalAndTheColoursOfTheHouse) {
  const Planned p = plan_model("house");
  EXPECT_EQ(p.model["schema"], "fabplan.view/1");
  EXPECT_EQ(p.model["scene"].size(), p.scene.bricks.size());
  EXPECT_EQ(p.model["goal"].size(), p.goal.bricks.size());
  EXPECT_EQ(p.model["plan"], plan::write_plan(p.plan));
  EXPECT_TRUE(p.model["timeline"].is_null());
  for (const nlohmann::json& b : p.model["scene"]) {
    EXPECT_TRUE(p.model["colours"].contains(std::to_string(b["color"].get<int>())));
    EXPECT_TRUE(p.model["shapes"].contains(b["part"].get<std::string>()));
  }
  EXPECT_EQ(p.model["colours"]["4"]["name"], "red");
  EXPECT_EQ(p.model["plate"]["nx"], 24);
  EXPECT_NO_THROW(check_plan_for_view(p.plan, p.scene, catalogue(), "plan.json"));
}

TEST(ViewModel, PageEscapesTheDataAndInlinesTheBundle) {
  nlohmann::json model = {{"text", "</script><script>alert(1)</script>"}};
  const std::string page = make_view_page(model, "console.log('bundle')", "a <b> title");
  EXPECT_EQ(count(page, "</script>"), 2U) << "only the two script elements end";
  EXPECT_NE(page.find("\\u003c/script\\u003e"), std::string::npos);
  EXPECT_NE(page.find("<title>a &lt;b&gt; title</title>"), std::string::npos);
  EXPECT_NE(page.find("<script>console.log('bundle')</script>"), std::string::npos);
}

// The JSON in the page has no character that means something to HTML or old JavaScript, and
// parses back to the same value.
TEST(ViewModel, JsonForScriptEscapesWhatHtmlReads) {
  const nlohmann::json value = {{"s", "<!--<script>&</script> \xE2\x80\xA8\xE2\x80\xA9 \xC3\xA4"}};
  const std::string text = json_for_script(value);
  EXPECT_EQ(text, "{\"s\":\"\\u003c!--\\u003cscript\\u003e\\u0026\\u003c/script\\u003e \\u2028\\u2029 \xC3\xA4\"}");
  EXPECT_EQ(nlohmann::json::parse(text), value);
}

TEST(GridBox, InvertsTheLayoutsPoseOnAnyPlate) {
  const duplo::PartShape* plate_shape = catalogue().find("4268.dat");
  const duplo::PartShape* brick = catalogue().find("3011.dat");
  ASSERT_TRUE(plate_shape && brick);
  for (const bool turned_plate : {false, true}) {
    duplo::Plate plate;
    plate.shape = plate_shape;
    plate.nx = plate.nz = 24;
    plate.position = {40, 0, -80};
    plate.matrix = turned_plate ? std::array<double, 9>{0, 0, 1, 0, 1, 0, -1, 0, 0}
                                : std::array<double, 9>{1, 0, 0, 0, 1, 0, 0, 0, 1};
    nlohmann::json model = {{"plate", {{"nx", 24}, {"nz", 24}, {"position", plate.position}, {"matrix", plate.matrix}}},
                            {"shapes", {{"3011.dat", {{"studs_x", 4}, {"studs_z", 2}, {"height_levels", 2}}}}}};
    for (const duplo::GridPose g : {duplo::GridPose{3, 5, 0, 0}, duplo::GridPose{10, 2, 4, 1}}) {
      const duplo::LdrawPose pose = duplo::to_ldraw_pose(plate, *brick, g);
      const GridBox box = grid_box(model, "3011.dat", {{"position", pose.position}, {"matrix", pose.matrix}});
      EXPECT_EQ(box.i, g.i);
      EXPECT_EQ(box.j, g.j);
      EXPECT_EQ(box.level, g.level);
      EXPECT_EQ(box.size_i, g.rot == 0 ? 4 : 2);
      EXPECT_EQ(box.size_j, g.rot == 0 ? 2 : 4);
      EXPECT_EQ(box.height, 2);
    }
  }
}

TEST(RenderSvg, DrawsFarBoxesFirstAndBoxesOnTopLast) {
  const GridBox far{0, 0, 0, 2, 2, 2, "#111111", GridBox::Style::kBuilt};
  const GridBox near{2, 0, 0, 2, 2, 2, "#222222", GridBox::Style::kBuilt};
  const GridBox above{0, 0, 2, 2, 2, 2, "#333333", GridBox::Style::kBuilt};
  for (const auto& boxes : {std::vector<GridBox>{near, far, above}, std::vector<GridBox>{above, far, near}}) {
    const std::string svg = render_svg(boxes, "x");
    const std::size_t a = svg.find("fill=\"#111111\"");
    const std::size_t b = svg.find("fill=\"#222222\"");
    const std::size_t c = svg.find("fill=\"#333333\"");
    ASSERT_NE(a, std::string::npos);
    ASSERT_NE(b, std::string::npos);
    ASSERT_NE(c, std::string::npos);
    EXPECT_LT(a, b) << "the box behind is drawn before the one in front";
    EXPECT_LT(a, c) << "the box below is drawn before the one on top";
  }
  const std::string one = render_svg({far}, "");
  EXPECT_EQ(count(one, "class=\"stud\""), 4U) << "a 2x2 brick shows four studs";
  EXPECT_EQ(one.rfind("<svg", 0), 0U);
  EXPECT_NE(one.find("</svg>"), std::string::npos);
}

TEST(Instructions, OnePicturePerPlacementWithNewBuiltAndComingBricks) {
  const Planned p = plan_model("house");
  const std::vector<InstructionPage> pages = make_instructions(p.model, p.plan);
  std::size_t places = 0;
  for (const plan::PlanStep& s : p.plan.steps) places += s.action == plan::PlanAction::kPlace ? 1 : 0;
  ASSERT_EQ(pages.size(), places);
  const int goal = static_cast<int>(p.goal.bricks.size());
  for (std::size_t k = 0; k < pages.size(); ++k) {
    const InstructionPage& page = pages[k];
    EXPECT_EQ(page.place_number, static_cast<int>(k) + 1);
    EXPECT_EQ(page.new_bricks, 1) << page.caption;
    // The house's plan puts every brick straight into its goal pose, one per placement.
    EXPECT_EQ(page.built_bricks, static_cast<int>(k) + 1) << page.caption;
    EXPECT_EQ(page.ghost_bricks, goal - page.built_bricks) << page.caption;
    EXPECT_EQ(page.svg.find("class=\"new\"") != std::string::npos, true);
  }
  EXPECT_EQ(pages.back().ghost_bricks, 0);
  EXPECT_EQ(count(pages.back().svg, "class=\"ghost\""), 0U);
  EXPECT_EQ(pages.front().file, "step-01.svg");
  EXPECT_TRUE(std::regex_search(pages.front().caption, std::regex("^1\\. (yellow|red) 2x[24] brick \\[[0-9]+\\]$")))
      << pages.front().caption;
  const std::string index = make_instructions_index(p.model, p.plan, pages);
  for (const InstructionPage& page : pages) EXPECT_NE(index.find("src=\"" + page.file + "\""), std::string::npos);
  EXPECT_NE(index.find("x yellow 2x2 brick"), std::string::npos) << "the parts list";
}

}  // namespace
}  // namespace fabplan::view
