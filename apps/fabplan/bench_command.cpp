// fabplan bench: the paper's experiments, seed by seed, side by side with the
// paper's figures (EXPERIMENTS.md).

#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>

#include "commands.hpp"
#include "exit_codes.hpp"
#include "fabplan/core/input_error.hpp"
#include "fabplan/core/version.hpp"
#include "fabplan/io/file_write.hpp"
#include "fabplan/plan/plan_writer.hpp"
#include "fabplan/search/search_config.hpp"
#include "fabplan/sim/apex_mr_experiment.hpp"
#include "fabplan/sim/experiments.hpp"
#include "option_checks.hpp"

namespace fabplan::app {
namespace {

struct BenchArgs {
  std::vector<std::string> experiments;
  int runs = 0;
  std::string config = "both";
  std::string jsonl;
  double time_limit_s = 10;
  double max_memory_mb = 4096;
  std::string plans_dir;  // apex-mr: write each solved row's plan here
};

std::string cpu_name() {
  std::ifstream in("/proc/cpuinfo");
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("model name", 0) == 0) {
      const auto colon = line.find(':');
      return colon == std::string::npos ? line : line.substr(colon + 2);
    }
  }
  return "unknown";
}

std::string host_name() {
  char name[256] = {};
  return gethostname(name, sizeof name - 1) == 0 ? name : "unknown";
}

// "[#########           ] 45/100 house-1 paper" on a terminal; a line per tenth elsewhere.
void progress(const sim::RunRecord& r, int done, int total) {
  const bool tty = isatty(STDERR_FILENO) != 0;
  if (tty) {
    const int width = 30;
    const int filled = total > 0 ? done * width / total : width;
    std::cerr << "\r[" << std::string(static_cast<std::size_t>(filled), '#')
              << std::string(static_cast<std::size_t>(width - filled), ' ') << "] " << done << "/" << total << " "
              << r.experiment << " " << r.config << (done == total ? "\n" : "") << std::flush;
  } else if (done == total || (total >= 10 && done % (total / 10) == 0)) {
    std::cerr << r.experiment << " " << r.config << ": " << done << "/" << total << " runs\n";
  }
}

int run_scale(const BenchArgs& a) {
  search::SearchLimits limits;
  limits.time_limit_s = a.time_limit_s;
  limits.max_memory_bytes = static_cast<std::size_t>(a.max_memory_mb * 1024 * 1024);
  const std::string config = a.config == "both" ? "fast" : a.config;
  const sim::ScaleSeries series = sim::run_scale_series({25, 50, 100, 200, 500}, config, limits);
  std::cout << "fabplan bench --experiment scale on " << cpu_name() << ": generated structures, parts from feeders, "
            << "config " << config << "\n"
            << sim::scale_to_table(series);
  if (series.invalid > 0) {
    std::cout << series.invalid << " plan(s) failed the replay checker\n";
    return kExitPlanInvalid;
  }
  return kExitSolved;
}

nlohmann::json apex_record(const sim::ApexRow& r, const std::string& config, const std::string& host,
                           const std::string& cpu) {
  const auto or_null = [](const std::optional<double>& v) { return v ? nlohmann::json(*v) : nlohmann::json(); };
  return {{"experiment", "apex-mr"},
          {"task", r.task},
          {"robots", r.cell.robots},
          {"cell_file", r.cell.cell_file},
          {"config", config},
          {"status", r.status},
          {"reason", r.reason},
          {"goal_bricks", r.goal_bricks},
          {"steps", r.steps},
          {"expanded", r.expanded},
          {"generated", r.generated},
          {"time_ms", r.time_ms},
          {"cycle_s", or_null(r.cycle_s)},
          {"sequential_s", or_null(r.sequential_s)},
          {"ratio", or_null(r.ratio())},
          {"issues", r.issues},
          {"plan_file", r.plan ? nlohmann::json(sim::apex_plan_file_name(r)) : nlohmann::json()},
          {"fabplan_version", kVersion},
          {"host", host},
          {"cpu", cpu}};
}

int run_apex_mr(const BenchArgs& a) {
  const std::string config = a.config == "both" ? "fast" : a.config;
  if (!search::find_config(config)) {
    throw InputError("--config", 0, "unknown configuration '" + a.config + "' (known: fast, paper, both)");
  }
  if (!a.plans_dir.empty() && !std::filesystem::is_directory(a.plans_dir)) {
    throw InputError(a.plans_dir, 0, "--plans: not a folder");
  }
  std::optional<io::OutputFile> jsonl;
  if (!a.jsonl.empty()) jsonl.emplace(a.jsonl);
  const std::string cpu = cpu_name();
  const std::string host = host_name();
  sim::ApexOptions options;
  options.runs = a.runs;
  options.config = config;
  options.limits.time_limit_s = a.time_limit_s;
  options.limits.max_memory_bytes = static_cast<std::size_t>(a.max_memory_mb * 1024 * 1024);
  options.on_row = [&](const sim::ApexRow& r, int done, int total) {
    if (jsonl) jsonl->append(apex_record(r, config, host, cpu).dump() + "\n");
    if (!a.plans_dir.empty() && r.plan) {
      io::write_file((std::filesystem::path(a.plans_dir) / sim::apex_plan_file_name(r)).string(),
                     plan::write_plan(*r.plan).dump(1) + "\n");
    }
    sim::RunRecord shown;
    shown.experiment = "apex-mr " + r.task;
    shown.config = std::to_string(r.cell.robots) + (r.cell.robots == 1 ? " robot" : " robots");
    progress(shown, done, total);
  };
  const sim::ApexMrExperiment& experiment = sim::apex_mr_experiment();
  const sim::ApexSeries series = sim::run_apex_mr(experiment, options);
  if (jsonl) jsonl->commit();
  std::cout << "fabplan bench --experiment apex-mr on " << cpu << " (" << host << "): " << experiment.tasks.size()
            << " APEX-MR tasks from their start layouts, config " << config << "\n"
            << sim::apex_mr_to_table(series, experiment);
  if (series.invalid > 0) {
    std::cout << series.invalid << " plan(s) failed the replay checker\n";
    return kExitPlanInvalid;
  }
  return kExitSolved;
}

