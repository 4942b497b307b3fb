#include <gtest/gtest.h>

#include <cmath>

#include "fabplan/robot/motion.hpp"

namespace fabplan::robot {
namespace {

TEST(Trapezoid, FullSpeedAndTriangle) {
  const Trapezoid full{2.0, 1.0, 4.0};  // D >= v^2/a: D/v + v/a
  EXPECT_DOUBLE_EQ(full.duration(), 2.25);
  EXPECT_DOUBLE_EQ(full.position(full.duration()), 2.0);
  EXPECT_NEAR(full.position(0.25), 0.5 * 4.0 * 0.0625, 1e-12);
  const Trapezoid triangle{0.04, 1.0, 4.0};  // D < v^2/a: 2 sqrt(D/a)
  EXPECT_DOUBLE_EQ(triangle.duration(), 0.2);
  EXPECT_NEAR(triangle.position(0.1), 0.02, 1e-12);
  EXPECT_EQ(Trapezoid{}.duration(), 0.0);
}

TEST(Trapezoid, PositionIsMonotone) {
  const Trapezoid t{1.3, 0.7, 2.0};
  double last = 0;
  for (double s = 0; s <= t.duration() + 0.1; s += 0.001) {
    EXPECT_GE(t.position(s), last - 1e-12);
    last = t.position(s);
  }
  EXPECT_DOUBLE_EQ(last, 1.3);
}

TEST(PtpMotion, LeadingJointSetsTheTimeAndAllArriveTogether) {
  const Joints v{1, 1, 1, 1, 1, 1};
  const Joints a{4, 4, 4, 4, 4, 4};
  const PtpMotion m({0, 0, 0, 0, 0, 0}, {2.0, -1.0, 0.5, 0, 0, 0}, v, a);
  EXPECT_DOUBLE_EQ(m.duration(), 2.25);
  const Joints mid = m.at(m.duration() / 2);
  EXPECT_NEAR(mid[1] / mid[0], -0.5, 1e-12);  // a straight line in joint space
  const Joints end = m.at(m.duration());
  EXPECT_DOUBLE_EQ(end[0], 2.0);
  EXPECT_DOUBLE_EQ(end[1], -1.0);
}

TEST(LinMotion, StraightLine) {
  Eigen::Isometry3d a = Eigen::Isometry3d::Identity();
  Eigen::Isometry3d b = a;
  b.translation() = Eigen::Vector3d(0, 0, 0.05);
  const LinMotion m(a, b, 0.1, 1.0);
  EXPECT_NEAR(m.duration(), 0.05 / 0.1 + 0.1 / 1.0, 1e-12);
  EXPECT_NEAR(m.at(m.duration() / 2).translation().z(), 0.025, 1e-12);
}

TEST(Gripper, Duration) { EXPECT_NEAR(gripper_duration(0.008, 0.1, 5.0, 0.15), 0.08 + 0.02 + 0.15, 1e-12); }

}  // namespace
}  // namespace fabplan::robot
