// Inverse kinematics per solve (target: at most 2 us with all branches) on
// reachable poses of the KR 6 R900 sixx and the UR5, and the forward
// kinematics beside it.

#include <benchmark/benchmark.h>

#include <random>
#include <vector>

#include "fabplan/cell/cell_file.hpp"
#include "fabplan/cell/robot_gripper_module.hpp"
#include "fabplan/robot/kinematics.hpp"
#include "fabplan/search/search_config.hpp"
#include "fabplan/studgrid/ldraw.hpp"
#include "fabplan/studgrid/solve.hpp"
#include "test_paths.hpp"

namespace {

using namespace fabplan::robot;

std::vector<Eigen::Isometry3d> random_poses(const RobotModel& m, int n) {
  std::mt19937 rng(3);
  std::vector<Eigen::Isometry3d> poses;
  for (int k = 0; k < n; ++k) {
    Joints q;
    for (std::size_t j = 0; j < kJoints; ++j) {
      std::uniform_real_distribution<double> u(m.joints[j].lower, m.joints[j].upper);
      q[j] = u(rng);
    }
    poses.push_back(forward(m, q));
  }
  return poses;
}

// 1024 reachable poses of one arm type, served round robin.
struct ArmPoses {
  explicit ArmPoses(const char* type) : model(*make_robot_model(type)), poses(random_poses(model, 1024)) {}
  RobotModel model;
  std::vector<Eigen::Isometry3d> poses;
  std::size_t k = 0;
  const Eigen::Isometry3d& next() { return poses[k++ & 1023]; }
};

void all_branches(benchmark::State& state, const char* type) {
  ArmPoses p(type);
  IkSolutions out;
  for (auto _ : state) {
    inverse(p.model, p.next(), out);
    benchmark::DoNotOptimize(out.count);
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()));
}
// All eight closed-form branches, limits (and for the KUKA the +-2 pi variants) applied.
void BM_IkKr6R900AllBranches(benchmark::State& state) { all_branches(state, "kr6_r900_sixx"); }
BENCHMARK(BM_IkKr6R900AllBranches);
void BM_IkUr5AllBranches(benchmark::State& state) { all_branches(state, "ur5"); }
BENCHMARK(BM_IkUr5AllBranches);

// The eight branches alone, before limits.
void BM_IkKr6R900Branches(benchmark::State& state) {
  ArmPoses p("kr6_r900_sixx");
  IkBranches out;
  for (auto _ : state) {
    opw_branches(*p.model.opw, p.next(), out);
    benchmark::DoNotOptimize(out.q[0][0]);
  }
}
BENCHMARK(BM_IkKr6R900Branches);

void BM_FkKr6R900(benchmark::State& state) {
  const RobotModel m = *make_robot_model("kr6_r900_sixx");
  Joints q{0.1, -1.2, 1.3, 0.2, 0.9, -0.4};
  for (auto _ : state) {
    q[0] += 1e-9;
    benchmark::DoNotOptimize(forward(m, q));
  }
}
BENCHMARK(BM_FkKr6R900);

}  // namespace

// Planning the house (fast configuration) with and without reachability in the
// manipulator module (default cell; each run starts with an empty pose cache).
namespace {

void BM_PlanHouseReach(benchmark::State& state) {
  using namespace fabplan;
  const studgrid::PartCatalogue catalogue = studgrid::PartCatalogue::builtin();
  const std::string dir = std::string(fabplan::test_paths::kSourceDir) + "/examples/duplo/";
  const studgrid::Layout scene =
      studgrid::make_scene_layout(studgrid::read_ldraw_file(dir + "house-scene.ldr"), catalogue);
  const studgrid::Layout goal =
      studgrid::make_goal_layout(studgrid::read_ldraw_file(dir + "house.ldr"), catalogue, scene.plate);
  const int robots = static_cast<int>(state.range(1));
  const cell::CellDescription robot_cell = cell::default_cell_description(robots);
  studgrid::StudGridOptions options;
  options.cell = cell::default_cell(robots);
  if (state.range(0) != 0) options.robot_cell = &robot_cell;
  for (auto _ : state) {
    studgrid::PlanRun run =
        studgrid::plan_stud_grid(goal, scene, *search::find_config("fast"), search::SearchLimits{}, options);
    if (run.plan.status != studgrid::PlanStatus::kSolved) state.SkipWithError("no plan");
    benchmark::DoNotOptimize(run);
  }
}
BENCHMARK(BM_PlanHouseReach)
    ->ArgNames({"reach", "robots"})
    ->Args({0, 1})
    ->Args({1, 1})
    ->Args({0, 2})
    ->Args({1, 2})
    ->Unit(benchmark::kMicrosecond);

}  // namespace
