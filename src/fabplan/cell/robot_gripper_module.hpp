#pragma once
// Manipulator module for cells of robots that each carry one gripper: an
// action that grasps gets every robot whose gripper is free; an action that
// releases gets the robot whose gripper holds the parts. With reachability,
// only robots that reach the action's contact poses (cell/reachability.hpp).

#include <cstdint>
#include <vector>

#include "fabplan/cell/reachability.hpp"
#include "fabplan/core/attribute.hpp"
#include "fabplan/core/modules.hpp"

namespace fabplan::cell {

class RobotGripperModule final : public ManipulatorModule {
 public:
  // Throws std::invalid_argument for more than kMaxManipulators manipulators
  // or a gripper mounted on something that is not a robot of the cell.
  explicit RobotGripperModule(std::vector<Manipulator> manipulators);
  // With reachability: robot k of `reach` is the k-th robot among the manipulators.
  RobotGripperModule(std::vector<Manipulator> manipulators, const Reachability* reach, const ActionGeometry* geometry);
  [[nodiscard]] std::string_view name() const override { return "cell.robot-gripper"; }
  void assign(const ProcessAction& action, const Situation& situation, ManipulatorMask busy,
              std::vector<ManipulatorSet>& out) const override;

  [[nodiscard]] const std::vector<Manipulator>& manipulators() const { return manipulators_; }

 private:
  [[nodiscard]] ManipulatorSet team_of(ManipulatorId gripper) const;
  [[nodiscard]] bool reaches(ManipulatorId gripper, const ContactPoses& poses) const;

  std::vector<Manipulator> manipulators_;
  std::vector<ManipulatorId> grippers_;
  std::vector<int> robot_index_;  // manipulator id -> index among the robots, -1 for others
  const Reachability* reach_ = nullptr;
  const ActionGeometry* geometry_ = nullptr;
};

// The paper's cell with n robots: robot1..n, each with gripper1..n mounted.
[[nodiscard]] std::vector<Manipulator> default_cell(int robots);

}  // namespace fabplan::cell
