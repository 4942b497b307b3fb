#pragma once
// Where the tool goes on a part: the plate frame P of a plan (its LDraw
// frame scaled to metres, z up: (x, y, z) LDU -> 0.0004 (x, z, -y)), the
// contact poses of the gripper's TCP on a part (docs/timeline-format.md), and
// the domain's answer to the cell's reachability question for pick and place
// actions.

#include <Eigen/Geometry>
#include <array>
#include <memory>
#include <string>
#include <vector>

#include "fabplan/cell/reachability.hpp"
#include "fabplan/studgrid/context.hpp"

namespace fabplan::studgrid {

// P <- an LDraw pose.
[[nodiscard]] Eigen::Isometry3d plate_frame_pose(const std::array<double, 3>& position,
                                                 const std::array<double, 9>& matrix);
// P <- a part at a grid pose (origin: the top centre of its body).
[[nodiscard]] Eigen::Isometry3d plate_frame_pose(const Plate& plate, const PartShape& shape, const GridPose& pose);

// The TCP between the jaws on a part at `part_pose`, the jaws closing along the
// plate frame's x (scene X) or y (scene Z) axis, either way round; the TCP sits
// mid-height on the body, at least `grip_depth` above the part's bottom.
[[nodiscard]] cell::ContactPoses contact_poses(const PartShape& shape, const Eigen::Isometry3d& part_pose, bool along_x,
                                               double grip_depth);

// How a cell's gripper meets a part: between its jaws `grip_depth` above the finger tips, or
// (the top tool) with its tip on a strip of `band_studs` studs along an edge of the part's top.
struct ToolContact {
  bool top = false;
  double grip_depth = 0.008;
  int band_studs = 2;
};
[[nodiscard]] ToolContact tool_contact(const cell::GripperSpec& gripper);

// The TCP on a part at `part_pose` for either tool, either way round: contact_poses for the jaws;
// for the top tool, on the part's top face at the centre of the strip `press` of studs along the
// plate frame's x (`along_x`) or y axis.
[[nodiscard]] cell::ContactPoses tool_contact_poses(const PartShape& shape, const Eigen::Isometry3d& part_pose,
                                                    bool along_x, PressStrip press, const ToolContact& tool);

// Contact poses of the pick and place actions in the situation the world has loaded.
class StudGridActionGeometry final : public cell::ActionGeometry {
 public:
  StudGridActionGeometry(const StudGridContext& context, const ToolContact& tool) : context_(&context), tool_(tool) {}
  bool contact_poses(const ProcessAction& action, const Situation& situation, cell::ContactPoses& out) const override;

 private:
  const StudGridContext* context_;
  ToolContact tool_;
};

// "robot2 cannot reach yellow 2x4 brick (scene line 12) at cell 20,17 level 0 (where it stands)", for every
// part where it stands and where the goal wants it, and every robot.
[[nodiscard]] std::vector<std::string> unreachable_parts(const StudGridParts& parts, const cell::Reachability& reach,
                                                         const cell::CellDescription& cell);

}  // namespace fabplan::studgrid
