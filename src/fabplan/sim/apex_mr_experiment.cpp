#include "fabplan/sim/apex_mr_experiment.hpp"

#include <algorithm>
#include <cstdio>
#include <sstream>
#include <stdexcept>

#include "fabplan/cell/cell_file.hpp"
#include "fabplan/cell/robot_gripper_module.hpp"
#include "fabplan/core/input_error.hpp"
#include "fabplan/formats/apex_mr.hpp"
#include "fabplan/formats/stud_structure.hpp"
#include "fabplan/plan/plan_checker.hpp"
#include "fabplan/search/search_config.hpp"
#include "fabplan/sim/plan_file.hpp"
#include "fabplan/sim/simulation.hpp"
#include "fabplan/studgrid/catalogue.hpp"
#include "fabplan/studgrid/cell_options.hpp"
#include "fabplan/studgrid/layout.hpp"
#include "fabplan/studgrid/ldraw.hpp"
#include "fabplan/studgrid/solve.hpp"

// tests/data/apex-mr, compiled in by src/CMakeLists.txt (cmake/embed_text.cmake).
namespace fabplan::embedded {
std::string_view apex_mr_library();
std::string_view apex_mr_licence();
std::string_view apex_mr_task_R();
std::string_view apex_mr_task_S();
std::string_view apex_mr_task_big_chair();
std::string_view apex_mr_task_bridge();
std::string_view apex_mr_task_cliff();
std::string_view apex_mr_task_faucet();
std::string_view apex_mr_task_fish_high();
std::string_view apex_mr_task_guitar();
std::string_view apex_mr_task_rss();
std::string_view apex_mr_task_stairs_rotated();
std::string_view apex_mr_task_tower();
std::string_view apex_mr_task_vessel();
std::string_view apex_mr_setup_R();
std::string_view apex_mr_setup_S();
std::string_view apex_mr_setup_big_chair();
std::string_view apex_mr_setup_bridge();
std::string_view apex_mr_setup_cliff();
std::string_view apex_mr_setup_faucet();
std::string_view apex_mr_setup_fish_high();
std::string_view apex_mr_setup_guitar();
std::string_view apex_mr_setup_rss();
std::string_view apex_mr_setup_stairs_rotated();
std::string_view apex_mr_setup_vessel();
std::string_view system_one_robot_cell();
std::string_view system_two_robots_cell();
}  // namespace fabplan::embedded

