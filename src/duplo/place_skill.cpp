#include "duplo/place_skill.hpp"

#include "duplo/grip_rules.hpp"

namespace fabplan::duplo {

void PlaceSkill::propose(const Situation&, std::vector<ProcessAction>& out) const {
  const DuploWorld& world = *context_->world;
  std::vector<GridPose> targets;
  for (PartIndex p : world.held_parts()) {
    auto propose_at = [&](const GridPose& t) {
      const auto axis = place_axis(world, context_->fingers, p, world.grip_axis(p), t);
      if (!axis) return false;
      ProcessAction a;
      a.kind = kActionPlace;
      a.behaviours = kBehaviourMove | kBehaviourRelease;
      a.holder = world.holder(p);
      a.args = {p, t.i, t.j, t.level, t.rot, *axis};
      out.push_back(a);
      return true;
    };
    targets.clear();
    context_->goal_targets(p, targets);
    const auto& goal = context_->parts->parts[p].goal_pose;
    bool to_goal = false;
    for (const GridPose& t : targets) {
      if (propose_at(t) && goal && t == *goal) to_goal = true;
    }
    // A part that can go nowhere the goal wants waits aside.
    if (to_goal || !context_->set_aside) continue;
    targets.clear();
    context_->set_aside->places(world, p, context_->aside_places, targets);
    for (const GridPose& t : targets) propose_at(t);
  }
}

bool PlaceSkill::apply(const ProcessAction& action, const ManipulatorSet& manipulators, Transition& out) const {
  const DuploWorld& world = *context_->world;
  const PartIndex p = action.args[0];
  if (!manipulators.contains(world.holder(p))) return false;
  const GridPose pose = target_of(action);
  const Box box = box_of(*world.parts().parts[p].shape, pose);
  out.removes.push_back(world.grasp_attribute(p));
  if (world.on_plate_studs(box)) out.establishes.push_back(context_->placement(p, pose, kPlatePart, GridPose{}));
  std::vector<PartIndex> below;
  world.parts_below(box, below);
  for (PartIndex lower : below) out.establishes.push_back(context_->placement(p, pose, lower, world.pose(lower)));
  return true;
}

}  // namespace fabplan::duplo
