#include "fabplan/studgrid/tool_poses.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "fabplan/studgrid/action_parameters.hpp"
#include "fabplan/studgrid/grip_rules.hpp"
#include "fabplan/studgrid/problem.hpp"
#include "fabplan/studgrid/world.hpp"

namespace fabplan::studgrid {

Eigen::Isometry3d plate_frame_pose(const std::array<double, 3>& position, const std::array<double, 9>& matrix) {
  Eigen::Matrix3d m;
  m << 1, 0, 0, 0, 0, 1, 0, -1, 0;  // LDraw (y down) -> P (z up)
  Eigen::Matrix3d r;
  r << matrix[0], matrix[1], matrix[2], matrix[3], matrix[4], matrix[5], matrix[6], matrix[7], matrix[8];
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.linear() = m * r * m.transpose();
  t.translation() = 0.0004 * (m * Eigen::Vector3d(position[0], position[1], position[2]));
  return t;
}

Eigen::Isometry3d plate_frame_pose(const Plate& plate, const PartShape& shape, const GridPose& pose) {
  const LdrawPose p = to_ldraw_pose(plate, shape, pose);
  return plate_frame_pose(p.position, p.matrix);
}

cell::ContactPoses contact_poses(const PartShape& shape, const Eigen::Isometry3d& part_pose, bool along_x,
                                 double grip_depth) {
  const double h = shape.height_levels * shape.family->level_m();
  const double below_top = std::max(0.002, std::min(h / 2, h - grip_depth - 0.001));
  cell::ContactPoses out;
  for (int turn = 0; turn < 2; ++turn) {
    const double yaw = (along_x ? 0.0 : std::numbers::pi / 2) + turn * std::numbers::pi;
    const Eigen::Vector3d x(std::cos(yaw), std::sin(yaw), 0);
    const Eigen::Vector3d z(0, 0, -1);
    Eigen::Isometry3d tcp = Eigen::Isometry3d::Identity();
    tcp.linear().col(0) = x;
    tcp.linear().col(1) = z.cross(x);
    tcp.linear().col(2) = z;
    tcp.translation() = part_pose.translation() - Eigen::Vector3d(0, 0, below_top);
    out.pose[static_cast<std::size_t>(turn)] = tcp;
  }
  out.count = 2;
  return out;
}

ToolContact tool_contact(const cell::GripperSpec& gripper) {
  ToolContact out;
  out.top = gripper.top_tool();
  out.grip_depth = gripper.fingers.grip_depth;
  out.band_studs = gripper.top.band_studs;
  return out;
}

cell::ContactPoses tool_contact_poses(const PartShape& shape, const Eigen::Isometry3d& part_pose, bool along_x,
                                      PressStrip press, const ToolContact& tool) {
  if (!tool.top) return contact_poses(shape, part_pose, along_x, tool.grip_depth);
  // The part's studs along the plate frame's x and y as it is turned.
  const Eigen::Matrix3d turn = part_pose.linear().cwiseAbs();
  const int studs_x = static_cast<int>(std::lround(turn(0, 0) * shape.studs_x + turn(0, 1) * shape.studs_z));
  const int studs_y = static_cast<int>(std::lround(turn(1, 0) * shape.studs_x + turn(1, 1) * shape.studs_z));
  const int length = along_x ? studs_x : studs_y;
  const int across = along_x ? studs_y : studs_x;
  // The strip's centre from the part's, in half pitches: along it, and across it to its edge.
  const int studs = std::min(tool.band_studs, length);
  const double half = shape.family->half_pitch_m();
  const double along_off = (2 * std::min(press.offset, length - studs) + studs - length) * half;
  const double across_off = (press.edge == 0 ? -1 : 1) * (across - 1) * half;
  const Eigen::Vector3d x = along_x ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY();
  const Eigen::Vector3d y = along_x ? Eigen::Vector3d::UnitY() : Eigen::Vector3d::UnitX();
  cell::ContactPoses out = contact_poses(shape, part_pose, along_x, tool.grip_depth);
  for (int c = 0; c < out.count; ++c) {  // the tip on the studs' base, over the strip
    out.pose[static_cast<std::size_t>(c)].translation() = part_pose.translation() + along_off * x + across_off * y;
  }
  return out;
}

bool StudGridActionGeometry::contact_poses(const ProcessAction& action, const Situation&,
                                           cell::ContactPoses& out) const {
  const StudGridParts& parts = *context_->parts;
  if (action.kind == kActionPick) {
    const PickParameters pick = pick_parameters(action);
    if (pick.from_feeder) return false;  // the feeder presents it where the cell says
    const PartShape& shape = *parts.parts[static_cast<std::size_t>(pick.part)].shape;
    out = tool_contact_poses(shape, plate_frame_pose(parts.plate, shape, context_->world->pose(pick.part)),
                             pick.axis == JawAxis::kX, PressStrip{}, tool_);
    return true;
  }
  const PlaceParameters place = place_parameters(action);
  const PartShape& shape = *parts.parts[static_cast<std::size_t>(place.part)].shape;
  const int axis = place.axis == JawAxis::kX ? 0 : 1;
  const auto strip = tool_.top ? press_strip(*context_->world, context_->fingers, box_of(shape, place.target), axis)
                               : std::optional<PressStrip>(PressStrip{});
  out = tool_contact_poses(shape, plate_frame_pose(parts.plate, shape, place.target), axis == 0,
                           strip.value_or(PressStrip{}), tool_);
  return true;
}

std::vector<std::string> unreachable_parts(const StudGridParts& parts, const cell::Reachability& reach,
                                           const cell::CellDescription& cell) {
  std::vector<std::string> out;
  for (PartIndex p = 1; p < static_cast<PartIndex>(parts.parts.size()); ++p) {
    const StudGridPart& part = parts.parts[static_cast<std::size_t>(p)];
    struct Where {
      std::optional<GridPose> pose;
      const char* what;
    };
    const std::array<Where, 2> places{
        Where{part.feeder < 0 ? std::optional<GridPose>(part.scene_pose) : std::nullopt, "where it stands"},
        Where{part.goal_pose, "where the goal wants it"}};
    for (const Where& w : places) {
      if (!w.pose) continue;
      const Eigen::Isometry3d pose = plate_frame_pose(parts.plate, *part.shape, *w.pose);
      for (std::size_t r = 0; r < reach.robots(); ++r) {
        const ToolContact tool = tool_contact(cell.grippers[r]);
        // Either jaw axis will do, and either far corner of the top tool's strips; the planner picks
        // what the rules allow.
        const int long_side = std::max(part.shape->studs_x, part.shape->studs_z);
        const PressStrip far{1, std::max(0, long_side - tool.band_studs)};
        bool reached = false;
        for (int way = 0; way < 4 && !reached; ++way) {
          reached =
              reach.reaches(r, tool_contact_poses(*part.shape, pose, way % 2 == 0, way < 2 ? PressStrip{} : far, tool));
        }
        if (reached) continue;
        out.push_back(cell.robots[r].name + " cannot reach " + describe_part(parts, p) + " at cell " +
                      std::to_string(w.pose->i) + "," + std::to_string(w.pose->j) + " level " +
                      std::to_string(w.pose->level) + " (" + w.what + ")");
      }
    }
  }
  return out;
}

}  // namespace fabplan::studgrid
