#pragma once
// Oriented boxes for collision checks in the cell: the gripper (two fingers and
// the housing), the held parts, and the arm (a box along each link, from one
// joint origin to the next). The link envelopes are assumed sizes, generous
// for the KR 6 sixx and UR5 arms, not their meshes.

#include <Eigen/Geometry>
#include <vector>

#include "fabplan/cell/cell_file.hpp"
#include "fabplan/robot/kinematics.hpp"

namespace fabplan::exec {

// An oriented box: pose of its centre, half extents along its axes.
struct Box {
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  Eigen::Vector3d half = Eigen::Vector3d::Zero();
};
[[nodiscard]] bool overlap(const Box& a, const Box& b);
[[nodiscard]] Eigen::AlignedBox3d bounds(const Box& b);

// Finger and body boxes of a gripper at a TCP pose with a jaw opening (for tests and the checks).
void gripper_boxes(const cell::GripperSpec& gripper, const Eigen::Isometry3d& tcp, double opening,
                   std::vector<Box>& out);
// The same, then the held parts' boxes (given relative to the TCP) where the TCP takes them.
void tool_boxes(const cell::GripperSpec& gripper, const Eigen::Isometry3d& tcp, double opening,
                const std::vector<Box>& held, std::vector<Box>& out);

// A robot's boxes at a pose, with their bounds, for checks of one robot against another.
struct RobotShape {
  std::vector<Box> boxes;
  std::vector<Eigen::AlignedBox3d> box_bounds;
  Eigen::AlignedBox3d bound;
};

// The arm's links (in `frame` <- robot base), the gripper and the held parts (relative to the TCP).
void robot_shape(const cell::RobotSpec& robot, const cell::GripperSpec& gripper,
                 const Eigen::Isometry3d& frame_from_base, const robot::Joints& q, double opening,
                 const std::vector<Box>& held, RobotShape& out);

// True when two shapes come closer than `margin` (boxes grown by half of it each).
[[nodiscard]] bool touch(const RobotShape& a, const RobotShape& b, double margin);

}  // namespace fabplan::exec
