#include "duplo/deadlock_predictor.hpp"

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
  return action.kind == kActionPlace && dooms(action.args[0], PlaceSkill::target_of(action));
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
