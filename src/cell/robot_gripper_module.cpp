#include "cell/robot_gripper_module.hpp"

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
}

ManipulatorSet RobotGripperModule::team_of(ManipulatorId gripper) const {
  ManipulatorSet set;
  const ManipulatorId robot = manipulators_[static_cast<std::size_t>(gripper)].mounted_on;
  if (robot != kNoManipulator) set.add(robot);
  set.add(gripper);
  return set;
}

void RobotGripperModule::assign(const ProcessAction& action, const Situation&, ManipulatorMask busy,
                                std::vector<ManipulatorSet>& out) const {
  if (action.holder != kNoManipulator) {
    out.push_back(team_of(action.holder));
    return;
  }
  // Grasping needs a free gripper; moving alone (no parts to hold) any robot's gripper team.
  for (ManipulatorId g : grippers_) {
    const bool free = !(busy >> g & 1);
    if (free || !(action.behaviours & kBehaviourGrasp)) out.push_back(team_of(g));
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
