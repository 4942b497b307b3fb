// The cell's execution: box overlap, gripper boxes, and a small job run in the default cell.

#include <gtest/gtest.h>

#include <algorithm>
#include <limits>
#include <numbers>
#include <regex>
#include <sstream>

#include "fabplan/exec/execution.hpp"
#include "fabplan/exec/program_export.hpp"
#include "fabplan/exec/schedule_handshake.hpp"
#include "fabplan/exec/step_motion.hpp"
#include "job_fixtures.hpp"

namespace fabplan::exec {
namespace {

using cell::CellDescription;
using cell::default_cell_description;
using cell::parse_cell;
using fixtures::a_pick_long_before_its_place;
using fixtures::append_pair;
using fixtures::box_at;
using fixtures::pairs_across_the_middle;
using fixtures::pairs_from_both_sides;
using fixtures::pick_and_place;

TEST(BoxOverlap, SeparatedTouchingAndTurned) {
  const Eigen::Vector3d h(0.01, 0.01, 0.01);
  EXPECT_TRUE(overlap(box_at({0, 0, 0}, h), box_at({0.019, 0, 0}, h)));
  EXPECT_FALSE(overlap(box_at({0, 0, 0}, h), box_at({0.021, 0, 0}, h)));
  // Turned 45 degrees, a box reaches 0.0141 along x: a gap of 0.023 between centres separates, 0.022 does not.
  EXPECT_TRUE(overlap(box_at({0, 0, 0}, h), box_at({0.0235, 0, 0}, h, std::numbers::pi / 4)));
  EXPECT_FALSE(overlap(box_at({0, 0, 0}, h), box_at({0.0245, 0, 0}, h, std::numbers::pi / 4)));
  // Corner to corner diagonally: separated along an axis that is neither box's face normal.
  EXPECT_FALSE(overlap(box_at({0, 0, 0}, h), box_at({0.0205, 0.0205, 0}, h)));
}

TEST(GripperBoxes, FingersBesideTheJawsBodyAbove) {
  const CellDescription cell = default_cell_description(1);
  std::vector<Box> boxes;
  gripper_boxes(cell.grippers[0], Eigen::Isometry3d::Identity(), 0.04, boxes);
  ASSERT_EQ(boxes.size(), 3u);
  EXPECT_NEAR(boxes[0].pose.translation().x(), -0.025, 1e-12);  // inner face at -opening/2
  EXPECT_NEAR(boxes[1].pose.translation().x(), 0.025, 1e-12);
  EXPECT_LT(boxes[2].pose.translation().z(), -0.09);  // the body is behind the fingers (towards the flange)
  // A brick held between the jaws touches neither finger.
  const Box brick = box_at({0, 0, 0}, {0.0159, 0.0159, 0.0096});
  EXPECT_FALSE(overlap(brick, boxes[0]));
  EXPECT_FALSE(overlap(brick, boxes[1]));
}

TEST(Execution, PickAndPlaceInTheDefaultCell) {
  const CellDescription cell = default_cell_description(1);
  const Execution e = execute(cell, cell.plate, pick_and_place({0.1, 0.1, 0.0096}, {-0.1, -0.05, 0.0096}));
  EXPECT_TRUE(e.issues.empty()) << e.issues.front().what;
  ASSERT_EQ(e.sequential.size(), 2u);
  EXPECT_GT(e.sequential[0].grip, e.sequential[0].start);
  EXPECT_LT(e.sequential[0].grip, e.sequential[0].end);
  EXPECT_DOUBLE_EQ(e.sequential[1].start, e.sequential[0].end);
  EXPECT_GT(e.sequential_time, e.sequential[1].end);  // and home
  EXPECT_DOUBLE_EQ(e.cycle_time, e.sequential_time);
  ASSERT_EQ(e.tracks.size(), 1u);
  for (std::size_t k = 1; k < e.tracks[0].t.size(); ++k)
    EXPECT_LE(e.tracks[0].t[k] - e.tracks[0].t[k - 1], 0.04 + 1e-9);
}

TEST(Execution, OutOfReachAndCollisionsAreReported) {
  const CellDescription cell = default_cell_description(1);
  const Execution far = execute(cell, cell.plate, pick_and_place({0.1, 0.1, 0.0096}, {0.9, 0, 0.0096}));
  ASSERT_EQ(far.issues.size(), 1u);
  EXPECT_EQ(far.issues[0].step, 2);
  EXPECT_NE(far.issues[0].what.find("cannot reach"), std::string::npos) << far.issues[0].what;
  // A wall of bricks right beside the place, taller than the fingers are long.
  auto jobs = pick_and_place({0.1, 0.1, 0.0096}, {-0.1, -0.05, 0.0096});
  jobs[1].standing.push_back(box_at({-0.1 + 0.045, -0.05, 0.1}, {0.01, 0.05, 0.1}));
  const Execution hit = execute(cell, cell.plate, jobs);
  ASSERT_EQ(hit.issues.size(), 1u);
  EXPECT_NE(hit.issues[0].what.find("hits a standing part"), std::string::npos) << hit.issues[0].what;
}

// A tower 10 cm tall beside a pick, outside the tool's column, and within 12 cm of the place: the
// pick goes down from just above its brick, the place from above the tower (it leaves over it).
TEST(Execution, APickBesideATowerDoesNotClimbOverIt) {
  const CellDescription cell = default_cell_description(1);
  auto jobs = pick_and_place({0.05, 0.0, 0.0096}, {-0.05, 0.0, 0.0096});
  const Box tower = box_at({0.05, 0.08, 0.05}, {0.0159, 0.0159, 0.05});
  for (Job& j : jobs) j.standing.push_back(tower);
  const Execution e = execute(cell, cell.plate, jobs);
  EXPECT_TRUE(e.issues.empty()) << e.issues.front().what;
  ASSERT_TRUE(e.waypoints[0].reached && e.waypoints[1].reached);
  EXPECT_LT(e.waypoints[0].above.translation().z(), 0.1);
  EXPECT_GT(e.waypoints[1].above.translation().z(), 0.1 + cell.motion.clearance);
  // Moved into the tool's column, the tower sets the pick's height too.
  jobs[0].standing.back() = box_at({0.05, 0.04, 0.05}, {0.0159, 0.0159, 0.05});
  const Execution beside = execute(cell, cell.plate, jobs);
  ASSERT_TRUE(beside.waypoints[0].reached);
  EXPECT_GT(beside.waypoints[0].above.translation().z(), 0.1 + cell.motion.clearance);
}

// The parts move with the jaws only while they hold them: a pick's jaws travel empty until they
// close. Here a part 5 cm tall hangs below the jaws once they hold it; where the robot starts, a
// small box stands 4 cm below the TCP, clear of the empty jaws but inside where the part will be.
TEST(Execution, AnEmptyGripperDoesNotCarryThePartItWillPick) {
  const CellDescription cell = default_cell_description(1);
  std::vector<Issue> issues;
  const ExecutionOptions options;
  detail::Runner runner(cell, cell.plate, options, issues);
  Job pick = pick_and_place({0.1, 0.1, 0.06}, {-0.1, -0.05, 0.06})[0];
  pick.held = {{box_at({0, 0, 0.02}, {0.0159, 0.0159, 0.03})}};  // tool z points down
  Eigen::Isometry3d start = pick.tcp_candidates[0];
  start.translation() = Eigen::Vector3d(-0.05, 0.1, 0.12);
  const auto q0 = runner.solve(0, start, cell.robots[0].home);
  ASSERT_TRUE(q0);
  pick.standing.push_back(box_at({-0.05, 0.1, 0.08}, {0.005, 0.005, 0.005}));
  const detail::StepMotion m = runner.plan_step(pick, *q0, 0.05, std::nullopt);
  EXPECT_TRUE(issues.empty()) << issues.front().what;
  EXPECT_GE(m.candidate, 0);
  // A place's jaws hold it from the start: the same box is hit.
  Job place = pick;
  place.action = StepAction::kPlace;
  (void)runner.plan_step(place, *q0, 0.05, std::nullopt);
  ASSERT_FALSE(issues.empty());
  EXPECT_NE(issues.front().what.find("at 0.00 s into the step, a held part of robot1 hits a standing part"),
            std::string::npos)
      << issues.front().what;
}

// The numbers inside the first {...} or [...] after `key` in `text`.
std::vector<double> numbers_after(const std::string& text, const std::string& key) {
  const std::size_t at = text.find(key);
  EXPECT_NE(at, std::string::npos) << key;
  const std::size_t open = text.find_first_of("{[", at);
  const std::size_t close = text.find_first_of("}]", open);
  std::vector<double> out;
  const std::string inside = text.substr(open + 1, close - open - 1);
  // Whole numbers only (not the 1 of "A1").
  const std::regex number(R"((?:^|[\s,])(-?\d+(?:\.\d+)?)(?=[\s,]|$))");
  for (auto it = std::sregex_iterator(inside.begin(), inside.end(), number); it != std::sregex_iterator(); ++it) {
    out.push_back(std::stod((*it)[1].str()));
  }
  return out;
}

int count(const std::string& text, const std::string& what) {
  int n = 0;
  for (std::size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

TEST(ProgramExport, KrlStructureAndTaughtJointsReproduceTheSimulation) {
  const CellDescription cell = default_cell_description(1);
  const auto jobs = pick_and_place({0.1, 0.1, 0.0096}, {-0.1, -0.05, 0.0096});
  const Execution e = execute(cell, cell.plate, jobs);
  const RobotProgram p = krl_program(cell, 0, cell.plate, jobs, e, "plan.json");
  EXPECT_EQ(p.name, "robot1");
  EXPECT_EQ(p.source.rfind("&ACCESS RVP\n&REL 1\nDEF robot1()\n", 0), 0u);
  EXPECT_TRUE(p.source.ends_with("END\n"));
  EXPECT_EQ(p.data.rfind("&ACCESS RVP\n&REL 1\nDEFDAT robot1\n", 0), 0u);
  EXPECT_TRUE(p.data.ends_with("ENDDAT\n"));
  EXPECT_EQ(count(p.source, "\n  PTP "), 2 + 2);  // home, a move above each step, home
  EXPECT_EQ(count(p.source, "\n  LIN "), 2 * 2);
  EXPECT_EQ(count(p.source, "WSG_GRASP = TRUE"), 1);
  EXPECT_EQ(count(p.source, "WSG_RELEASE = TRUE"), 1);
  EXPECT_NE(p.data.find("SIGNAL WSG_GRASP $OUT[1]"), std::string::npos);
  EXPECT_NE(p.source.find("$TOOL = TOOL_DATA[1]  ; calibrated to fabplan's TCP between the jaws, in the flange "
                          "frame: {X 0.000, Y 0.000, Z 164.500, A 0.000, B 0.000, C 0.000}"),
            std::string::npos);
  EXPECT_NE(p.source.find("$BASE = BASE_DATA[1]  ; calibrated to the plate frame in $ROBROOT: {X 550.000, Y 0.000, Z "
                          "0.000"),
            std::string::npos);
  const Eigen::Isometry3d plate_in_base = cell.robots[0].base.inverse() * cell.plate;
  for (int n = 1; n <= 2; ++n) {
    const std::string a = "XA" + std::to_string(n);
    EXPECT_NE(p.source.find("PTP " + a + "\n"), std::string::npos);
    // The taught joint values (degrees) put the TCP where the simulation had it above the contact.
    const std::vector<double> deg = numbers_after(p.data, "DECL E6AXIS " + a + "=");
    ASSERT_EQ(deg.size(), 12u);
    robot::Joints q;
    for (std::size_t k = 0; k < 6; ++k) q[k] = deg[k] * std::numbers::pi / 180.0;
    const Eigen::Isometry3d tcp =
        plate_in_base.inverse() * robot::forward(cell.robots[0].model, q) * cell.grippers[0].tcp();
    const Waypoints& w = e.waypoints[static_cast<std::size_t>(n - 1)];
    EXPECT_LT((tcp.translation() - w.above.translation()).norm(), 1e-5) << a;
    EXPECT_LT((tcp.linear() - w.above.linear()).norm(), 1e-5) << a;
    // The LIN target in BASE: mm and A/B/C of the tool pointing down (C 180).
    const std::vector<double> contact = numbers_after(p.data, "DECL POS XC" + std::to_string(n) + "=");
    ASSERT_EQ(contact.size(), 6u);
    EXPECT_NEAR(contact[0], w.contact.translation().x() * 1000, 1e-3);
    EXPECT_NEAR(contact[1], w.contact.translation().y() * 1000, 1e-3);
    EXPECT_NEAR(contact[2], w.contact.translation().z() * 1000, 1e-3);
    EXPECT_NEAR(std::abs(contact[5]), 180.0, 1e-3);
  }
  // Not a UR arm.
  EXPECT_THROW((void)urscript_program(cell, 0, cell.plate, jobs, e, "plan.json"), std::invalid_argument);
}

TEST(ProgramExport, UrScriptJointVectorsReproduceTheSimulation) {
  CellDescription cell = parse_cell(R"({"schema": "fabplan.cell/1", "plate": {"xyz": [0.45, 0, 0]},
      "robots": [{"name": "ur", "type": "ur5", "base": {"xyz": [0, 0, 0]}, "gripper": {"name": "g"}}]})",
                                    "cell.json");
  const auto jobs = pick_and_place({0.1, 0.1, 0.0096}, {-0.1, -0.05, 0.0096});
  const Execution e = execute(cell, cell.plate, jobs);
  ASSERT_TRUE(e.issues.empty()) << e.issues.front().what;
  const RobotProgram p = urscript_program(cell, 0, cell.plate, jobs, e, "plan.json");
  EXPECT_EQ(p.source.rfind("def ur():\n", 0), 0u);
  EXPECT_TRUE(p.source.ends_with("end\nur()\n"));
  EXPECT_EQ(count(p.source, "  movej("), 4);
  EXPECT_EQ(count(p.source, "  movel(p["), 4);
  EXPECT_EQ(count(p.source, "set_digital_out(0, True)"), 1);
  EXPECT_NE(p.source.find("set_tcp(p[0.000000, 0.000000, 0.164500"), std::string::npos);
  // The second movej goes above step 1's contact.
  const std::size_t first = p.source.find("  movej(");
  const std::vector<double> q = numbers_after(p.source.substr(p.source.find("  movej(", first + 1)), "movej(");
  ASSERT_EQ(q.size(), 6u);
  const robot::Joints joints{q[0], q[1], q[2], q[3], q[4], q[5]};
  const Eigen::Isometry3d tcp =
      cell.plate.inverse() * robot::forward(cell.robots[0].model, joints) * cell.grippers[0].tcp();
  EXPECT_LT((tcp.translation() - e.waypoints[0].above.translation()).norm(), 1e-5);
  EXPECT_THROW((void)krl_program(cell, 0, cell.plate, jobs, e, "plan.json"), std::invalid_argument);
}

TEST(Execution, TwoRobotsWorkAtOnceButNotInTheSameZone) {
  const CellDescription cell = default_cell_description(2);
  // Two pick-and-place pairs far apart, then a third placed where the first went.
  auto jobs = pick_and_place({-0.15, -0.15, 0.0096}, {-0.1, -0.1, 0.0096});
  auto second = pick_and_place({0.15, 0.15, 0.0096}, {0.1, 0.1, 0.0096});
  auto third = pick_and_place({0.15, -0.15, 0.0096}, {-0.1, -0.1, 0.0288});
  for (auto* pair : {&second, &third}) {
    for (Job& j : *pair) j.index += static_cast<int>(jobs.size());
    (*pair)[1].pick_job = static_cast<int>(jobs.size());
    jobs.insert(jobs.end(), pair->begin(), pair->end());
  }
  jobs[1].pick_job = 0;
  ExecutionOptions options;
  options.reassign = true;
  const Execution e = execute(cell, cell.plate, jobs, options);
  ASSERT_EQ(e.parallel.size(), 6u);
  EXPECT_NE(e.robot_of[0], e.robot_of[2]);            // the second pair goes to the other robot
  EXPECT_EQ(e.robot_of[0], e.robot_of[1]);            // a place runs on the robot that picked
  EXPECT_LT(e.parallel[2].start, e.parallel[1].end);  // ... at the same time as the first pair
  // The third place lands on the first brick: it starts only after that place has left the zone.
  EXPECT_GE(e.parallel[5].start, e.parallel[1].grip);
  EXPECT_LT(e.cycle_time, e.sequential_time);
  // Steps of one robot never overlap.
  for (std::size_t a = 0; a < 6; ++a) {
    for (std::size_t b = a + 1; b < 6; ++b) {
      if (e.robot_of[a] == e.robot_of[b]) {
        EXPECT_LE(e.parallel[a].end, e.parallel[b].start + 1e-12);
      }
    }
  }
}

// The robots' shapes (links, gripper) at time t of the parallel schedule, from the tracks.
RobotShape shape_on_track(const CellDescription& cell, const Track& track, double t) {
  std::size_t k = 0;
  while (k + 1 < track.t.size() && track.t[k + 1] <= t) ++k;
  robot::Joints q = track.q[k];
  if (k + 1 < track.t.size()) {
    const double f = (t - track.t[k]) / (track.t[k + 1] - track.t[k]);
    for (std::size_t j = 0; j < 6; ++j) q[j] += f * (track.q[k + 1][j] - q[j]);
  }
  RobotShape shape;
  robot_shape(cell.robots[track.robot], cell.grippers[track.robot],
              cell.plate.inverse() * cell.robots[track.robot].base, q, track.opening[k], {}, shape);
  return shape;
}

// Four pairs, picks on both sides, placed in a row along the far edge.
std::vector<Job> pairs_to_a_far_row() {
  return pairs_from_both_sides(
      4, [](int n, double side) { return Eigen::Vector3d(side * 0.15, -0.1 + 0.06 * n, 0.0096); },
      [](int n, double) { return Eigen::Vector3d(-0.05 + 0.05 * n, 0.1, 0.0096); });
}

// The parallel schedule with each pick (and its place) given to the robot that can start it first.
Execution execute_reassigned(const CellDescription& cell, const std::vector<Job>& jobs) {
  ExecutionOptions options;
  options.reassign = true;
  return execute(cell, cell.plate, jobs, options);
}

TEST(Execution, TwoRobotsNeverComeCloseAndShareTheWork) {
  const CellDescription cell = default_cell_description(2);
  const std::vector<Job> jobs = pairs_across_the_middle();
  const Execution e = execute_reassigned(cell, jobs);
  ASSERT_TRUE(e.issues.empty()) << e.issues.front().what;
  ASSERT_EQ(e.order.size(), jobs.size());
  EXPECT_LT(e.cycle_time, 0.9 * e.sequential_time);
  EXPECT_NE(std::count(e.robot_of.begin(), e.robot_of.end(), 0u), 0);
  EXPECT_NE(std::count(e.robot_of.begin(), e.robot_of.end(), 1u), 0);
  // Checked again here from the sampled tracks: the two shapes never overlap.
  ASSERT_EQ(e.tracks.size(), 2u);
  for (double t = 0; t <= e.cycle_time; t += 0.01) {
    const RobotShape a = shape_on_track(cell, e.tracks[0], t);
    const RobotShape b = shape_on_track(cell, e.tracks[1], t);
    ASSERT_FALSE(touch(a, b, 0.0)) << "the robots touch at " << t << " s";
  }
  // In execution order the start times rise, and a place follows its pick.
  for (std::size_t k = 1; k < e.order.size(); ++k) {
    EXPECT_LE(e.parallel[e.order[k - 1]].start, e.parallel[e.order[k]].start);
  }
  for (std::size_t k = 1; k < jobs.size(); k += 2) EXPECT_GE(e.parallel[k].start, e.parallel[k - 1].end - 1e-9);
}

// The ways of waiting are scheduled on threads of their own: the schedule kept is the same,
// run after run.
TEST(Execution, TheParallelScheduleIsTheSameRunAfterRun) {
  const CellDescription cell = default_cell_description(2);
  const std::vector<Job> jobs = pairs_across_the_middle();
  const Execution first = execute_reassigned(cell, jobs);
  for (int run = 0; run < 3; ++run) {
    const Execution again = execute_reassigned(cell, jobs);
    ASSERT_EQ(again.order, first.order);
    EXPECT_EQ(again.robot_of, first.robot_of);
    EXPECT_EQ(again.cycle_time, first.cycle_time);
    for (std::size_t k = 0; k < jobs.size(); ++k) {
      EXPECT_EQ(again.parallel[k].start, first.parallel[k].start) << "step " << k;
      EXPECT_EQ(again.parallel[k].end, first.parallel[k].end) << "step " << k;
    }
  }
}

// A plan for two robots where robot 2 lifts a brick first and places it last, while robot 1
// does two pairs far from it: the schedule defers that pick to just before its place, so robot 2
// never waits aside holding the brick, and the steps of the pairs still come in order.
TEST(Execution, APickWhosePlaceComesLaterIsDeferredWhereItCommutes) {
  const CellDescription cell = default_cell_description(2);
  const std::vector<Job> jobs = a_pick_long_before_its_place();
  const Execution e = execute(cell, cell.plate, jobs);
  ASSERT_TRUE(e.issues.empty()) << e.issues.front().what;
  EXPECT_FALSE(e.waypoints[0].parks) << "robot 2 waited aside holding the brick";
  EXPECT_LT(e.parallel[5].start - e.parallel[0].end, 1e-9);  // the place goes on straight from its pick
  EXPECT_EQ(e.robot_of[0], 1u);
  EXPECT_EQ(e.robot_of[5], 1u);
  EXPECT_GE(e.parallel[2].start, e.parallel[1].end - 1e-9);
  EXPECT_GE(e.parallel[4].start, e.parallel[3].end - 1e-9);
  EXPECT_LT(e.cycle_time, e.sequential_time);
}

TEST(ProgramExport, TwoRobotProgramsFollowTheSchedule) {
  const CellDescription cell = default_cell_description(2);
  const std::vector<Job> jobs = pairs_to_a_far_row();
  const Execution e = execute_reassigned(cell, jobs);
  ASSERT_TRUE(e.issues.empty()) << e.issues.front().what;
  for (std::size_t r = 0; r < 2; ++r) {
    const RobotProgram p = krl_program(cell, r, cell.plate, jobs, e, "plan.json");
    std::vector<int> expected;  // this robot's step indices in schedule order
    int places = 0;
    for (std::size_t k : e.order) {
      if (e.robot_of[k] != r) continue;
      expected.push_back(jobs[k].index);
      places += jobs[k].action == StepAction::kPlace ? 1 : 0;
    }
    std::vector<int> seen;
    const std::regex comment(R"(; step (\d+): )");
    for (auto it = std::sregex_iterator(p.source.begin(), p.source.end(), comment); it != std::sregex_iterator(); ++it)
      seen.push_back(std::stoi((*it)[1].str()));
    EXPECT_FALSE(expected.empty()) << "robot " << r << " got no step";
    EXPECT_EQ(seen, expected) << "robot " << r;
    EXPECT_EQ(count(p.source, "PTP XHOME  ; leave the plate"), places) << "robot " << r;
    EXPECT_EQ(count(p.source, " s in the schedule"), static_cast<int>(expected.size()));
  }
}

// The programs of pairs_across_the_middle, run with the handshake at any
// timing: every robot waits as the handshake says, each step takes from 0.3 to 3 times its
// simulated duration. No robot may wait forever, and steps that follow one another in the
// schedule must do so.
TEST(ScheduleHandshake, KeepsTheScheduleOrderWhateverTheTiming) {
  const CellDescription cell = default_cell_description(2);
  const std::vector<Job> jobs = pairs_across_the_middle();
  const Execution e = execute_reassigned(cell, jobs);
  ASSERT_TRUE(e.issues.empty()) << e.issues.front().what;
  const std::size_t robots = 2;
  std::vector<std::vector<std::size_t>> steps(robots);
  std::vector<std::vector<std::vector<PartnerWait>>> waits(robots);
  int wait_count = 0;
  for (std::size_t r = 0; r < robots; ++r) {
    steps[r] = robot_steps(r, jobs, e);
    waits[r] = partner_waits(r, robots, jobs, e);
    ASSERT_EQ(waits[r].size(), steps[r].size());
    for (const auto& w : waits[r]) wait_count += static_cast<int>(w.size());
  }
  EXPECT_GT(wait_count, 0);  // the robots do depend on each other here
  std::uint64_t x = 7;
  for (int run = 0; run < 50; ++run) {
    std::vector<double> start(jobs.size(), -1), end(jobs.size(), -1);
    std::vector<std::size_t> next(robots, 0);
    std::vector<double> free(robots, 0);
    for (bool moved = true; moved;) {
      moved = false;
      for (std::size_t r = 0; r < robots; ++r) {
        if (next[r] == steps[r].size()) continue;
        double t = free[r];
        bool ready = true;
        for (const PartnerWait& w : waits[r][next[r]]) {
          if (next[w.partner] < static_cast<std::size_t>(w.finished)) ready = false;  // not finished yet
          if (ready) t = std::max(t, end[steps[w.partner][static_cast<std::size_t>(w.finished) - 1]]);
        }
        if (!ready) continue;
        const std::size_t k = steps[r][next[r]];
        x = x * 6364136223846793005ull + 1442695040888963407ull;
        const double factor = 0.3 + 2.7 * static_cast<double>(x >> 11) / 9007199254740992.0;
        start[k] = t;
        end[k] = t + factor * (e.parallel[k].end - e.parallel[k].start);
        free[r] = end[k];
        ++next[r];
        moved = true;
      }
    }
    for (std::size_t r = 0; r < robots; ++r) {
      ASSERT_EQ(next[r], steps[r].size()) << "robot " << r << " waits forever";
    }
    for (std::size_t a = 0; a < jobs.size(); ++a) {
      for (std::size_t b = 0; b < jobs.size(); ++b) {
        if (e.parallel[a].end <= e.parallel[b].start + 1e-9) {
          EXPECT_LE(end[a], start[b]) << a << " before " << b;
        }
      }
    }
  }
}

TEST(ScheduleHandshake, ProgramsCountTheirStepsAndWaitForThePartners) {
  const CellDescription cell = default_cell_description(2);
  const std::vector<Job> jobs = pairs_to_a_far_row();
  const Execution e = execute_reassigned(cell, jobs);
  for (std::size_t r = 0; r < 2; ++r) {
    const RobotProgram p = krl_program(cell, r, cell.plate, jobs, e, "plan.json");
    const auto steps = robot_steps(r, jobs, e);
    int waits = 0;
    for (const auto& w : partner_waits(r, 2, jobs, e)) waits += static_cast<int>(w.size());
    EXPECT_NE(p.data.find("SIGNAL FP_DONE $OUT[17] TO $OUT[32]"), std::string::npos);
    EXPECT_NE(p.data.find("SIGNAL FP_PARTNER1 $IN[17] TO $IN[32]"), std::string::npos);
    EXPECT_EQ(count(p.source, "\n  FP_DONE = "), static_cast<int>(steps.size()) + 1);  // 0, then after each step
    EXPECT_NE(p.source.find("  FP_DONE = " + std::to_string(gray_code(static_cast<unsigned>(steps.size())))),
              std::string::npos);
    EXPECT_EQ(count(p.source, "\n  WHILE FP_COUNT(FP_PARTNER1) < "), waits);
    EXPECT_EQ(count(p.source, "\nDEFFCT INT FP_COUNT("), 1);
    EXPECT_TRUE(p.source.ends_with("ENDFCT\n"));
  }
  // One robot: nothing to keep in step with.
  const CellDescription one = default_cell_description(1);
  const auto single = pick_and_place({0.1, 0.1, 0.0096}, {-0.1, -0.05, 0.0096});
  const RobotProgram alone = krl_program(one, 0, one.plate, single, execute(one, one.plate, single), "plan.json");
  EXPECT_EQ(alone.source.find("FP_"), std::string::npos);
  EXPECT_EQ(alone.data.find("FP_"), std::string::npos);
}

TEST(ScheduleHandshake, UrProgramsChangeOneOutputPerStep) {
  CellDescription cell = parse_cell(R"({"schema": "fabplan.cell/1", "plate": {"xyz": [0, 0, 0]},
      "robots": [{"name": "left", "type": "ur5", "base": {"xyz": [-0.45, 0, 0]}, "gripper": {"name": "g1"}},
                 {"name": "right", "type": "ur5", "base": {"xyz": [0.45, 0, 0], "rpy_deg": [0, 0, 180]},
                  "gripper": {"name": "g2"}}]})",
                                    "cell.json");
  std::vector<Job> jobs;
  append_pair(jobs, {-0.1, 0.1, 0.0096}, {-0.05, -0.05, 0.0096});
  append_pair(jobs, {0.1, 0.1, 0.0096}, {0.05, -0.05, 0.0096});
  jobs[2].robot = jobs[3].robot = 1;
  const Execution e = execute(cell, cell.plate, jobs);
  for (std::size_t r = 0; r < 2; ++r) {
    const RobotProgram p = urscript_program(cell, r, cell.plate, jobs, e, "plan.json");
    const auto steps = robot_steps(r, jobs, e);
    int waits = 0;
    for (const auto& w : partner_waits(r, 2, jobs, e)) waits += static_cast<int>(w.size());
    EXPECT_EQ(count(p.source, "  def fp_partner_count():\n"), 1);
    // All eight cleared at the start, then one per step.
    EXPECT_EQ(count(p.source, "set_configurable_digital_out("), 8 + static_cast<int>(steps.size()));
    EXPECT_EQ(count(p.source, "  while fp_partner_count() < "), waits);
  }
}

