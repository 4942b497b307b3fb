#include "shelf_skills.hpp"

namespace shelf {

using fabplan::AttributeId;
using fabplan::AttributeTable;
using fabplan::ManipulatorSet;
using fabplan::PartIndex;
using fabplan::ProcessAction;

namespace {

// The gripper of a set: the member that can hold `box` (robots have no held attribute).
fabplan::ManipulatorId gripper_in(const ManipulatorSet& set, const ShelfAttributes& attributes, PartIndex box) {
  for (std::uint8_t k = 0; k < set.count; ++k) {
    if (attributes.held(box, set.ids[k]) != AttributeTable::kMissing) return set.ids[k];
  }
  return fabplan::kNoManipulator;
}

}  // namespace

void PickSkill::propose(const fabplan::Situation& /*situation*/, std::vector<ProcessAction>& out) const {
  for (PartIndex box = 0; box < attributes_->boxes(); ++box) {
    if (model_->place(box) != BoxPlace::kTable) continue;
    ProcessAction action;
    action.kind = kPick;
    action.behaviours = fabplan::kBehaviourMove | fabplan::kBehaviourGrasp;
    action.set_parameters(BoxParameters{box});
    out.push_back(action);
  }
}

bool PickSkill::apply(const ProcessAction& action, const ManipulatorSet& manipulators, fabplan::Transition& out) const {
  const PartIndex box = action.parameters<BoxParameters>().box;
  const fabplan::ManipulatorId gripper = gripper_in(manipulators, *attributes_, box);
  if (gripper == fabplan::kNoManipulator) return false;
  out.removes.push_back(attributes_->on_table(box));
  out.establishes.push_back(attributes_->held(box, gripper));
  return true;
}

void PlaceSkill::propose(const fabplan::Situation& /*situation*/, std::vector<ProcessAction>& out) const {
  for (PartIndex box = 0; box < attributes_->boxes(); ++box) {
    if (model_->place(box) != BoxPlace::kHeld || !model_->reachable(box)) continue;
    ProcessAction action;
    action.kind = kPlace;
    action.behaviours = fabplan::kBehaviourMove | fabplan::kBehaviourRelease;
    action.holder = model_->holder(box);  // only the gripper that holds it can let go of it
    action.set_parameters(BoxParameters{box});
    out.push_back(action);
  }
}

bool PlaceSkill::apply(const ProcessAction& action, const ManipulatorSet& manipulators,
                       fabplan::Transition& out) const {
  if (!manipulators.contains(action.holder)) return false;
  const PartIndex box = action.parameters<BoxParameters>().box;
  const AttributeId held = attributes_->held(box, action.holder);
  if (held == AttributeTable::kMissing) return false;
  out.removes.push_back(held);
  out.establishes.push_back(attributes_->in_slot(box));
  return true;
}

}  // namespace shelf
