#include "free_gripper_module.hpp"

#include <stdexcept>
#include <string>

namespace shelf {

using fabplan::Manipulator;
using fabplan::ManipulatorId;
using fabplan::ManipulatorKind;
using fabplan::ManipulatorSet;

std::vector<Manipulator> shelf_cell(int robots) {
  std::vector<Manipulator> cell;
  for (int r = 1; r <= robots; ++r) {
    const auto robot = static_cast<ManipulatorId>(cell.size());
    cell.push_back(Manipulator{"robot" + std::to_string(r), ManipulatorKind::kRobot, fabplan::kNoManipulator});
    cell.push_back(Manipulator{"gripper" + std::to_string(r), ManipulatorKind::kGripper, robot});
  }
  return cell;
}

FreeGripperModule::FreeGripperModule(std::vector<Manipulator> manipulators) : manipulators_(std::move(manipulators)) {
  if (manipulators_.size() > fabplan::kMaxManipulators) {
    throw std::invalid_argument("a cell holds at most " + std::to_string(fabplan::kMaxManipulators) + " manipulators");
  }
  for (std::size_t k = 0; k < manipulators_.size(); ++k) {
    const Manipulator& m = manipulators_[k];
    if (m.kind != ManipulatorKind::kGripper) continue;
    // Checked once here, so assign() can index with the gripper's robot without a test.
    if (m.mounted_on < 0 || static_cast<std::size_t>(m.mounted_on) >= manipulators_.size() ||
        manipulators_[static_cast<std::size_t>(m.mounted_on)].kind != ManipulatorKind::kRobot) {
      throw std::invalid_argument("gripper " + m.name + " is not mounted on a robot of the cell");
    }
    grippers_.push_back(static_cast<ManipulatorId>(k));
  }
}

ManipulatorSet FreeGripperModule::team_of(ManipulatorId gripper) const {
  ManipulatorSet set;
  set.add(manipulators_[static_cast<std::size_t>(gripper)].mounted_on);
  set.add(gripper);
  return set;
}

void FreeGripperModule::assign(const fabplan::ProcessAction& action, const fabplan::Situation& /*situation*/,
                               fabplan::ManipulatorMask busy, std::vector<ManipulatorSet>& out) const {
  if (action.holder != fabplan::kNoManipulator) {
    for (ManipulatorId g : grippers_) {
      if (g == action.holder) out.push_back(team_of(g));
    }
    return;
  }
  for (ManipulatorId g : grippers_) {
    const bool free = ((busy >> g) & 1U) == 0;
    if (free || (action.behaviours & fabplan::kBehaviourGrasp) == 0) out.push_back(team_of(g));
  }
}

}  // namespace shelf
