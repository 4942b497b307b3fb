// Planning the case-study models in-process, the way EXPERIMENTS.md times a
// run: analysis + search + plan extraction, after the files are read.

#include <benchmark/benchmark.h>

#include <algorithm>
#include <map>
#include <string>
#include <vector>

#include "fabplan/search/search_config.hpp"
#include "fabplan/studgrid/catalogue.hpp"
#include "fabplan/studgrid/layout.hpp"
#include "fabplan/studgrid/ldraw.hpp"
#include "fabplan/studgrid/solve.hpp"
#include "fabplan/studgrid/structure_generators.hpp"
#include "test_paths.hpp"

namespace {

using namespace fabplan;

struct Case {
  studgrid::PartCatalogue catalogue = studgrid::PartCatalogue::builtin();
  studgrid::Layout scene;
  studgrid::Layout goal;
};

const Case& load(const std::string& name) {
  static std::map<std::string, Case> cases;
  auto [it, inserted] = cases.try_emplace(name);
  if (inserted) {
    const std::string dir = std::string(fabplan::test_paths::kSourceDir) + "/examples/duplo/";
    Case& c = it->second;
    c.scene = studgrid::make_scene_layout(studgrid::read_ldraw_file(dir + name + "-scene.ldr"), c.catalogue);
    c.goal = studgrid::make_goal_layout(studgrid::read_ldraw_file(dir + name + ".ldr"), c.catalogue, c.scene.plate);
  }
  return it->second;
}

void plan_case(benchmark::State& state, const std::string& name, const std::string& config_name,
               bool deadlock_prediction = true) {
  const Case& c = load(name);
  search::SearchConfig config = *search::find_config(config_name);
  config.deadlock_prediction = config.deadlock_prediction && deadlock_prediction;
  std::uint64_t expanded = 0;
  std::size_t steps = 0;
  for (auto _ : state) {
    studgrid::PlanRun run = studgrid::plan_stud_grid(c.goal, c.scene, config, search::SearchLimits{});
    expanded = run.plan.stats.expanded;
    steps = run.plan.steps.size();
    if (run.plan.status != studgrid::PlanStatus::kSolved) state.SkipWithError("no plan");
    benchmark::DoNotOptimize(run);
  }
  state.counters["expanded"] = static_cast<double>(expanded);
  state.counters["steps"] = static_cast<double>(steps);
}

// The scale series' structures (walls), every part from a feeder, `fast`:
// time per situation against bricks is what incremental work must keep flat.
void plan_scale_walls(benchmark::State& state) {
  static const studgrid::PartCatalogue catalogue = studgrid::PartCatalogue::builtin();
  const auto bricks = static_cast<int>(state.range(0));
  const studgrid::Layout plate_only = studgrid::make_scene_layout(
      studgrid::LdrawModel{"empty", {studgrid::generate_structure(studgrid::StructureKind::kWalls, 0).front()}},
      catalogue);
  const std::string text =
      studgrid::write_ldraw(studgrid::generate_structure(studgrid::StructureKind::kWalls, bricks), "w");
  const studgrid::Layout goal =
      studgrid::make_goal_layout(studgrid::parse_ldraw(text, "w.ldr"), catalogue, plate_only.plate);
  studgrid::StudGridOptions options;
  options.feeders = studgrid::feeders_for(goal);
  const search::SearchConfig& config = *search::find_config("fast");
  std::uint64_t expanded = 0;
  for (auto _ : state) {
    studgrid::PlanRun run = studgrid::plan_stud_grid(goal, plate_only, config, search::SearchLimits{}, options);
    expanded = run.plan.stats.expanded;
    if (run.plan.status != studgrid::PlanStatus::kSolved) state.SkipWithError("no plan");
    benchmark::DoNotOptimize(run);
  }
  state.counters["expanded"] = static_cast<double>(expanded);
  state.counters["per_situation"] = benchmark::Counter(
      static_cast<double>(expanded), benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}

}  // namespace

BENCHMARK(plan_scale_walls)->Arg(25)->Arg(100)->Arg(500)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(plan_case, house_fast, std::string("house"), std::string("fast"))->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(plan_case, house_paper, std::string("house"), std::string("paper"))->Unit(benchmark::kMicrosecond);
// Experiment #6: no deadlock prediction, some 9,500 situations (per situation: time / expanded).
BENCHMARK_CAPTURE(plan_case, house_6_fast, std::string("house"), std::string("fast"), false)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(plan_case, diamond_fast, std::string("diamond"), std::string("fast"))->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(plan_case, diamond_paper, std::string("diamond"), std::string("paper"))
    ->Unit(benchmark::kMicrosecond);

// A fixed reference workload, measured in the same run, so that results on a
// shared, noisy machine can be read as ratios: sorting 4,096 integers.
static void baseline_sort_4096(benchmark::State& state) {
  std::vector<int> base(4096);
  std::uint64_t x = 12345;
  for (int& v : base) {
    x = x * 6364136223846793005ull + 1442695040888963407ull;
    v = static_cast<int>(x >> 33);
  }
  for (auto _ : state) {
    std::vector<int> v = base;
    std::sort(v.begin(), v.end());
    benchmark::DoNotOptimize(v.data());
  }
}
BENCHMARK(baseline_sort_4096)->Unit(benchmark::kMicrosecond);
