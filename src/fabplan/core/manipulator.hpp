#pragma once
// Manipulators: the robots, grippers and tools of a cell, as the planner sees
// them. Which of them can perform a process action is the manipulator
// modules' business (src/fabplan/cell).

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace fabplan {

using ManipulatorId = std::int16_t;
inline constexpr ManipulatorId kNoManipulator = -1;

enum class ManipulatorKind { kRobot, kGripper };

struct Manipulator {
  std::string name;
  ManipulatorKind kind = ManipulatorKind::kRobot;
  ManipulatorId mounted_on = kNoManipulator;  // a gripper's robot
};

// The manipulators assigned to one process action (a robot with its gripper, or a team).
struct ManipulatorSet {
  std::array<ManipulatorId, 4> ids{kNoManipulator, kNoManipulator, kNoManipulator, kNoManipulator};
  std::uint8_t count = 0;

  void add(ManipulatorId id) { ids[count++] = id; }
  [[nodiscard]] bool contains(ManipulatorId id) const {
    for (std::uint8_t k = 0; k < count; ++k) {
      if (ids[k] == id) return true;
    }
    return false;
  }
  friend bool operator==(const ManipulatorSet&, const ManipulatorSet&) = default;
};

[[nodiscard]] const char* to_string(ManipulatorKind kind);

// One bit per manipulator (a cell has at most 64).
using ManipulatorMask = std::uint64_t;
inline constexpr std::size_t kMaxManipulators = 64;

}  // namespace fabplan
