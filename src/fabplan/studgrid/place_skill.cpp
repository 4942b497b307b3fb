#include "fabplan/studgrid/place_skill.hpp"

#include <algorithm>

#include "fabplan/studgrid/grip_rules.hpp"

namespace fabplan::studgrid {
namespace {

ProcessAction place_at(const StudGridWorld& world, PartIndex p, const GridPose& t, int axis) {
  return place_action(PlaceParameters{.part = p, .target = t, .axis = jaw_axis(axis)}, world.holder(p));
}

}  // namespace

void PlaceSkill::propose(const Situation&, std::vector<ProcessAction>& out) const {
  const StudGridWorld& world = *context_->world;
  std::vector<GridPose>& targets = targets_;
  for (PartIndex p : world.held_parts()) {
    if (world.carried(p).size() > 1) {
      propose_set(p, out);
      continue;
    }
    auto propose_at = [&](const GridPose& t) {
      const auto axis = place_axis(world, context_->fingers, p, world.grip_axis(p), t);
      if (!axis) return false;
      out.push_back(place_at(world, p, t, *axis));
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

void PlaceSkill::propose_set(PartIndex h, std::vector<ProcessAction>& out) const {
  StudGridWorld& world = *context_->world;
  // The set goes wherever one of its parts meets a goal support standing
  // outside it; the set keeps its turn.
  std::vector<GridPose> targets;
  std::vector<GridPose> part_targets;
  for (PartIndex m : world.carried(h)) {
    part_targets.clear();
    context_->goal_targets(m, part_targets);
    for (const GridPose& t : part_targets) {
      if (t.rot != world.pose(m).rot) continue;
      const GridPose& pm = world.pose(m);
      const GridPose& ph = world.pose(h);
      const GridPose th{t.i - pm.i + ph.i, t.j - pm.j + ph.j, t.level - pm.level + ph.level, ph.rot};
      if (std::find(targets.begin(), targets.end(), th) == targets.end()) targets.push_back(th);
    }
  }
  for (const GridPose& t : targets) {
    const auto axis = place_set_axis(world, context_->fingers, h, world.grip_axis(h), t);
    if (axis) out.push_back(place_at(world, h, t, *axis));
  }
}

bool PlaceSkill::apply(const ProcessAction& action, const ManipulatorSet& manipulators, Transition& out) const {
  const StudGridWorld& world = *context_->world;
  const PlaceParameters place = place_parameters(action);
  const PartIndex p = place.part;
  if (!manipulators.contains(world.holder(p))) return false;
  out.removes.push_back(world.grasp_attribute(p));
  // Each part of the set plugs onto what stands under it; the set's own
  // placements stay as they are.
  const GridPose& target = place.target;
  std::vector<PartIndex>& below = below_;
  for (PartIndex m : world.carried(p)) {
    const GridPose pose = carried_pose(world, p, m, target);
    const Box box = box_of(*world.parts().parts[m].shape, pose);
    if (world.on_plate_studs(box)) out.establishes.push_back(context_->placement(m, pose, kPlatePart, GridPose{}));
    below.clear();
    world.parts_below(box, below);
    for (PartIndex lower : below) out.establishes.push_back(context_->placement(m, pose, lower, world.pose(lower)));
  }
  return true;
}

}  // namespace fabplan::studgrid
