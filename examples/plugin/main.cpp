// shelf_planner: a domain of its own planned by fabplan's search, built against the installed
// package. Exit status: 0 when a plan was found, 1 when not (or on an error), 2 for a bad argument.

#include <exception>
#include <iostream>
#include <string_view>
#include <vector>

#include "fabplan/core/registry.hpp"
#include "fabplan/search/best_first_search.hpp"
#include "fabplan/search/search_config.hpp"
#include "fabplan/studgrid/register_domain.hpp"
#include "plan_report.hpp"
#include "shelf_arguments.hpp"
#include "shelf_domain.hpp"
#include "shelf_registry.hpp"

namespace {

constexpr int kExitSolved = 0;
constexpr int kExitNotSolved = 1;
constexpr int kExitBadArgument = 2;
constexpr int kRobots = 2;

int run(const shelf::ShelfSize& size) {
  fabplan::Registry registry;
  shelf::register_shelf(registry);
  fabplan::studgrid::register_stud_grid(registry);
  shelf::print_registry(std::cout, registry);

  const fabplan::search::SearchConfig* config = fabplan::search::find_config("paper");
  if (!config) {
    std::cerr << "shelf_planner: this fabplan has no search configuration \"paper\"\n";
    return kExitNotSolved;
  }

  shelf::ShelfDomain domain(size, kRobots);
  fabplan::PlanningProblem problem = domain.problem();
  std::cout << "\nShelf of " << size.columns << " column(s) x " << size.rows
            << " row(s): " << domain.attributes().boxes() << " boxes on the table, " << kRobots
            << " robots with a gripper each; search \"" << config->name << "\" (" << config->description << ")\n";

  const fabplan::search::SearchResult result =
      fabplan::search::best_first_search(problem, *config, fabplan::search::SearchLimits{});
  if (result.status == fabplan::search::SearchStatus::kSolved) {
    shelf::print_plan(std::cout, problem, domain.attributes(), result.steps);
  }
  std::cout << "Status: " << fabplan::search::to_string(result.status);
  if (result.stop != fabplan::search::StopReason::kNone) {
    std::cout << " (" << fabplan::search::to_string(result.stop) << ")";
  }
  if (result.status == fabplan::search::SearchStatus::kSolved) std::cout << ", plan cost " << result.plan_cost;
  std::cout << "\n" << fabplan::search::to_text(result.stats) << "\n";
  return result.status == fabplan::search::SearchStatus::kSolved ? kExitSolved : kExitNotSolved;
}

}  // namespace

int main(int argc, char** argv) {
  const std::vector<std::string_view> args(argv + (argc > 0 ? 1 : 0), argv + argc);
  const shelf::Arguments arguments = shelf::parse_arguments(args);
  if (arguments.help) {
    std::cout << shelf::usage();
    return kExitSolved;
  }
  if (!arguments.error.empty()) {
    std::cerr << "shelf_planner: " << arguments.error << "\n" << shelf::usage();
    return kExitBadArgument;
  }
  try {
    return run(arguments.size);
  } catch (const std::exception& e) {
    std::cerr << "shelf_planner: " << e.what() << "\n";
    return kExitNotSolved;
  }
}