// robot2 picks at `from` first and places at `to` last; robot1 picks and places `pairs` in between.
std::vector<Job> held_while_the_other_builds(const Eigen::Vector3d& from, const Eigen::Vector3d& to,
                                             const std::vector<std::pair<Eigen::Vector3d, Eigen::Vector3d>>& pairs) {
  std::vector<Job> jobs;
  append_pair(jobs, from, to);
  for (const auto& [pick, place] : pairs) append_pair(jobs, pick, place);
  std::rotate(jobs.begin() + 1, jobs.begin() + 2, jobs.end());  // the first place goes to the end
  jobs.back().pick_job = 0;
  for (std::size_t k = 1; k + 1 < jobs.size(); k += 2) jobs[k + 1].pick_job = static_cast<int>(k);
  for (std::size_t k = 0; k < jobs.size(); ++k) jobs[k].index = static_cast<int>(k) + 1;
  jobs.front().robot = jobs.back().robot = 1;
  return jobs;
}

// A robot that holds its part while the other builds waits aside (its home turned a quarter turn
// about A1), not at its home on the plate's edge; the exported program goes there too.
TEST(Execution, ARobotHoldingForALaterStepWaitsAside) {
  const CellDescription cell = default_cell_description(2);
  // robot2 places last, on the brick robot1 places last; robot1 picks near robot2's side.
  std::vector<std::pair<Eigen::Vector3d, Eigen::Vector3d>> pairs;
  for (int n = 0; n < 3; ++n) pairs.push_back({{0.12, -0.1 + 0.08 * n, 0.0096}, {-0.08, -0.1 + 0.08 * n, 0.0096}});
  const std::vector<Job> jobs = held_while_the_other_builds({0.15, 0.16, 0.0096}, {-0.08, 0.06, 0.0288}, pairs);
  const Execution e = execute(cell, cell.plate, jobs);
  for (const Issue& i : e.issues) ADD_FAILURE() << "step " << i.step << ": " << i.what;
  const Waypoints& held = e.waypoints.front();
  ASSERT_TRUE(held.parks);
  EXPECT_NEAR(std::abs(held.park_q[0] - cell.robots[1].home[0]), std::numbers::pi / 2, 1e-12);
  for (std::size_t j = 1; j < 6; ++j) EXPECT_EQ(held.park_q[j], cell.robots[1].home[j]);
  EXPECT_FALSE(e.waypoints[e.order.back()].parks);  // the schedule's last step: nobody comes after it
  const RobotProgram p = krl_program(cell, 1, cell.plate, jobs, e, "plan.json");
  EXPECT_NE(p.source.find("\n  PTP XP1  ; wait aside"), std::string::npos) << p.source;
  EXPECT_NE(p.data.find("DECL E6AXIS XP1="), std::string::npos);
}

