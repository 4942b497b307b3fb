#pragma once
// A* (and weighted A*) over situations: the loop is written once, statistics
// are kept in fixed fields, limits stop it with a result instead of a crash.

#include <functional>
#include <string>
#include <vector>

#include "fabplan/core/planning_problem.hpp"
#include "fabplan/search/limits.hpp"
#include "fabplan/search/search_config.hpp"
#include "fabplan/search/statistics.hpp"

namespace fabplan::search {

enum class SearchStatus { kSolved, kNoPlan, kLimitReached };

[[nodiscard]] const char* to_string(SearchStatus status);

struct PlanStep {
  ProcessAction action;
  ManipulatorSet manipulators;
};

struct SearchResult {
  SearchStatus status = SearchStatus::kNoPlan;
  StopReason stop = StopReason::kNone;
  std::vector<PlanStep> steps;
  SearchStatistics stats;
  double plan_cost = 0;  // sum of edge weights along the plan
};

[[nodiscard]] SearchResult best_first_search(PlanningProblem& problem, const SearchConfig& config,
                                             const SearchLimits& limits);

// Each step of a plan with the situation it starts from, what a domain reads to say what the
// step does: derived one after the other from the problem's initial situation, so the memory is
// that of one situation, not of one per step. Throws std::logic_error when a step does not apply.
void for_each_step(PlanningProblem& problem, const std::vector<PlanStep>& steps,
                   const std::function<void(const PlanStep& step, const Situation& before)>& visit);

}  // namespace fabplan::search