namespace fabplan::sim {

const ApexMrExperiment& apex_mr_experiment() {
  namespace e = embedded;
  static const ApexMrExperiment experiment{
      {
          {"R", e::apex_mr_task_R(), e::apex_mr_setup_R(), false},
          {"S", e::apex_mr_task_S(), e::apex_mr_setup_S(), false},
          {"big_chair", e::apex_mr_task_big_chair(), e::apex_mr_setup_big_chair(), true},
          {"bridge", e::apex_mr_task_bridge(), e::apex_mr_setup_bridge(), false},
          {"cliff", e::apex_mr_task_cliff(), e::apex_mr_setup_cliff(), false},
          {"faucet", e::apex_mr_task_faucet(), e::apex_mr_setup_faucet(), false},
          {"fish_high", e::apex_mr_task_fish_high(), e::apex_mr_setup_fish_high(), false},
          {"guitar", e::apex_mr_task_guitar(), e::apex_mr_setup_guitar(), false},
          {"rss", e::apex_mr_task_rss(), e::apex_mr_setup_rss(), false},
          {"stairs_rotated", e::apex_mr_task_stairs_rotated(), e::apex_mr_setup_stairs_rotated(), false},
          {"tower", e::apex_mr_task_tower(), std::nullopt, true},
          {"vessel", e::apex_mr_task_vessel(), e::apex_mr_setup_vessel(), false},
      },
      // The System cells with the top tool, as APEX-MR's arms carry (examples/cells/, compiled in).
      {{1, "examples/cells/system-one-robot.json", e::system_one_robot_cell()},
       {2, "examples/cells/system-two-robots.json", e::system_two_robots_cell()}},
  };
  return experiment;
}

std::string_view apex_mr_licence() { return embedded::apex_mr_licence(); }

namespace {

const studgrid::PartCatalogue& catalogue() {
  static const studgrid::PartCatalogue c = studgrid::PartCatalogue::builtin_families();
  return c;
}

// The goal and the start layout, as `fabplan plan assembly_tasks/NAME.json` reads them.
struct ApexProblem {
  std::string goal_file;  // "assembly_tasks/bridge.json", as the plan file names it
  studgrid::Layout goal;
  studgrid::Layout scene;
  std::string scene_ldraw;  // carried in the plan file, so it validates without the files
};

ApexProblem load_task(const ApexTask& task) {
  const formats::ApexLibrary library = formats::parse_apex_library(embedded::apex_mr_library(), "lego_library.json");
  ApexProblem p;
  p.goal_file = "assembly_tasks/" + task.name + ".json";
  const formats::ApexModel goal = formats::parse_apex_task(task.task_json, p.goal_file, library);
  std::optional<formats::ApexModel> setup;
  const std::string setup_file = "env_setup/env_setup_" + task.name + ".json";
  if (task.env_setup_json) setup = formats::parse_apex_env_setup(*task.env_setup_json, setup_file, library);
  const std::string goal_ldraw = formats::structure_ldraw(formats::apex_goal_structure(goal, setup ? &*setup : nullptr),
                                                          {task.name + " (APEX-MR assembly task, as LDraw)"});
  const studgrid::LdrawModel goal_model = studgrid::parse_ldraw(goal_ldraw, p.goal_file + " (as LDraw)");
  if (setup) {
    p.scene_ldraw = formats::structure_ldraw(formats::apex_setup_structure(*setup),
                                             {"env_setup_" + task.name + " (APEX-MR start layout, as LDraw)"});
  } else {
    p.scene_ldraw =
        studgrid::write_ldraw(studgrid::plates_for_goal(goal_model, catalogue()), "empty plate for " + p.goal_file);
  }
  p.scene = studgrid::make_scene_layout(studgrid::parse_ldraw(p.scene_ldraw, setup ? setup_file : "empty plate"),
                                        catalogue());
  p.goal = studgrid::make_goal_layout(goal_model, catalogue(), p.scene.plate);
  return p;
}

// A cell choice as `plan` takes it: the built-in cell (--robots N), or a cell file (--cell FILE:
// its manipulators, tool and feeders; reachability on).
struct RowCell {
  cell::CellDescription description;
  studgrid::StudGridOptions options;
  // Several robots: each pick (and its place) goes to the robot that can start it first, as
  // `simulate` runs a plan of the built-in cell (--reassign).
  bool reassign = false;
};

RowCell row_cell(const ApexCellChoice& choice) {
  RowCell c;
  c.reassign = choice.robots > 1;
  if (choice.cell_file.empty()) {
    c.description = cell::default_cell_description(choice.robots, studgrid::system_family().name);
  } else if (!choice.cell_text.empty()) {
    c.description = cell::parse_cell(std::string(choice.cell_text), choice.cell_file);
  } else {
    c.description = cell::read_cell_file(choice.cell_file);
  }
  studgrid::apply_cell(c.description, choice.cell_file.empty() ? "the built-in cell" : choice.cell_file, catalogue(),
                       studgrid::system_family(), c.options);
  return c;
}

plan::PlanOptions recorded_options(const ApexTask& task, const ApexCellChoice& choice) {
  plan::PlanOptions o;
  o.grasp = "single";
  if (task.feeders) o.feeders = "auto";
  if (choice.cell_file.empty()) {
    o.robots = choice.robots;
  } else {
    o.cell_file = choice.cell_file;
  }
  return o;
}

// The median of the runs' times; the plan of the last run (the search is deterministic).
studgrid::PlanRun plan_runs(const ApexProblem& p, const search::SearchConfig& config, const ApexOptions& options,
                            const studgrid::StudGridOptions& duplo_options, int runs, double& median_ms) {
  std::vector<double> times;
  studgrid::PlanRun run;
  for (int k = 0; k < runs; ++k) {
    run = studgrid::PlanRun{};  // the previous run's memory goes back before the next plan
    run = studgrid::plan_stud_grid(p.goal, p.scene, config, options.limits, duplo_options);
    times.push_back(run.plan.total_ms);
  }
  std::sort(times.begin(), times.end());
  median_ms = times[times.size() / 2];
  return run;
}

// Executes a checked plan in the cell: cycle and sequential time, and what went wrong.
void execute(ApexRow& row, const ApexProblem& p, const RowCell& c) {
  try {
    const Simulation s = simulate_plan(*row.plan, p.goal_file, p.scene, catalogue(), c.description, c.reassign);
    row.cycle_s = s.execution.cycle_time;
    row.sequential_s = s.execution.sequential_time;
    row.issues = s.execution.issues.size();
    if (!s.execution.issues.empty()) {
      const exec::Issue& i = s.execution.issues.front();
      row.first_issue = "step " + std::to_string(i.step) + ": " + i.what;
    }
  } catch (const InputError& e) {
    row.status = "not_executable";
    row.reason = e.what();
  }
}

ApexRow run_row(const ApexTask& task, const ApexProblem& p, const ApexCellChoice& choice,
                const search::SearchConfig& config, const ApexOptions& options, int runs) {
  RowCell c = row_cell(choice);
  if (task.feeders) studgrid::add_auto_feeders(p.goal, c.options.feeders);
  if (!choice.cell_file.empty()) c.options.robot_cell = &c.description;
  ApexRow row;
  row.task = task.name;
  row.cell = choice;
  row.goal_bricks = p.goal.bricks.size();
  const studgrid::PlanRun run = plan_runs(p, config, options, c.options, runs, row.time_ms);
  row.status = studgrid::to_string(run.plan.status);
  row.reason = run.plan.reason;
  row.steps = run.plan.steps.size();
  row.expanded = run.plan.stats.expanded;
  row.generated = run.plan.stats.generated;
  if (run.plan.status != studgrid::PlanStatus::kSolved) return row;
  row.plan =
      make_plan_document(*run.problem, run.plan,
                         PlanFileInfo{p.goal_file, std::nullopt, p.scene_ldraw, 0, recorded_options(task, choice)});
  plan::CheckOptions check;
  check.single_grasp = true;
  const plan::CheckResult verdict = plan::check_plan(p.goal, p.scene, *row.plan, catalogue(), check);
  if (!verdict.valid) {
    row.status = "invalid_plan";
    row.reason = verdict.message;
    return row;
  }
  execute(row, p, c);
  return row;
}

}  // namespace

ApexSeries run_apex_mr(const ApexMrExperiment& experiment, const ApexOptions& options) {
  const search::SearchConfig* config = search::find_config(options.config);
  if (!config) throw std::invalid_argument("unknown configuration " + options.config);
  ApexSeries series;
  series.runs = options.runs > 0 ? options.runs : experiment.default_runs;
  const int total = static_cast<int>(experiment.tasks.size() * experiment.cells.size());
  for (const ApexTask& task : experiment.tasks) {
    const ApexProblem problem = load_task(task);
    for (const ApexCellChoice& choice : experiment.cells) {
      series.rows.push_back(run_row(task, problem, choice, *config, options, series.runs));
      if (series.rows.back().status == "invalid_plan") ++series.invalid;
      if (options.on_row) options.on_row(series.rows.back(), static_cast<int>(series.rows.size()), total);
    }
  }
  return series;
}

namespace {

std::string cell_name(const ApexCellChoice& c) {
  if (!c.cell_file.empty()) return c.cell_file;
  return "built-in cell, " + std::to_string(c.robots) + (c.robots == 1 ? " robot" : " robots");
}

std::string optional_number(const std::optional<double>& v, const char* format) {
  if (!v) return "-";
  char b[32];
  std::snprintf(b, sizeof b, format, *v);
  return b;
}

// A refusal's reason to its first item: no-plan reasons list every brick, separated by "; ".
std::string short_reason(const std::string& reason) {
  constexpr std::size_t kLength = 300;
  const std::size_t list = reason.find("; ");
  std::string first = list == std::string::npos ? reason : reason.substr(0, list) + "; ...";
  return first.size() <= kLength ? first : first.substr(0, kLength) + "...";
}

// "Copyright (c) 2025 Intelligent Control Lab", from the licence as it is compiled in.
std::string copyright_line() {
  std::istringstream in{std::string(apex_mr_licence())};
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("Copyright", 0) == 0) return line;
  }
  return "see its LICENSE";
}