// While the other robot has nothing to do for a while (it holds its part for the last step),
// the one that builds does not park after each place; it does once the other's turn comes near
// (within the units the schedule weighs at once).
TEST(Execution, NoRoomIsMadeForARobotWithNothingComing) {
  const CellDescription cell = default_cell_description(2);
  std::vector<std::pair<Eigen::Vector3d, Eigen::Vector3d>> pairs;
  for (int n = 0; n < 10; ++n)
    pairs.push_back({{-0.15, -0.15 + 0.033 * n, 0.0096}, {-0.08, -0.15 + 0.033 * n, 0.0096}});
  const std::vector<Job> jobs = held_while_the_other_builds({0.15, 0.16, 0.0096}, {-0.08, 0.06, 0.0288}, pairs);
  const Execution e = execute(cell, cell.plate, jobs);
  for (const Issue& i : e.issues) ADD_FAILURE() << "step " << i.step << ": " << i.what;
  EXPECT_FALSE(e.waypoints[2].parks);  // robot1's first place: robot2's turn is far off
  int parked = 0;                      // ... but as it comes near, robot1 makes room
  for (std::size_t k = 2; k + 1 < jobs.size(); k += 2) parked += e.waypoints[k].parks ? 1 : 0;
  EXPECT_GT(parked, 0);
}

