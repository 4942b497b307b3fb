#include "cell/cell_file.hpp"

#include <gtest/gtest.h>

#include "core/input_error.hpp"

namespace fabplan::cell {
namespace {

const char* kTwoRobots = R"({
  "schema": "fabplan.cell/1",
  "robots": [
    { "name": "left", "type": "kr6_r900_sixx", "gripper": { "name": "lg", "max_opening_mm": 80 } },
    { "name": "right", "gripper": { "name": "rg", "finger_strip_cells": 2 } }
  ],
  "feeders": [ { "name": "red-2x4", "part": "3011.dat", "color": 4, "count": 3 },
               { "name": "any", "part": "3437.dat", "color": 14, "count": null } ]
})";

std::string error_of(const std::string& text) {
  try {
    (void)parse_cell(text, "cell.json");
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

TEST(CellFile, ReadsRobotsGrippersAndFeeders) {
  const CellDescription cell = parse_cell(kTwoRobots, "cell.json");
  ASSERT_EQ(cell.manipulators.size(), 4u);
  EXPECT_EQ(cell.manipulators[0].name, "left");
  EXPECT_EQ(cell.manipulators[1].kind, ManipulatorKind::kGripper);
  EXPECT_EQ(cell.manipulators[1].mounted_on, 0);
  EXPECT_EQ(cell.manipulators[3].mounted_on, 2);
  EXPECT_DOUBLE_EQ(cell.grippers[0].max_opening_mm, 80);
  EXPECT_EQ(cell.grippers[1].finger_strip_cells, 2);
  ASSERT_EQ(cell.feeders.size(), 2u);
  EXPECT_EQ(cell.feeders[0].count, std::optional<int>(3));
  EXPECT_FALSE(cell.feeders[1].count);
}

TEST(CellFile, BadValuesNameTheKeyTheValueAndWhy) {
  EXPECT_EQ(error_of(R"({"schema":"fabplan.cell/2","robots":[]})"),
            "cell.json: schema: must be \"fabplan.cell/1\", not \"fabplan.cell/2\"");
  EXPECT_EQ(error_of(R"({"schema":"fabplan.cell/1","robots":[]})"), "cell.json: robots: must be a non-empty list");
  EXPECT_EQ(
      error_of(R"({"schema":"fabplan.cell/1","robots":[{"name":"a","gripper":{"name":"g","max_opening_mm":0}}]})"),
      "cell.json: robots[0].gripper.max_opening_mm: must be a positive number, not 0");
  EXPECT_EQ(error_of(R"({"schema":"fabplan.cell/1","robots":[{"name":"a","gripper":{"name":"a"}}]})"),
            "cell.json: robots[0].gripper.name: the name \"a\" is used twice");
  EXPECT_EQ(error_of(R"({"schema":"fabplan.cell/1","robots":[{"name":"a","grip":{}}]})"),
            "cell.json: robots[0]: unknown key \"grip\"");
  EXPECT_EQ(error_of(R"({"schema":"fabplan.cell/1","robots":[{"name":"a","gripper":{"name":"g","type":"robotiq"}}]})"),
            "cell.json: robots[0].gripper.type: unknown gripper type \"robotiq\" (known: wsg50)");
  EXPECT_EQ(error_of(R"({"schema":"fabplan.cell/1","robots":[{"name":"a","gripper":{"name":"g"}}],
                         "feeders":[{"name":"f","part":"3011.dat","color":4,"count":-1}]})"),
            "cell.json: feeders[0].count: must be a whole number of at least 0, not -1");
  EXPECT_NE(error_of("{\n\"schema\": \n}").find("cell.json:3: not valid JSON"), std::string::npos);
}

}  // namespace
}  // namespace fabplan::cell
