#pragma once
// What is asked: the initial and goal situations, and the modules that say
// which process actions and manipulators lead from one situation to the next.
// The domain owns the modules; the problem only points at them.

#include <cstddef>
#include <vector>

#include "fabplan/core/attribute.hpp"
#include "fabplan/core/manipulator.hpp"
#include "fabplan/core/modules.hpp"
#include "fabplan/core/situation.hpp"

namespace fabplan {

struct PlanningProblem {
  AttributeTable* attributes = nullptr;
  std::size_t part_count = 0;  // parts are indexed 0..part_count-1 in attributes
  std::vector<Manipulator> manipulators;
  Situation initial;
  Situation goal;
  SituationModel* model = nullptr;
  std::vector<const SkillModule*> skills;
  const ManipulatorModule* manipulator_module = nullptr;
  std::vector<const SituationFilter*> filters;
};

// The goal is reached when every goal attribute is established and nothing
// counted is established beyond them (nothing held, nothing misplaced).
[[nodiscard]] bool is_goal(const Situation& situation, const Situation& goal, const AttributeTable& table);

// The manipulators a situation keeps busy (attributes with traits.occupies).
[[nodiscard]] ManipulatorMask occupied_manipulators(const Situation& situation, const AttributeTable& table);

}  // namespace fabplan
