#pragma once
// Writing plans: the fabplan.plan/1 file (plan-format.md) and the readable
// text the CLI prints. Both come from the same StudGridPlan.

#include <optional>
#include <string>

#include <nlohmann/json_fwd.hpp>

#include "fabplan/plan/plan_document.hpp"
#include "fabplan/studgrid/solve.hpp"

namespace fabplan::sim {

struct PlanFileInfo {
  std::string goal_file;
  std::optional<std::string> scene_file;     // null when the scene was generated
  std::optional<std::string> scene_ldraw;    // the generated scene's text
  double parse_ms = 0;                       // reading the LDraw files (reported apart from planning)
  std::optional<plan::PlanOptions> options;  // what `plan` was told that changes the problem
};

// The plan as the plan file's document (plan/plan_document.hpp).
[[nodiscard]] plan::PlanDocument make_plan_document(const studgrid::StudGridProblem& problem,
                                                    const studgrid::StudGridPlan& plan, const PlanFileInfo& info);

// make_plan_document, written by plan::write_plan.
[[nodiscard]] nlohmann::json plan_to_json(const studgrid::StudGridProblem& problem, const studgrid::StudGridPlan& plan,
                                          const PlanFileInfo& info);

// One line per step: "  3  pick   red 2x4 brick [12]   from cell 4,7 level 0   jaws along z   robot1 gripper1".
[[nodiscard]] std::string plan_to_text(const studgrid::StudGridProblem& problem, const studgrid::StudGridPlan& plan);

// The statistics block with fixed wording, for people and scripts.
[[nodiscard]] std::string stats_to_text(const studgrid::StudGridPlan& plan, double parse_ms);

}  // namespace fabplan::sim
