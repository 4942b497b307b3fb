#include "duplo/deadlock_predictor.hpp"

#include "duplo/grip_rules.hpp"
#include "duplo/place_skill.hpp"

namespace fabplan::duplo {

const InsertionOrder* DeadlockPredictor::parent_order() const {
  const DuploWorld& world = *context_->world;
  if (cached_generation_ != world.generation()) {
    cached_generation_ = world.generation();
    cached_stuck_ = !check_->stuck_parts(world.built_flags(), &cached_order_).empty();
  }
  return cached_stuck_ ? nullptr : &cached_order_;
}

bool DeadlockPredictor::rejects(const Situation&, const ProcessAction& action, const Situation&) const {
  if (action.kind != kActionPlace) return false;
  const PartIndex h = action.args[0];
  const GridPose target = PlaceSkill::target_of(action);
  return context_->world->carried(h).size() > 1 ? dooms_set(h, target) : dooms(h, target);
}

bool DeadlockPredictor::dooms_set(PartIndex h, const GridPose& target) const {
  const DuploWorld& world = *context_->world;
  // The parts that land in their goal poses count as built (a sub-assembly
  // completes from below, so landing in place is enough for this test).
  built_ = world.built_flags();
  bool any = false;
  for (PartIndex m : world.carried(h)) {
    const auto& goal = world.parts().parts[m].goal_pose;
    if (goal && *goal == carried_pose(world, h, m, target)) {
      built_[static_cast<std::size_t>(m)] = 1;
      any = true;
    }
  }
  if (!any || !parent_order()) return false;
  return !check_->can_complete(built_);
}

bool DeadlockPredictor::dooms(PartIndex p, const GridPose& target) const {
  const DuploWorld& world = *context_->world;
  const DuploPart& part = world.parts().parts[p];
  if (!part.goal_pose || target != *part.goal_pose) return false;
  // p becomes built when it lands on the plate or on a built part, as in the goal.
  bool becomes_built = false;
  for (const GoalSupport& s : context_->goal_supports[static_cast<std::size_t>(p)]) {
    if (s.support == kPlatePart || world.built(s.support)) {
      becomes_built = true;
      break;
    }
  }
  if (!becomes_built) return false;
  const InsertionOrder* order = parent_order();
  if (!order || check_->still_completes_with_first(*order, p)) return false;
  built_ = world.built_flags();
  built_[p] = 1;
  return !check_->can_complete(built_);
}

}  // namespace fabplan::duplo
