#include "shelf_registry.hpp"

#include <utility>

namespace shelf {

using fabplan::ModuleRole;

void register_shelf(fabplan::Registry& registry) {
  fabplan::DomainInfo d;
  d.name = "shelf";
  d.description = "boxes carried from a table into a shelf whose back slots are reachable only past empty front slots";
  // The names match the modules' name() (shelf_skills.hpp, free_gripper_module.hpp, ...).
  d.modules = {
      {ModuleRole::kWorldModel,
       "shelf.model",
       "where each box is (table, gripper, slot) and which slots are filled",
       {}},
      {ModuleRole::kSkill, "shelf.pick", "grasp a box that stands on the table", {}},
      {ModuleRole::kSkill, "shelf.place", "put a held box into its slot, if no box stands in front of that slot", {}},
      {ModuleRole::kManipulator,
       "shelf.free-gripper",
       "robots with one gripper each: grasps go to free grippers, releases to the holder",
       {}},
      {ModuleRole::kFilter,
       "shelf.back-first",
       "drop situations where a box stands in front of an empty slot (that slot can never be filled)",
       {}},
  };
  registry.add(std::move(d));
}

}  // namespace shelf
