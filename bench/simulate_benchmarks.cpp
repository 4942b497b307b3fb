// Simulated execution of the house plan in the built-in cell, in-process (the
// plan made once, outside the timing): one robot's cycle, and the parallel
// schedule of two robots, for a plan made for one robot (`simulate --robots 2`)
// and for one made for two (`plan --robots 2`, where the schedule defers a pick).

#include <benchmark/benchmark.h>

#include <nlohmann/json.hpp>
#include <string>

#include "fabplan/cell/cell_file.hpp"
#include "fabplan/cell/robot_gripper_module.hpp"
#include "fabplan/search/search_config.hpp"
#include "fabplan/sim/plan_file.hpp"
#include "fabplan/sim/simulation.hpp"
#include "fabplan/studgrid/catalogue.hpp"
#include "fabplan/studgrid/layout.hpp"
#include "fabplan/studgrid/ldraw.hpp"
#include "fabplan/studgrid/solve.hpp"
#include "test_paths.hpp"

namespace {

using namespace fabplan;

void simulate_house(benchmark::State& state) {
  const auto planned_for = static_cast<int>(state.range(0));
  const auto robots = static_cast<int>(state.range(1));
  const studgrid::PartCatalogue catalogue = studgrid::PartCatalogue::builtin();
  const std::string dir = std::string(fabplan::test_paths::kSourceDir) + "/examples/duplo/";
  const studgrid::Layout scene =
      studgrid::make_scene_layout(studgrid::read_ldraw_file(dir + "house-scene.ldr"), catalogue);
  const studgrid::Layout goal =
      studgrid::make_goal_layout(studgrid::read_ldraw_file(dir + "house.ldr"), catalogue, scene.plate);
  studgrid::StudGridOptions options;
  options.cell = cell::default_cell(planned_for);
  const studgrid::PlanRun run =
      studgrid::plan_stud_grid(goal, scene, *search::find_config("fast"), search::SearchLimits{}, options);
  if (run.plan.status != studgrid::PlanStatus::kSolved) {
    state.SkipWithError("no plan");
    return;
  }
  const plan::PlanDocument plan = sim::make_plan_document(
      *run.problem, run.plan, sim::PlanFileInfo{"house.ldr", "house-scene.ldr", std::nullopt, 0, {}});
  const cell::CellDescription robot_cell = cell::default_cell_description(robots);
  double makespan = 0;
  std::size_t issues = 0;
  for (auto _ : state) {
    const sim::Simulation s = sim::simulate_plan(plan, "house-plan.json", scene, catalogue, robot_cell, robots > 1);
    makespan = s.execution.cycle_time;
    issues = s.execution.issues.size();
    benchmark::DoNotOptimize(s);
  }
  if (issues != 0) state.SkipWithError("the simulation reports issues");
  state.counters["makespan_s"] = makespan;
}

}  // namespace

BENCHMARK(simulate_house)
    ->ArgNames({"planned_for", "robots"})
    ->Args({1, 1})
    ->Args({1, 2})
    ->Args({2, 2})
    ->UseRealTime()  // with several robots the ways of waiting are scheduled on threads of their own
    ->Unit(benchmark::kMillisecond);
