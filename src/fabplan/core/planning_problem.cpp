#include "fabplan/core/planning_problem.hpp"

namespace fabplan {

bool is_goal(const Situation& situation, const Situation& goal, const AttributeTable& table) {
  // Both id lists are sorted: one merge pass.
  auto g = goal.ids().begin();
  const auto g_end = goal.ids().end();
  for (AttributeId id : situation.ids()) {
    while (g != g_end && *g < id) return false;  // a goal attribute is missing
    if (g != g_end && *g == id) {
      ++g;
    } else if (table.traits(id).counted) {
      return false;
    }
  }
  return g == g_end;
}

ManipulatorMask occupied_manipulators(const Situation& situation, const AttributeTable&) {
  static_assert(kMaxManipulators == 64, "Situation::occupied() holds 64 manipulators");
  return situation.occupied();
}

}  // namespace fabplan
