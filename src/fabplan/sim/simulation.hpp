#pragma once
// A fabplan.plan/1 file executed in a robot cell: its steps become jobs for
// exec::execute (tool poses from the DUPLO grid, held parts and standing parts
// as boxes), and the result is written as a fabplan.timeline/1 file
// (docs/timeline-format.md).

#include <string>

#include <nlohmann/json_fwd.hpp>

#include "fabplan/cell/cell_file.hpp"
#include "fabplan/exec/execution.hpp"
#include "fabplan/plan/plan_document.hpp"
#include "fabplan/studgrid/catalogue.hpp"
#include "fabplan/studgrid/layout.hpp"

namespace fabplan::sim {

struct Simulation {
  Eigen::Isometry3d cell_from_plate = Eigen::Isometry3d::Identity();
  std::vector<exec::Job> jobs;
  exec::Execution execution;
};

// Throws InputError(plan_name, 0, reason) for a plan that breaks a rule of plan-format.md on the scene
// (as plan::check_plan finds it, the goal aside), and for steps the cell cannot run
// ("steps[3].manipulators: none of [\"robot2\"] is a robot or gripper of the cell").
[[nodiscard]] Simulation simulate_plan(const plan::PlanDocument& plan, const std::string& plan_name,
                                       const studgrid::Layout& scene, const studgrid::PartCatalogue& catalogue,
                                       const cell::CellDescription& cell, bool reassign = false);

[[nodiscard]] nlohmann::json timeline_to_json(const Simulation& simulation, const cell::CellDescription& cell,
                                              const std::string& plan_file, const std::string& cell_file);

// The plan with "start_s" and "end_s" on every step from the parallel schedule, and the
// manipulators that run it (the cell's, reassigned steps included); the steps in the
// schedule's order, numbered again from 1, and the feeder parts named again in that order.
void add_schedule(plan::PlanDocument& plan, const Simulation& simulation, const cell::CellDescription& cell);

// The timeline for the plan add_schedule wrote to `plan_file`: that plan lists
// its steps in the schedule's order and numbers them again from 1, so the
// timeline's steps and issues take the same numbers (the viewer pairs steps by
// number).
void number_as_scheduled(nlohmann::json& timeline, const Simulation& simulation, const std::string& plan_file);

}  // namespace fabplan::sim
