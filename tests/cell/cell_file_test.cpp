#include "fabplan/cell/cell_file.hpp"

#include <gtest/gtest.h>

#include <numbers>

#include "fabplan/core/input_error.hpp"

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
            "cell.json: robots[0].gripper.type: unknown gripper type \"robotiq\" (known: wsg50, insert_twist)");
  EXPECT_EQ(error_of(R"({"schema":"fabplan.cell/1","robots":[{"name":"a","gripper":{"name":"g"}}],
                         "feeders":[{"name":"f","part":"3011.dat","color":4,"count":-1}]})"),
            "cell.json: feeders[0].count: must be a whole number of at least 0, not -1");
  EXPECT_NE(error_of("{\n\"schema\": \n}").find("cell.json:3: not valid JSON"), std::string::npos);
}

TEST(CellFile, FingerSetsAndTheTopTool) {
  const CellDescription cell = parse_cell(R"({"schema": "fabplan.cell/1", "robots": [
      { "name": "a", "gripper": { "name": "ga", "fingers": { "set": "system", "length": 0.08 } } },
      { "name": "b", "gripper": { "name": "gb", "type": "insert_twist",
                                  "tool": { "band_studs": 1, "length": 0.05, "body": [0.01, 0.02, 0.05] } } } ] })",
                                          "cell.json");
  const GripperSpec& jaws = cell.grippers[0];
  EXPECT_EQ(jaws.finger_set, "system");
  EXPECT_FALSE(jaws.top_tool());
  EXPECT_DOUBLE_EQ(jaws.fingers.width, 0.008);  // the set's, scaled to the 8 mm pitch
  EXPECT_DOUBLE_EQ(jaws.fingers.length, 0.08);  // and what the file says over it
  const GripperSpec& top = cell.grippers[1];
  EXPECT_TRUE(top.top_tool());
  EXPECT_EQ(top.top.band_studs, 1);
  EXPECT_DOUBLE_EQ(top.reach_below_tcp(), 0.0);
  // The tool centre point is the tip, `length` out from the mount.
  EXPECT_NEAR(top.tcp().translation().z(), 0.05, 1e-12);
  EXPECT_EQ(
      error_of(R"({"schema":"fabplan.cell/1","robots":[{"name":"a","gripper":{"name":"g","fingers":{"set":"x"}}}]})"),
      "cell.json: robots[0].gripper.fingers.set: unknown finger set \"x\" (known: duplo, system)");
  EXPECT_EQ(error_of(R"({"schema":"fabplan.cell/1","robots":[{"name":"a","gripper":{"name":"g","type":"insert_twist",
                         "max_opening_mm": 50}}]})"),
            "cell.json: robots[0].gripper.max_opening_mm: an insert_twist tool has no jaws");
  EXPECT_EQ(error_of(R"({"schema":"fabplan.cell/1","robots":[{"name":"a","gripper":{"name":"g","tool":{}}}]})"),
            "cell.json: robots[0].gripper.tool: only an insert_twist gripper takes \"tool\"");
  EXPECT_EQ(error_of(R"({"schema":"fabplan.cell/1","robots":[{"name":"a","gripper":{"name":"g","type":"insert_twist",
                         "tool":{"band_studs":0}}}]})"),
            "cell.json: robots[0].gripper.tool.band_studs: must be a whole number of at least 1, not 0");
}

TEST(CellFile, RobotTypesPosesHomesAndOverrides) {
  const CellDescription cell = parse_cell(R"({
    "schema": "fabplan.cell/1",
    "plate": { "xyz": [0.5, 0.1, 0.02], "rpy_deg": [0, 0, 90] },
    "homes": { "up": [0, -90, 90, 0, 0, 0] },
    "overrides": { "lin_speed": 0.1, "approach": 0.04 },
    "robots": [
      { "name": "a", "type": "kr6_r700_sixx", "base": { "xyz": [0, 0, 0.1] }, "home": "up", "speed": 0.5,
        "gripper": { "name": "ga", "mount": { "rpy_deg": [0, 0, 45] }, "fingers": { "length": 0.05 } } },
      { "name": "b", "type": "ur5", "home": [0, -90, 0, -90, 0, 0], "gripper": { "name": "gb" } }
    ] })",
                                          "cell.json");
  ASSERT_EQ(cell.robots.size(), 2u);
  EXPECT_EQ(cell.robots[0].model.type, "kr6_r700_sixx");
  EXPECT_EQ(cell.robots[1].model.type, "ur5");
  EXPECT_NEAR(cell.robots[0].base.translation().z(), 0.1, 1e-12);
  EXPECT_NEAR(cell.robots[0].home[4], 0.0, 1e-12);
  EXPECT_NEAR(cell.robots[1].home[1], -std::numbers::pi / 2, 1e-12);
  EXPECT_DOUBLE_EQ(cell.robots[0].speed, 0.5);
  EXPECT_DOUBLE_EQ(cell.motion.lin_speed, 0.1);
  EXPECT_DOUBLE_EQ(cell.motion.approach, 0.04);
  EXPECT_NEAR(cell.plate.translation().y(), 0.1, 1e-12);
  EXPECT_NEAR(cell.plate.linear()(1, 0), 1.0, 1e-12);  // turned 90 degrees about z
  // TCP: jaw face 72.5 mm + 50 mm fingers - 8 mm grip depth along the mount's z.
  EXPECT_NEAR(cell.grippers[0].tcp().translation().z(), 0.0725 + 0.05 - 0.008, 1e-12);
  // The second robot, without a base, faces the plate from the other side.
  EXPECT_NEAR(cell.robots[1].base.translation().x(), 0.5 + 0.55, 1e-12);
}

