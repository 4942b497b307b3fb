#pragma once
// The parameters of the stud-grid skills' process actions, by name and type. A pick
// and a place keep them in the action's payload; this header alone packs them
// into it and unpacks them, for the skills, the hints, the filters and the plan.

#include <array>
#include <cassert>
#include <cstdint>

#include "fabplan/core/attribute.hpp"
#include "fabplan/core/manipulator.hpp"
#include "fabplan/core/process_action.hpp"
#include "fabplan/studgrid/layout.hpp"

namespace fabplan::studgrid {

enum StudGridActionKind : std::uint16_t { kActionPick = 0, kActionPlace = 1 };

// The scene axis the jaws close along (plate X or Z).
enum class JawAxis : std::uint8_t { kX = 0, kZ = 1 };
[[nodiscard]] constexpr JawAxis jaw_axis(int scene_axis) { return scene_axis == 0 ? JawAxis::kX : JawAxis::kZ; }
[[nodiscard]] constexpr int scene_axis(JawAxis axis) { return static_cast<int>(axis); }

// The fields leave no padding (ProcessAction::set_parameters checks): actions
// compare their payload's bytes.
struct PickParameters {
  PartIndex part = 0;          // the part the jaws close on
  std::uint8_t grasp = 0;      // the part's own axis the jaws close along, as its Grasp attribute says
  JawAxis axis = JawAxis::kX;  // that axis in the scene, the part turned as it stands
  bool from_feeder = false;    // taken from its feeder, which presents it unturned
  std::uint8_t unused = 0;
};

struct PlaceParameters {
  PartIndex part = 0;          // the gripped part; with a sub-assembly, the one the jaws hold
  GridPose target;             // that part's new pose; the rest of the set keeps its place relative to it
  JawAxis axis = JawAxis::kX;  // the jaws' axis there
  std::array<std::uint8_t, 3> unused{};
};

[[nodiscard]] inline ProcessAction pick_action(const PickParameters& parameters) {
  ProcessAction a;
  a.kind = kActionPick;
  a.behaviours = kBehaviourMove | kBehaviourGrasp;
  a.set_parameters(parameters);
  return a;
}

// `holder`: the gripper that holds the part, the only one that can put it down.
[[nodiscard]] inline ProcessAction place_action(const PlaceParameters& parameters, ManipulatorId holder) {
  ProcessAction a;
  a.kind = kActionPlace;
  a.behaviours = kBehaviourMove | kBehaviourRelease;
  a.holder = holder;
  a.set_parameters(parameters);
  return a;
}

[[nodiscard]] inline PickParameters pick_parameters(const ProcessAction& action) {
  assert(action.kind == kActionPick);
  return action.parameters<PickParameters>();
}

[[nodiscard]] inline PlaceParameters place_parameters(const ProcessAction& action) {
  assert(action.kind == kActionPlace);
  return action.parameters<PlaceParameters>();
}

// The part the jaws close on (pick) or hold (place).
[[nodiscard]] inline PartIndex gripped_part(const ProcessAction& action) {
  return action.kind == kActionPick ? pick_parameters(action).part : place_parameters(action).part;
}

}  // namespace fabplan::studgrid