// A robot that has let go waits above the next pick it may run, where that keeps it out of the
// other's way: the pick then starts there, and the schedule saves the ways home and back.
// Eight pairs, picked at two places beside the plate (one nearer each robot), placed close
// together in the middle.
std::vector<Job> pairs_from_beside_the_plate() {
  return pairs_from_both_sides(
      8, [](int, double side) { return Eigen::Vector3d(side * 0.12, -0.26, 0.0096); },
      [](int n, double side) { return Eigen::Vector3d(side * 0.016, -0.06 + 0.04 * (n / 2), 0.0096); });
}

TEST(Execution, ARobotThatHasLetGoWaitsAboveItsNextPick) {
  const CellDescription cell = default_cell_description(2);
  const std::vector<Job> jobs = pairs_from_beside_the_plate();
  ExecutionOptions options;
  options.reassign = true;
  options.waiting = Waiting::kHome;
  const Execution home = execute(cell, cell.plate, jobs, options);
  options.waiting = Waiting::kAboveNextPickElseHome;
  const Execution near = execute(cell, cell.plate, jobs, options);
  for (const Issue& i : near.issues) ADD_FAILURE() << "step " << i.step << ": " << i.what;
  ASSERT_TRUE(home.issues.empty());
  int above = 0;
  int from_there = 0;
  for (std::size_t k = 0; k < near.order.size(); ++k) {
    const Waypoints& w = near.waypoints[near.order[k]];
    if (!w.parks || w.parked_at != Waypoints::ParkedAt::kAboveNextPick) continue;
    ++above;
    // Mostly the robot's next step is that pick, from right there.
    const std::size_t r = near.robot_of[near.order[k]];
    std::size_t next = k + 1;
    while (next < near.order.size() && near.robot_of[near.order[next]] != r) ++next;
    if (next < near.order.size() && jobs[near.order[next]].action == StepAction::kPick &&
        near.waypoints[near.order[next]].above_q == w.park_q)
      ++from_there;
  }
  EXPECT_GT(above, 0);
  EXPECT_GT(from_there, 0);
  // The robots' motions take less time in all (the steps' durations, without the waits).
  EXPECT_LT(near.sequential_time, home.sequential_time);
  // Left to choose, the schedule takes the best of the ways to wait.
  options.waiting = Waiting::kBest;
  EXPECT_LE(execute(cell, cell.plate, jobs, options).cycle_time, std::min(near.cycle_time, home.cycle_time));
}

