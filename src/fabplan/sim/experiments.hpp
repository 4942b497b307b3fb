#pragma once
// The paper's experiments (Tables 1 and 2, EXPERIMENTS.md): each a model, a
// set of switches and the paper's published row, run seed by seed on
// scattered scenes, every plan checked by the replay checker.

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "fabplan/search/limits.hpp"
#include "fabplan/studgrid/catalogue.hpp"
#include "fabplan/studgrid/layout.hpp"

namespace fabplan::sim {

// A row of the paper's tables (Java, single thread, i7-7600U 2.8 GHz).
struct PaperRow {
  int runs = 0;
  std::optional<double> avg_ms;
  std::optional<double> std_ms;
  std::optional<double> states_avg;
  std::optional<double> states_min;
  std::optional<double> states_max;
  std::string note;  // "> 1,800 s, memory exhausted at 1.1 M situations"
};

struct Experiment {
  std::string name;   // "house-1"
  std::string title;  // "house, single grasp, bottom-up"
  std::string model;  // "@house.ldr"
  int default_runs = 100;
  bool bottom_up = true;
  bool deadlock_prediction = true;
  int robots = 1;
  bool multi_grasp = false;  // needs the multi-grasp skill, which fabplan does not have yet
  PaperRow paper;
};

[[nodiscard]] const std::vector<Experiment>& paper_experiments();
[[nodiscard]] const Experiment* find_experiment(const std::string& name);

struct RunRecord {
  std::string experiment;
  std::string config;
  std::uint64_t seed = 0;
  std::string status;  // solved | no_plan | limit_reached | invalid_plan
  std::string reason;
  std::size_t steps = 0;
  std::uint64_t expanded = 0;
  std::uint64_t generated = 0;
  double time_ms = 0;
  std::size_t peak_memory_bytes = 0;
};

struct ExperimentSummary {
  std::string experiment;
  std::string config;
  int runs = 0;
  int solved = 0;
  int limited = 0;
  int invalid = 0;                 // plans the checker rejected: a failure of fabplan
  std::vector<std::size_t> steps;  // distinct plan lengths
  double avg_ms = 0;
  double std_ms = 0;
  double states_avg = 0;
  std::uint64_t states_min = 0;
  std::uint64_t states_max = 0;
  double us_per_state = 0;
  std::size_t peak_memory_bytes = 0;
};

struct BenchOptions {
  int runs = 0;  // 0: the experiment's default
  search::SearchLimits limits;
  // Called after every run (records for --jsonl, the progress bar).
  std::function<void(const RunRecord&, int done, int total)> on_run;
};

[[nodiscard]] ExperimentSummary run_experiment(const Experiment& experiment, const std::string& config,
                                               const BenchOptions& options);

// The scale series: generated structures of growing size, every part from a
// feeder onto an empty plate, planned with `config`.
struct ScalePoint {
  std::string kind;
  int bricks = 0;
  std::string status;
  std::size_t steps = 0;
  std::uint64_t expanded = 0;
  double time_ms = 0;
};
struct ScaleSeries {
  std::vector<ScalePoint> points;
  int invalid = 0;
};
[[nodiscard]] ScaleSeries run_scale_series(const std::vector<int>& sizes, const std::string& config,
                                           const search::SearchLimits& limits);
// Time and situations against bricks per kind, with the least-squares slope of
// log(time) over log(bricks): the growth exponent.
[[nodiscard]] std::string scale_to_table(const ScaleSeries& series);

// The table: our row beside the paper's, with the speed-up as a ratio.
[[nodiscard]] std::string summaries_to_table(const std::vector<ExperimentSummary>& summaries);

}  // namespace fabplan::sim
