#include "fabplan/cell/robot_gripper_module.hpp"

#include <stdexcept>
#include <string>

namespace fabplan::cell {

RobotGripperModule::RobotGripperModule(std::vector<Manipulator> manipulators) : manipulators_(std::move(manipulators)) {
  if (manipulators_.size() > kMaxManipulators) {
    throw std::invalid_argument("a cell holds at most " + std::to_string(kMaxManipulators) + " manipulators");
  }
  for (std::size_t k = 0; k < manipulators_.size(); ++k) {
    const Manipulator& m = manipulators_[k];
    if (m.kind != ManipulatorKind::kGripper) continue;
    if (m.mounted_on != kNoManipulator &&
        (static_cast<std::size_t>(m.mounted_on) >= manipulators_.size() ||
         manipulators_[static_cast<std::size_t>(m.mounted_on)].kind != ManipulatorKind::kRobot)) {
      throw std::invalid_argument("gripper " + m.name + " is not mounted on a robot of the cell");
    }
    grippers_.push_back(static_cast<ManipulatorId>(k));
  }
  int robots = 0;
  for (const Manipulator& m : manipulators_) robot_index_.push_back(m.kind == ManipulatorKind::kRobot ? robots++ : -1);
}

RobotGripperModule::RobotGripperModule(std::vector<Manipulator> manipulators, const Reachability* reach,
                                       const ActionGeometry* geometry)
    : RobotGripperModule(std::move(manipulators)) {
  reach_ = reach;
  geometry_ = geometry;
}

bool RobotGripperModule::reaches(ManipulatorId gripper, const ContactPoses& poses) const {
  const ManipulatorId robot = manipulators_[static_cast<std::size_t>(gripper)].mounted_on;
  if (robot == kNoManipulator) return true;
  const int index = robot_index_[static_cast<std::size_t>(robot)];
  if (index < 0 || static_cast<std::size_t>(index) >= reach_->robots()) return true;
  return reach_->reaches(static_cast<std::size_t>(index), poses);
}

ManipulatorSet RobotGripperModule::team_of(ManipulatorId gripper) const {
  ManipulatorSet set;
  const ManipulatorId robot = manipulators_[static_cast<std::size_t>(gripper)].mounted_on;
  if (robot != kNoManipulator) set.add(robot);
  set.add(gripper);
  return set;
}

void RobotGripperModule::assign(const ProcessAction& action, const Situation& situation, ManipulatorMask busy,
                                std::vector<ManipulatorSet>& out) const {
  ContactPoses poses;
  const bool check = reach_ && geometry_ && geometry_->contact_poses(action, situation, poses);
  if (action.holder != kNoManipulator) {
    if (!check || reaches(action.holder, poses)) out.push_back(team_of(action.holder));
    return;
  }
  // Grasping needs a free gripper; moving alone (no parts to hold) any robot's gripper team.
  for (ManipulatorId g : grippers_) {
    const bool free = !(busy >> g & 1);
    if (!free && (action.behaviours & kBehaviourGrasp)) continue;
    if (!check || reaches(g, poses)) out.push_back(team_of(g));
  }
}

std::vector<Manipulator> default_cell(int robots) {
  std::vector<Manipulator> cell;
  for (int r = 1; r <= robots; ++r) {
    const auto robot = static_cast<ManipulatorId>(cell.size());
    cell.push_back(Manipulator{"robot" + std::to_string(r), ManipulatorKind::kRobot, kNoManipulator});
    cell.push_back(Manipulator{"gripper" + std::to_string(r), ManipulatorKind::kGripper, robot});
  }
  return cell;
}

}  // namespace fabplan::cell
