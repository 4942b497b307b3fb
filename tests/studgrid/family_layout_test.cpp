// A model is read on the grid of its parts' family: LEGO System parts on the System grid (20 LDU
// pitch, 8 LDU levels), DUPLO on DUPLO's; a model that mixes them is bad input.

#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "fabplan/core/input_error.hpp"
#include "fabplan/formats/detect.hpp"
#include "fabplan/io/file_read.hpp"
#include "fabplan/studgrid/layout.hpp"
#include "test_paths.hpp"

namespace fabplan::studgrid {
namespace {

const PartCatalogue& both() {
  static const PartCatalogue c = PartCatalogue::builtin_families();
  return c;
}

// A 2x4 brick on a 48x48 base plate, one brick high (24 LDU) above it, at stud cell (0, 2) of the
// plate's corner: its centre 40 LDU and 60 LDU in from the corner at -480.
constexpr const char* kSystemModel =
    "0 system\n"
    "1 71 0 0 0 1 0 0 0 1 0 0 0 1 4186.dat\n"
    "1 4 -440 -24 -420 1 0 0 0 1 0 0 0 1 3001.dat\n"
    "1 1 -440 -48 -420 1 0 0 0 1 0 0 0 1 3001.dat\n";

TEST(FamilyLayout, SystemModelReadsOnTheSystemGrid) {
  const Layout layout = make_scene_layout(parse_ldraw(kSystemModel, "s.ldr"), both());
  ASSERT_NE(layout.plate.shape, nullptr);
  EXPECT_EQ(layout.plate.shape->family, &system_family());
  EXPECT_EQ(layout.plate.nx, 48);
  ASSERT_EQ(layout.bricks.size(), 2u);
  EXPECT_EQ(layout.bricks[0].pose.i, 0);
  EXPECT_EQ(layout.bricks[0].pose.j, 2);
  EXPECT_EQ(layout.bricks[0].pose.level, 0);
  EXPECT_EQ(layout.bricks[1].pose.level, 3);  // a System brick is three plate levels high
  EXPECT_EQ(model_family(parse_ldraw(kSystemModel, "s.ldr"), both()), &system_family());
  // Back to LDraw where it was read.
  const LdrawPose back = to_ldraw_pose(layout.plate, *layout.bricks[1].shape, layout.bricks[1].pose);
  EXPECT_DOUBLE_EQ(back.position[0], -440.0);
  EXPECT_DOUBLE_EQ(back.position[1], -48.0);
  EXPECT_DOUBLE_EQ(back.position[2], -420.0);
}

// Every APEX-MR task and start layout, converted to LDraw, reads on the System grid: each part
// stud-connected on a 48x48 plate region and written back where it stood.
TEST(FamilyLayout, ApexMrTasksAndSetupsReadOnTheSystemGrid) {
  int files = 0;
  for (const char* folder : {"/apex-mr/assembly_tasks", "/apex-mr/env_setup"}) {
    for (const auto& entry : std::filesystem::directory_iterator(std::string(test_paths::kTestData) + folder)) {
      const std::string path = entry.path().string();
      const auto converted = formats::convert_to_ldraw(io::read_input_file(path), path);
      ASSERT_TRUE(converted) << path;
      const LdrawModel model = parse_ldraw(converted->ldraw, path);
      const Layout layout = make_scene_layout(model, both());
      EXPECT_EQ(layout.plate.shape->family, &system_family()) << path;
      EXPECT_EQ(layout.plate.nx % 48, 0) << path;
      ASSERT_FALSE(layout.bricks.empty()) << path;
      for (const Brick& b : layout.bricks) {
        const LdrawPose back = to_ldraw_pose(layout.plate, *b.shape, b.pose);
        const LdrawPart* part = nullptr;
        for (const LdrawPart& p : model.parts) part = p.line == b.line ? &p : part;
        ASSERT_NE(part, nullptr) << path << ":" << b.line;
        for (int k = 0; k < 3; ++k) EXPECT_NEAR(back.position[k], part->position[k], 1e-6) << path << ":" << b.line;
      }
      ++files;
    }
  }
  EXPECT_EQ(files, 25);  // 13 tasks, 12 start layouts
}

TEST(FamilyLayout, DuploModelStaysDuplo) {
  const std::string text = "0 duplo\n1 71 0 0 0 1 0 0 0 1 0 0 0 1 4268.dat\n1 4 0 -48 0 1 0 0 0 1 0 0 0 1 3437.dat\n";
  EXPECT_EQ(model_family(parse_ldraw(text, "d.ldr"), both()), &duplo_family());
  EXPECT_EQ(make_scene_layout(parse_ldraw(text, "d.ldr"), both()).plate.shape->family, &duplo_family());
}

TEST(FamilyLayout, MixingFamiliesNamesALineOfEach) {
  const std::string text =
      "0 mixed\n1 71 0 0 0 1 0 0 0 1 0 0 0 1 4268.dat\n1 4 0 -48 0 1 0 0 0 1 0 0 0 1 3437.dat\n"
      "1 4 0 -96 0 1 0 0 0 1 0 0 0 1 3001.dat\n";
  for (int pass = 0; pass < 2; ++pass) {
    try {
      if (pass == 0) {
        (void)model_family(parse_ldraw(text, "m.ldr"), both());
      } else {
        (void)make_scene_layout(parse_ldraw(text, "m.ldr"), both());
      }
      ADD_FAILURE() << "a mixed model was read";
    } catch (const InputError& e) {
      EXPECT_EQ(e.line(), 4) << e.what();
      const std::string what = e.what();
      EXPECT_NE(what.find("3001.dat is LEGO System"), std::string::npos) << what;
      EXPECT_NE(what.find("m.ldr:2 (4268.dat) is DUPLO"), std::string::npos) << what;
    }
  }
}

TEST(FamilyLayout, NoBasePlateListsTheModelsFamilysPlates) {
  try {
    (void)make_scene_layout(parse_ldraw("0 t\n1 4 0 -24 0 1 0 0 0 1 0 0 0 1 3001.dat\n", "t.ldr"), both());
    ADD_FAILURE() << "a scene without a base plate was read";
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("4186.dat"), std::string::npos) << what;
    EXPECT_EQ(what.find("4268.dat"), std::string::npos) << what;
  }
}

TEST(FamilyLayout, UnknownPartNamesTheCataloguesFamilies) {
  EXPECT_EQ(PartCatalogue::builtin().family_names(), "DUPLO");
  EXPECT_EQ(both().family_names(), "DUPLO or LEGO System");
  try {
    (void)make_scene_layout(
        parse_ldraw("0 t\n1 71 0 0 0 1 0 0 0 1 0 0 0 1 4186.dat\n1 4 0 -24 0 1 0 0 0 1 0 0 0 1 99999z.dat\n", "t.ldr"),
        both());
    ADD_FAILURE() << "an unknown part was read";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("unknown part 99999z.dat (not in the DUPLO or LEGO System part catalogue)"),
              std::string::npos)
        << e.what();
  }
}

TEST(FamilyLayout, SystemGoalOnADuploPlateIsBadInput) {
  const std::string scene = "0 s\n1 71 0 0 0 1 0 0 0 1 0 0 0 1 4268.dat\n";
  const std::string goal = "0 g\n1 4 0 -24 0 1 0 0 0 1 0 0 0 1 3001.dat\n";
  const Layout s = make_scene_layout(parse_ldraw(scene, "s.ldr"), both());
  try {
    (void)make_goal_layout(parse_ldraw(goal, "g.ldr"), both(), s.plate);
    ADD_FAILURE() << "a System goal was laid on a DUPLO plate";
  } catch (const InputError& e) {
    EXPECT_EQ(e.line(), 2) << e.what();
    EXPECT_NE(std::string(e.what()).find("the goal's parts are LEGO System"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace fabplan::studgrid
