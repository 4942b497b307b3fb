#pragma once
// Keeping several robots' programs in step with the simulated schedule when
// each robot runs on its own controller: every robot counts the steps it has
// finished on a group of digital outputs wired to its partners' inputs, and
// before a step waits until each partner has finished as many steps as the
// schedule had it finish by then. Steps that run one after the other in the
// schedule then do so on the robots, however their real timing drifts, and no
// robot can wait for another forever (the waits follow the schedule's time).
// Steps the schedule runs at the same time keep clear of each other at the
// simulated timing only (within the clearance the scheduler keeps).

#include <cstddef>
#include <vector>

#include "fabplan/exec/schedule_types.hpp"

namespace fabplan::exec {

// The jobs robot `robot` runs, in the order the schedule starts them.
[[nodiscard]] std::vector<std::size_t> robot_steps(std::size_t robot, const std::vector<Job>& jobs,
                                                   const Execution& execution);

struct PartnerWait {
  std::size_t partner = 0;  // robot index
  int finished = 0;         // steps of the partner's robot_steps to wait for
};

// Per step of robot_steps(robot): the waits before it, only where a partner's
// count rises above what this robot waited for last (none with one robot).
[[nodiscard]] std::vector<std::vector<PartnerWait>> partner_waits(std::size_t robot, std::size_t robots,
                                                                  const std::vector<Job>& jobs,
                                                                  const Execution& execution);

// The count as the outputs show it: Gray code, so consecutive counts differ in
// one bit, and a partner reading while it changes sees the old count or the new.
[[nodiscard]] constexpr unsigned gray_code(unsigned n) { return n ^ (n >> 1); }

}  // namespace fabplan::exec
