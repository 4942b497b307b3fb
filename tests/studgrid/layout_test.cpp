#include "fabplan/studgrid/layout.hpp"

#include <gtest/gtest.h>

#include <optional>
#include <string>

#include "fabplan/core/input_error.hpp"
#include "test_paths.hpp"

namespace fabplan::studgrid {
namespace {

const std::string kData = std::string(fabplan::test_paths::kTestData) + "/ldraw/";
const std::string kExamples = std::string(fabplan::test_paths::kSourceDir) + "/examples/duplo/";

const PartCatalogue& catalogue() {
  static const PartCatalogue c = PartCatalogue::builtin();
  return c;
}

Layout scene_file(const std::string& path) { return make_scene_layout(read_ldraw_file(path), catalogue()); }

// A scene on the 24x24 plate: line 1 is a comment, line 2 the plate, `lines` start at line 3.
std::string on_plate(const std::string& lines) {
  return "0 test scene\n1 71 0 0 0 1 0 0 0 1 0 0 0 1 4268.dat\n" + lines;
}

InputError scene_error(const std::string& text, const std::string& name = "x.ldr") {
  try {
    (void)make_scene_layout(parse_ldraw(text, name), catalogue());
  } catch (const InputError& e) {
    return e;
  }
  ADD_FAILURE() << "expected an InputError for:\n" << text;
  return InputError(name, -1, "no error");
}

void expect_message(const InputError& e, int line, const std::string& text) {
  EXPECT_EQ(e.line(), line) << e.what();
  EXPECT_NE(std::string(e.what()).find(text), std::string::npos) << "message: " << e.what() << "\nwanted: " << text;
}

const Brick& brick_at_line(const Layout& layout, int line) {
  for (const Brick& b : layout.bricks) {
    if (b.line == line) return b;
  }
  ADD_FAILURE() << "no brick at line " << line;
  return layout.bricks.front();
}

TEST(Layout, FootprintExtent) {
  const PartShape& b24 = *catalogue().find("3011.dat");
  EXPECT_EQ(footprint_extent(b24, 0).x, 4);
  EXPECT_EQ(footprint_extent(b24, 0).z, 2);
  EXPECT_EQ(footprint_extent(b24, 1).x, 2);
  EXPECT_EQ(footprint_extent(b24, 1).z, 4);
}

TEST(Layout, HouseGridPoses) {
  const Layout house = scene_file(kExamples + "house.ldr");
  EXPECT_EQ(house.bricks.size(), 26u);
  EXPECT_EQ(house.plate.shape->file, "4268.dat");
  EXPECT_EQ(house.plate.line, 6);
  EXPECT_EQ(house.plate.nx, 24);
  EXPECT_EQ(house.plate.nz, 24);
  // Line 8: 3437 at (-80, -48, -80): X from -120 to -40, the cell centred at -100 is i = 9.
  EXPECT_EQ(brick_at_line(house, 8).pose, (GridPose{9, 9, 0, 0}));
  EXPECT_EQ(brick_at_line(house, 8).colour, 14);
  EXPECT_EQ(brick_at_line(house, 8).id, "8");
  // Line 10: 3011 at (-80, -48, 40), quarter turn: 2 along X (from -120), 4 along Z (from -40).
  const Brick& turned = brick_at_line(house, 10);
  EXPECT_EQ(turned.pose, (GridPose{9, 11, 0, 1}));
  EXPECT_EQ(footprint_extent(*turned.shape, turned.pose.rot).z, 4);
  // Line 42: chimney 3437 at (0, -480, -40), bottom on level 18.
  EXPECT_EQ(brick_at_line(house, 42).pose, (GridPose{11, 10, 18, 0}));
}

TEST(Layout, CaseStudyFilesAreValid) {
  for (const char* name : {"house-scene.ldr", "diamond.ldr", "diamond-scene.ldr"}) {
    SCOPED_TRACE(name);
    EXPECT_NO_THROW((void)scene_file(kExamples + name));
  }
  const Layout diamond = scene_file(kExamples + "diamond.ldr");
  ASSERT_EQ(diamond.bricks.size(), 4u);
  EXPECT_EQ(diamond.bricks[1].pose, (GridPose{10, 11, 2, 0}));
  EXPECT_EQ(diamond.bricks[3].pose, (GridPose{11, 11, 4, 0}));
  EXPECT_EQ(scene_file(kExamples + "house-scene.ldr").bricks.size(), 26u);
}

TEST(Layout, ToLdrawPoseInvertsTheLayout) {
  const LdrawModel model = read_ldraw_file(kExamples + "house.ldr");
  const Layout house = make_scene_layout(model, catalogue());
  for (const Brick& b : house.bricks) {
    const LdrawPart* original = nullptr;
    for (const LdrawPart& p : model.parts) {
      if (p.line == b.line) original = &p;
    }
    ASSERT_NE(original, nullptr);
    const LdrawPose pose = to_ldraw_pose(house.plate, *b.shape, b.pose);
    EXPECT_EQ(pose.position, original->position) << "line " << b.line;
    EXPECT_EQ(pose.matrix, original->matrix) << "line " << b.line;
  }
}

// Every part of a model moved rigidly by a quarter turn k and an offset.
LdrawModel moved(LdrawModel model, const std::array<double, 9>& r, const std::array<double, 3>& offset) {
  for (LdrawPart& p : model.parts) {
    const auto q = p.position;
    for (int row = 0; row < 3; ++row) {
      p.position[row] = r[row * 3] * q[0] + r[row * 3 + 1] * q[1] + r[row * 3 + 2] * q[2] + offset[row];
    }
    std::array<double, 9> m{};
    for (int row = 0; row < 3; ++row) {
      for (int c = 0; c < 3; ++c) {
        for (int k = 0; k < 3; ++k) m[row * 3 + c] += r[row * 3 + k] * p.matrix[k * 3 + c];
      }
    }
    p.matrix = m;
  }
  return model;
}

constexpr std::array<double, 9> kTurn1{0, 0, 1, 0, 1, 0, -1, 0, 0};

TEST(Layout, PlateInAnotherPoseGivesTheSameGrid) {
  const LdrawModel model = read_ldraw_file(kExamples + "house.ldr");
  const Layout house = make_scene_layout(model, catalogue());
  const LdrawModel elsewhere = moved(model, kTurn1, {1000, -24, 520});
  const Layout scene = make_scene_layout(elsewhere, catalogue());
  const Layout goal = make_goal_layout(elsewhere, catalogue(), house.plate);
  ASSERT_EQ(scene.bricks.size(), house.bricks.size());
  ASSERT_EQ(goal.bricks.size(), house.bricks.size());
  EXPECT_EQ(goal.plate.position, house.plate.position);  // the goal's plate is the scene's
  for (std::size_t k = 0; k < house.bricks.size(); ++k) {
    EXPECT_EQ(scene.bricks[k].pose, house.bricks[k].pose) << house.bricks[k].line;
    EXPECT_EQ(goal.bricks[k].pose, house.bricks[k].pose) << house.bricks[k].line;
    // ... and back into the moved file's frame.
    const LdrawPose pose = to_ldraw_pose(scene.plate, *scene.bricks[k].shape, scene.bricks[k].pose);
    EXPECT_EQ(pose.position, elsewhere.parts[k + 1].position);
    EXPECT_EQ(pose.matrix, elsewhere.parts[k + 1].matrix);
  }
}

TEST(Layout, SampleWallsAgree) {
  const Layout clean = scene_file(kData + "duplo_wall_on_baseplate.ldr");
  const Layout noisy = scene_file(kData + "duplo_wall_editor_style.ldr");
  ASSERT_EQ(clean.bricks.size(), 12u);
  ASSERT_EQ(noisy.bricks.size(), clean.bricks.size());
  for (std::size_t k = 0; k < clean.bricks.size(); ++k) {
    EXPECT_EQ(noisy.bricks[k].pose, clean.bricks[k].pose) << k;
    EXPECT_EQ(noisy.bricks[k].shape, clean.bricks[k].shape) << k;
  }
  // 3011 at (80, -96, 0) with a half turn: stored as rot 0 (a 2x4 repeats every half turn).
  EXPECT_EQ(brick_at_line(clean, 15).pose, (GridPose{12, 11, 2, 0}));
  // 3011 at (-360, -48, 200), quarter turn: i = 2, j = 15.
  EXPECT_EQ(brick_at_line(clean, 22).pose, (GridPose{2, 15, 0, 1}));
  // 87084 (2x3) at (300, -48, 280).
  EXPECT_EQ(brick_at_line(clean, 23).pose, (GridPose{18, 18, 0, 0}));
}

TEST(Layout, MpdCornerOn12x16Plate) {
  const Layout corner = scene_file(kData + "duplo_corner.mpd");
  EXPECT_EQ(corner.plate.shape->file, "6851.dat");
  EXPECT_EQ(corner.plate.nx, 16);
  EXPECT_EQ(corner.plate.nz, 12);
  ASSERT_EQ(corner.bricks.size(), 5u);
  const auto& b = corner.bricks;
  EXPECT_EQ(b[0].id, "11/6");
  EXPECT_EQ(b[0].pose, (GridPose{4, 1, 0, 0}));
  EXPECT_EQ(b[1].pose, (GridPose{4, 1, 2, 0}));
  EXPECT_EQ(b[2].id, "13/6");
  EXPECT_EQ(b[2].colour, 4);
  EXPECT_EQ(b[2].pose, (GridPose{10, 5, 0, 1}));
  EXPECT_EQ(b[3].pose, (GridPose{10, 5, 2, 1}));
  EXPECT_EQ(b[4].shape->kind, PartKind::kPlate);
  EXPECT_EQ(b[4].pose, (GridPose{4, 1, 4, 0}));
}

TEST(Layout, LeocadTutorialIsNotDuplo) {
  try {
    (void)scene_file(kData + "leocad_tutorial1.ldr");
    FAIL();
  } catch (const InputError& e) {
    // LEGO System parts: unknown to the DUPLO table, or known to it as not on the DUPLO grid.
    expect_message(e, 2, "leocad_tutorial1.ldr:2: ");
    EXPECT_NE(std::string(e.what()).find("3710.dat"), std::string::npos) << e.what();
    EXPECT_GT(e.problems().size(), 1u) << "every bad part is named";
  }
}

TEST(Layout, TowerHasNoBasePlate) {
  try {
    (void)scene_file(kData + "duplo_tower_2x2.ldr");
    FAIL();
  } catch (const InputError& e) {
    expect_message(e, 0, "duplo_tower_2x2.ldr: no base plate (4268.dat, 6475.dat, 6851.dat or 31043.dat)");
  }
}

TEST(Layout, GoalWithoutPlateIsCentred) {
  const Layout house = scene_file(kExamples + "house.ldr");
  const LdrawModel tower = read_ldraw_file(kData + "duplo_tower_2x2.ldr");
  const Layout goal = make_goal_layout(tower, catalogue(), house.plate);
  ASSERT_EQ(goal.bricks.size(), 4u);
  for (int k = 0; k < 4; ++k) EXPECT_EQ(goal.bricks[k].pose, (GridPose{11, 11, 2 * k, 0}));
  EXPECT_EQ(goal.bricks[0].line, 6);
  EXPECT_EQ(goal.bricks[0].file, kData + "duplo_tower_2x2.ldr");
  EXPECT_EQ(goal.plate.shape, house.plate.shape);

  const Layout at = make_goal_layout(tower, catalogue(), house.plate, std::array<int, 2>{3, -1});
  EXPECT_EQ(at.bricks[3].pose, (GridPose{3, -1, 6, 0}));

  // Odd width (3 cells) on 24 cells: floor((24 - 3) / 2) = 10; arbitrary grid offset and height.
  const std::string odd =
      "0 odd\n"
      "1 4 7 -200 3 1 0 0 0 1 0 0 0 1 87084.dat\n"
      "1 4 -13 -248 -37 1 0 0 0 1 0 0 0 1 3437.dat\n";
  const Layout g = make_goal_layout(parse_ldraw(odd, "odd.ldr"), catalogue(), house.plate);
  EXPECT_EQ(g.bricks[0].pose, (GridPose{10, 11, 0, 0}));
  EXPECT_EQ(g.bricks[1].pose, (GridPose{10, 10, 2, 0}));
}

// Placed off the plate, or over a corner cell that has no stud, the goal's bottom brick could never
// go in: that is bad input, named, not a search that finds no order.
TEST(Layout, GoalWithoutPlateMustStandOnTheScenesStuds) {
  const Layout house = scene_file(kExamples + "house.ldr");
  const LdrawModel tower = read_ldraw_file(kData + "duplo_tower_2x2.ldr");
  EXPECT_NO_THROW((void)make_goal_layout(tower, catalogue(), house.plate, std::array<int, 2>{22, 22}));
  for (const auto& [at, cells] : {std::pair(std::array<int, 2>{23, 23}, std::string("cells 23..24, 23..24")),
                                  std::pair(std::array<int, 2>{24, 0}, std::string("cells 24..25, 0..1")),
                                  std::pair(std::array<int, 2>{-2, 5}, std::string("cells -2..-1, 5..6"))}) {
    try {
      (void)make_goal_layout(tower, catalogue(), house.plate, at);
      ADD_FAILURE() << at[0] << "," << at[1];
    } catch (const InputError& e) {
      EXPECT_EQ(e.line(), 6);
      EXPECT_NE(std::string(e.what()).find("part 3437.dat stands on no stud of the scene's 24x24 plate with the goal "
                                           "placed by --at " +
                                           std::to_string(at[0]) + "," + std::to_string(at[1]) + " (its " + cells),
                std::string::npos)
          << e.what();
    }
  }
}

// --at places a goal without a plate; given for one with a plate, it would be ignored.
TEST(Layout, AtIsRefusedForAGoalWithItsOwnPlate) {
  const Layout house = scene_file(kExamples + "house.ldr");
  const LdrawModel goal = read_ldraw_file(kExamples + "house.ldr");
  try {
    (void)make_goal_layout(goal, catalogue(), house.plate, std::array<int, 2>{3, 3});
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.line(), 6);
    EXPECT_NE(std::string(e.what()).find("--at 3,3 places a goal without a base plate; this goal has one (4268.dat)"),
              std::string::npos)
        << e.what();
  }
}

TEST(Layout, GoalWithoutPlateMustShareOneGrid) {
  const Layout house = scene_file(kExamples + "house.ldr");
  const std::string text =
      "0 x\n"
      "1 4 0 -48 0 1 0 0 0 1 0 0 0 1 3437.dat\n"
      "1 4 20 -96 0 1 0 0 0 1 0 0 0 1 3437.dat\n";
  try {
    (void)make_goal_layout(parse_ldraw(text, "g.ldr"), catalogue(), house.plate);
    FAIL();
  } catch (const InputError& e) {
    expect_message(e, 3, "g.ldr:3: part 3437.dat is off the stud grid (X is 20 LDU from a stud position)");
  }
}

TEST(Layout, GoalPlateMustMatch) {
  const Layout house = scene_file(kExamples + "house.ldr");
  const std::string goal = "0 g\n\n1 71 0 0 0 1 0 0 0 1 0 0 0 1 6475.dat\n1 4 -60 -48 -20 1 0 0 0 1 0 0 0 1 3437.dat\n";
  try {
    (void)make_goal_layout(parse_ldraw(goal, "g.ldr"), catalogue(), house.plate);
    FAIL();
  } catch (const InputError& e) {
    expect_message(e, 3, "g.ldr:3: the goal's base plate 6475.dat");
    expect_message(e, 3, "differs from the scene's base plate 4268.dat");
  }
  // The alias of the same plate part is fine (31459 is 3011 under another number).
  const std::string same = "0 g\n1 71 0 0 0 1 0 0 0 1 0 0 0 1 4268.dat\n1 4 -40 -48 0 1 0 0 0 1 0 0 0 1 31459.dat\n";
  const Layout g = make_goal_layout(parse_ldraw(same, "g.ldr"), catalogue(), house.plate);
  EXPECT_EQ(g.bricks[0].shape->canonical, "3011.dat");
}

TEST(Layout, Tilted) {
  const InputError e = scene_error(on_plate("1 14 0 -48 0 0.7071 0 0.7071 0 1 0 -0.7071 0 0.7071 3437.dat\n"));
  expect_message(e, 3, "x.ldr:3: part 3437.dat is tilted: its matrix is not a quarter turn about the vertical");
  // Upside down is a tilt too (determinant +1).
  expect_message(scene_error(on_plate("0\n1 14 0 -48 0 1 0 0 0 -1 0 0 0 -1 3437.dat\n")), 4, "is tilted");
}

TEST(Layout, Mirrored) {
  const InputError e = scene_error(on_plate("1 14 0 -48 0 -1 0 0 0 1 0 0 0 1 3437.dat\n"));
  expect_message(e, 3, "x.ldr:3: part 3437.dat is mirrored");
}

TEST(Layout, OffGrid) {
  expect_message(scene_error(on_plate("1 14 13 -48 0 1 0 0 0 1 0 0 0 1 3437.dat\n")), 3,
                 "x.ldr:3: part 3437.dat is off the stud grid (X is 13 LDU from a stud position)");
  expect_message(scene_error(on_plate("1 14 0 -48 -30 1 0 0 0 1 0 0 0 1 3437.dat\n")), 3,
                 "(Z is 10 LDU from a stud position)");
  expect_message(scene_error(on_plate("1 14 0 -53 0 1 0 0 0 1 0 0 0 1 3437.dat\n")), 3, "(Y is 5 LDU from a level)");
  // Small noise is accepted.
  EXPECT_NO_THROW((void)make_scene_layout(parse_ldraw(on_plate("1 14 1.5 -48 0 1 0 0 0 1 0 0 0 1 3437.dat\n"), "x.ldr"),
                                          catalogue()));
}

TEST(Layout, BelowThePlate) {
  expect_message(scene_error(on_plate("1 14 0 0 0 1 0 0 0 1 0 0 0 1 3437.dat\n")), 3, "is below the base plate");
}

TEST(Layout, Overlapping) {
  const InputError e =
      scene_error(on_plate("1 14 -80 -48 -80 1 0 0 0 1 0 0 0 1 3437.dat\n"
                           "1 14 -40 -48 -80 1 0 0 0 1 0 0 0 1 3011.dat\n"));
  expect_message(e, 4, "x.ldr:4: part 3011.dat overlaps part at line 3 (cell 9,9 level 0)");
  // Bricks overlap in their upper level too.
  expect_message(scene_error(on_plate("1 14 0 -48 0 1 0 0 0 1 0 0 0 1 3437.dat\n"
                                      "1 14 0 -96 0 1 0 0 0 1 0 0 0 1 3437.dat\n"
                                      "1 14 0 -48 0 1 0 0 0 1 0 0 0 1 40666.dat\n")),
                 5, "overlaps part at line 3 (cell 11,11 level 1)");
}

TEST(Layout, Floating) {
  const InputError e =
      scene_error(on_plate("1 14 0 -48 0 1 0 0 0 1 0 0 0 1 3437.dat\n"
                           "1 14 200 -96 0 1 0 0 0 1 0 0 0 1 3437.dat\n"));
  expect_message(e, 4, "x.ldr:4: part 3437.dat floats: it is not connected to the base plate through other parts");
  // On the 24x24 plate's studless corner only: not connected.
  expect_message(scene_error(on_plate("1 14 -480 -48 -480 1 0 0 0 1 0 0 0 1 3437.dat\n")), 3, "floats");
  // Hanging over the edge but on studs: fine, and a brick beside it held from above.
  EXPECT_NO_THROW((void)make_scene_layout(parse_ldraw(on_plate("1 14 -480 -48 0 1 0 0 0 1 0 0 0 1 3437.dat\n"
                                                               "1 14 -520 -96 0 1 0 0 0 1 0 0 0 1 3011.dat\n"
                                                               "1 14 -600 -48 0 1 0 0 0 1 0 0 0 1 3437.dat\n"),
                                                      "x.ldr"),
                                          catalogue()));
}

TEST(Layout, UnknownPart) {
  expect_message(
      scene_error(on_plate("0\n0\n0\n0\n0\n0\n1 14 0 -48 0 1 0 0 0 1 0 0 0 1 99999z.dat\n")), 9,
      "x.ldr:9: unknown part 99999z.dat (not in the DUPLO part catalogue); --skip-parts unknown leaves such parts out");
}

// A part the table knows but cannot build is named for what it is, with its title.
TEST(Layout, KnownPartThatIsNotABrick) {
  const std::optional<std::string> title = catalogue().known_title("3001.dat");
  ASSERT_TRUE(title.has_value());
  ASSERT_EQ(catalogue().find("3001.dat"), nullptr);
  expect_message(
      scene_error(on_plate("1 14 0 -48 0 1 0 0 0 1 0 0 0 1 3001.dat\n")), 3,
      "x.ldr:3: 3001.dat " + *title + " is not a brick on the stud grid; --skip-parts unknown leaves such parts out");
}

TEST(Layout, BasePlateCount) {
  expect_message(scene_error("0 x\n1 14 0 -48 0 1 0 0 0 1 0 0 0 1 3437.dat\n"), 0,
                 "x.ldr: no base plate (4268.dat, 6475.dat, 6851.dat or 31043.dat)");
  expect_message(scene_error("1 71 0 0 0 1 0 0 0 1 0 0 0 -1 4268.dat\n"), 1, "base plate 4268.dat is mirrored");
}

TEST(Layout, PlateStuds) {
  const Layout house = scene_file(kExamples + "house.ldr");
  EXPECT_FALSE(house.plate.has_stud(0, 0));
  EXPECT_FALSE(house.plate.has_stud(23, 0));
  EXPECT_FALSE(house.plate.has_stud(0, 23));
  EXPECT_FALSE(house.plate.has_stud(23, 23));
  EXPECT_TRUE(house.plate.has_stud(1, 0));
  EXPECT_FALSE(house.plate.has_stud(24, 5));
  EXPECT_FALSE(house.plate.has_stud(-1, 5));
  const Layout corner = scene_file(kData + "duplo_corner.mpd");
  EXPECT_FALSE(corner.plate.has_stud(0, 0));
  EXPECT_FALSE(corner.plate.has_stud(15, 11));
  EXPECT_TRUE(corner.plate.has_stud(14, 11));
  EXPECT_FALSE(corner.plate.has_stud(15, 12));
}

}  // namespace
}  // namespace fabplan::studgrid
