#pragma once
// Internal to the execution of a plan (exec/scheduler.cpp): once every step has
// its robot, motion and start, what the execution reports: the order steps
// start in, the cycle time (the makespan: each robot then goes home), the same
// steps one after the other with the sequential time, and each robot's sampled track.

#include <cstddef>
#include <vector>

#include "fabplan/cell/cell_file.hpp"
#include "fabplan/exec/schedule_types.hpp"
#include "fabplan/exec/step_motion.hpp"

namespace fabplan::exec::detail {

// The robots' state when the last step is scheduled.
struct RobotsAtTheEnd {
  std::vector<robot::Joints> q;
  std::vector<double> opening;
  std::vector<double> free;  // when each is done with its steps
};

// Fills out.order (sorted by start), cycle_time (the makespan), sequential, sequential_time and tracks from
// out.parallel, out.robot_of and the steps' motions.
void complete_execution(const Runner& runner, const cell::CellDescription& cell, const std::vector<Job>& jobs,
                        const std::vector<StepMotion>& motions, const RobotsAtTheEnd& at_end,
                        const ExecutionOptions& options, Execution& out);

}  // namespace fabplan::exec::detail
