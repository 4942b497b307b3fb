#pragma once
// Planning a stud-grid problem end to end, and the plan in domain terms: each step
// names its parts, gripper, jaw axis and, for a place, the target pose.

#include <optional>
#include <string>
#include <vector>

#include "fabplan/search/best_first_search.hpp"
#include "fabplan/studgrid/problem.hpp"

namespace fabplan::studgrid {

// A plan's outcome is the search's (solved, no plan, a limit reached).
using PlanStatus = search::SearchStatus;
using search::to_string;

struct StudGridStep {
  int index = 0;  // 1-based
  StudGridActionKind kind = kActionPick;
  std::vector<ManipulatorId> manipulators;
  PartIndex grip_part = 0;
  int axis = 0;                  // scene axis the jaws close along: 0 = X, 1 = Z
  std::vector<PartIndex> parts;  // all that moves, grip_part first
  std::vector<GridPose> poses;   // place: the new pose of each of `parts`
  GridPose target;               // place: pose of grip_part
  bool to_goal = false;          // place: every placed part lands in its goal pose
  bool from_feeder = false;      // pick: taken from the part's feeder
  // The top tool: the strip of studs along `axis` it engages. A pick engages the strip its place
  // will press (the tool holds the part by those studs).
  std::optional<PressStrip> press;
};

struct StudGridPlan {
  PlanStatus status = PlanStatus::kNoPlan;
  std::string reason;  // why, when not solved
  std::string config;
  std::vector<StudGridStep> steps;
  search::SearchStatistics stats;
  double search_ms = 0;
  double total_ms = 0;  // analysis + search + plan extraction (set by plan_stud_grid)
};

// What one step of a plan does, in domain terms: the parts a pick lifts (the
// gripped part first, with what comes up with it), where a place puts each part
// it carries and whether they all land in their goal poses. Reads the world at
// the situation before the step, which it loads. `index` is 1-based.
[[nodiscard]] StudGridStep describe_step(StudGridProblem& problem, const search::PlanStep& step,
                                         const Situation& before, int index);

// Searches and turns the result into steps.
[[nodiscard]] StudGridPlan solve(StudGridProblem& problem, const search::SearchConfig& config,
                                 const search::SearchLimits& limits);

// Sets up the problem from layouts and solves it; total_ms covers both.
struct PlanRun {
  std::unique_ptr<StudGridProblem> problem;
  StudGridPlan plan;
};
[[nodiscard]] PlanRun plan_stud_grid(const Layout& goal, const Layout& scene, const search::SearchConfig& config,
                                     const search::SearchLimits& limits, StudGridOptions options = {});

}  // namespace fabplan::studgrid
