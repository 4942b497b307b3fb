// Micro-benchmarks of the search's hot paths on the house: successor
// generation, the cost estimate, deadlock prediction, situation updates.

#include <benchmark/benchmark.h>

#include <memory>
#include <string>

#include "fabplan/search/cost_model.hpp"
#include "fabplan/search/search_config.hpp"
#include "fabplan/search/successor_generator.hpp"
#include "fabplan/studgrid/solve.hpp"
#include "test_paths.hpp"

namespace {

using namespace fabplan;

struct House {
  studgrid::PartCatalogue catalogue = studgrid::PartCatalogue::builtin();
  studgrid::Layout scene;
  studgrid::Layout goal;
  std::unique_ptr<studgrid::StudGridProblem> problem;
  House() {
    const std::string dir = std::string(fabplan::test_paths::kSourceDir) + "/examples/duplo/";
    scene = studgrid::make_scene_layout(studgrid::read_ldraw_file(dir + "house-scene.ldr"), catalogue);
    goal = studgrid::make_goal_layout(studgrid::read_ldraw_file(dir + "house.ldr"), catalogue, scene.plate);
    problem = std::make_unique<studgrid::StudGridProblem>(goal, scene, studgrid::StudGridOptions{});
  }
};

House& house() {
  static House h;
  return h;
}

void successor_generation(benchmark::State& state) {
  House& h = house();
  search::SuccessorGenerator generator(h.problem->problem(), true);
  std::vector<search::Successor> out;
  for (auto _ : state) {
    generator.expand(h.problem->problem().initial, out);
    benchmark::DoNotOptimize(out.data());
  }
  state.counters["successors"] = static_cast<double>(out.size());
}

void cost_estimate_bottom_up(benchmark::State& state) {
  House& h = house();
  const search::PaperCost cost(h.problem->problem(), true);
  for (auto _ : state) benchmark::DoNotOptimize(cost(h.problem->problem().initial));
}

void deadlock_prediction_full_check(benchmark::State& state) {
  House& h = house();
  // The lower half of the house built: the check that runs once per expansion.
  std::vector<char> built(h.problem->parts().parts.size(), 0);
  for (std::size_t p = 1; p < built.size(); ++p) {
    const auto& goal = h.problem->parts().parts[p].goal_pose;
    built[p] = goal && goal->level < 4;
  }
  for (auto _ : state) benchmark::DoNotOptimize(h.problem->order_check().can_complete(built));
}

void situation_change_and_hash(benchmark::State& state) {
  House& h = house();
  const Situation& s = h.problem->problem().initial;
  const AttributeId removed = s.ids()[3];
  const AttributeId added = h.problem->problem().goal.ids()[5];
  for (auto _ : state) {
    const Situation child = s.changed({&removed, 1}, {&added, 1}, *h.problem->problem().attributes);
    benchmark::DoNotOptimize(child.hash());
  }
}

}  // namespace

BENCHMARK(successor_generation)->Unit(benchmark::kMicrosecond);
BENCHMARK(cost_estimate_bottom_up)->Unit(benchmark::kNanosecond);
BENCHMARK(deadlock_prediction_full_check)->Unit(benchmark::kNanosecond);
BENCHMARK(situation_change_and_hash)->Unit(benchmark::kNanosecond);
