#pragma once
// The project's own plan checker: replays a plan (the typed document that
// plan/plan_reader.hpp reads, which has already checked every field's type) on a
// world model of stud cells built from the goal and scene layouts, and reports
// the first rule of plan-format.md ("What makes a plan valid") that a step breaks.
//
// Written independently of the planner's skills on purpose: it is the second,
// simpler implementation of the same rules, so a bug in the fast search code
// cannot hide behind the same bug here.

#include <string>

#include "fabplan/plan/plan_document.hpp"
#include "fabplan/studgrid/catalogue.hpp"
#include "fabplan/studgrid/layout.hpp"

namespace fabplan::plan {

struct CheckOptions {
  bool single_grasp = false;  // also require that every pick lifts exactly one part
};

struct CheckResult {
  bool valid = false;
  int step = 0;         // 1-based step that broke a rule; 0 when the problem is not a step's
  std::string message;  // "VALID steps=52 picks=26 places=26 moved=26" or the broken rule
  int steps = 0;
  int picks = 0;
  int places = 0;
  int moved = 0;  // distinct parts moved at least once
};

// `goal` must be mapped onto the scene's plate (make_goal_layout). Parts taken
// from feeders are looked up in `catalogue` by the feeder's part name.
[[nodiscard]] CheckResult check_plan(const studgrid::Layout& goal, const studgrid::Layout& scene,
                                     const PlanDocument& plan, const studgrid::PartCatalogue& catalogue,
                                     const CheckOptions& options = {});

// A plan the program is about to write to `file` must pass the checker: one that does not is a
// bug of the program, not bad input, so this throws std::logic_error naming the file and the
// broken rule (the command line's exit 30) and nothing is written.
void require_valid_plan_to_write(const studgrid::Layout& goal, const studgrid::Layout& scene, const PlanDocument& plan,
                                 const studgrid::PartCatalogue& catalogue, const std::string& file,
                                 const CheckOptions& options = {});

}  // namespace fabplan::plan
