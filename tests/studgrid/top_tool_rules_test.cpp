// The top tool's strips on hand-made boxes: which strips it may hold a part by, in what order, which
// it presses, and the room its body needs (studgrid/grip_rules.hpp).

#include <gtest/gtest.h>

#include <set>
#include <utility>
#include <vector>

#include "fabplan/studgrid/grip_rules.hpp"

namespace fabplan::studgrid {
namespace {

// The System cells' tool: two studs, a body 16 mm along its strip and 8 mm across it.
FingerGeometry system_tool(double across_mm = 8.0) {
  FingerGeometry tool;
  tool.tool = GripTool::kTopPress;
  tool.band_cells = 2;
  tool.strip_cells = 0;
  tool.body_along_mm = 16.0;
  tool.body_across_mm = across_mm;
  tool.family = &system_family();
  return tool;
}

std::vector<std::pair<int, int>> strips(const FingerGeometry& tool, const Box& box, int axis) {
  std::vector<std::pair<int, int>> out;
  for_each_strip(tool, box, axis, [&](PressStrip s) {
    out.emplace_back(s.edge, s.offset);
    return false;
  });
  return out;
}

// A brick of 2x4 studs along x at cell 10,10 on the plate, three plate levels high.
const Box kBrick2x4{10, 10, 4, 2, 0, 3};

TEST(TopToolRules, StripsRunAlongEitherEdgeEndsFirst) {
  const FingerGeometry tool = system_tool();
  using Strips = std::vector<std::pair<int, int>>;
  EXPECT_EQ(strips(tool, kBrick2x4, 0), (Strips{{0, 0}, {0, 2}, {0, 1}, {1, 0}, {1, 2}, {1, 1}}));
  EXPECT_EQ(strips(tool, kBrick2x4, 1), (Strips{{0, 0}, {1, 0}}));  // the two short edges, whole
  const Box brick1x4{10, 10, 1, 4, 0, 3};                           // one stud across: one edge
  EXPECT_EQ(strips(tool, brick1x4, 1), (Strips{{0, 0}, {0, 2}, {0, 1}}));
  EXPECT_TRUE(strips(tool, brick1x4, 0).empty()) << "no strip of one stud across a 1x4";
  const Box brick1x1{10, 10, 1, 1, 0, 3};
  EXPECT_EQ(strips(tool, brick1x1, 0), (Strips{{0, 0}})) << "a 1x1 is held by its one stud";
}

TEST(TopToolRules, StripCellsLieOnTheEdge) {
  const FingerGeometry tool = system_tool();
  const Box low = strip_cells(tool, kBrick2x4, 0, PressStrip{0, 2});
  EXPECT_EQ(std::make_pair(low.i, low.j), std::make_pair(12, 10));
  EXPECT_EQ(std::make_pair(low.ex, low.ez), std::make_pair(2, 1));
  const Box across = strip_cells(tool, kBrick2x4, 1, PressStrip{1, 0});
  EXPECT_EQ(std::make_pair(across.i, across.j), std::make_pair(13, 10));
  EXPECT_EQ(std::make_pair(across.ex, across.ez), std::make_pair(1, 2));
}

TEST(TopToolRules, PressesAWhollySupportedStripElseTheBestElseNone) {
  const FingerGeometry tool = system_tool();
  const auto always = [](PressStrip) { return true; };
  // Support under the high-x half only: the first wholly supported strip along x is at offset 2.
  const auto high_half = [](int i, int) { return i >= 12; };
  EXPECT_EQ(best_press_strip(tool, kBrick2x4, 0, high_half, always), (PressStrip{0, 2}));
  // Support under one corner stud: the strips with it; the first of them in the planner's order.
  const auto corner = [](int i, int j) { return i == 13 && j == 11; };
  EXPECT_EQ(best_press_strip(tool, kBrick2x4, 0, corner, always), (PressStrip{1, 2}));
  EXPECT_EQ(best_press_strip(tool, kBrick2x4, 1, corner, always), (PressStrip{1, 0}));
  // Nothing under the edges (a 4x4 plate on a post under its middle): no strip.
  const Box plate4x4{10, 10, 4, 4, 3, 1};
  const auto middle = [](int i, int j) { return i >= 11 && i <= 12 && j >= 11 && j <= 12; };
  for (int axis = 0; axis < 2; ++axis) EXPECT_FALSE(best_press_strip(tool, plate4x4, axis, middle, always));
  // A strip without room for the body is passed over.
  const auto not_low_edge = [](PressStrip s) { return s.edge == 1; };
  EXPECT_EQ(best_press_strip(tool, kBrick2x4, 0, high_half, not_low_edge), (PressStrip{1, 2}));
}

TEST(TopToolRules, TheBodyNeedsRoomBesideTheStripWhereItReachesPast) {
  OccupancyGrid grid(48, 48);
  grid.add(kBrick2x4);
  // A taller neighbour along the brick's low-z side.
  grid.add(Box{10, 9, 4, 1, 0, 6});
  const FingerGeometry slim = system_tool(8.0);  // as wide as a stud: over the strip only
  EXPECT_TRUE(tool_body_clear(grid, slim, kBrick2x4, 0, PressStrip{0, 0}));
  const FingerGeometry wide = system_tool(16.0);  // half a stud past the edge on both sides
  EXPECT_FALSE(tool_body_clear(grid, wide, kBrick2x4, 0, PressStrip{0, 0}));
  EXPECT_TRUE(tool_body_clear(grid, wide, kBrick2x4, 0, PressStrip{1, 0})) << "the high edge has room";
  EXPECT_TRUE(fingers_fit(grid, wide, kBrick2x4, 0));
  // A neighbour no taller than the brick leaves room above it.
  OccupancyGrid low(48, 48);
  low.add(kBrick2x4);
  low.add(Box{10, 9, 4, 1, 0, 3});
  EXPECT_TRUE(tool_body_clear(low, wide, kBrick2x4, 0, PressStrip{0, 0}));
}

}  // namespace
}  // namespace fabplan::studgrid
