#include "fabplan/studgrid/register_domain.hpp"

namespace fabplan::studgrid {

void register_stud_grid(Registry& registry) {
  DomainInfo d;
  d.name = "stud-grid";
  d.description =
      "parts on a stud grid (LEGO DUPLO, LEGO System) on a base plate, built by robots with side jaws or a top tool "
      "(LDraw models)";
  d.modules = {
      {ModuleRole::kAnalyzer,
       "stud-grid.brick-analyzer",
       "Placement attributes between every plugged pair of parts, Fixpoint for the base plate",
       {}},
      {ModuleRole::kWorldModel,
       "stud-grid.world",
       "stud-column occupancy and part poses derived from a situation's attributes",
       {}},
      {ModuleRole::kSkill,
       "stud-grid.pickup",
       "grasp and lift a free-standing part (single grasp): jaws along or across it, or the top tool on its studs",
       {{"--config", "fast", "skip picks whose part cannot be put down anywhere (one gripper)"}}},
      {ModuleRole::kSkill, "stud-grid.place", "put a held part where the goal wants it relative to its supports", {}},
      {ModuleRole::kFilter,
       "stud-grid.deadlock-prediction",
       "drop situations where a missing goal part can no longer be inserted (assembly by disassembly)",
       {{"--no-deadlock-prediction", "", "switch it off"}}},
      {ModuleRole::kManipulator,
       "cell.robot-gripper",
       "robots with one gripper each: grasps go to free grippers, releases to the holder",
       {{"--robots", "N", "robots in the default cell"}}},
  };
  registry.add(std::move(d));
}

}  // namespace fabplan::studgrid
