// fabplan plan: set up, search, print and write the plan.

#include <algorithm>
#include <chrono>
#include <fstream>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>

#include "cell/cell_file.hpp"
#include "cell/robot_gripper_module.hpp"
#include "commands.hpp"
#include "core/input_error.hpp"
#include "studgrid/cell_options.hpp"
#include "studgrid/solve.hpp"
#include "studgrid/tool_poses.hpp"
#include "exit_codes.hpp"
#include "inputs.hpp"
#include "io/file_write.hpp"
#include "option_checks.hpp"
#include "plan/plan_checker.hpp"
#include "plan/plan_writer.hpp"
#include "run_limits.hpp"
#include "search/search_config.hpp"
#include "sim/plan_file.hpp"
#include "view_page.hpp"

namespace fabplan::app {
namespace {

struct PlanArgs {
  InputOptions input;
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

int run_plan(PlanArgs& a) {
  const auto start = std::chrono::steady_clock::now();
  const search::SearchConfig* base = search::find_config(a.config);
  if (!base) throw InputError("--config", 0, "unknown configuration '" + a.config + "' (known: fast, paper)");
  search::SearchConfig config = *base;
  if (a.no_deadlock_prediction) config.deadlock_prediction = false;
  if (a.no_bottom_up) config.bottom_up = false;
  search::SearchLimits limits;
  if (a.max_states > 0) limits.max_states = a.max_states;
  if (a.at.size() == 2) a.input.at = std::array<int, 2>{a.at[0], a.at[1]};
  if (a.scatter >= 0) a.input.scatter_seed = static_cast<std::uint64_t>(a.scatter);
  if (!a.feeders.empty() && a.feeders != "auto") {
    throw InputError("--feeders", 0, "unknown feeder set-up '" + a.feeders + "' (known: auto)");
  }
  std::optional<cell::CellDescription> cell_description;
  if (!a.cell_file.empty()) cell_description = cell::read_cell_file(a.cell_file);
  // Feeders and no scene: every part comes from a feeder onto an empty plate.
  const bool any_feeders = !a.feeders.empty() || (cell_description && !cell_description->feeders.empty());
  if (any_feeders && !a.input.scene && !a.input.scatter_seed) a.input.empty_scene = true;

  set_phase("reading the inputs");
  const Inputs in = load_inputs(a.input);
  std::cerr << describe_skipped(in.goal) << describe_skipped(in.scene);
  if (!a.write_scene.empty() && in.scene_ldraw) write_text_file(a.write_scene, *in.scene_ldraw);

  studgrid::StudGridOptions options;
  options.multi_grasp = a.grasp == "multi";
  // Without a cell file, the built-in cell with fingers for the model's family.
  const studgrid::StudGridFamily& family = *in.scene.plate.shape->family;
  const cell::CellDescription robot_cell =
      cell_description ? *cell_description : cell::default_cell_description(a.robots, family.name);
  studgrid::apply_cell(robot_cell, cell_description ? a.cell_file : "the built-in cell", in.catalogue, family, options);
  if (a.feeders == "auto") studgrid::add_auto_feeders(in.goal, options.feeders);
  // Reachability: on with a cell file (its kinematics), with --reach for the built-in cell.
  const bool reach = a.cell_file.empty() ? a.reach : !a.no_reach;
  if (reach) options.robot_cell = &robot_cell;
  set_phase("searching");
  studgrid::PlanRun run = studgrid::plan_stud_grid(in.goal, in.scene, config, search_limits_within(a.limits, limits), options);
  const studgrid::StudGridPlan& plan = run.plan;

  sim::PlanFileInfo info{in.goal_file, in.scene_file, in.scene_ldraw, in.parse_ms, std::nullopt};
  // The options that change the problem travel with the plan (docs/plan-format.md).
  plan::PlanOptions recorded;
  recorded.at = a.input.at;
  recorded.parts_file = a.input.parts_file;
  recorded.skip_parts = a.input.skip_parts;
  recorded.grasp = a.grasp;
  if (!a.feeders.empty()) recorded.feeders = a.feeders;
  if (!a.cell_file.empty()) {
    recorded.cell_file = a.cell_file;
  } else {
    recorded.robots = a.robots;
  }
  info.options = recorded;
  std::ostream& text = a.json_path == "-" ? std::cerr : std::cout;
  const std::string scene = in.scene_file          ? *in.scene_file
                            : a.input.scatter_seed ? "scattered scene " + std::to_string(*a.input.scatter_seed)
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
    const plan::PlanDocument document = sim::make_plan_document(*run.problem, plan, info);
    if (plan.status == studgrid::PlanStatus::kSolved) {
      plan::CheckOptions check;
      check.single_grasp = !options.multi_grasp;
      plan::require_valid_plan_to_write(in.goal, in.scene, document, in.catalogue,
                                        a.json_path.empty() ? a.view_path : a.json_path, check);
    }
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
