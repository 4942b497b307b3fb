#pragma once
// The cell file (`--cell CELL.json`, schema `fabplan.cell/1`): the robots of a
// cell, each with one gripper, and the feeders. Kinematics, base poses and
// timing come with the cell model of the robot-cell issue; the keys are read
// now so that files written for it stay valid here.
//
// {
//   "schema": "fabplan.cell/1",
//   "robots": [ { "name": "left", "type": "kr6_r900_sixx",
//                 "gripper": { "name": "left-gripper", "type": "wsg50",
//                              "max_opening_mm": 110, "finger_strip_cells": 1 } } ],
//   "feeders": [ { "name": "red-2x4", "part": "3011.dat", "color": 4, "count": null } ]
// }

#include <optional>
#include <string>
#include <vector>

#include "core/manipulator.hpp"

namespace fabplan::cell {

struct GripperSpec {
  std::string name;
  std::string type = "wsg50";
  double max_opening_mm = 110.0;
  int finger_strip_cells = 1;
};

struct FeederSpec {
  std::string name;
  std::string part;  // LDraw part name, resolved by the domain
  int colour = 16;
  std::optional<int> count;  // nothing = unlimited
};

struct CellDescription {
  std::vector<Manipulator> manipulators;  // robot, its gripper, next robot, ...
  std::vector<GripperSpec> grippers;      // in robot order
  std::vector<FeederSpec> feeders;
};

// Throws InputError(path, line, "robots[1].gripper.max_opening_mm: must be a positive number, not -3").
[[nodiscard]] CellDescription read_cell_file(const std::string& path);
[[nodiscard]] CellDescription parse_cell(const std::string& text, const std::string& name);

}  // namespace fabplan::cell
