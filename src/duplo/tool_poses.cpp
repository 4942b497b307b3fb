#include "duplo/tool_poses.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "duplo/action_parameters.hpp"
#include "duplo/duplo_problem.hpp"
#include "duplo/duplo_world.hpp"

namespace fabplan::duplo {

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

bool DuploActionGeometry::contact_poses(const ProcessAction& action, const Situation&, cell::ContactPoses& out) const {
  const DuploParts& parts = *context_->parts;
  if (action.kind == kActionPick) {
    const PickParameters pick = pick_parameters(action);
    if (pick.from_feeder) return false;  // the feeder presents it where the cell says
    const PartShape& shape = *parts.parts[static_cast<std::size_t>(pick.part)].shape;
    out = duplo::contact_poses(shape, plate_frame_pose(parts.plate, shape, context_->world->pose(pick.part)),
                               pick.axis == JawAxis::kX, grip_depth_);
    return true;
  }
  const PlaceParameters place = place_parameters(action);
  const PartShape& shape = *parts.parts[static_cast<std::size_t>(place.part)].shape;
  out = duplo::contact_poses(shape, plate_frame_pose(parts.plate, shape, place.target), place.axis == JawAxis::kX,
                             grip_depth_);
  return true;
}

std::vector<std::string> unreachable_parts(const DuploParts& parts, const cell::Reachability& reach,
                                           const cell::CellDescription& cell) {
  std::vector<std::string> out;
  for (PartIndex p = 1; p < static_cast<PartIndex>(parts.parts.size()); ++p) {
    const DuploPart& part = parts.parts[static_cast<std::size_t>(p)];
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
        const double depth = cell.grippers[r].fingers.grip_depth;
        // Either jaw axis will do; the planner picks the one the fingers allow.
        if (reach.reaches(r, duplo::contact_poses(*part.shape, pose, true, depth)) ||
            reach.reaches(r, duplo::contact_poses(*part.shape, pose, false, depth))) {
          continue;
        }
        out.push_back(cell.robots[r].name + " cannot reach " + describe_part(parts, p) + " at cell " +
                      std::to_string(w.pose->i) + "," + std::to_string(w.pose->j) + " level " +
                      std::to_string(w.pose->level) + " (" + w.what + ")");
      }
    }
  }
  return out;
}

}  // namespace fabplan::duplo