void write_footer(std::ostream& out, const ApexSeries& series, const ApexMrExperiment& experiment) {
  std::size_t solved = 0;
  double ratio_sum = 0;
  std::size_t ratios = 0;
  for (const ApexRow& r : series.rows) {
    if (r.status != "solved") continue;
    ++solved;
    if (r.cell.robots > 1 && r.ratio()) ratio_sum += *r.ratio(), ++ratios;
  }
  char line[256];
  std::snprintf(line, sizeof line, "Solved %zu of %zu rows; ", solved, series.rows.size());
  out << line;
  if (ratios > 0) {
    std::snprintf(line, sizeof line, "mean ratio with several robots %.3f over %zu task(s), APEX-MR %.2f.\n",
                  ratio_sum / static_cast<double>(ratios), ratios, experiment.reference_ratio);
  } else {
    std::snprintf(line, sizeof line, "no plan with several robots to compare with APEX-MR's %.2f.\n",
                  experiment.reference_ratio);
  }
  out << line;
  for (std::size_t k = 0; k < series.rows.size(); ++k) {
    const ApexRow& r = series.rows[k];
    // The same refusal in every cell is named once.
    const bool as_before = k > 0 && series.rows[k - 1].task == r.task && series.rows[k - 1].status == r.status &&
                           series.rows[k - 1].reason == r.reason;
    if (r.status != "solved") {
      if (!as_before) out << "  " << r.task << ": " << r.status << ": " << short_reason(r.reason) << "\n";
    } else if (r.issues > 0) {
      out << "  " << r.task << ", " << cell_name(r.cell) << ": " << r.issues << " execution issue(s), first "
          << short_reason(r.first_issue) << "\n";
    }
  }
  out << "Tasks: APEX-MR (github.com/intelligent-control-lab/APEX-MR, config/lego_tasks at cec9c85), MIT licence, "
      << copyright_line() << ".\n";
}

}  // namespace

