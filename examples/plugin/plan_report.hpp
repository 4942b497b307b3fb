#pragma once
// What shelf_planner prints: the registered domains, and a plan in words with the shelf it fills.

#include <ostream>
#include <vector>

#include "fabplan/core/manipulator.hpp"
#include "fabplan/core/planning_problem.hpp"
#include "fabplan/core/registry.hpp"
#include "fabplan/search/best_first_search.hpp"
#include "shelf_attributes.hpp"

namespace shelf {

// Every domain with its modules (role, name, description) and their options.
void print_registry(std::ostream& out, const fabplan::Registry& registry);

// One line per step, read from the situation before it (search::for_each_step), then the shelf
// with the number of the step that filled each slot.
void print_plan(std::ostream& out, fabplan::PlanningProblem& problem, const ShelfAttributes& attributes,
                const std::vector<fabplan::search::PlanStep>& steps);

}  // namespace shelf
