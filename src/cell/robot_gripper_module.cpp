#include "cell/robot_gripper_module.hpp"

#include <string>

namespace fabplan::cell {

RobotGripperModule::RobotGripperModule(std::vector<Manipulator> manipulators, const AttributeTable& table)
    : manipulators_(std::move(manipulators)), table_(&table) {
  for (std::size_t k = 0; k < manipulators_.size(); ++k) {
    if (manipulators_[k].kind == ManipulatorKind::kGripper) grippers_.push_back(static_cast<ManipulatorId>(k));
  }
}

ManipulatorSet RobotGripperModule::team_of(ManipulatorId gripper) const {
  ManipulatorSet set;
  const ManipulatorId robot = manipulators_[static_cast<std::size_t>(gripper)].mounted_on;
  if (robot != kNoManipulator) set.add(robot);
  set.add(gripper);
  return set;
}

const std::vector<char>& RobotGripperModule::busy(const Situation& situation) const {
  if (busy_valid_ && busy_hash_ == situation.hash()) return busy_;
  busy_.assign(manipulators_.size(), 0);
  for (AttributeId id : situation.ids()) {
    const std::int16_t m = table_->traits(id).occupies;
    if (m >= 0) busy_[static_cast<std::size_t>(m)] = 1;
  }
  busy_hash_ = situation.hash();
  busy_valid_ = true;
  return busy_;
}

void RobotGripperModule::assign(const ProcessAction& action, const Situation& situation,
                                std::vector<ManipulatorSet>& out) const {
  if (action.holder != kNoManipulator) {
    out.push_back(team_of(action.holder));
    return;
  }
  if (!(action.behaviours & kBehaviourGrasp)) return;
  const std::vector<char>& b = busy(situation);
  for (ManipulatorId g : grippers_) {
    if (!b[static_cast<std::size_t>(g)]) out.push_back(team_of(g));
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
