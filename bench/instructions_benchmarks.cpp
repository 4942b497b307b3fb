// fabplan instructions on walls of 250 to 2,000 bricks (tests/data/walls/wall-2000.ldr,
// its first N bricks: the file lists the wall course by course): the page must grow
// linearly with the plan, in time and in bytes (issue 18).

#include <benchmark/benchmark.h>

#include <map>
#include <ostream>
#include <streambuf>
#include <string>

#include <nlohmann/json.hpp>

#include "fabplan/search/search_config.hpp"
#include "fabplan/sim/plan_file.hpp"
#include "fabplan/studgrid/catalogue.hpp"
#include "fabplan/studgrid/layout.hpp"
#include "fabplan/studgrid/ldraw.hpp"
#include "fabplan/studgrid/solve.hpp"
#include "fabplan/view/instructions.hpp"
#include "fabplan/view/view_model.hpp"
#include "test_paths.hpp"

namespace {

using namespace fabplan;

// Counts what is written and keeps none of it.
class CountingBuffer : public std::streambuf {
 public:
  std::size_t bytes = 0;

 protected:
  std::streamsize xsputn(const char*, std::streamsize n) override {
    bytes += static_cast<std::size_t>(n);
    return n;
  }
  int_type overflow(int_type c) override {
    ++bytes;
    return c;
  }
};

struct WallCase {
  plan::PlanDocument plan;
  nlohmann::json model;
};

// The plan of the wall's first `bricks` bricks, every part from a feeder, and its view model.
const WallCase& wall(int bricks) {
  static std::map<int, WallCase> cases;
  static const studgrid::PartCatalogue catalogue = studgrid::PartCatalogue::builtin();
  auto [it, inserted] = cases.try_emplace(bricks);
  if (!inserted) return it->second;
  const std::string file = std::string(fabplan::test_paths::kSourceDir) + "/tests/data/walls/wall-2000.ldr";
  studgrid::LdrawModel model = studgrid::read_ldraw_file(file);
  model.parts.resize(static_cast<std::size_t>(bricks) + 1);  // the plate, then the bricks
  const studgrid::Layout scene =
      studgrid::make_scene_layout(studgrid::LdrawModel{"empty", {model.parts.front()}}, catalogue);
  const studgrid::Layout goal = studgrid::make_goal_layout(model, catalogue, scene.plate);
  studgrid::StudGridOptions options;
  options.feeders = studgrid::feeders_for(goal);
  const auto run = studgrid::plan_stud_grid(goal, scene, *search::find_config("fast"), search::SearchLimits{}, options);
  WallCase& c = it->second;
  c.plan = sim::make_plan_document(*run.problem, run.plan, sim::PlanFileInfo{"wall.ldr", "", {}, 0, {}});
  view::ViewInput in;
  in.goal = &goal;
  in.scene = &scene;
  in.catalogue = &catalogue;
  c.model = view::make_view_model(c.plan, in);
  return c;
}

void instructions_on_walls(benchmark::State& state) {
  const WallCase& c = wall(static_cast<int>(state.range(0)));
  std::size_t bytes = 0;
  for (auto _ : state) {
    CountingBuffer buffer;
    std::ostream out(&buffer);
    const auto steps = view::write_instructions(out, c.model, c.plan);
    benchmark::DoNotOptimize(steps);
    bytes = buffer.bytes;
  }
  state.counters["bytes"] = static_cast<double>(bytes);
  state.counters["bytes_per_brick"] = static_cast<double>(bytes) / static_cast<double>(state.range(0));
  state.SetComplexityN(state.range(0));
}

BENCHMARK(instructions_on_walls)->Arg(250)->Arg(500)->Arg(1000)->Arg(2000)->Unit(benchmark::kMillisecond)->Complexity();

}  // namespace
