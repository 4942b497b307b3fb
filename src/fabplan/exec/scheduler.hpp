#pragma once
// The parallel schedule of a plan's jobs on a cell's robots (docs/scheduler.md).
// Steps go in one unit at a time (a pick with the place of what it lifts, or a
// step alone): of the next units in plan order, the one whose motions are
// reached, then clean, then start first, then end first, among those that
// commute with the earlier ones still waiting. A step starts when its robot is
// free, once the contacts of the scheduled steps it does not commute with are
// done, at the first time from which its robot keeps clear of the others. The
// choices the schedule makes are the values of a SchedulePolicy; `execute`
// (execution.hpp) tries several and keeps the best.

#include <Eigen/Geometry>
#include <cstddef>
#include <optional>
#include <tuple>
#include <vector>

#include "fabplan/cell/cell_file.hpp"
#include "fabplan/exec/clearance.hpp"
#include "fabplan/exec/collision_boxes.hpp"
#include "fabplan/exec/schedule_types.hpp"
#include "fabplan/exec/step_conflicts.hpp"
#include "fabplan/exec/step_motion.hpp"

namespace fabplan::exec {

// Which robot takes a unit.
enum class RobotChoice {
  kFixed,      // the plan's robot (Job::robot); a place runs on the robot that picked
  kFirstFree,  // a pick (and its place) goes to the free robot that can start it first; a magazine
               // serves the free robots nearest it (SchedulePolicy::about_as_near)
};

// How a step's start time is found where it would come too close to another robot.
struct StartSearch {
  double retry_s = 0.025;  // s between the start times tried
  double give_up_s = 30;   // s of waiting (or till the others are done) after which a clash is reported instead
};

struct SchedulePolicy {
  // Where a robot waits (kBest is not one way: taken as kAboveNextPickElseAside; `execute` tries the three).
  Waiting waiting = Waiting::kAboveNextPickElseAside;
  // A pick whose place the plan has later, with only other robots' steps that commute with it between,
  // goes in just before its place.
  bool defer_picks = true;
  RobotChoice robot_choice = RobotChoice::kFixed;
  StartSearch start{};
  std::size_t lookahead = 6;   // units of the plan weighed at once (1 with one robot)
  double keep_out_m = 0.1;     // m a robot waiting for its next pick keeps from the others above their places
  double about_as_near = 1.2;  // a magazine this much farther from a robot than from the nearest is not its
};

// The policy `execute` runs for `options` (its robot choice) with a way of waiting and deferral on or off.
[[nodiscard]] SchedulePolicy policy_for(const ExecutionOptions& options, Waiting waiting, bool defer_picks);

// One schedule of `jobs`: construct, then run() once. The references must outlive it.
class Scheduler {
 public:
  Scheduler(const cell::CellDescription& cell, const Eigen::Isometry3d& cell_from_plate, const std::vector<Job>& jobs,
            const ExecutionOptions& options, SchedulePolicy policy);
  Scheduler(const Scheduler&) = delete;
  Scheduler& operator=(const Scheduler&) = delete;

  // The execution: both schedules, tracks, waypoints and issues.
  [[nodiscard]] Execution run();
  // Some pick goes in just before its place, later than in the plan (known once constructed).
  [[nodiscard]] bool deferred() const { return deferred_; }

 private:
  struct Unit {
    std::size_t first = 0;
    std::optional<std::size_t> second;  // the place of what the pick lifts
    [[nodiscard]] std::size_t last() const { return second ? *second : first; }
  };
  // A step timed on a robot, with the issues its motion had and the pick it then waits above.
  struct Attempt {
    detail::StepMotion motion;
    std::vector<Issue> issues;
    double start = 0;
    int aim = -1;
  };
  // A unit on a robot: the unit's place in `pending_`, the robot, its steps timed.
  struct Option {
    std::size_t slot = 0, robot = 0;
    Attempt first;
    std::optional<Attempt> second;
  };
  // What stands beyond the plan's standing parts at each step of a unit (see out_of_order).
  struct Extra {
    std::vector<Box> first, second;
  };
  // Where a step leaves its robot, and the pick it then waits above.
  struct Park {
    std::optional<robot::Joints> at;
    int aim = -1;
  };

