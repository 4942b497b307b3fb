#include "fabplan/studgrid/solve.hpp"

#include <chrono>

#include "fabplan/studgrid/grip_rules.hpp"

namespace fabplan::studgrid {

StudGridStep describe_step(StudGridProblem& problem, const search::PlanStep& s, const Situation& before, int index) {
  const StudGridParts& parts = problem.parts();
  StudGridWorld& world = *problem.context().world;
  world.load(before);
  StudGridStep step;
  step.index = index;
  step.kind = static_cast<StudGridActionKind>(s.action.kind);
  for (std::uint8_t k = 0; k < s.manipulators.count; ++k) step.manipulators.push_back(s.manipulators.ids[k]);
  if (step.kind == kActionPick) {
    const PickParameters pick = pick_parameters(s.action);
    step.grip_part = pick.part;
    step.axis = scene_axis(pick.axis);
    step.from_feeder = pick.from_feeder;
    if (step.from_feeder || !world.lifted_with(step.grip_part, step.parts)) step.parts = {step.grip_part};
    if (problem.context().fingers.top_press()) step.press = PressStrip{};  // until its place is known
    return step;
  }
  const PlaceParameters place = place_parameters(s.action);
  step.grip_part = place.part;
  step.target = place.target;
  step.axis = scene_axis(place.axis);
  step.to_goal = true;
  for (PartIndex m : world.carried(step.grip_part)) {
    step.parts.push_back(m);
    step.poses.push_back(carried_pose(world, step.grip_part, m, step.target));
    const auto& goal = parts.parts[m].goal_pose;
    step.to_goal = step.to_goal && goal && *goal == step.poses.back();
  }
  const FingerGeometry& tool = problem.context().fingers;
  if (tool.top_press()) {
    step.press = press_strip(world, tool, box_of(*parts.parts[step.grip_part].shape, step.target), step.axis);
  }
  return step;
}

namespace {

// The top tool keeps hold of a part by the studs it took it by, so each pick engages the strip its
// part's next place presses, as the part lies at the pick: the same strip if the part keeps its
// turn (or turns half round, which maps its studs onto themselves), else the strip a quarter turn
// maps onto it, which lies on the other edge.
void hold_by_pressed_strip(const StudGridParts& parts, std::vector<StudGridStep>& steps) {
  for (std::size_t k = 0; k < steps.size(); ++k) {
    StudGridStep& pick = steps[k];
    if (pick.kind != kActionPick || !pick.press) continue;
    for (std::size_t n = k + 1; n < steps.size(); ++n) {
      const StudGridStep& place = steps[n];
      if (place.kind != kActionPlace || place.grip_part != pick.grip_part) continue;
      if (!place.press) break;
      pick.press = *place.press;
      const Box box = box_of(*parts.parts[place.grip_part].shape, place.target);
      const bool one_across = (place.axis == 0 ? box.ez : box.ex) == 1;
      if (pick.axis != place.axis && !one_across) pick.press->edge = 1 - pick.press->edge;
      break;
    }
  }
}

}  // namespace

StudGridPlan solve(StudGridProblem& problem, const search::SearchConfig& config, const search::SearchLimits& limits) {
  StudGridPlan plan;
  plan.config = config.name;
  if (problem.infeasible()) {
    plan.status = PlanStatus::kNoPlan;
    plan.reason = *problem.infeasible();
    return plan;
  }
  const search::SearchResult result = search::best_first_search(problem.problem(), config, limits);
  plan.stats = result.stats;
  plan.search_ms = result.stats.search_ms;
  plan.status = result.status;
  switch (result.status) {
    case search::SearchStatus::kSolved:
      break;
    case search::SearchStatus::kNoPlan:
      plan.reason = "the search explored every reachable situation (" + std::to_string(result.stats.expanded) +
                    " expanded) without reaching the goal";
      break;
    case search::SearchStatus::kLimitReached:
      plan.reason = std::string("stopped at the ") + search::to_string(result.stop) + " limit after " +
                    std::to_string(result.stats.expanded) + " situations expanded; best cost estimate reached " +
                    std::to_string(result.stats.best_estimate) + " of " +
                    std::to_string(result.stats.initial_estimate) + " at the start";
      break;
  }
  int index = 0;
  search::for_each_step(problem.problem(), result.steps, [&](const search::PlanStep& s, const Situation& before) {
    plan.steps.push_back(describe_step(problem, s, before, ++index));
  });
  hold_by_pressed_strip(problem.parts(), plan.steps);
  return plan;
}

PlanRun plan_stud_grid(const Layout& goal, const Layout& scene, const search::SearchConfig& config,
                       const search::SearchLimits& limits, StudGridOptions options) {
  const auto start = std::chrono::steady_clock::now();
  PlanRun run;
  options.skill_hints = options.skill_hints || config.domain_hints;
  options.deadlock_veto = options.skill_hints && config.deadlock_prediction;
  run.problem = std::make_unique<StudGridProblem>(goal, scene, std::move(options));
  run.plan = solve(*run.problem, config, limits);
  run.plan.total_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  return run;
}

}  // namespace fabplan::studgrid