TEST(CellFile, DefaultCellIsThePapers) {
  const CellDescription one = default_cell_description(1);
  ASSERT_EQ(one.robots.size(), 1u);
  EXPECT_EQ(one.robots[0].model.type, "kr6_r900_sixx");
  EXPECT_EQ(one.grippers[0].type, "wsg50");
  EXPECT_EQ(one.manipulators[0].name, "robot1");
  EXPECT_EQ(one.manipulators[1].name, "gripper1");
  EXPECT_NEAR(one.plate.translation().x(), 0.55, 1e-12);
  const CellDescription two = default_cell_description(2);
  EXPECT_NEAR(two.robots[1].base.translation().x(), 1.1, 1e-12);
  EXPECT_NEAR(two.robots[1].base.linear()(0, 0), -1.0, 1e-12);
}

TEST(CellFile, BadRobotValuesNameTheKeyTheValueAndWhy) {
  auto robot = [](const std::string& fields) {
    return error_of(R"({"schema":"fabplan.cell/1","robots":[{"name":"a","gripper":{"name":"g"},)" + fields + "}]}");
  };
  EXPECT_EQ(robot(R"("type":"kr16")"),
            "cell.json: robots[0].type: unknown robot type \"kr16\" (known: kr6_r900_sixx, kr6_r700_sixx, ur5)");
  EXPECT_EQ(robot(R"("base":{"xyz":[1,2]})"), "cell.json: robots[0].base.xyz: must be a list of 3 numbers, not [1,2]");
  EXPECT_EQ(robot(R"("base":{"xzy":[1,2,3]})"), "cell.json: robots[0].base: unknown key \"xzy\"");
  EXPECT_EQ(robot(R"("home":[0,-200,90,0,0,0])"),
            "cell.json: robots[0].home: joint 2 = -200 deg is outside the kr6_r900_sixx's limits -190..45");
  EXPECT_EQ(robot(R"("home":"park")"), "cell.json: robots[0].home: no home pose named \"park\" in \"homes\"");
  EXPECT_EQ(robot(R"("speed":1.5)"), "cell.json: robots[0].speed: must be a number from 0.01 to 1, not 1.5");
  // Near zero, the motions (sampled along their durations) would take the simulation's time and
  // memory without bound: 1e-7 took 19 GB before it was stopped.
  EXPECT_EQ(robot(R"("speed":1e-7)"), "cell.json: robots[0].speed: must be a number from 0.01 to 1, not 1e-07");
  EXPECT_EQ(robot(R"("acceleration":0)"), "cell.json: robots[0].acceleration: must be a number from 0.01 to 1, not 0");
  EXPECT_EQ(error_of(R"({"schema":"fabplan.cell/1","robots":[{"name":"a","gripper":{"name":"g",
                         "fingers":{"length":0.005}}}]})"),
            "cell.json: robots[0].gripper.fingers.grip_depth: must be shorter than the fingers (0.005)");
  EXPECT_EQ(error_of(R"({"schema":"fabplan.cell/1","plate":[0,0,0],"robots":[{"name":"a","gripper":{"name":"g"}}]})"),
            "cell.json: plate: must be an object with \"xyz\" and \"rpy_deg\", not [0,0,0]");
  EXPECT_EQ(
      error_of(
          R"({"schema":"fabplan.cell/1","overrides":{"lin_speed":-1},"robots":[{"name":"a","gripper":{"name":"g"}}]})"),
      "cell.json: overrides.lin_speed: must be a number from 0.01 to 2, not -1");
  auto override = [](const std::string& field) {
    return error_of(R"({"schema":"fabplan.cell/1","overrides":{)" + field +
                    R"(},"robots":[{"name":"a","gripper":{"name":"g"}}]})");
  };
  EXPECT_EQ(override(R"("lin_acceleration":1e-6)"),
            "cell.json: overrides.lin_acceleration: must be a number from 0.1 to 50, not 1e-06");
  EXPECT_EQ(override(R"("approach":2)"), "cell.json: overrides.approach: must be a number from 0.001 to 0.5, not 2");
  EXPECT_EQ(override(R"("clearance":"1")"),
            "cell.json: overrides.clearance: must be a number from 0.001 to 0.5, not \"1\"");
}

}  // namespace
}  // namespace fabplan::cell
