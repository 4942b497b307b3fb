#pragma once
// Planning a model the way `fabplan plan` does, as one call: the inputs read, the cell set up,
// the search run and the plan as the plan file's document. The fabplan program and the Python
// module both plan through it, so they give the same plan for the same request.

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>

#include "fabplan/api/inputs.hpp"
#include "fabplan/cell/cell_file.hpp"
#include "fabplan/plan/plan_document.hpp"
#include "fabplan/search/limits.hpp"
#include "fabplan/studgrid/solve.hpp"

namespace fabplan::api {

// What `fabplan plan` is told (its options of the same names, README.md).
struct PlanRequest {
  InputOptions input;
  std::string config = "fast";  // fast or paper
  search::SearchLimits limits;
  int robots = 1;                // the built-in cell's robots, when no cell file is given
  std::string cell_file;         // fabplan.cell/1; empty: the built-in cell
  std::string grasp = "single";  // single or multi
  std::string feeders;           // "" or "auto"
  bool deadlock_prediction = true;
  bool bottom_up = true;
  bool reach = false;     // reachability with the built-in cell
  bool no_reach = false;  // no reachability with a cell file
  // Told what is being done ("reading the inputs", "searching"), for limits that name it.
  std::function<void(const char* phase)> on_phase;
  // Asked for the search's limits just before it starts, given `limits`: a caller whose own time
  // limit covers reading the inputs gives the search what is left of it.
  std::function<search::SearchLimits(const search::SearchLimits& limits)> limits_at_search;
};

// A request planned. Not copyable: the run's problem points into the inputs and the cell.
struct PlannedModel {
  Inputs inputs;
  cell::CellDescription cell;
  search::SearchConfig config;
  bool multi_grasp = false;
  studgrid::PlanRun run;

  PlannedModel() = default;
  PlannedModel(const PlannedModel&) = delete;
  PlannedModel& operator=(const PlannedModel&) = delete;

  [[nodiscard]] const studgrid::StudGridPlan& plan() const { return run.plan; }
  [[nodiscard]] bool solved() const { return run.plan.status == studgrid::PlanStatus::kSolved; }
};

// Throws InputError for bad input (a file, line and reason), before any search.
[[nodiscard]] std::unique_ptr<PlannedModel> plan_model(PlanRequest request);

// The plan as the plan file's document, with what the request changed about the problem recorded
// (docs/plan-format.md). A solved plan is checked against the rules of plan-format.md first:
// `name` names it when it breaks one (std::logic_error: a planner bug, not bad input).
[[nodiscard]] plan::PlanDocument plan_document(const PlannedModel& planned, const PlanRequest& request,
                                               const std::string& name);

}  // namespace fabplan::api
