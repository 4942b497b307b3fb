#pragma once
// A plan file checked and run as one call each, the way `fabplan validate` and `fabplan simulate`
// do it (and the Python module): what the plan was made with (its options) is the default for
// what the request leaves out.

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "fabplan/api/inputs.hpp"
#include "fabplan/cell/cell_file.hpp"
#include "fabplan/plan/plan_checker.hpp"
#include "fabplan/plan/plan_document.hpp"
#include "fabplan/sim/simulation.hpp"

namespace fabplan::api {

struct ValidateRequest {
  std::string goal;                  // empty: the plan's goal_file
  std::optional<std::string> scene;  // none: the plan's scene_ldraw, else its scene_file; "-": its scene_ldraw only
  std::optional<std::string> parts_file;  // none: the plan's
  std::optional<std::array<int, 2>> at;   // none: the plan's
  std::vector<std::string> skip_parts;    // empty: the plan's
  bool single_grasp = false;              // also require one part per pick (default: the plan's grasp)
  studgrid::LdrawReadOptions read;
};

// Replays the plan on the goal and scene; bad input (a model that cannot be read, a plan whose
// scene is missing) throws InputError.
[[nodiscard]] plan::CheckResult validate_plan(const plan::PlanDocument& plan, const std::string& plan_path,
                                              const ValidateRequest& request);

struct SimulateRequest {
  std::string cell_file;                  // empty: the plan's, else the built-in cell
  int robots = 0;                         // the built-in cell's robots; 0: as many as the plan's cell has
  std::optional<std::string> parts_file;  // none: the plan's
  std::vector<std::string> skip_parts;    // empty: the plan's
  bool reassign = false;                  // each pick to the robot that can start it first
  bool keep_robots = false;               // each step on the robot the plan names
  studgrid::LdrawReadOptions read;
};

struct SimulatedPlan {
  PlanScene scene;
  cell::CellDescription cell;
  std::string cell_file;  // empty: the built-in cell
  sim::Simulation simulation;
};

// Executes the plan in the cell; a plan the cell cannot run throws InputError naming the step.
[[nodiscard]] SimulatedPlan simulate_plan(const plan::PlanDocument& plan, const std::string& plan_path,
                                          const SimulateRequest& request);

}  // namespace fabplan::api
