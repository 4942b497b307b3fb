// LDraw files as editors write them (issue 19): packed MPDs, every bad line named at once,
// several base plates, empty goals, parts that are not bricks and SkipParts. Each test reads small
// LDraw texts through the real reader and layout.

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <optional>
#include <string>
#include <vector>

#include "fabplan/core/input_error.hpp"
#include "fabplan/studgrid/catalogue.hpp"
#include "fabplan/studgrid/layout.hpp"
#include "fabplan/studgrid/ldraw.hpp"

namespace fabplan::studgrid {
namespace {

const PartCatalogue& catalogue() {
  static const PartCatalogue c = PartCatalogue::builtin();
  return c;
}

// A part line: colour, position, identity matrix unless given, file.
std::string part_line(int colour, double x, double y, double z, const std::string& file,
                      const std::string& matrix = "1 0 0 0 1 0 0 0 1") {
  auto num = [](double v) {
    std::string s = std::to_string(v);
    s.erase(s.find_last_not_of('0') + 1);
    if (s.back() == '.') s.pop_back();
    return s;
  };
  return "1 " + std::to_string(colour) + " " + num(x) + " " + num(y) + " " + num(z) + " " + matrix + " " + file + "\n";
}

LdrawReadOptions keep_going() {
  LdrawReadOptions o;
  o.keep_going = true;
  return o;
}

template <typename Make>
InputError error_of(Make&& make) {
  try {
    make();
  } catch (const InputError& e) {
    return e;
  }
  ADD_FAILURE() << "expected an InputError";
  return InputError("none", -1, "no error");
}

std::vector<int> lines_of(const InputError& e) {
  std::vector<int> out;
  for (const InputProblem& p : e.problems()) out.push_back(p.line);
  return out;
}

bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

// -- 1. packed MPDs --

// The same small model twice: parts referenced by name, and parts packed into the file as a
// packing editor writes them (parts last, a subpart and primitives inside, one without its
// !LDRAW_ORG line, a submodel named with a space and a backslash, blocks closed by 0 NOFILE).
const std::string kUnpacked = "0 FILE main.ldr\n" + part_line(71, 0, 0, 0, "4268.dat") +
                              part_line(4, 0, -48, 0, "3011.dat") + part_line(16, 0, -96, 0, "tower part.ldr") +
                              "0 NOFILE\n0 FILE tower part.ldr\n" + part_line(1, 0, 0, 0, "3437.dat") +
                              part_line(2, 0, -48, 0, "3437.dat") + "0 NOFILE\n";

const std::string kPacked =
    "0 FILE main.ldr\n0 Author: Stud.io\n" + part_line(71, 0, 0, 0, "4268.dat") + part_line(4, 0, -48, 0, "3011.dat") +
    part_line(16, 0, -96, 0, "Sub\\Tower Part.ldr") + "0 NOFILE\n" +
    "0 FILE 3011.dat\n0 Duplo Brick  2 x  4\n0 Name: 3011.dat\n0 !LDRAW_ORG Part UPDATE 2004-03\n" +
    part_line(16, 0, 0, 0, "stud.dat") + "4 16 -80 0 -40 80 0 -40 80 0 40 -80 0 40\n0 NOFILE\n" +
    "0 FILE sub/tower part.ldr\n" + part_line(1, 0, 0, 0, "3437.DAT") + part_line(2, 0, -48, 0, "3437.dat") +
    "0 NOFILE\n" + "0 FILE 3437.dat\n0 Duplo Brick  2 x  2\n" + part_line(16, 0, 0, 0, "s\\3437s01.dat") +
    part_line(16, 10, 0, 0, "4-4cyli.dat") + "0 NOFILE\n" + "0 FILE s\\3437s01.dat\n0 !LDRAW_ORG Subpart\n" +
    part_line(16, 0, 0, 0, "box5.dat") + "0 NOFILE\n" + "0 FILE 4268.dat\n0 !LDRAW_ORG Unofficial_Part\n" +
    part_line(16, 0, 0, 0, "stud.dat") + "0 NOFILE\n" + "0 FILE 4-4cyli.dat\n0 !LDRAW_ORG Primitive\n" +
    "2 24 1 0 0 0 0 1\n";

TEST(EditorFiles, PackedMpdYieldsTheSamePartsAsUnpacked) {
  const LdrawModel unpacked = parse_ldraw(kUnpacked, "unpacked.mpd");
  const LdrawModel packed = parse_ldraw(kPacked, "packed.mpd");
  ASSERT_EQ(unpacked.parts.size(), 4u);
  ASSERT_EQ(packed.parts.size(), unpacked.parts.size());
  for (std::size_t k = 0; k < packed.parts.size(); ++k) {
    EXPECT_EQ(packed.parts[k].part, unpacked.parts[k].part) << k;
    EXPECT_EQ(packed.parts[k].colour, unpacked.parts[k].colour) << k;
    EXPECT_EQ(packed.parts[k].position, unpacked.parts[k].position) << k;
    EXPECT_EQ(packed.parts[k].matrix, unpacked.parts[k].matrix) << k;
  }
  EXPECT_EQ(packed.parts[1].part, "3011.dat");
  EXPECT_EQ(unpacked.parts[2].id, "4/2");  // a part inside the submodel keeps its chain of lines
  EXPECT_EQ(packed.parts[2].id, "5/2");
  // And it plans as the same layout.
  const Layout a = make_scene_layout(unpacked, catalogue());
  const Layout b = make_scene_layout(packed, catalogue());
  ASSERT_EQ(a.bricks.size(), 3u);
  ASSERT_EQ(b.bricks.size(), a.bricks.size());
  for (std::size_t k = 0; k < a.bricks.size(); ++k) {
    EXPECT_EQ(b.bricks[k].shape, a.bricks[k].shape);
    EXPECT_EQ(b.bricks[k].pose, a.bricks[k].pose);
  }
}

TEST(EditorFiles, PackedPartUnknownToTheCatalogueIsAnUnknownPart) {
  const std::string text = "0 FILE main.ldr\n" + part_line(71, 0, 0, 0, "4268.dat") +
                           part_line(4, 0, -48, 0, "myfence.dat") + "0 FILE myfence.dat\n0 My fence\n" +
                           "0 !LDRAW_ORG Unofficial_Part\n" + part_line(16, 0, 0, 0, "stud.dat") +
                           part_line(16, 40, 0, 0, "3437.dat");
  const LdrawModel model = parse_ldraw(text, "fence.mpd");
  ASSERT_EQ(model.parts.size(), 2u);  // its own geometry and the brick inside it are not parts
  EXPECT_EQ(model.parts[1].part, "myfence.dat");
  const InputError e = error_of([&] { (void)make_scene_layout(model, catalogue()); });
  EXPECT_EQ(e.line(), 3);
  EXPECT_TRUE(contains(e.what(), "unknown part myfence.dat")) << e.what();
}

TEST(EditorFiles, EveryHeaderOfAPartMakesItAPart) {
  for (const char* header :
       {"0 !LDRAW_ORG Part UPDATE 2004-01", "0 !LDRAW_ORG Unofficial_Part", "0 LDRAW_ORG Unofficial Part",
        "0 !ldraw_org shortcut", "0 !LDRAW_ORG Unofficial_Subpart", "0 !LDRAW_ORG 48_Primitive",
        "0 !LDRAW_ORG Part Alias", "0 !LDRAW_ORG Unofficial_Shortcut Physical_Colour"}) {
    const std::string text = "0 FILE main.ldr\n" + part_line(4, 0, -48, 0, "myset.dat") + "0 FILE myset.dat\n" +
                             header + "\n" + part_line(16, 0, 0, 0, "3437.dat");
    const LdrawModel model = parse_ldraw(text, "m.mpd");
    ASSERT_EQ(model.parts.size(), 1u) << header;
    EXPECT_EQ(model.parts[0].part, "myset.dat") << header;
  }
}

TEST(EditorFiles, ABlockThatSaysItIsAModelStaysASubmodel) {
  const std::string text = "0 FILE main.ldr\n" + part_line(71, 0, 0, 0, "4268.dat") +
                           part_line(16, 0, -48, 0, "wall.dat") + "0 FILE wall.dat\n0 !LDRAW_ORG Unofficial_Model\n" +
                           part_line(4, 0, 0, 0, "3437.dat");
  const LdrawModel model = parse_ldraw(text, "m.mpd");
  ASSERT_EQ(model.parts.size(), 2u);
  EXPECT_EQ(model.parts[1].part, "3437.dat");
  EXPECT_EQ(model.parts[1].id, "3/3");
  // A block named as a model is one, whatever its header says.
  const std::string ldr = "0 FILE main.ldr\n" + part_line(16, 0, -48, 0, "wall.ldr") +
                          "0 FILE wall.ldr\n0 !LDRAW_ORG Part\n" + part_line(4, 0, 0, 0, "3437.dat");
  const LdrawModel from_ldr = parse_ldraw(ldr, "m.mpd");
  ASSERT_EQ(from_ldr.parts.size(), 1u);
  EXPECT_EQ(from_ldr.parts[0].part, "3437.dat");
}

// -- 2. every problem at once --

// Ten bad lines of mixed kinds (the reader's and the layout's), then a part that floats, which
// is not named: the bad parts below may be why it floats.
const std::string kTenBadLines = "0 ten bad lines\n" + part_line(71, 0, 0, 0, "4268.dat") +              // 2
                                 "1 4 0 -48 0 1 0 0 0 1 0 0 0 3437.dat\n" +                              // 3 short
                                 "7 this is not LDraw\n" +                                               // 4
                                 "1 4 0 -48 abc 1 0 0 0 1 0 0 0 1 3437.dat\n" +                          // 5
                                 part_line(4, 0, -48, 0, "99999z.dat") +                                 // 6
                                 part_line(4, -200, -48, 0, "3437.dat", "0.7 0 0.7 0 1 0 -0.7 0 0.7") +  // 7
                                 part_line(4, -280, -48, 0, "3437.dat", "-1 0 0 0 1 0 0 0 1") +          // 8
                                 part_line(4, -355, -48, -200, "3437.dat") +                             // 9
                                 part_line(4, 200, 24, 200, "3437.dat") +                                // 10
                                 part_line(4, 200, -3168, -200, "3437.dat") +                            // 11
                                 part_line(4, 0, -48, 0, "3437.dat") +                                   // 12 good
                                 part_line(4, 40, -48, 0, "3437.dat") +                                  // 13
                                 part_line(4, 360, -480, 360, "3437.dat");                               // 14

TEST(EditorFiles, TenBadLinesOfMixedKindsAreNamedInOneRun) {
  const LdrawModel model = parse_ldraw(kTenBadLines, "ten.ldr", keep_going());
  EXPECT_EQ(model.problems.count(), 3u);
  const InputError e = error_of([&] { (void)make_scene_layout(model, catalogue()); });
  EXPECT_EQ(lines_of(e), (std::vector<int>{3, 4, 5, 6, 7, 8, 9, 10, 11, 13}));
  EXPECT_EQ(e.total(), 10u);
  const std::string what = e.what();
  EXPECT_EQ(e.file(), "ten.ldr");
  EXPECT_EQ(e.line(), 3);
  EXPECT_EQ(what.rfind("ten.ldr:3: malformed part line: expected 15 fields", 0), 0u) << what;
  for (const char* text :
       {"\n  ten.ldr:4: unrecognised line", "\n  ten.ldr:5: malformed part line: z 'abc'",
        "\n  ten.ldr:6: unknown part 99999z.dat", "\n  ten.ldr:7: part 3437.dat is tilted",
        "\n  ten.ldr:8: part 3437.dat is mirrored", "\n  ten.ldr:9: part 3437.dat is off the stud grid",
        "\n  ten.ldr:10: part 3437.dat is below the base plate", "\n  ten.ldr:11: part 3437.dat stands too high",
        "\n  ten.ldr:13: part 3437.dat overlaps part at line 12", "\n  (10 problems)"}) {
    EXPECT_TRUE(contains(what, text)) << text << "\nin:\n" << what;
  }
  EXPECT_FALSE(contains(what, "floats")) << what;
  EXPECT_EQ(std::count(what.begin(), what.end(), '\n'), 10);
}

TEST(EditorFiles, TheReaderAloneNamesAllItsBadLines) {
  const InputError e = error_of([&] { (void)parse_ldraw(kTenBadLines, "ten.ldr"); });
  EXPECT_EQ(lines_of(e), (std::vector<int>{3, 4, 5}));
}

TEST(EditorFiles, ManyProblemsAreCappedWithACount) {
  std::string text = "0 x\n" + part_line(71, 0, 0, 0, "4268.dat");
  for (int k = 0; k < 30; ++k) text += part_line(4, 0, -48, 0, "nosuch" + std::to_string(k) + ".dat");
  const InputError e = error_of([&] { (void)make_scene_layout(parse_ldraw(text, "x.ldr"), catalogue()); });
  ASSERT_EQ(e.problems().size(), InputProblems::kDefaultCap);
  EXPECT_EQ(e.problems().front().line, 3);
  EXPECT_EQ(e.problems().back().line, 22);
  EXPECT_EQ(e.total(), 30u);
  EXPECT_TRUE(contains(e.what(), "\n  ... and 10 more problems (30 in all)")) << e.what();
}

TEST(EditorFiles, ABadLineInASubmodelUsedTwiceIsNamedOnce) {
  const std::string text = "0 FILE main.ldr\n" + part_line(71, 0, 0, 0, "4268.dat") +
                           part_line(16, 0, -48, 0, "s.ldr") + part_line(16, 200, -48, 0, "s.ldr") + "0 FILE s.ldr\n" +
                           part_line(4, 0, 0, 0, "nosuch.dat") + "1 4 0 0\n";
  const InputError e =
      error_of([&] { (void)make_scene_layout(parse_ldraw(text, "m.mpd", keep_going()), catalogue()); });
  EXPECT_EQ(lines_of(e), (std::vector<int>{6, 7}));
}

TEST(EditorFiles, AFloatingPartAloneIsNamed) {
  const std::string text = "0 x\n" + part_line(71, 0, 0, 0, "4268.dat") + part_line(4, 0, -48, 0, "3437.dat") +
                           part_line(4, 200, -96, 0, "3437.dat") + part_line(4, -200, -96, 0, "3437.dat");
  const InputError e = error_of([&] { (void)make_scene_layout(parse_ldraw(text, "x.ldr"), catalogue()); });
  EXPECT_EQ(lines_of(e), (std::vector<int>{4, 5}));
  EXPECT_TRUE(contains(e.what(), "floats")) << e.what();
}

// -- 3. several base plates --

// Two 24x24 plates side by side along X: one region of 48 by 24 studs.
const std::string kTwoPlates =
    "0 two plates\n" + part_line(71, 0, 0, 0, "4268.dat") + part_line(71, 960, 0, 0, "4268.dat");

TEST(EditorFiles, TwoPlatesSideBySideAreOneRegion) {
  const std::string text = kTwoPlates + part_line(4, 480, -48, 0, "3011.dat");  // across the seam
  const Layout scene = make_scene_layout(parse_ldraw(text, "two.ldr"), catalogue());
  EXPECT_EQ(scene.plate.nx, 48);
  EXPECT_EQ(scene.plate.nz, 24);
  EXPECT_EQ(scene.plate.position, (std::array<double, 3>{480, 0, 0}));
  EXPECT_EQ(scene.plate.line, 2);
  ASSERT_EQ(scene.plate.pieces.size(), 2u);
  EXPECT_EQ(scene.plate.pieces[1].i0, 24);
  EXPECT_EQ(scene.plate.pieces[1].line, 3);
  // Each plate keeps its studless corners.
  for (const auto& [i, j] : std::vector<std::array<int, 2>>{{0, 0}, {23, 0}, {24, 0}, {47, 23}, {23, 23}}) {
    EXPECT_FALSE(scene.plate.has_stud(i, j)) << i << "," << j;
  }
  EXPECT_TRUE(scene.plate.has_stud(23, 1));
  EXPECT_TRUE(scene.plate.has_stud(24, 1));
  EXPECT_FALSE(scene.plate.has_stud(48, 1));
  ASSERT_EQ(scene.bricks.size(), 1u);
  EXPECT_EQ(scene.bricks[0].pose, (GridPose{22, 11, 0, 0}));
  // The grid pose goes back to the same place in the file.
  const LdrawPose back = to_ldraw_pose(scene.plate, *scene.bricks[0].shape, scene.bricks[0].pose);
  EXPECT_EQ(back.position, (std::array<double, 3>{480, -48, 0}));
}

TEST(EditorFiles, OnePlateIsARegionOfOnePiece) {
  const Layout scene =
      make_scene_layout(parse_ldraw("0 x\n" + part_line(71, 100, 0, -40, "4268.dat"), "one.ldr"), catalogue());
  EXPECT_EQ(scene.plate.nx, 24);
  EXPECT_EQ(scene.plate.position, (std::array<double, 3>{100, 0, -40}));
  ASSERT_EQ(scene.plate.pieces.size(), 1u);
  EXPECT_EQ(scene.plate.pieces[0].i0, 0);
  EXPECT_EQ(scene.plate.pieces[0].nx, 24);
}

TEST(EditorFiles, A24x24AndATurned16x24Plate) {
  // 6475 is 24 studs along its X and 16 along Z; turned a quarter, it lies 16 by 24 beside the 4268.
  const std::string text = "0 x\n" + part_line(71, 0, 0, 0, "4268.dat") +
                           part_line(71, 800, 0, 0, "6475.dat", "0 0 1 0 1 0 -1 0 0") +
                           part_line(4, 920, -48, 0, "3437.dat");
  const Layout scene = make_scene_layout(parse_ldraw(text, "x.ldr"), catalogue());
  EXPECT_EQ(scene.plate.nx, 40);
  EXPECT_EQ(scene.plate.nz, 24);
  ASSERT_EQ(scene.plate.pieces.size(), 2u);
  EXPECT_EQ(scene.plate.pieces[1].nx, 16);
  EXPECT_EQ(scene.plate.pieces[1].nz, 24);
  // Each plate's corners are its own.
  EXPECT_EQ(scene.plate.has_stud(24, 0), !catalogue().find("6475.dat")->studless_corners);
  EXPECT_FALSE(scene.plate.has_stud(23, 0));
  EXPECT_TRUE(scene.plate.has_stud(25, 0));
  EXPECT_EQ(scene.bricks.at(0).pose.i, 34);
}

TEST(EditorFiles, PlatesOffOneGridAreRefusedByLine) {
  auto plates_error = [](const std::string& second) {
    return error_of([&] {
      (void)make_scene_layout(parse_ldraw("0 x\n" + part_line(71, 0, 0, 0, "4268.dat") + second, "x.ldr"), catalogue());
    });
  };
  InputError e = plates_error(part_line(71, 970, 0, 0, "4268.dat"));
  EXPECT_EQ(e.line(), 3);
  EXPECT_TRUE(contains(e.what(), "base plate 4268.dat is not on the first base plate's stud grid")) << e.what();
  e = plates_error(part_line(71, 960, -24, 0, "4268.dat"));
  EXPECT_TRUE(contains(e.what(), "x.ldr:3: base plate 4268.dat is not at the height of the first base plate"))
      << e.what();
  e = plates_error(part_line(71, 480, 0, 0, "4268.dat"));
  EXPECT_TRUE(contains(e.what(), "x.ldr:3: base plate 4268.dat overlaps the base plate at line 2")) << e.what();
  e = plates_error(part_line(71, 960, 0, 0, "4268.dat", "0.7 0 0.7 0 1 0 -0.7 0 0.7"));
  EXPECT_TRUE(contains(e.what(), "x.ldr:3: base plate 4268.dat is tilted")) << e.what();
  e = plates_error(part_line(71, 96000, 0, 0, "4268.dat"));
  EXPECT_TRUE(contains(e.what(), "x.ldr:3: base plate 4268.dat lies more than")) << e.what();
}

TEST(EditorFiles, AGoalOnTwoPlatesIsLaidOnTheScenesPlates) {
  const Layout scene = make_scene_layout(parse_ldraw(kTwoPlates, "scene.ldr"), catalogue());
  // The same two plates drawn elsewhere, turned a half turn: the goal's first plate (at 2000)
  // lies on the scene's first, so its second plate (at 2000 - 960, turned) lies on the scene's second.
  const std::string turned = "-1 0 0 0 1 0 0 0 -1";
  const std::string goal = "0 g\n" + part_line(71, 2000, 0, 0, "4268.dat", turned) +
                           part_line(71, 1040, 0, 0, "4268.dat", turned) + part_line(4, 1040, -48, 0, "3437.dat");
  const Layout g = make_goal_layout(parse_ldraw(goal, "g.ldr"), catalogue(), scene.plate);
  ASSERT_EQ(g.bricks.size(), 1u);
  EXPECT_EQ(g.bricks[0].pose, (GridPose{35, 11, 0, 0}));  // the middle of the second plate
  // A goal plate that lies on no scene plate.
  const std::string off = "0 g\n" + part_line(71, 0, 0, 0, "4268.dat") + part_line(71, 0, 0, 960, "4268.dat") +
                          part_line(4, 0, -48, 0, "3437.dat");
  const InputError e = error_of([&] { (void)make_goal_layout(parse_ldraw(off, "g.ldr"), catalogue(), scene.plate); });
  EXPECT_EQ(e.line(), 3);
  EXPECT_TRUE(contains(e.what(), "the goal's base plate 4268.dat lies on no base plate of the scene")) << e.what();
}

TEST(EditorFiles, AGoalWithoutAPlateIsCentredOnTheRegion) {
  const Layout scene = make_scene_layout(parse_ldraw(kTwoPlates, "scene.ldr"), catalogue());
  const Layout g =
      make_goal_layout(parse_ldraw("0 g\n" + part_line(4, 0, -48, 0, "3011.dat"), "g.ldr"), catalogue(), scene.plate);
  ASSERT_EQ(g.bricks.size(), 1u);
  EXPECT_EQ(g.bricks[0].pose, (GridPose{22, 11, 0, 0}));
}

// -- 4. empty goals --

TEST(EditorFiles, AGoalWithNothingToPlaceIsBadInput) {
  const Layout scene = make_scene_layout(parse_ldraw(kTwoPlates, "scene.ldr"), catalogue());
  auto goal_error = [&](const std::string& text, const LayoutOptions& options = {}) {
    return error_of(
        [&] { (void)make_goal_layout(parse_ldraw(text, "g.ldr"), catalogue(), scene.plate, std::nullopt, options); });
  };
  InputError e = goal_error("0 an empty model\n0 Name: g.ldr\n");
  EXPECT_EQ(std::string(e.what()), "g.ldr: the goal file holds no parts");
  e = goal_error("0 g\n" + part_line(71, 0, 0, 0, "4268.dat"));
  EXPECT_EQ(std::string(e.what()), "g.ldr: the goal has nothing to place: it holds only its base plate 4268.dat");
  e = goal_error(kTwoPlates);
  EXPECT_EQ(std::string(e.what()),
            "g.ldr: the goal has nothing to place: it holds only its base plates 4268.dat and 4268.dat");
  LayoutOptions skip_bricks;
  skip_bricks.skip.names = {"3437.dat"};
  e = goal_error("0 g\n" + part_line(4, 0, -48, 0, "3437.dat"), skip_bricks);
  EXPECT_EQ(std::string(e.what()), "g.ldr: the goal has nothing to place: --skip-parts left out all 1 of its parts");
}

// -- 5. parts that are not bricks, and SkipParts --

TEST(EditorFiles, SkipUnknownLeavesOutWhatIsNotABrickAndReportsIt) {
  const std::string text = "0 x\n" + part_line(71, 0, 0, 0, "4268.dat") + part_line(4, 0, -48, 0, "3437.dat") +
                           part_line(4, 200, -48, 0, "99999z.dat") + part_line(4, -200, -48, 0, "3001.dat");
  const InputError e = error_of([&] { (void)make_scene_layout(parse_ldraw(text, "x.ldr"), catalogue()); });
  EXPECT_EQ(lines_of(e), (std::vector<int>{4, 5}));
  LayoutOptions options;
  options.skip.unknown = true;
  const Layout scene = make_scene_layout(parse_ldraw(text, "x.ldr"), catalogue(), options);
  EXPECT_EQ(scene.bricks.size(), 1u);
  ASSERT_EQ(scene.skipped.size(), 2u);
  EXPECT_EQ(scene.skipped[0].line, 4);
  EXPECT_EQ(scene.skipped[0].part, "99999z.dat");
  EXPECT_EQ(scene.skipped[0].title, "unknown part");
  EXPECT_EQ(scene.skipped[1].file, "x.ldr");
  EXPECT_EQ(scene.skipped[1].part, "3001.dat");
  EXPECT_EQ(scene.skipped[1].title, catalogue().known_title("3001.dat").value_or("?"));
}

TEST(EditorFiles, SkipByNameLeavesOutABrickAndWhatStoodOnItFloats) {
  const std::string text = "0 x\n" + part_line(71, 0, 0, 0, "4268.dat") + part_line(4, 0, -48, 0, "3011.dat") +
                           part_line(4, 0, -96, 0, "3437.dat") + part_line(4, 320, -48, 0, "3437.dat");
  LayoutOptions options;
  options.skip.names = {"PARTS\\3011.DAT"};
  const InputError e = error_of([&] { (void)make_scene_layout(parse_ldraw(text, "x.ldr"), catalogue(), options); });
  EXPECT_EQ(lines_of(e), (std::vector<int>{4}));
  EXPECT_TRUE(contains(e.what(), "x.ldr:4: part 3437.dat floats")) << e.what();
  // A goal: the same, and what is skipped is reported.
  const std::string goal = "0 g\n" + part_line(4, 0, -48, 0, "3011.dat") + part_line(4, 320, -48, 0, "3437.dat");
  const Layout scene = make_scene_layout(parse_ldraw(kTwoPlates, "scene.ldr"), catalogue());
  const Layout g = make_goal_layout(parse_ldraw(goal, "g.ldr"), catalogue(), scene.plate, std::nullopt, options);
  ASSERT_EQ(g.bricks.size(), 1u);
  ASSERT_EQ(g.skipped.size(), 1u);
  EXPECT_EQ(g.skipped[0].part, "3011.dat");
  EXPECT_EQ(g.skipped[0].line, 2);
  EXPECT_EQ(g.skipped[0].title, catalogue().find("3011.dat")->title);
}

}  // namespace
}  // namespace fabplan::studgrid
