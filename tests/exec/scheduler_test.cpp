// The scheduler's policy values, each alone: deferral, the robot choice, the way of waiting,
// and how execute picks the policies from its options.

#include "fabplan/exec/scheduler.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <vector>

#include "job_fixtures.hpp"

namespace fabplan::exec {
namespace {

using cell::CellDescription;
using cell::default_cell_description;
using fixtures::a_pick_long_before_its_place;
using fixtures::pairs_across_the_middle;
using fixtures::pick_and_place;

// pairs_across_the_middle, the pairs alternating between robots 1 and 2.
std::vector<Job> pairs_across_the_middle_by_side() {
  std::vector<Job> jobs = pairs_across_the_middle();
  for (std::size_t k = 0; k < jobs.size(); ++k) jobs[k].robot = (k / 2) % 2;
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
  const std::vector<Job> jobs = pairs_across_the_middle_by_side();
  SchedulePolicy policy;
  policy.robot_choice = RobotChoice::kFixed;
  const Execution e = schedule(cell, jobs, policy);
  ASSERT_EQ(e.robot_of.size(), jobs.size());
  for (std::size_t k = 0; k < jobs.size(); ++k) EXPECT_EQ(e.robot_of[k], jobs[k].robot) << "job " << k;
}

TEST(SchedulePolicy, TheFirstFreeRobotTakesWorkPlannedForTheOther) {
  const CellDescription cell = default_cell_description(2);
  const std::vector<Job> jobs = pairs_across_the_middle();  // all on robot 0
  SchedulePolicy policy;
  policy.robot_choice = RobotChoice::kFirstFree;
  const Execution e = schedule(cell, jobs, policy);
  EXPECT_NE(std::count(e.robot_of.begin(), e.robot_of.end(), 1u), 0);
  for (std::size_t k = 1; k < jobs.size(); k += 2) EXPECT_EQ(e.robot_of[k], e.robot_of[k - 1]) << "a place's robot";
}

TEST(SchedulePolicy, WaitingAtHomeParksAtHomeOnly) {
  const CellDescription cell = default_cell_description(2);
  const std::vector<Job> jobs = pairs_across_the_middle_by_side();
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
