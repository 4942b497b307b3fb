#include "fabplan/studgrid/deadlock_predictor.hpp"

#include "fabplan/studgrid/action_parameters.hpp"
#include "fabplan/studgrid/grip_rules.hpp"

namespace fabplan::studgrid {

const InsertionOrder* DeadlockPredictor::parent_order() const {
  const StudGridWorld& world = *context_->world;
  if (cached_generation_ != world.generation()) {
    cached_generation_ = world.generation();
    if (auto it = derived_.find(world.situation_hash()); it != derived_.end()) {
      cached_order_ = std::move(it->second);
      derived_.erase(it);
      cached_stuck_ = false;
    } else {
      auto fresh = std::make_shared<InsertionOrder>();
      cached_stuck_ = !check_->stuck_parts(world.built_flags(), fresh.get()).empty();
      cached_order_ = std::move(fresh);
    }
  }
  return cached_stuck_ ? nullptr : cached_order_.get();
}

void DeadlockPredictor::remember(const Situation& child, std::shared_ptr<const InsertionOrder> order) const {
  // Bounded: a large search forgets the orders of children it never expanded.
  if (derived_.size() >= 65536) derived_.clear();
  derived_.insert_or_assign(child.hash(), std::move(order));
}

bool DeadlockPredictor::rejects(const Situation&, const ProcessAction& action, const Situation& child) const {
  const StudGridWorld& world = *context_->world;
  if (action.kind != kActionPlace) {
    const PartIndex h = pick_parameters(action).part;
    // Lifting a part that is not built leaves what is built, and so the order,
    // as it was (nothing built hangs on a part that is not).
    const bool keeps_built = world.state(h) != PartState::kStanding || !world.built(h);
    if (parent_order() && keeps_built) remember(child, cached_order_);
    return false;
  }
  const PlaceParameters place = place_parameters(action);
  const PartIndex h = place.part;
  const GridPose& target = place.target;
  if (world.carried(h).size() > 1) return dooms_set(h, target);
  if (dooms(h, target)) return true;
  if (child_known_) {
    remember(child, child_keeps_parent_order_ ? cached_order_
                                              : std::make_shared<const InsertionOrder>(std::move(child_order_)));
  }
  return false;
}

bool DeadlockPredictor::dooms(PartIndex p, const GridPose& target) const {
  child_known_ = false;
  child_keeps_parent_order_ = false;
  const StudGridWorld& world = *context_->world;
  const StudGridPart& part = world.parts().parts[p];
  const InsertionOrder* order = parent_order();
  // p becomes built when it lands on the plate or on a built part, as in the goal.
  bool becomes_built = false;
  if (part.goal_pose && target == *part.goal_pose) {
    for (const GoalSupport& s : context_->goal_supports[static_cast<std::size_t>(p)]) {
      if (s.support == kPlatePart || world.built(s.support)) {
        becomes_built = true;
        break;
      }
    }
  }
  if (!becomes_built) {
    child_known_ = child_keeps_parent_order_ = order != nullptr;
    return false;
  }
  if (!order) return false;  // already stuck: not pruned further
  if (check_->after_inserting_first(*order, p, &child_order_)) {
    child_known_ = true;
    return false;
  }
  if (check_->covers_a_missing_part(world.built_flags(), p)) return true;
  built_ = world.built_flags();
  built_[static_cast<std::size_t>(p)] = 1;
  if (!check_->stuck_parts(built_, &child_order_).empty()) return true;
  child_known_ = true;
  return false;
}

bool DeadlockPredictor::dooms_set(PartIndex h, const GridPose& target) const {
  const StudGridWorld& world = *context_->world;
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

}  // namespace fabplan::studgrid
