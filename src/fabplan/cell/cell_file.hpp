#pragma once
// The cell file (`--cell CELL.json`, schema `fabplan.cell/1`, documented in
// docs/cell-format.md): the robots of a cell with their type, base pose, home
// pose and speed overrides, each with one gripper (type, mount, fingers), the
// base plate's pose in the cell, motion settings, and the feeders.
// Without a file the built-in default is the paper's cell: one KR 6 R900 sixx
// with a WSG 50, the 24x24 plate in front of it (default_cell_description).
//
// {
//   "schema": "fabplan.cell/1",
//   "plate": { "xyz": [0.55, 0, 0], "rpy_deg": [0, 0, 0] },
//   "homes": { "down": [0, -90, 90, 0, 90, 0] },
//   "overrides": { "lin_speed": 0.2, "lin_acceleration": 2.0, "approach": 0.03, "clearance": 0.02 },
//   "robots": [ { "name": "left", "type": "kr6_r900_sixx",
//                 "base": { "xyz": [0, 0, 0], "rpy_deg": [0, 0, 0] }, "home": "down",
//                 "speed": 1.0, "acceleration": 1.0,
//                 "gripper": { "name": "left-gripper", "type": "wsg50",
//                              "max_opening_mm": 110, "finger_strip_cells": 1,
//                              "mount": { "xyz": [0, 0, 0], "rpy_deg": [0, 0, 0] },
//                              "fingers": { "length": 0.10, "width": 0.02, "thickness": 0.01 } } } ],
//   "feeders": [ { "name": "red-2x4", "part": "3011.dat", "color": 4, "count": null } ]
// }

#include <Eigen/Geometry>
#include <optional>
#include <string>
#include <vector>

#include "fabplan/core/manipulator.hpp"
#include "fabplan/robot/kinematics.hpp"

namespace fabplan::cell {

// Parallel-jaw fingers; the tool centre point lies between the jaws, `grip_depth` above the finger tips.
struct FingerSpec {
  double length = 0.10;       // m, jaw face to tip: long enough to keep the body over standing bricks
  double width = 0.02;        // m, across the jaw axis
  double thickness = 0.01;    // m, along the jaw axis
  double grip_depth = 0.008;  // m, tip below the TCP
};

// Finger sets for the WSG 50 ("fingers": {"set": NAME}): "duplo", the paper's fingers one 16 mm
// stud cell wide; "system", scaled to LEGO System's 8 mm pitch and 9.6 mm bricks.
[[nodiscard]] std::optional<FingerSpec> finger_set(const std::string& name);

// The insert-and-twist top tool (Liu et al. 2023, as on APEX-MR's arms): a narrow body whose tip
// engages a strip of studs along an edge of a part's top; the tool centre point is the tip, on the studs' base.
struct TopToolSpec {
  int band_studs = 2;     // studs in the strip it engages (and presses)
  double length = 0.065;  // m, mounting face to tip
  Eigen::Vector3d body{0.016, 0.008,
                       0.065};  // m, envelope centred on the tool axis: along its strip (TCP x), across, up
};

struct GripperSpec {
  std::string name;
  std::string type = "wsg50";  // or "insert_twist"
  std::string finger_set = "duplo";
  TopToolSpec top;  // type "insert_twist"
  double max_opening_mm = 110.0;
  int finger_strip_cells = 1;
  Eigen::Isometry3d mount = Eigen::Isometry3d::Identity();  // flange <- gripper base
  FingerSpec fingers;
  double jaw_height = 0.0725;  // gripper base -> jaw mounting face (WSG 50)
  double speed = 0.1;          // m/s jaw speed (WSG 50: 0.005..0.42)
  double acceleration = 5.0;   // m/s^2 (WSG 50: 0.1..5)
  double settle = 0.15;        // s for the grip force to build up
  // Body envelope (WSG 50-110 housing), centred on the gripper z axis: along jaws, across, height.
  Eigen::Vector3d body{0.146, 0.05, 0.0735};
  double mass = 1.2;  // kg with its fingers (WSG 50-110: 1.2 kg), for the robot programs' payload
  [[nodiscard]] bool top_tool() const { return type == "insert_twist"; }
  // How far what the tool moves reaches below the tool centre point: finger tips, or nothing.
  [[nodiscard]] double reach_below_tcp() const { return top_tool() ? 0.0 : fingers.grip_depth; }
  // flange <- tool centre point.
  [[nodiscard]] Eigen::Isometry3d tcp() const;
};

// The robot controller's numbers the programs use (fabplan export): where the gripper's commands
// and its confirmations are wired, how long a confirmation may take, and (KRL) which of the
// controller's calibrated tool, base and timer entries to use.
struct ControllerSpec {
  int close_output = 1;          // KRL $OUT[n] / UR digital out n: close the jaws on the part
  int open_output = 2;           // ... open them
  int closed_input = 1;          // KRL $IN[n] / UR digital in n: the jaws hold a part
  int opened_input = 2;          // ... the jaws are open
  double confirm_timeout = 2.0;  // s a confirmation may take before the program halts
  int tool_data = 1;             // KRL TOOL_DATA[n]
  int base_data = 1;             // KRL BASE_DATA[n]
  int timer = 1;                 // KRL $TIMER[n] for the confirmation's timeout
};

struct RobotSpec {
  std::string name;
  robot::RobotModel model;
  Eigen::Isometry3d base = Eigen::Isometry3d::Identity();  // cell <- robot base
  robot::Joints home{};
  double speed = 1.0;         // override, fraction of the joint speed limits
  double acceleration = 1.0;  // override, fraction of the assumed joint accelerations
  ControllerSpec controller;  // defaults: KUKA as above; UR: outputs 0 and 1, inputs 0 and 1
};

struct MotionSettings {
  double lin_speed = 0.2;         // m/s for approach and retreat
  double lin_acceleration = 2.0;  // m/s^2
  double approach = 0.03;         // m the tool travels straight above a grasp or placement at least
  double clearance = 0.02;        // m above everything standing when moving point to point
};

struct FeederSpec {
  std::string name;
  std::string part;  // LDraw part name, resolved by the domain
  int colour = 16;
  std::optional<int> count;                                // nothing = unlimited
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();  // cell <- the presented part's bottom centre
};

struct CellDescription {
  std::vector<Manipulator> manipulators;  // robot, its gripper, next robot, ...
  std::vector<RobotSpec> robots;          // in robot order
  std::vector<GripperSpec> grippers;      // in robot order
  std::vector<FeederSpec> feeders;
  Eigen::Isometry3d plate = Eigen::Isometry3d::Identity();  // cell <- centre of the plate's top face
  MotionSettings motion;
};

// Throws InputError(path, line, "robots[1].gripper.max_opening_mm: must be a positive number, not -3").
[[nodiscard]] CellDescription read_cell_file(const std::string& path);
[[nodiscard]] CellDescription parse_cell(const std::string& text, const std::string& name);

// The paper's cell with n robots (robot1/gripper1, ...): KR 6 R900 sixx arms with
// WSG 50 grippers, the plate centred 0.55 m in front of the first; a second robot
// faces it from the opposite side.
// `finger_set`: the WSG 50's fingers, for the model's family (finger_set()).
[[nodiscard]] CellDescription default_cell_description(int robots, const std::string& finger_set = "duplo");

}  // namespace fabplan::cell
