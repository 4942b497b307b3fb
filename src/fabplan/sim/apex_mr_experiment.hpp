#pragma once
// `fabplan bench --experiment apex-mr`: the 12 APEX-MR assembly tasks (github.com/
// intelligent-control-lab/APEX-MR, MIT; compiled in from tests/data/apex-mr), each planned from
// its start layout with one robot and with two, every plan checked by the replay checker and
// executed in the cell: steps, situations, planning time (median of the runs), and the cycle time
// (the makespan with two robots) against the same plan's steps one after the other, beside
// APEX-MR's reported ratio.

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "fabplan/plan/plan_document.hpp"
#include "fabplan/search/limits.hpp"

namespace fabplan::sim {

// One task as the bench plans it, its files' text compiled in.
struct ApexTask {
  std::string name;                                // "bridge": assembly_tasks/bridge.json
  std::string_view task_json;                      // the assembly task
  std::optional<std::string_view> env_setup_json;  // its start layout; none: an empty plate
  // Goal bricks the start layout lacks come from feeders (as `plan --feeders auto`): tower has no
  // set-up, big_chair's holds 12 restocking bricks of its 258.
  bool feeders = false;
};

// The cell a row plans and executes in. Switching to a cell file is this one value: the
// experiment's `cells` below.
struct ApexCellChoice {
  int robots = 1;
  std::string cell_file;       // empty: the built-in cell with `robots` robots (--robots N); else as `plan --cell FILE`
  std::string_view cell_text;  // the file's text when compiled in (the System cells); else it is read
};

struct ApexMrExperiment {
  std::vector<ApexTask> tasks;
  std::vector<ApexCellChoice> cells;
  // APEX-MR (RSS 2025) reports its asynchronous two-arm execution 48 % shorter than sequential
  // execution on its tasks: makespan / sequential = 0.52.
  double reference_ratio = 0.52;
  int default_runs = 3;
};

[[nodiscard]] const ApexMrExperiment& apex_mr_experiment();
// APEX-MR's MIT licence, which travels with its compiled-in files.
[[nodiscard]] std::string_view apex_mr_licence();

struct ApexRow {
  std::string task;
  ApexCellChoice cell;
  std::size_t goal_bricks = 0;
  std::string status;  // solved | no_plan | limit_reached | invalid_plan | not_executable
  std::string reason;
  std::size_t steps = 0;
  std::uint64_t expanded = 0;
  std::uint64_t generated = 0;
  double time_ms = 0;  // median over the runs: analysis + search + plan extraction
  // The execution of a solved plan in the cell.
  std::optional<double> cycle_s;           // the end of the last motion: the makespan with several robots
  std::optional<double> sequential_s;      // the same steps one after the other
  std::size_t issues = 0;                  // reach, joint limits, collisions the execution found
  std::string first_issue;                 // "step 7: ..."
  std::optional<plan::PlanDocument> plan;  // when solved, with the start layout as scene_ldraw
  [[nodiscard]] std::optional<double> ratio() const {
    if (!cycle_s || !sequential_s || *sequential_s <= 0) return std::nullopt;
    return *cycle_s / *sequential_s;
  }
};

struct ApexOptions {
  int runs = 0;  // planning runs per row, the median time reported; 0: the experiment's default
  std::string config = "fast";
  search::SearchLimits limits;
  std::function<void(const ApexRow&, int done, int total)> on_row;  // after every row
};

struct ApexSeries {
  std::vector<ApexRow> rows;  // task by task, each cell in the experiment's order
  int runs = 0;
  int invalid = 0;  // plans the replay checker rejected: a failure of fabplan
};

// Throws std::invalid_argument for an unknown configuration, InputError for a cell file that
// does not read.
[[nodiscard]] ApexSeries run_apex_mr(const ApexMrExperiment& experiment, const ApexOptions& options);

// One line per row, APEX-MR's reference ratio in the header, the refusals' reasons after.
[[nodiscard]] std::string apex_mr_to_table(const ApexSeries& series, const ApexMrExperiment& experiment);

// "bridge-2robots.json": where `bench --plans DIR` writes a row's plan.
[[nodiscard]] std::string apex_plan_file_name(const ApexRow& row);

}  // namespace fabplan::sim
