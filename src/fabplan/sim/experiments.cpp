#include "fabplan/sim/experiments.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <set>
#include <sstream>

#include "fabplan/plan/plan_checker.hpp"
#include "fabplan/search/search_config.hpp"
#include "fabplan/sim/plan_file.hpp"
#include "fabplan/studgrid/builtin_models.hpp"
#include "fabplan/studgrid/scatter.hpp"
#include "fabplan/studgrid/solve.hpp"
#include "fabplan/studgrid/structure_generators.hpp"

namespace fabplan::sim {

using plan::check_plan;
using plan::CheckOptions;
using plan::CheckResult;

const std::vector<Experiment>& paper_experiments() {
  // EXPERIMENTS.md, "The paper's figures".
  static const std::vector<Experiment> all = {
      {"diamond",
       "diamond, single grasp, bottom-up",
       "@diamond.ldr",
       10000,
       true,
       true,
       1,
       false,
       {10000, 0.88, 0.79, 15.91, 12, 18, ""}},
      {"house-1",
       "house, single grasp, bottom-up",
       "@house.ldr",
       100,
       true,
       true,
       1,
       false,
       {100, 281.0, 74.0, 368.21, 182, 738, ""}},
      {"house-2",
       "house, single grasp, no bottom-up",
       "@house.ldr",
       100,
       false,
       true,
       1,
       false,
       {100, 368477.0, 214223.0, 519948.7, 8580, 1060000, ""}},
      {"house-3",
       "house, multi grasp, bottom-up",
       "@house.ldr",
       100,
       true,
       true,
       1,
       true,
       {100, 389.0, 137.0, 418.77, 208, 752, ""}},
      {"house-4",
       "house, multi grasp, no bottom-up",
       "@house.ldr",
       100,
       false,
       true,
       1,
       true,
       {100, 1005.0, 432.0, 956.55, 294, 2598, ""}},
      {"house-5",
       "house, two robots, single grasp, bottom-up",
       "@house.ldr",
       100,
       true,
       true,
       2,
       false,
       {100, 9112.0, 5598.0, 1427.42, 556, 3173, ""}},
      {"house-6",
       "house, no deadlock prediction",
       "@house.ldr",
       1,
       true,
       false,
       1,
       false,
       {1, std::nullopt, std::nullopt, std::nullopt, std::nullopt, std::nullopt,
        "> 1,800 s, memory exhausted at > 1.1 M situations"}},
  };
  return all;
}

const Experiment* find_experiment(const std::string& name) {
  for (const Experiment& e : paper_experiments()) {
    if (e.name == name) return &e;
  }
  return nullptr;
}

namespace {

const studgrid::PartCatalogue& catalogue() {
  static const studgrid::PartCatalogue c = studgrid::PartCatalogue::builtin();
  return c;
}

studgrid::Layout goal_for_scatter(const std::string& model) {
  const studgrid::BuiltinModel* b = studgrid::find_builtin_model(model);
  const studgrid::LdrawModel goal = b ? studgrid::parse_ldraw(b->text, model) : studgrid::read_ldraw_file(model);
  studgrid::LdrawPart plate;
  plate.part = "4268.dat";
  plate.colour = 71;
  plate.matrix = {1, 0, 0, 0, 1, 0, 0, 0, 1};
  const studgrid::Layout plate_only =
      studgrid::make_scene_layout(studgrid::LdrawModel{"scatter", {plate}}, catalogue());
  return studgrid::make_goal_layout(goal, catalogue(), plate_only.plate);
}

}  // namespace

ExperimentSummary run_experiment(const Experiment& e, const std::string& config_name, const BenchOptions& options) {
  ExperimentSummary sum;
  sum.experiment = e.name;
  sum.config = config_name;
  const search::SearchConfig* base = search::find_config(config_name);
  if (!base) throw std::invalid_argument("unknown configuration " + config_name);
  search::SearchConfig config = *base;
  config.bottom_up = e.bottom_up;
  config.deadlock_prediction = e.deadlock_prediction;
  studgrid::StudGridOptions duplo_options;
  duplo_options.cell = cell::default_cell(e.robots);
  duplo_options.multi_grasp = e.multi_grasp;

  const studgrid::Layout goal = goal_for_scatter(e.model);
  const int runs = options.runs > 0 ? options.runs : e.default_runs;
  std::vector<double> times;
  std::set<std::size_t> lengths;
  sum.states_min = ~std::uint64_t{0};
  std::uint64_t states_total = 0;
  double time_total = 0;
  for (int k = 1; k <= runs; ++k) {
    const auto seed = static_cast<std::uint64_t>(k);
    const std::string text = studgrid::write_ldraw(studgrid::scatter_scene(goal, seed, false), "scatter");
    const studgrid::Layout scene = studgrid::make_scene_layout(studgrid::parse_ldraw(text, "scatter.ldr"), catalogue());
    const studgrid::PlanRun run = studgrid::plan_stud_grid(goal, scene, config, options.limits, duplo_options);

    RunRecord r;
    r.experiment = e.name;
    r.config = config_name;
    r.seed = seed;
    r.status = studgrid::to_string(run.plan.status);
    r.reason = run.plan.reason;
    r.steps = run.plan.steps.size();
    r.expanded = run.plan.stats.expanded;
    r.generated = run.plan.stats.generated;
    r.time_ms = run.plan.total_ms;
    r.peak_memory_bytes = run.plan.stats.peak_memory_bytes;
    ++sum.runs;
    sum.peak_memory_bytes = std::max(sum.peak_memory_bytes, r.peak_memory_bytes);
    if (run.plan.status == studgrid::PlanStatus::kSolved) {
      const plan::PlanDocument plan =
          make_plan_document(*run.problem, run.plan, PlanFileInfo{e.model, std::nullopt, text, 0, {}});
      CheckOptions check;
      check.single_grasp = !e.multi_grasp;
      const CheckResult verdict = check_plan(goal, scene, plan, catalogue(), check);
      if (!verdict.valid) {
        r.status = "invalid_plan";
        r.reason = verdict.message;
        ++sum.invalid;
      } else {
        ++sum.solved;
        lengths.insert(r.steps);
        times.push_back(r.time_ms);
        time_total += r.time_ms;
        states_total += r.expanded;
        sum.states_min = std::min(sum.states_min, r.expanded);
        sum.states_max = std::max(sum.states_max, r.expanded);
      }
    } else if (run.plan.status == studgrid::PlanStatus::kLimitReached) {
      ++sum.limited;
    }
    if (options.on_run) options.on_run(r, k, runs);
  }
  sum.steps.assign(lengths.begin(), lengths.end());
  if (sum.solved > 0) {
    sum.avg_ms = time_total / sum.solved;
    double var = 0;
    for (double t : times) var += (t - sum.avg_ms) * (t - sum.avg_ms);
    sum.std_ms = std::sqrt(var / sum.solved);
    sum.states_avg = static_cast<double>(states_total) / sum.solved;
    sum.us_per_state = states_total > 0 ? time_total * 1000.0 / static_cast<double>(states_total) : 0;
  } else {
    sum.states_min = 0;
  }
  return sum;
}

ScaleSeries run_scale_series(const std::vector<int>& sizes, const std::string& config_name,
                             const search::SearchLimits& limits) {
  const search::SearchConfig* config = search::find_config(config_name);
  if (!config) throw std::invalid_argument("unknown configuration " + config_name);
  constexpr std::size_t kScaleRepeats = 3;
  ScaleSeries series;
  const studgrid::Layout plate_only = studgrid::make_scene_layout(
      studgrid::LdrawModel{"empty", {studgrid::generate_structure(studgrid::StructureKind::kWalls, 0).front()}},
      catalogue());
  auto goal_of = [&](studgrid::StructureKind kind, int bricks) {
    const std::string text = studgrid::write_ldraw(studgrid::generate_structure(kind, bricks), "scale");
    return studgrid::make_goal_layout(studgrid::parse_ldraw(text, "scale.ldr"), catalogue(), plate_only.plate);
  };
  auto plan = [&](const studgrid::Layout& goal) {
    studgrid::StudGridOptions options;
    options.feeders = studgrid::feeders_for(goal);
    return studgrid::plan_stud_grid(goal, plate_only, *config, limits, options);
  };
  // One untimed run first: the first plan of a process pays for cold caches
  // and page faults, which would flatter the fitted growth exponent.
  if (!sizes.empty()) (void)plan(goal_of(studgrid::StructureKind::kWalls, sizes[0]));
  for (studgrid::StructureKind kind : studgrid::all_structure_kinds()) {
    for (int bricks : sizes) {
      const studgrid::Layout goal = goal_of(kind, bricks);
      // The median of three plans: a single one may pay for the heap's growth or a neighbour's load.
      // Each run's memory goes back before the next plan, which can then reuse it.
      std::array<double, kScaleRepeats> times{};
      studgrid::PlanRun run;
      for (double& t : times) {
        run = studgrid::PlanRun{};
        run = plan(goal);
        t = run.plan.total_ms;
      }
      std::sort(times.begin(), times.end());
      ScalePoint point{studgrid::to_string(kind),
                       bricks,
                       studgrid::to_string(run.plan.status),
                       run.plan.steps.size(),
                       run.plan.stats.expanded,
                       times[kScaleRepeats / 2]};
      if (run.plan.status == studgrid::PlanStatus::kSolved) {
        const plan::PlanDocument plan_file =
            make_plan_document(*run.problem, run.plan, PlanFileInfo{"scale.ldr", {}, {}, 0, {}});
        CheckOptions check;
        check.single_grasp = true;
        const CheckResult verdict = check_plan(goal, plate_only, plan_file, catalogue(), check);
        if (!verdict.valid) {
          point.status = "invalid_plan";
          ++series.invalid;
        }
      }
      series.points.push_back(point);
    }
  }
  return series;
}

std::string scale_to_table(const ScaleSeries& series) {
  std::ostringstream out;
  char line[256];
  std::snprintf(line, sizeof line, "%-9s %7s %-14s %7s %9s %12s %12s\n", "kind", "bricks", "status", "steps",
                "expanded", "time ms", "us/situation");
  out << line;
  std::string kind;
  std::vector<std::pair<double, double>> logs;  // (log bricks, log time) of solved points
  auto exponent = [&]() {
    if (logs.size() < 2) return;
    double mx = 0, my = 0;
    for (auto [x, y] : logs) mx += x, my += y;
    mx /= static_cast<double>(logs.size());
    my /= static_cast<double>(logs.size());
    double sxy = 0, sxx = 0;
    for (auto [x, y] : logs) sxy += (x - mx) * (y - my), sxx += (x - mx) * (x - mx);
    std::snprintf(line, sizeof line, "%-9s growth exponent of total time: %.2f\n", kind.c_str(), sxy / sxx);
    out << line;
  };
  for (const ScalePoint& p : series.points) {
    if (p.kind != kind) {
      exponent();
      kind = p.kind;
      logs.clear();
    }
    std::snprintf(line, sizeof line, "%-9s %7d %-14s %7zu %9llu %12.3f %12.2f\n", p.kind.c_str(), p.bricks,
                  p.status.c_str(), p.steps, static_cast<unsigned long long>(p.expanded), p.time_ms,
                  p.expanded ? p.time_ms * 1000.0 / static_cast<double>(p.expanded) : 0.0);
    out << line;
    if (p.status == "solved" && p.time_ms > 0) logs.emplace_back(std::log(p.bricks), std::log(p.time_ms));
  }
  exponent();
  return out.str();
}

namespace {

std::string time_text(double ms) {
  char b[64];
  if (ms >= 1000.0) {
    std::snprintf(b, sizeof b, "%.3f s", ms / 1000.0);
  } else if (ms >= 1.0) {
    std::snprintf(b, sizeof b, "%.3f ms", ms);
  } else {
    std::snprintf(b, sizeof b, "%.1f us", ms * 1000.0);
  }
  return b;
}

std::string states_text(double avg, double lo, double hi) {
  char b[96];
  std::snprintf(b, sizeof b, "%.2f (%.0f-%.0f)", avg, lo, hi);
  return b;
}

}  // namespace

std::string summaries_to_table(const std::vector<ExperimentSummary>& summaries) {
  std::ostringstream out;
  char line[512];
  std::snprintf(line, sizeof line, "%-9s %-6s %6s %7s %6s %-24s %-26s %9s | %-34s %s\n", "exp", "config", "runs",
                "solved", "steps", "avg time (std)", "states avg (min-max)", "us/state", "paper: avg time, states",
                "speed-up");
  out << line;
  for (const ExperimentSummary& s : summaries) {
    const Experiment* e = find_experiment(s.experiment);
    std::string paper = "-";
    if (e) {
      if (e->paper.avg_ms) {
        paper = time_text(*e->paper.avg_ms) + ", " +
                states_text(*e->paper.states_avg, *e->paper.states_min, *e->paper.states_max);
      } else {
        paper = e->paper.note;
      }
    }
    std::string steps;
    for (std::size_t n : s.steps) steps += (steps.empty() ? "" : ",") + std::to_string(n);
    if (steps.empty()) steps = "-";
    char avg[64];
    std::snprintf(avg, sizeof avg, "%s (+-%s)", time_text(s.avg_ms).c_str(), time_text(s.std_ms).c_str());
    std::string speedup = "-";
    if (s.config != "paper") {
      speedup = "other search";  // a speed-up only where the search is the paper's
    } else if (e && e->paper.avg_ms && s.solved > 0 && s.avg_ms > 0) {
      char b[32];
      std::snprintf(b, sizeof b, "%.0fx", *e->paper.avg_ms / s.avg_ms);
      speedup = b;
    } else if (e && !e->paper.avg_ms && s.solved > 0) {
      speedup = "paper: none";
    }
    std::snprintf(
        line, sizeof line, "%-9s %-6s %6d %7d %6s %-24s %-26s %9.2f | %-34s %s\n", s.experiment.c_str(),
        s.config.c_str(), s.runs, s.solved, steps.c_str(), s.solved ? avg : "-",
        s.solved
            ? states_text(s.states_avg, static_cast<double>(s.states_min), static_cast<double>(s.states_max)).c_str()
            : "-",
        s.us_per_state, paper.c_str(), speedup.c_str());
    out << line;
    if (s.limited || s.invalid) {
      std::snprintf(line, sizeof line, "%-9s %-6s        %d run(s) stopped at a limit, %d invalid plan(s)\n", "", "",
                    s.limited, s.invalid);
      out << line;
    }
  }
  return out.str();
}

}  // namespace fabplan::sim
