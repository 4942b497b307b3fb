#pragma once
// The shelf cell's manipulator module: robots that each carry one gripper. A grasp may go to any
// robot whose gripper is free; a release only to the robot whose gripper holds the box.

#include <string_view>
#include <vector>

#include "fabplan/core/manipulator.hpp"
#include "fabplan/core/modules.hpp"

namespace shelf {

// robot1, gripper1 on robot1, robot2, gripper2 on robot2, ...
[[nodiscard]] std::vector<fabplan::Manipulator> shelf_cell(int robots);

class FreeGripperModule final : public fabplan::ManipulatorModule {
 public:
  // Throws std::invalid_argument when a gripper is not mounted on a robot of the list or the
  // list is longer than a ManipulatorMask has bits.
  explicit FreeGripperModule(std::vector<fabplan::Manipulator> manipulators);
  [[nodiscard]] std::string_view name() const override { return "shelf.free-gripper"; }
  void assign(const fabplan::ProcessAction& action, const fabplan::Situation& situation, fabplan::ManipulatorMask busy,
              std::vector<fabplan::ManipulatorSet>& out) const override;

 private:
  [[nodiscard]] fabplan::ManipulatorSet team_of(fabplan::ManipulatorId gripper) const;

  std::vector<fabplan::Manipulator> manipulators_;
  std::vector<fabplan::ManipulatorId> grippers_;
};

}  // namespace shelf