// A robot whose place must wait for the other to leave the middle may wait at its home or aside
// with its brick, where its place then ends sooner than from above where it took the brick.
TEST(Execution, ARobotWhosePlaceMustWaitMayWaitOutOfTheWayWithItsPart) {
  const CellDescription cell = default_cell_description(2);
  const std::vector<Job> jobs = pairs_from_beside_the_plate();
  const Execution e = execute_reassigned(cell, jobs);
  for (const Issue& i : e.issues) ADD_FAILURE() << "step " << i.step << ": " << i.what;
  int staged = 0;
  for (std::size_t k = 0; k + 1 < jobs.size(); k += 2) {
    const Waypoints& pick = e.waypoints[k];
    if (!pick.parks) continue;
    ++staged;
    const std::size_t r = e.robot_of[k];
    EXPECT_NE(pick.parked_at, Waypoints::ParkedAt::kAboveNextPick);
    const double turn = std::abs(pick.park_q[0] - cell.robots[r].home[0]);
    EXPECT_TRUE(turn < 1e-12 || std::abs(turn - std::numbers::pi / 2) < 1e-12) << turn;
    for (std::size_t j = 1; j < 6; ++j) EXPECT_EQ(pick.park_q[j], cell.robots[r].home[j]);
    EXPECT_EQ(e.robot_of[k + 1], r);
    EXPECT_GT(e.parallel[k + 1].start, e.parallel[k].end) << "waited out of the way, yet the place went on at once";
    // The robot's program says why it goes there.
    const RobotProgram p = krl_program(cell, r, cell.plate, jobs, e, "plan.json");
    EXPECT_NE(p.source.find("holding the part(s) until their place"), std::string::npos) << p.source;
  }
  EXPECT_GT(staged, 0);
}

