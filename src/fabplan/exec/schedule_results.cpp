#include "fabplan/exec/schedule_results.hpp"

#include <algorithm>
#include <utility>

namespace fabplan::exec::detail {

void complete_execution(const Runner& runner, const cell::CellDescription& cell, const std::vector<Job>& jobs,
                        const std::vector<StepMotion>& motions, const RobotsAtTheEnd& at_end,
                        const ExecutionOptions& options, Execution& out) {
  const std::size_t robots = cell.robots.size();
  // Execution order: by start time. Steps that do not commute keep their order.
  std::stable_sort(out.order.begin(), out.order.end(),
                   [&](std::size_t a, std::size_t b) { return out.parallel[a].start < out.parallel[b].start; });
  std::vector<StepMotion> homes;
  for (std::size_t r = 0; r < robots; ++r) homes.push_back(runner.home(r, at_end.q[r], at_end.opening[r]));
  out.cycle_time = 0;
  for (std::size_t r = 0; r < robots; ++r)
    out.cycle_time = std::max(out.cycle_time, at_end.free[r] + homes[r].duration);

  // One after the other.
  double t = 0;
  for (std::size_t k = 0; k < jobs.size(); ++k) {
    const Job& j = jobs[k];
    out.sequential.push_back(
        {j.index, j.action, out.robot_of[k], j.parts, t, t + motions[k].grip, t + motions[k].duration});
    t += motions[k].duration;
  }
  double home_time = 0;
  for (const StepMotion& h : homes) home_time = std::max(home_time, h.duration);
  out.sequential_time = t + home_time;

  // Tracks along the parallel schedule, each robot waiting in place between its steps.
  for (std::size_t r = 0; r < robots; ++r) {
    Track track;
    track.robot = r;
    track.t.push_back(0);
    track.q.push_back(cell.robots[r].home);
    track.opening.push_back(kStartOpening);
    for (std::size_t k : out.order) {
      if (out.robot_of[k] != r) continue;
      hold_until(track, out.parallel[k].start);
      append_track(track, motions[k], out.parallel[k].start, options.sample_period);
    }
    append_track(track, homes[r], at_end.free[r], options.sample_period);
    hold_until(track, out.cycle_time);
    out.tracks.push_back(std::move(track));
  }
}

}  // namespace fabplan::exec::detail
