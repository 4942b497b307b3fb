// The cell's execution: box overlap, gripper boxes, and a small job run in the default cell.

#include <gtest/gtest.h>

#include <numbers>

#include "cell/execution.hpp"

namespace fabplan::cell {
namespace {

Box box_at(const Eigen::Vector3d& centre, const Eigen::Vector3d& half, double yaw = 0) {
  Box b;
  b.pose = Eigen::Translation3d(centre) * Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ());
  b.half = half;
  return b;
}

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

// One pick and one place in front of the robot: reachable, timed, the second
// robot-free; a standing tower in the way is reported.
std::vector<Job> pick_and_place(const Eigen::Vector3d& from, const Eigen::Vector3d& to) {
  std::vector<Job> jobs(2);
  for (std::size_t k = 0; k < 2; ++k) {
    Job& j = jobs[k];
    j.index = static_cast<int>(k) + 1;
    j.action = k == 0 ? "pick" : "place";
    j.parts = {"7"};
    Eigen::Isometry3d tcp = Eigen::Isometry3d::Identity();
    tcp.linear() = Eigen::Vector3d(1, -1, -1).asDiagonal();  // tool z down, jaws along x
    tcp.translation() = (k == 0 ? from : to);
    j.tcp_candidates = {tcp};
    j.grip_width = 0.0318;
    j.held = {{box_at({0, 0, 0}, {0.0159, 0.0159, 0.0096})}};
    j.standing = {box_at({0, 0, -0.0055}, {0.19, 0.19, 0.005})};  // the plate
  }
  return jobs;
}

TEST(Execution, PickAndPlaceInTheDefaultCell) {
  const CellDescription cell = default_cell_description(1);
  const Execution e = execute(cell, cell.plate, pick_and_place({0.1, 0.1, 0.0096}, {-0.1, -0.05, 0.0096}));
  EXPECT_TRUE(e.issues.empty()) << e.issues.front().what;
  ASSERT_EQ(e.sequential.size(), 2u);
  EXPECT_GT(e.sequential[0].grip, e.sequential[0].start);
  EXPECT_LT(e.sequential[0].grip, e.sequential[0].end);
  EXPECT_DOUBLE_EQ(e.sequential[1].start, e.sequential[0].end);
  EXPECT_GT(e.cycle_time, e.sequential[1].end);  // and home
  EXPECT_DOUBLE_EQ(e.makespan, e.cycle_time);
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

}  // namespace
}  // namespace fabplan::cell
