#pragma once
// What the robot carries, for the payload a robot program declares (KRL $LOAD, URScript
// set_payload): the gripper, and after a pick the parts it holds.

#include <Eigen/Geometry>
#include <vector>

#include "fabplan/cell/cell_file.hpp"
#include "fabplan/exec/collision_boxes.hpp"

namespace fabplan::exec {

// A part's mass from its envelope: at the envelope density of a LEGO System 2x4 brick, 2.2 g
// (APEX-MR's brick library) in 31.8 x 15.8 x 9.6 mm. A DUPLO 2x4 brick comes out at 18 g. The
// robot's payload is mostly the gripper's; a few grams either way do not change it.
inline constexpr double kPartEnvelopeDensity = 456.0;  // kg/m^3

struct Payload {
  double mass = 0;                                   // kg
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();  // centre of mass in the flange frame, m
};

// The gripper (its centre of mass on its axis, halfway from the flange to the TCP) and the parts
// `held` relative to its TCP.
[[nodiscard]] Payload payload_of(const cell::GripperSpec& gripper, const std::vector<Box>& held);

}  // namespace fabplan::exec
