#include "fabplan/studgrid/context.hpp"

#include <algorithm>

namespace fabplan::studgrid {

int StudGridContext::gripper_count() const {
  return static_cast<int>(std::count_if(manipulators->begin(), manipulators->end(),
                                        [](const Manipulator& m) { return m.kind == ManipulatorKind::kGripper; }));
}

ManipulatorId StudGridContext::gripper_of(const ManipulatorSet& set) const {
  for (std::uint8_t k = 0; k < set.count; ++k) {
    if ((*manipulators)[static_cast<std::size_t>(set.ids[k])].kind == ManipulatorKind::kGripper) return set.ids[k];
  }
  return kNoManipulator;
}

void StudGridContext::goal_targets(PartIndex p, std::vector<GridPose>& out) const {
  const std::size_t first = out.size();
  for (const GoalSupport& s : goal_supports[static_cast<std::size_t>(p)]) {
    GridPose pose;
    if (s.support == kPlatePart) {
      pose = GridPose{s.di, s.dj, 0, s.rot};
    } else {
      // With hints only the goal pose itself: a goal-shaped sub-assembly built
      // on parts lying elsewhere has to be taken apart again (single grasp).
      if (hints && !world->built(s.support)) continue;
      if (world->state(s.support) != PartState::kStanding) continue;
      const GridPose& sp = world->pose(s.support);
      if (sp.rot != s.support_rot) continue;  // the offset only holds for the goal's orientation
      pose = GridPose{sp.i + s.di, sp.j + s.dj, sp.level + parts->parts[s.support].shape->height_levels, s.rot};
    }
    if (std::find(out.begin() + static_cast<std::ptrdiff_t>(first), out.end(), pose) == out.end()) out.push_back(pose);
  }
}

AttributeId StudGridContext::placement(PartIndex upper, const GridPose& upper_pose, PartIndex lower,
                                       const GridPose& lower_pose) const {
  AttributeTraits traits;
  // Facts about parts the goal does not use never need undoing.
  traits.counted = parts->is_goal_part(upper) && parts->is_goal_part(lower);
  return table->intern(types.placement_key(upper, upper_pose, lower, lower_pose), traits);
}

}  // namespace fabplan::studgrid