// Picks from magazines go to the robot nearest the magazine; the same picks from the plate go to
// whichever robot can start them first.
TEST(Execution, AMagazineServesTheRobotNearestIt) {
  const CellDescription cell = default_cell_description(2);
  std::vector<Job> jobs = pairs_from_beside_the_plate();
  auto nearest = [&](const Job& pick) {
    std::size_t best = 0;
    double distance = std::numeric_limits<double>::infinity();
    for (std::size_t r = 0; r < 2; ++r) {
      const Eigen::Vector3d base = (cell.plate.inverse() * cell.robots[r].base).translation();
      const double d = (pick.tcp_candidates.front().translation() - base).head<2>().norm();
      if (d < distance) {
        best = r;
        distance = d;
      }
    }
    return best;
  };
  auto picks_by_the_nearest = [&](const Execution& e) {
    int n = 0;
    for (std::size_t k = 0; k < jobs.size(); k += 2) n += e.robot_of[k] == nearest(jobs[k]) ? 1 : 0;
    return n;
  };
  const Execution off_the_plate = execute_reassigned(cell, jobs);
  for (Job& j : jobs) j.from_feeder = j.action == StepAction::kPick;
  const Execution from_magazines = execute_reassigned(cell, jobs);
  for (const Issue& i : from_magazines.issues) ADD_FAILURE() << "step " << i.step << ": " << i.what;
  EXPECT_EQ(picks_by_the_nearest(from_magazines), 8);
  EXPECT_LT(picks_by_the_nearest(off_the_plate), 8);
}
}  // namespace
}  // namespace fabplan::exec
