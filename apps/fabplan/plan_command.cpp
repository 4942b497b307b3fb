// fabplan plan: set up, search, print and write the plan.

#include <algorithm>
#include <chrono>
#include <fstream>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>

#include "commands.hpp"
#include "exit_codes.hpp"
#include "fabplan/api/planner.hpp"
#include "fabplan/cell/cell_file.hpp"
#include "fabplan/cell/robot_gripper_module.hpp"
#include "fabplan/core/input_error.hpp"
#include "fabplan/io/file_write.hpp"
#include "fabplan/plan/plan_checker.hpp"
#include "fabplan/plan/plan_writer.hpp"
#include "fabplan/search/search_config.hpp"
#include "fabplan/sim/plan_file.hpp"
#include "fabplan/studgrid/cell_options.hpp"
#include "fabplan/studgrid/solve.hpp"
#include "fabplan/studgrid/tool_poses.hpp"
#include "option_checks.hpp"
#include "run_limits.hpp"
#include "view_page.hpp"

namespace fabplan::app {
namespace {

struct PlanArgs {
  api::InputOptions input;
  std::string config = "fast";
  std::string json_path;
  std::string view_path;
  std::string write_scene;
  std::uint64_t max_states = 0;
  RunLimits limits;
  int robots = 1;
  bool no_deadlock_prediction = false;
  bool no_bottom_up = false;
  std::string grasp = "single";
  bool quiet = false;
  bool reach = false;     // reachability with the default cell
  bool no_reach = false;  // no reachability with a cell file
  std::string feeders;
  std::string cell_file;
  std::vector<int> at;
  std::int64_t scatter = -1;
};

// "-" is standard output; a file is written whole or not at all, never through a link, and
// replaced when it exists (the user named it).
void write_text_file(const std::string& path, const std::string& text) {
  if (path == io::kStandardOutput) {
    io::write_standard_output(text);
    return;
  }
  io::write_file(path, text);
}

api::PlanRequest plan_request(const PlanArgs& a) {
  api::PlanRequest request;
  request.input = a.input;
  request.input.read = ldraw_read_options();
  if (a.at.size() == 2) request.input.at = std::array<int, 2>{a.at[0], a.at[1]};
  if (a.scatter >= 0) request.input.scatter_seed = static_cast<std::uint64_t>(a.scatter);
  request.config = a.config;
  if (a.max_states > 0) request.limits.max_states = a.max_states;
  // The command's time and memory left once the inputs are read.
  const RunLimits run_limits = a.limits;
  request.limits_at_search = [run_limits](const search::SearchLimits& limits) {
    return search_limits_within(run_limits, limits);
  };
  request.robots = a.robots;
  request.cell_file = a.cell_file;
  request.grasp = a.grasp;
  request.feeders = a.feeders;
  request.deadlock_prediction = !a.no_deadlock_prediction;
  request.bottom_up = !a.no_bottom_up;
  request.reach = a.reach;
  request.no_reach = a.no_reach;
  request.on_phase = set_phase;
  return request;
}

int run_plan(const PlanArgs& a) {
  const auto start = std::chrono::steady_clock::now();
  const api::PlanRequest request = plan_request(a);
  const std::unique_ptr<api::PlannedModel> planned = api::plan_model(request);
  const api::Inputs& in = planned->inputs;
  std::cerr << api::describe_skipped(in.goal) << api::describe_skipped(in.scene);
  if (!a.write_scene.empty() && in.scene_ldraw) write_text_file(a.write_scene, *in.scene_ldraw);
  const studgrid::PlanRun& run = planned->run;
  const studgrid::StudGridPlan& plan = run.plan;
  const search::SearchConfig& config = planned->config;
  const cell::CellDescription& robot_cell = planned->cell;
  std::ostream& text = a.json_path == "-" ? std::cerr : std::cout;
  const std::string scene = in.scene_file ? *in.scene_file
                            : request.input.scatter_seed
                                ? "scattered scene " + std::to_string(*request.input.scatter_seed)
                                : std::string("an empty plate");
  text << "fabplan: " << in.goal_file << " on " << scene << ", " << in.goal.bricks.size() << " goal brick(s), config "
       << config.name << "\n";
  if (!a.quiet) text << sim::plan_to_text(*run.problem, plan);
  if (plan.status == studgrid::PlanStatus::kNoPlan) text << "No plan: " << plan.reason << "\n";
  if (plan.status == studgrid::PlanStatus::kLimitReached) text << "Stopped: " << plan.reason << "\n";
  if (const cell::Reachability* r = run.problem->reachability()) {
    const std::vector<std::string> unreachable = studgrid::unreachable_parts(run.problem->parts(), *r, robot_cell);
    for (const std::string& u : unreachable) text << "Reach: " << u << "\n";
    text << "Reachability: " << unreachable.size() << " unreachable part pose(s) for some robot; " << r->cache_size()
         << " pose(s) solved and cached.\n";
  }
  text << sim::stats_to_text(plan, in.parse_ms);
  if (!a.json_path.empty() || !a.view_path.empty()) {
    set_phase("checking and writing the plan");
    const plan::PlanDocument document =
        api::plan_document(*planned, request, a.json_path.empty() ? a.view_path : a.json_path);
    const nlohmann::json plan_json = plan::write_plan(document);
    if (!a.json_path.empty()) {
      write_text_file(a.json_path, plan_json.dump(1) + "\n");
      if (a.json_path != "-") text << "Plan file: " << a.json_path << "\n";
    }
    if (!a.view_path.empty()) {
      if (!viewer_available()) {
        std::cerr << "fabplan: " << viewer_missing_message() << "\n";
        return kExitNoViewer;
      }
      write_view_page(in, document, "the plan", nullptr, "", a.view_path);
    }
  }
  const double process_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  text << "Command time: " << process_ms << " ms.\n";
  if (!a.view_path.empty()) text << "Viewer page: " << a.view_path << "\n";
  switch (plan.status) {
    case studgrid::PlanStatus::kSolved:
      return kExitSolved;
    case studgrid::PlanStatus::kNoPlan:
      return kExitNoPlan;
    case studgrid::PlanStatus::kLimitReached:
      return kExitLimit;
  }
  return kExitInternal;
}

}  // namespace

Command add_plan_command(CLI::App& app) {
  auto args = std::make_shared<PlanArgs>();
  CLI::App* sub =
      app.add_subcommand("plan", "plan the assembly of a goal model from a scene (default: the built-in house)");
  sub->add_option("goal", args->input.goal, "goal model (.ldr/.mpd), or @house.ldr / @diamond.ldr")
      ->capture_default_str();
  auto* scene = sub->add_option("--scene", args->input.scene, "initial scene (.ldr/.mpd)");
  auto* scatter =
      sub->add_option("--scatter", args->scatter, "replace the scene with the paper's random set-up of this seed")
          ->check(kSeed);
  scene->excludes(scatter);
  sub->add_flag("--scatter-anywhere", args->input.scatter_anywhere,
                "with --scatter: bricks may also lie on the goal's footprint (the plan clears the site)");
  sub->add_option("--write-scene", args->write_scene, "with --scatter: also write the generated scene to this file");
  sub->add_option("--at", args->at, "stud cell I J of the minimum corner of a goal without a base plate")
      ->expected(2)
      ->delimiter(',');
  sub->add_option("--config", args->config, "search configuration: fast or paper")->capture_default_str();
  sub->add_option("--json", args->json_path, "write the plan file (fabplan.plan/1) here; '-' = standard output");
  sub->add_option("--view", args->view_path, "also write the viewer page (as fabplan view does) here");
  sub->add_option("--max-states", args->max_states, "stop after expanding this many situations (exit 11)")
      ->check(whole_number_up_to(UINT64_MAX));
  add_run_limit_options(*sub, args->limits);
  auto* cell_option =
      sub->add_option("--cell", args->cell_file, "cell file (fabplan.cell/1): robots with their grippers, feeders");
  sub->add_option("--robots", args->robots, "robots in the default cell, each with a WSG 50 gripper")
      ->excludes(cell_option)
      ->check(CLI::Range(1, 8))
      ->capture_default_str();
  sub->add_flag("--no-deadlock-prediction", args->no_deadlock_prediction, "switch early deadlock prediction off");
  sub->add_flag("--no-bottom-up", args->no_bottom_up, "switch the bottom-up preference of the cost estimate off");
  sub->add_option("--grasp", args->grasp,
                  "single: a pick lifts the gripped brick alone; multi: it lifts all that comes up with it, "
                  "so sub-assemblies can be built aside and moved whole")
      ->check(CLI::IsMember({"single", "multi"}))
      ->capture_default_str();
  sub->add_option("--parts", args->input.parts_file, "extra part catalogue rows (TSV as data/duplo/duplo_parts.tsv)");
  add_skip_parts_option(*sub, args->input.skip_parts, false);
  sub->add_option("--feeders", args->feeders,
                  "auto: a magazine per shape and colour of the goal supplies what the scene lacks "
                  "(without --scene: everything, onto an empty plate)");
  sub->add_flag("-q,--quiet", args->quiet, "print only the statistics, not the steps");
  sub->add_flag("--reach", args->reach,
                "assign only robots that reach the action (inverse kinematics of the built-in cell; "
                "always on with --cell)");
  sub->add_flag("--no-reach", args->no_reach, "with --cell: ignore the robots' reach");
  return [args] {
    enforce_run_limits(args->limits);
    return run_plan(*args);
  };
}

}  // namespace fabplan::app