namespace {

// With several robots: the cycle time against the task's one-robot plan's, when both executed.
std::optional<double> against_one_robot(const ApexSeries& series, const ApexRow& row) {
  if (row.cell.robots == 1 || !row.cycle_s) return std::nullopt;
  for (const ApexRow& r : series.rows) {
    if (r.task == row.task && r.cell.robots == 1 && r.cycle_s && *r.cycle_s > 0) return *row.cycle_s / *r.cycle_s;
  }
  return std::nullopt;
}

}  // namespace

std::string apex_mr_to_table(const ApexSeries& series, const ApexMrExperiment& experiment) {
  std::ostringstream out;
  char line[512];
  out << "bricks = the goal's, a set-up's fixed pedestal included; time = analysis + search + plan extraction, "
      << "median of " << series.runs << " run(s); cycle = the end of the last motion (with several robots the "
      << "makespan); seq. = the same steps one after the other; ratio = cycle / seq. (APEX-MR, two arms "
      << "asynchronous: " << optional_number(experiment.reference_ratio, "%.2f")
      << "); vs 1 = cycle / the one-robot plan's cycle\n";
  std::snprintf(line, sizeof line, "%-15s %6s %6s %-14s %6s %9s %9s %10s %9s %9s %6s %6s %6s\n", "task", "bricks",
                "robots", "status", "steps", "expanded", "generated", "time ms", "cycle s", "seq. s", "ratio", "vs 1",
                "issues");
  out << line;
  for (const ApexRow& r : series.rows) {
    std::snprintf(line, sizeof line, "%-15s %6zu %6d %-14s %6zu %9llu %9llu %10.3f %9s %9s %6s %6s %6zu\n",
                  r.task.c_str(), r.goal_bricks, r.cell.robots, r.status.c_str(), r.steps,
                  static_cast<unsigned long long>(r.expanded), static_cast<unsigned long long>(r.generated), r.time_ms,
                  optional_number(r.cycle_s, "%.2f").c_str(), optional_number(r.sequential_s, "%.2f").c_str(),
                  optional_number(r.ratio(), "%.3f").c_str(),
                  optional_number(against_one_robot(series, r), "%.3f").c_str(), r.issues);
    out << line;
  }
  write_footer(out, series, experiment);
  return out.str();
}

std::string apex_plan_file_name(const ApexRow& row) {
  return row.task + "-" + std::to_string(row.cell.robots) + (row.cell.robots == 1 ? "robot" : "robots") + ".json";
}

}  // namespace fabplan::sim