int run_bench(const BenchArgs& a) {
  const auto alone = [&](const char* name) {
    const bool named = std::find(a.experiments.begin(), a.experiments.end(), name) != a.experiments.end();
    if (named && a.experiments.size() > 1) {
      throw InputError("--experiment", 0, std::string(name) + " runs alone, not with other experiments");
    }
    return named;
  };
  if (alone("apex-mr")) return run_apex_mr(a);
  if (!a.plans_dir.empty()) throw InputError("--plans", 0, "only the apex-mr experiment writes its plans");
  if (alone("scale")) return run_scale(a);
  std::vector<const sim::Experiment*> chosen;
  if (a.experiments.empty()) {
    for (const sim::Experiment& e : sim::paper_experiments()) chosen.push_back(&e);
  }
  for (const std::string& name : a.experiments) {
    const sim::Experiment* e = sim::find_experiment(name);
    if (!e) {
      std::string known;
      for (const sim::Experiment& x : sim::paper_experiments()) known += (known.empty() ? "" : ", ") + x.name;
      known += ", scale, apex-mr";
      throw InputError("--experiment", 0, "unknown experiment '" + name + "' (known: " + known + ")");
    }
    chosen.push_back(e);
  }
  std::vector<std::string> configs;
  if (a.config == "both") {
    configs = {"paper", "fast"};
  } else if (a.config == "paper" || a.config == "fast") {
    configs = {a.config};
  } else {
    throw InputError("--config", 0, "unknown configuration '" + a.config + "' (known: fast, paper, both)");
  }

  // Opened before the first run (a place that cannot be written fails at once), put in place
  // whole when all runs are done.
  std::optional<io::OutputFile> jsonl;
  if (!a.jsonl.empty()) jsonl.emplace(a.jsonl);
  const std::string cpu = cpu_name();
  const std::string host = host_name();
  sim::BenchOptions options;
  options.runs = a.runs;
  options.limits.time_limit_s = a.time_limit_s;
  options.limits.max_memory_bytes = static_cast<std::size_t>(a.max_memory_mb * 1024 * 1024);
  options.on_run = [&](const sim::RunRecord& r, int done, int total) {
    if (jsonl) {
      const nlohmann::json j{{"experiment", r.experiment},
                             {"config", r.config},
                             {"seed", r.seed},
                             {"status", r.status},
                             {"reason", r.reason},
                             {"steps", r.steps},
                             {"expanded", r.expanded},
                             {"generated", r.generated},
                             {"time_ms", r.time_ms},
                             {"peak_memory_bytes", r.peak_memory_bytes},
                             {"fabplan_version", kVersion},
                             {"host", host},
                             {"cpu", cpu}};
      jsonl->append(j.dump() + "\n");
    }
    progress(r, done, total);
  };

  std::vector<sim::ExperimentSummary> summaries;
  int invalid = 0;
  for (const sim::Experiment* e : chosen) {
    for (const std::string& c : configs) {
      summaries.push_back(sim::run_experiment(*e, c, options));
      invalid += summaries.back().invalid;
    }
  }
  if (jsonl) jsonl->commit();
  std::cout << "fabplan bench on " << cpu << " (" << host << "); time = analysis + search + plan extraction per run;"
            << " paper: Java on an i7-7600U 2.8 GHz\n";
  std::cout << sim::summaries_to_table(summaries);
  if (invalid > 0) {
    std::cout << invalid << " plan(s) failed the replay checker: see the records with status invalid_plan\n";
    return kExitPlanInvalid;
  }
  return kExitSolved;
}

}  // namespace

Command add_bench_command(CLI::App& app) {
  auto args = std::make_shared<BenchArgs>();
  CLI::App* sub =
      app.add_subcommand("bench", "run the paper's experiments (Tables 1 and 2) and print ours beside theirs");
  sub->add_option("--experiment", args->experiments,
                  "diamond, house-1 ... house-6 (repeatable; default: all); or alone: scale (the scale series), "
                  "apex-mr (the 12 APEX-MR tasks with one and two robots, executed in the cell)");
  sub->add_option("--runs", args->runs,
                  "runs per experiment, seeds 1..N (default: the paper's count); apex-mr: plans per task and "
                  "cell, the median time reported (default: 3)")
      ->check(whole_number_up_to(INT32_MAX));
  sub->add_option("--config", args->config, "paper, fast or both")->capture_default_str();
  sub->add_option("--jsonl", args->jsonl, "write one JSON record per run (apex-mr: per task and cell) to this file");
  sub->add_option("--plans", args->plans_dir, "apex-mr: write each solved plan (TASK-NROBOTS.json) into this folder");
  sub->add_option("--time-limit", args->time_limit_s, "seconds per run before it is stopped (reported, not dropped)")
      ->check(kPositiveNumber)
      ->capture_default_str();
  sub->add_option("--max-memory", args->max_memory_mb, "MiB of search memory per run before it is stopped")
      ->check(kPositiveNumber)
      ->capture_default_str();
  return [args] { return run_bench(*args); };
}

}  // namespace fabplan::app
