// The scheduler's policy values, each alone: deferral, the robot choice, the way of waiting,
// and how execute picks the policies from its options.

#include "exec/scheduler.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <vector>

namespace fabplan::exec {
namespace {

using cell::CellDescription;
using cell::default_cell_description;

Box box_at(const Eigen::Vector3d& centre, const Eigen::Vector3d& half) {
  Box b;
  b.pose = Eigen::Translation3d(centre) * Eigen::Isometry3d::Identity();
  b.half = half;
  return b;
}

// A DUPLO 2x2 brick's job at `at` (tool z down, jaws along x), on the plate.
Job job_at(StepAction action, const Eigen::Vector3d& at, int index) {
  Job j;
  j.index = index;
  j.action = action;
  j.parts = {"7"};
  Eigen::Isometry3d tcp = Eigen::Isometry3d::Identity();
  tcp.linear() = Eigen::Vector3d(1, -1, -1).asDiagonal();
  tcp.translation() = at;
  j.tcp_candidates = {tcp};
  j.grip_width = 0.0318;
  j.held = {{box_at({0, 0, 0}, {0.0159, 0.0159, 0.0096})}};
  j.standing = {box_at({0, 0, -0.0055}, {0.19, 0.19, 0.005})};  // the plate
  return j;
}

// Appends a pick at `from` and the place of its part at `to`, on `robot`.
void append_pair(std::vector<Job>& jobs, const Eigen::Vector3d& from, const Eigen::Vector3d& to, std::size_t robot) {
  const int n = static_cast<int>(jobs.size());
  jobs.push_back(job_at(StepAction::kPick, from, n + 1));
  jobs.push_back(job_at(StepAction::kPlace, to, n + 2));
  jobs.back().pick_job = n;
  jobs[jobs.size() - 2].robot = jobs.back().robot = robot;
}

// Robot 2 lifts a brick first and places it last; robot 1 does two pairs far from it between.
std::vector<Job> a_pick_long_before_its_place() {
  std::vector<Job> jobs;
  jobs.push_back(job_at(StepAction::kPick, {0.1, 0.15, 0.0096}, 1));
  jobs[0].robot = 1;
  append_pair(jobs, {-0.12, -0.15, 0.0096}, {-0.12, -0.05, 0.0096}, 0);
  append_pair(jobs, {-0.05, -0.15, 0.0096}, {-0.05, -0.05, 0.0096}, 0);
  jobs.push_back(job_at(StepAction::kPlace, {0.1, 0.05, 0.0096}, 6));
  jobs.back().robot = 1;
  jobs.back().pick_job = 0;
  return jobs;
}

// Six pairs, picks on both sides (the side's robot), placed in a row across the middle.
std::vector<Job> pairs_across_the_middle() {
  std::vector<Job> jobs;
  for (int n = 0; n < 6; ++n) {
    const double side = n % 2 == 0 ? -1 : 1;
    append_pair(jobs, {side * 0.15, -0.15 + 0.06 * n, 0.0096}, {-0.08 + 0.032 * n, 0.0, 0.0096},
                static_cast<std::size_t>(n % 2));
  }
  return jobs;
}

Execution schedule(const CellDescription& cell, const std::vector<Job>& jobs, const SchedulePolicy& policy,
                   bool* deferred = nullptr) {
  const ExecutionOptions options;
  Scheduler scheduler(cell, cell.plate, jobs, options, policy);
  if (deferred) *deferred = scheduler.deferred();
  return scheduler.run();
}

TEST(SchedulePolicy, DeferringPicksPutsALonelyPickJustBeforeItsPlace) {
  const CellDescription cell = default_cell_description(2);
  const std::vector<Job> jobs = a_pick_long_before_its_place();
  SchedulePolicy policy;
  policy.defer_picks = true;
  bool deferred = false;
  const Execution e = schedule(cell, jobs, policy, &deferred);
  EXPECT_TRUE(deferred);
  ASSERT_TRUE(e.issues.empty()) << e.issues.front().what;
  EXPECT_LT(e.parallel[5].start - e.parallel[0].end, 1e-9);  // the place goes on straight from its pick
  EXPECT_FALSE(e.waypoints[0].parks);
}

TEST(SchedulePolicy, WithoutDeferralNoPickIsDeferred) {
  const CellDescription cell = default_cell_description(2);
  const std::vector<Job> jobs = a_pick_long_before_its_place();
  SchedulePolicy policy;
  policy.defer_picks = false;
  bool deferred = true;
  const Execution e = schedule(cell, jobs, policy, &deferred);
  EXPECT_FALSE(deferred);
  // The pick is a unit of its own: its robot lifts the brick and waits aside holding it.
  EXPECT_TRUE(e.waypoints[0].parks);
  EXPECT_EQ(e.waypoints[0].parked_at, Waypoints::ParkedAt::kAside);
  EXPECT_LT(e.parallel[0].start, e.parallel[4].start);
}

TEST(SchedulePolicy, AFixedRobotChoiceKeepsEveryStepOnItsRobot) {
  const CellDescription cell = default_cell_description(2);
  const std::vector<Job> jobs = pairs_across_the_middle();
  SchedulePolicy policy;
  policy.robot_choice = RobotChoice::kFixed;
  const Execution e = schedule(cell, jobs, policy);
  ASSERT_EQ(e.robot_of.size(), jobs.size());
  for (std::size_t k = 0; k < jobs.size(); ++k) EXPECT_EQ(e.robot_of[k], jobs[k].robot) << "job " << k;
}

TEST(SchedulePolicy, TheFirstFreeRobotTakesWorkPlannedForTheOther) {
  const CellDescription cell = default_cell_description(2);
  std::vector<Job> jobs = pairs_across_the_middle();
  for (Job& j : jobs) j.robot = 0;
  SchedulePolicy policy;
  policy.robot_choice = RobotChoice::kFirstFree;
  const Execution e = schedule(cell, jobs, policy);
  EXPECT_NE(std::count(e.robot_of.begin(), e.robot_of.end(), 1u), 0);
  for (std::size_t k = 1; k < jobs.size(); k += 2) EXPECT_EQ(e.robot_of[k], e.robot_of[k - 1]) << "a place's robot";
}

TEST(SchedulePolicy, WaitingAtHomeParksAtHomeOnly) {
  const CellDescription cell = default_cell_description(2);
  const std::vector<Job> jobs = pairs_across_the_middle();
  SchedulePolicy policy;
  policy.waiting = Waiting::kHome;
  const Execution e = schedule(cell, jobs, policy);
  int parked = 0;
  for (std::size_t k = 1; k < jobs.size(); k += 2) {
    if (!e.waypoints[k].parks) continue;
    ++parked;
    EXPECT_EQ(e.waypoints[k].parked_at, Waypoints::ParkedAt::kHome) << "job " << k;
  }
  EXPECT_GT(parked, 0);
}

TEST(SchedulePolicy, ExecuteRunsTheRobotChoiceOfItsOptions) {
  ExecutionOptions options;
  EXPECT_EQ(policy_for(options, Waiting::kHome, true).robot_choice, RobotChoice::kFixed);
  options.reassign = true;
  const SchedulePolicy p = policy_for(options, Waiting::kAboveNextPickElseHome, false);
  EXPECT_EQ(p.robot_choice, RobotChoice::kFirstFree);
  EXPECT_EQ(p.waiting, Waiting::kAboveNextPickElseHome);
  EXPECT_FALSE(p.defer_picks);
  const SchedulePolicy defaults;
  EXPECT_EQ(p.lookahead, defaults.lookahead);
  EXPECT_EQ(p.start.retry_s, defaults.start.retry_s);
}

}  // namespace
}  // namespace fabplan::exec
