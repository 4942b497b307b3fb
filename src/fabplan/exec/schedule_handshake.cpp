#include "fabplan/exec/schedule_handshake.hpp"

#include <algorithm>

namespace fabplan::exec {

std::vector<std::size_t> robot_steps(std::size_t robot, const std::vector<Job>& jobs, const Execution& execution) {
  std::vector<std::size_t> out;
  for (std::size_t k : execution.order) {
    if (k < jobs.size() && execution.robot_of[k] == robot) out.push_back(k);
  }
  return out;
}

std::vector<std::vector<PartnerWait>> partner_waits(std::size_t robot, std::size_t robots, const std::vector<Job>& jobs,
                                                    const Execution& execution) {
  constexpr double kSameTime = 1e-9;  // s: a step that ends as another starts comes before it
  const std::vector<std::size_t> mine = robot_steps(robot, jobs, execution);
  std::vector<std::vector<double>> partner_ends(robots);  // per partner, its steps' end times in its order
  for (std::size_t o = 0; o < robots; ++o) {
    if (o == robot) continue;
    for (std::size_t k : robot_steps(o, jobs, execution)) partner_ends[o].push_back(execution.parallel[k].end);
  }
  std::vector<int> waited(robots, 0);
  std::vector<std::vector<PartnerWait>> out(mine.size());
  for (std::size_t s = 0; s < mine.size(); ++s) {
    const double start = execution.parallel[mine[s]].start;
    for (std::size_t o = 0; o < robots; ++o) {
      if (o == robot) continue;
      // A robot's steps follow one another, so those over by `start` are a prefix.
      const auto& ends = partner_ends[o];
      const auto over =
          std::partition_point(ends.begin(), ends.end(), [&](double end) { return end <= start + kSameTime; });
      const int finished = static_cast<int>(over - ends.begin());
      if (finished > waited[o]) {
        out[s].push_back({o, finished});
        waited[o] = finished;
      }
    }
  }
  return out;
}

}  // namespace fabplan::exec
