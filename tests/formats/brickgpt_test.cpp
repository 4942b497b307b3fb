// The BrickGPT reader: "HxW (x,y,z)" as BrickGPT's Brick class reads it (src/brickgpt/data/
// brick_structure.py at commit 83ca526: H along x, W along y, z the layer from 0), every bad line
// named at once, and the sample car collision-free and stud-connected on its base plate.

#include "fabplan/formats/brickgpt.hpp"

#include <gtest/gtest.h>

#include "fabplan/core/input_error.hpp"
#include "fabplan/io/file_read.hpp"
#include "structure_check.hpp"
#include "test_paths.hpp"

namespace fabplan::formats {
namespace {

const std::string kCar = std::string(test_paths::kTestData) + "/brickgpt/car_test.txt";

TEST(BrickGpt, ReadsSizePositionAndLayer) {
  const auto bricks = parse_brickgpt("2x1 (7,14,0)\n\n1x4 (4,16,1)\r\n", "b.txt");
  ASSERT_EQ(bricks.size(), 2U);
  EXPECT_EQ(bricks[0].h, 2);
  EXPECT_EQ(bricks[0].w, 1);
  EXPECT_EQ(bricks[0].x, 7);
  EXPECT_EQ(bricks[0].y, 14);
  EXPECT_EQ(bricks[0].z, 0);
  EXPECT_EQ(bricks[1].line, 3);
  EXPECT_EQ(bricks[1].z, 1);
}

TEST(BrickGpt, EveryBadLineIsNamedWithItsReason) {
  try {
    (void)parse_brickgpt("2x4 (0,0,0)\n3x5 (1,1,1)\nhello\n2x4 (1,2)\n2x4 (-1,0,0)\n", "b.txt");
    FAIL() << "read";
  } catch (const InputError& e) {
    ASSERT_EQ(e.total(), 4U) << e.what();
    EXPECT_EQ(e.problems()[0].line, 2);
    EXPECT_NE(e.problems()[0].reason.find("no LEGO System brick is 3x5"), std::string::npos);
    EXPECT_EQ(e.problems()[1].line, 3);
    EXPECT_NE(e.problems()[1].reason.find("expected a brick as HxW (x,y,z)"), std::string::npos);
    EXPECT_EQ(e.problems()[2].line, 4);
    EXPECT_EQ(e.problems()[3].line, 5);
  }
}

TEST(BrickGpt, EmptyTextIsRefused) { EXPECT_THROW((void)parse_brickgpt("\n \n", "b.txt"), InputError); }

TEST(BrickGpt, TheStructureIsCentredOnTheSmallestPlateThatHoldsIt) {
  const auto bricks = parse_brickgpt("2x4 (0,0,0)\n1x2 (1,3,1)\n", "b.txt");
  const StudStructure s = brickgpt_structure(bricks, "b.txt");
  EXPECT_EQ(s.plate_studs, 16);
  ASSERT_EQ(s.bricks.size(), 2U);
  // The bounding box is 2 x 5 studs: corner at ((16 - 2) / 2, (16 - 5) / 2) = (7, 5).
  EXPECT_EQ(s.bricks[0].x, 7);
  EXPECT_EQ(s.bricks[0].y, 5);
  EXPECT_EQ(s.bricks[0].size_x, 2);
  EXPECT_EQ(s.bricks[0].size_y, 4);
  EXPECT_EQ(s.bricks[0].level, 1);
  EXPECT_EQ(s.bricks[1].x, 8);
  EXPECT_EQ(s.bricks[1].y, 8);
  EXPECT_EQ(s.bricks[1].level, 2);
  EXPECT_THROW((void)brickgpt_structure(parse_brickgpt("1x2 (0,0,0)\n1x2 (60,0,0)\n", "b.txt"), "b.txt"), InputError);
}

TEST(BrickGpt, TheSampleCarIsCollisionFreeAndStudConnected) {
  const auto bricks = parse_brickgpt(io::read_input_file(kCar), kCar);
  EXPECT_EQ(bricks.size(), 99U);
  const StudStructure s = brickgpt_structure(bricks, kCar);
  EXPECT_EQ(s.plate_studs, 32);
  const test::CheckResult c = test::check_structure(s);
  EXPECT_TRUE(c.collisions.empty()) << c.collisions.front();
  EXPECT_TRUE(c.unreached.empty()) << c.unreached.front();
  EXPECT_TRUE(c.off_plate.empty());
}

TEST(BrickGpt, LdrawPlacesEachBrickAsBrickGptsOwnWriterDoes) {
  // BrickGPT's to_ldr puts a brick's centre at ((x + h / 2) 20, (y + w / 2) 20); here the grid
  // is shifted by the centring and the plate's centre is the origin, so only differences between
  // bricks compare: 2x1 (7,14,0) and 2x2 (7,12,0) of the car, 40 LDU apart along z... centre
  // z 14.5 vs 13 studs: 30 LDU; same x centre (8 studs).
  const std::string l = brickgpt_ldraw("2x1 (7,14,0)\n2x2 (7,12,0)\n", "c.txt");
  EXPECT_NE(l.find("\n1 71 0 0 0 1 0 0 0 1 0 0 0 1 3867.dat\n"), std::string::npos) << l;
  // Bounding box 2 x 3 from (7, 12): corner moves to (7, 6) on the 16 plate; the 2x1 spans
  // x 7..8, y 8: centre (8, 8.5) studs -> (0, 10) LDU; the 2x2 centre (8, 7) -> (0, -20).
  EXPECT_NE(l.find("\n1 4 0 -24 10 1 0 0 0 1 0 0 0 1 3004.dat\n"), std::string::npos) << l;
  EXPECT_NE(l.find("\n1 15 0 -24 -20 1 0 0 0 1 0 0 0 1 3003.dat\n"), std::string::npos) << l;
  EXPECT_NE(l.find("MIT licence"), std::string::npos);
}

}  // namespace
}  // namespace fabplan::formats