  // The units.
  void make_units();
  [[nodiscard]] bool deferrable(std::size_t pick, std::size_t place) const;
  [[nodiscard]] bool depends(const Unit& later, const Unit& earlier) const;
  [[nodiscard]] bool ready(std::size_t slot) const;
  [[nodiscard]] std::size_t weighed() const;

  // Robots.
  [[nodiscard]] bool reassigning() const { return policy_.robot_choice == RobotChoice::kFirstFree; }
  [[nodiscard]] double reach(std::size_t r, const Job& job) const;
  void mark_due();
  [[nodiscard]] std::vector<std::size_t> robots_for(std::size_t slot) const;
  [[nodiscard]] std::vector<std::size_t> free_robots_for(std::size_t k, const Job& job) const;

  // Waiting.
  [[nodiscard]] int next_pick(std::size_t r, int except) const;
  [[nodiscard]] bool out_of_the_way(std::size_t r, const robot::Joints& at, std::size_t own, std::size_t next);
  [[nodiscard]] Park park_for(std::size_t k, const Job& on, const robot::Joints& q0,
                              const std::optional<robot::Joints>& stage);
  [[nodiscard]] Park park_after_place(std::size_t k, const Job& on, const robot::Joints& q0);

  // Timing.
  [[nodiscard]] Attempt attempt(std::size_t k, std::size_t r, const robot::Joints& q0, double opening0,
                                const std::vector<Box>& extra, const std::optional<robot::Joints>& stage);
  [[nodiscard]] double earliest(std::size_t k, std::size_t r, Attempt& a, double from) const;
  [[nodiscard]] std::vector<Box> out_of_order(std::size_t at, const Unit& u) const;
  [[nodiscard]] Extra extra_of(std::size_t slot) const;
  [[nodiscard]] std::optional<Option> option(std::size_t slot, std::size_t r, const Extra& extra,
                                             const std::optional<robot::Joints>& stage);

  // Choosing and committing.
  [[nodiscard]] static bool clean(const Option& o);
  [[nodiscard]] static double end_of(const Attempt& a) { return a.start + a.motion.duration; }
  [[nodiscard]] static std::tuple<bool, bool, double, double> rank(const Option& o);
  [[nodiscard]] std::optional<Option> best_option();
  void stage_if_sooner(Option& best);
  void commit(std::size_t k, std::size_t r, Attempt& a);
  void release_shapes();

  const cell::CellDescription& cell_;
  const std::vector<Job>& jobs_;
  const ExecutionOptions& options_;
  const SchedulePolicy policy_;
  const std::size_t robots_;
  const std::size_t lookahead_;
  Execution out_;
  detail::Runner runner_;                    // reports into out_.issues
  std::vector<detail::StepMotion> motions_;  // per job, once scheduled
  detail::Clearance clearance_;
  const detail::StepConflicts conflicts_;
  std::vector<Unit> units_;          // in the plan's order of each unit's last step
  std::vector<char> place_follows_;  // per job: a pick whose unit goes on with its place
  bool deferred_ = false;
  std::vector<std::size_t> pending_;      // units not yet scheduled, in plan order
  std::vector<robot::Joints> q_;          // per robot: where its latest step left it
  std::vector<double> opening_;           // ... its jaws
  std::vector<double> free_;              // ... when it is done
  std::vector<char> holding_;             // ... it holds parts
  std::vector<char> due_;                 // robots with work among the units weighed now
  std::vector<int> aim_;                  // per robot: the pick it waits above since its latest place
  std::vector<char> done_;                // per job: scheduled
  std::vector<Eigen::Vector2d> base_at_;  // per robot: where its base stands over the plate
  // Per place and robot: its shape above the place (filled in when first asked, see out_of_the_way).
  std::vector<std::vector<std::optional<RobotShape>>> above_place_;
};

}  // namespace fabplan::exec
