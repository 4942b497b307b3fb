#include "fabplan/exec/execution.hpp"

#include <future>
#include <tuple>
#include <utility>
#include <vector>

#include "fabplan/exec/scheduler.hpp"

namespace fabplan::exec {
namespace {

// Fewer issues, then the shorter makespan.
bool better(const Execution& a, const Execution& b) {
  return std::tuple(a.issues.size(), a.cycle_time) < std::tuple(b.issues.size(), b.cycle_time);
}

// With deferred picks, and where some were, also without: a robot that does not lift its part
// early rests at its home meanwhile, which may stand in the others' way.
Execution schedule_best_deferral(const cell::CellDescription& cell, const Eigen::Isometry3d& cell_from_plate,
                                 const std::vector<Job>& jobs, const ExecutionOptions& options, Waiting waiting) {
  Scheduler deferring(cell, cell_from_plate, jobs, options, policy_for(options, waiting, true));
  Execution deferred = deferring.run();
  if (!deferring.deferred()) return deferred;
  Execution as_planned = Scheduler(cell, cell_from_plate, jobs, options, policy_for(options, waiting, false)).run();
  if (better(as_planned, deferred)) return as_planned;
  return deferred;
}

}  // namespace

Execution execute(const cell::CellDescription& cell, const Eigen::Isometry3d& cell_from_plate,
                  const std::vector<Job>& jobs, const ExecutionOptions& options) {
  if (cell.robots.size() < 2 || options.waiting != Waiting::kBest)
    return schedule_best_deferral(cell, cell_from_plate, jobs, options, options.waiting);
  // Waiting above the next pick saves the way home and back, but a robot waiting there, or at a
  // home at the plate's edge, can stand in the way of work that comes later, in ways the check of
  // the places waiting does not foresee: keep the cleanest schedule, then the shortest (the first
  // of equals). The three are independent, so they are built at once, each on its own thread.
  std::vector<std::future<Execution>> ways;
  for (Waiting w : {Waiting::kHome, Waiting::kAboveNextPickElseHome, Waiting::kAboveNextPickElseAside}) {
    ways.push_back(std::async(std::launch::async,
                              [&, w] { return schedule_best_deferral(cell, cell_from_plate, jobs, options, w); }));
  }
  Execution best = ways.front().get();
  for (std::size_t k = 1; k < ways.size(); ++k) {
    Execution other = ways[k].get();
    if (better(other, best)) best = std::move(other);
  }
  return best;
}

}  // namespace fabplan::exec
