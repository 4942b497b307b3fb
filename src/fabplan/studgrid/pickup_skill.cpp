#include "fabplan/studgrid/pickup_skill.hpp"

#include <algorithm>
#include <cmath>
#include <optional>

#include "fabplan/studgrid/grip_rules.hpp"

namespace fabplan::studgrid {

void PickupSkill::propose(const Situation&, std::vector<ProcessAction>& out) const {
  const StudGridWorld& world = *context_->world;
  const bool hints = context_->hints && context_->gripper_count() == 1;
  if (hints && !world.held_parts().empty()) return;  // the only gripper is busy
  know_goal_cells();
  // With the hint, parts lying on the goal's site are cleared first: they must
  // move anyway, and nothing on the site can be finished while they lie there.
  std::vector<ProcessAction> clearing;
  for (PartIndex p = 1; p < static_cast<PartIndex>(world.part_count()); ++p) {
    if (world.state(p) != PartState::kStanding) continue;
    // The hints never take a built part out again: skip it before any grid work.
    if (hints && world.built(p)) continue;
    const PartShape& shape = *world.parts().parts[p].shape;
    const int grasps = shape.symmetry_period() == 1 ? 1 : 2;
    // On the goal's footprint is within its finger room: ask the narrower question only then.
    const bool maybe_in_the_way = hints && context_->set_aside && context_->set_aside->maybe_in_the_way(world, p);
    const bool in_the_way = maybe_in_the_way && context_->set_aside->in_the_way(world, p);
    // A hint picks a part only for its goal or to move it out of the way: most parts wait
    // for their supports, which is quicker to see than whether the fingers get at them.
    const bool may_fit = hints && goal_cells_may_fit(p);
    if (hints && !maybe_in_the_way && !may_fit) continue;
    std::optional<ProcessAction> aside;
    bool proposed = false;
    // One grasp that gets the part to its goal is enough (hints): every such grasp
    // leads to the same situation once the part is placed.
    for (int local = 0; local < grasps && !proposed; ++local) {
      // The hints ask first whether the part could go to its goal (the rarer yes), then
      // whether the fingers get at it where it lies.
      const bool to_goal = may_fit && can_go_to_goal_after_lifting(p, local);
      if (hints && !to_goal && !(maybe_in_the_way && !aside)) continue;
      // Without hints, multi grasp offers every part with what comes up with
      // it; the hints only ever pick parts that can go straight to their goal.
      const auto axis = context_->multi_grasp && !hints
                            ? lift_axis(*context_->world, context_->fingers, p, local, lifted_)
                            : pick_axis(world, context_->fingers, p, local);
      if (!axis) continue;
      const ProcessAction a =
          pick_action(PickParameters{.part = p, .grasp = static_cast<std::uint8_t>(local), .axis = jaw_axis(*axis)});
      if (!hints) {
        out.push_back(a);
      } else if (to_goal) {
        (in_the_way ? clearing : out).push_back(a);
        proposed = true;
      } else {
        aside = a;
      }
    }
    // Beside the footprint, moving it aside is one option among the others.
    if (!proposed && aside) (in_the_way ? clearing : out).push_back(*aside);
  }
  // Clearing moves commute: one at a time, in part order, spares the search
  // every permutation of them.
  if (!clearing.empty()) {
    out.assign(1, clearing.front());
    return;
  }
  propose_feeder_picks(hints, out);
}

void PickupSkill::propose_feeder_picks(bool hints, std::vector<ProcessAction>& out) const {
  const StudGridWorld& world = *context_->world;
  const StudGridParts& parts = *context_->parts;
  // A feeder's parts are interchangeable: offer only the first still in it. Only the first is
  // ever taken, so those taken are the first of its list: find the rest's start by halving.
  first_in_feeders_.clear();
  for (const std::vector<PartIndex>& in_feeder : parts.feeder_parts) {
    const auto first = std::partition_point(in_feeder.begin(), in_feeder.end(),
                                            [&](PartIndex p) { return world.state(p) != PartState::kAbsent; });
    if (first != in_feeder.end()) first_in_feeders_.push_back(*first);
  }
  std::sort(first_in_feeders_.begin(), first_in_feeders_.end());  // in part order, as the actions always came
  for (PartIndex p : first_in_feeders_) {
    const PartShape& shape = *parts.parts[static_cast<std::size_t>(p)].shape;
    const int grasps = shape.symmetry_period() == 1 ? 1 : 2;
    const auto& goal = parts.parts[static_cast<std::size_t>(p)].goal_pose;
    for (int local = 0; local < grasps; ++local) {
      if (!context_->fingers.can_span(local == 0 ? shape.studs_x : shape.studs_z)) continue;
      if (hints &&
          !(goal && place_axis(world, context_->fingers, p, local, *goal) && !(veto_ && veto_->dooms(p, *goal)))) {
        continue;
      }
      // The feeder presents the part unturned: the jaws' axis is the grasp's.
      out.push_back(pick_action(PickParameters{
          .part = p, .grasp = static_cast<std::uint8_t>(local), .axis = jaw_axis(local), .from_feeder = true}));
      if (hints) break;  // one grasp that reaches the goal is enough
    }
  }
}

void PickupSkill::know_goal_cells() const {
  const StudGridWorld& world = *context_->world;
  if (goal_cells_.size() != world.part_count()) {
    goal_cells_.assign(world.part_count(), GoalCells{});
    for (PartIndex q = 1; q < static_cast<PartIndex>(world.part_count()); ++q) {
      if (!context_->parts->parts[q].goal_pose) continue;
      GoalCells& g = goal_cells_[static_cast<std::size_t>(q)];
      g.box = context_->parts->goal_box(q);
      // The housing is centred on the grip: half its length from the box's centre, and a cell for rounding.
      const FingerGeometry& f = context_->fingers;
      const double half_cells = std::max(f.body_along_mm, f.body_across_mm) / 2 / f.family->pitch_mm();
      const int grow = static_cast<int>(std::ceil(half_cells)) + 1 + f.strip_cells;
      g.reach = Box{g.box.i - grow, g.box.j - grow, g.box.ex + 2 * grow, g.box.ez + 2 * grow, 0, kMaxLevels};
      g.in_grid = world.grid().contains(g.box);
      g.on_plate = world.on_plate_studs(g.box);
    }
  }
}

bool PickupSkill::goal_cells_may_fit(PartIndex p) const {
  const StudGridWorld& world = *context_->world;
  const StudGridPart& part = context_->parts->parts[static_cast<std::size_t>(p)];
  if (!part.goal_pose || *part.goal_pose == world.pose(p)) return false;  // nowhere to go, or already there
  const GoalCells& goal = goal_cells_[static_cast<std::size_t>(p)];       // propose knows them
  // Where p itself stands in those cells or under them, only lifting it out tells.
  if (world.box(p).overlaps_footprint(goal.box)) return true;
  // place_cells_fit, cheapest question first: most goals wait for what they plug onto.
  if (!goal.on_plate && !world.any_part_below(goal.box)) return false;
  return goal.in_grid && !world.grid().any_at_or_above(goal.box, goal.box.level);
}

bool PickupSkill::can_go_to_goal_after_lifting(PartIndex p, int local_axis) const {
  const auto& goal = context_->parts->parts[p].goal_pose;
  if (!goal || *goal == context_->world->pose(p)) return false;  // nowhere to go, or already there
  // Ask the place rules on the world with p lifted out of its cells, where they look at them.
  // The goal's cells fit (goal_cells_may_fit) unless p stands in them: then only the fingers are left to ask.
  StudGridWorld& world = *context_->world;
  const Box box = world.box(p);
  const GoalCells& cells = goal_cells_[static_cast<std::size_t>(p)];
  const bool in_reach = box.overlaps_footprint(cells.reach);
  if (in_reach) world.grid().remove(box);
  const bool fits = box.overlaps_footprint(cells.box)
                        ? place_axis(world, context_->fingers, p, local_axis, *goal).has_value()
                        : place_fingers_axis(world, context_->fingers, p, local_axis, *goal).has_value();
  if (in_reach) world.grid().add(box);
  return fits && !(veto_ && veto_->dooms(p, *goal));
}

bool PickupSkill::apply(const ProcessAction& action, const ManipulatorSet& manipulators, Transition& out) const {
  const PickParameters pick = pick_parameters(action);
  const ManipulatorId gripper = context_->gripper_of(manipulators);
  if (gripper == kNoManipulator) return false;
  context_->world->placements_of(pick.part, out.removes);
  AttributeTraits traits;
  traits.structural = false;
  traits.occupies = gripper;
  out.establishes.push_back(context_->table->intern(context_->types.grasp_key(pick.part, gripper, pick.grasp), traits));
  return true;
}

}  // namespace fabplan::studgrid
