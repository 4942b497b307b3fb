// fabplan simulate: execute a plan in the robot cell and write the timeline
// (docs/timeline-format.md): reach, joint limits and speeds, collisions of the
// gripper and held parts with standing parts, the cycle time (the end of the
// last motion: with several robots the makespan of the parallel schedule) and
// the sequential time (all steps one after the other).

#include <fstream>
#include <iomanip>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>

#include "commands.hpp"
#include "exit_codes.hpp"
#include "fabplan/api/plan_files.hpp"
#include "fabplan/core/input_error.hpp"
#include "fabplan/io/file_write.hpp"
#include "fabplan/plan/plan_checker.hpp"
#include "fabplan/plan/plan_reader.hpp"
#include "fabplan/plan/plan_writer.hpp"
#include "fabplan/sim/simulation.hpp"
#include "option_checks.hpp"
#include "run_limits.hpp"

namespace fabplan::app {
namespace {

struct SimulateArgs {
  RunLimits limits;
  std::string plan;
  std::string cell_file;
  std::string json_path;
  std::string plan_out;
  std::optional<std::string> parts_file;
  std::vector<std::string> skip_parts;
  int robots = 0;
  bool reassign = false;
  bool keep_robots = false;
};

// "-" is standard output; a file is written whole or not at all, never through a link, and
// replaced when it exists (the user named it).
void write_json(const std::string& path, const nlohmann::json& doc) {
  if (path == io::kStandardOutput) {
    io::write_standard_output(doc.dump() + "\n");
    return;
  }
  io::write_file(path, doc.dump() + "\n");
}

int run_simulate(const SimulateArgs& a) {
  plan::PlanDocument plan = plan::read_plan_file(a.plan);
  api::SimulateRequest request;
  request.read = ldraw_read_options();
  request.cell_file = a.cell_file;
  request.robots = a.robots;
  request.parts_file = a.parts_file;
  request.skip_parts = a.skip_parts;
  request.reassign = a.reassign;
  request.keep_robots = a.keep_robots;
  set_phase("simulating");
  const api::SimulatedPlan simulated = api::simulate_plan(plan, a.plan, request);
  const sim::Simulation& simulation = simulated.simulation;
  const cell::CellDescription& cell = simulated.cell;
  const std::string& cell_file = simulated.cell_file;
  const api::PlanScene& scene = simulated.scene;
  set_phase("writing the results");
  std::ostream& text = a.json_path == "-" ? std::cerr : std::cout;
  const exec::Execution& e = simulation.execution;
  text << "fabplan: simulated " << a.plan << ": " << simulation.jobs.size() << " step(s) on " << cell.robots.size()
       << " robot(s)" << (cell_file.empty() ? " (built-in cell)" : " (cell " + cell_file + ")") << "\n";
  for (const exec::Issue& i : e.issues) text << "  step " << i.step << ": " << i.what << "\n";
  // One vocabulary with the timeline file: the cycle time is the end of the last motion (the
  // makespan with several robots), the sequential time all steps one after the other.
  const std::size_t robots = cell.robots.size();
  text << std::fixed << std::setprecision(2) << "Cycle time: " << e.cycle_time << " s (the end of the last motion";
  if (robots > 1) {
    text << "; with " << robots << " robots the makespan, " << std::setprecision(3) << e.cycle_time / e.sequential_time
         << " of the sequential time" << std::setprecision(2);
  }
  text << ").\n";
  text << "Sequential time: " << e.sequential_time << " s (all steps one after the other, " << robots
       << (robots > 1 ? " robots" : " robot") << ").\n";
  text << "Issues: " << e.issues.size() << ".\n";
  if (!a.json_path.empty()) {
    nlohmann::json timeline = sim::timeline_to_json(simulation, cell, a.plan, cell_file);
    // Beside --plan-out it is that plan's timeline, numbered as it is.
    if (!a.plan_out.empty()) sim::number_as_scheduled(timeline, simulation, a.plan_out);
    write_json(a.json_path, timeline);
  }
  if (!a.plan_out.empty()) {
    sim::add_schedule(plan, simulation, cell);
    // The rules of plan-format.md on the scene (the goal is not simulate's to know).
    plan::require_valid_plan_to_write(studgrid::Layout{}, scene.scene, plan, scene.catalogue, a.plan_out);
    write_json(a.plan_out, plan::write_plan(plan));
  }
  return e.issues.empty() ? kExitSolved : kExitPlanInvalid;
}

}  // namespace

Command add_simulate_command(CLI::App& app) {
  auto args = std::make_shared<SimulateArgs>();
  CLI::App* sub = app.add_subcommand(
      "simulate",
      "execute a plan in the robot cell: timeline, cycle time, reach and collision checks (exit 1 on issues)");
  sub->add_option("plan", args->plan, "plan file (fabplan.plan/1)")->required();
  auto* cell_option =
      sub->add_option("--cell", args->cell_file,
                      "cell file (fabplan.cell/1); default: the plan's own (plan --cell), else the built-in cell");
  sub->add_option("--json", args->json_path, "write the timeline (fabplan.timeline/1) here, '-' for standard output");
  sub->add_option("--plan-out", args->plan_out, "write the plan with the schedule (start_s, end_s per step) here");
  sub->add_option("--parts", args->parts_file, "extra part catalogue rows (TSV); default: the plan's own options");
  add_skip_parts_option(*sub, args->skip_parts, true);
  auto* robots = sub->add_option("--robots", args->robots,
                                 "run in the built-in cell with this many robots (default: as many as the plan's "
                                 "cell has); with several, each pick and its place go to the robot that can start "
                                 "it first")
                     ->check(CLI::Range(1, 8));
  robots->excludes(cell_option);
  auto* reassign = sub->add_flag("--reassign", args->reassign,
                                 "give each pick (and its place) to the robot of the cell that can start it first (the "
                                 "default with several robots)");
  sub->add_flag("--keep-robots", args->keep_robots, "run each step on the robot the plan names")->excludes(reassign);
  add_run_limit_options(*sub, args->limits);
  return [args] {
    enforce_run_limits(args->limits);
    return run_simulate(*args);
  };
}

}  // namespace fabplan::app
