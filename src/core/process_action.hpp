#pragma once
// Process actions: one abstract step from the product's point of view (pick a
// brick, place it), with the behaviour interfaces it needs from manipulators.
// A skill module proposes them; manipulators are assigned afterwards.

#include <array>
#include <cstdint>
#include <vector>

#include "core/attribute.hpp"
#include "core/manipulator.hpp"

namespace fabplan {

// Behaviour interfaces (the paper's "generic behavior interfaces").
enum Behaviour : std::uint8_t {
  kBehaviourMove = 1,     // carry something through space: a robot
  kBehaviourGrasp = 2,    // close on a part: a gripper that holds nothing yet
  kBehaviourRelease = 4,  // open and let go: the gripper that holds the parts
};

struct ProcessAction {
  std::uint16_t skill = 0;                // index of the proposing skill in PlanningProblem::skills
  std::uint16_t kind = 0;                 // the skill's own action kind
  std::uint8_t behaviours = 0;            // Behaviour bits needed
  ManipulatorId holder = kNoManipulator;  // must be performed by this gripper (it holds the parts)
  std::array<std::int32_t, 6> args{};     // the skill's parameters: parts, axis, target
  friend bool operator==(const ProcessAction&, const ProcessAction&) = default;
};

// What executing an action with given manipulators changes.
struct Transition {
  std::vector<AttributeId> removes;
  std::vector<AttributeId> establishes;
  void clear() {
    removes.clear();
    establishes.clear();
  }
};

}  // namespace fabplan
