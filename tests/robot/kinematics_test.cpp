// The kinematics against the published test vectors (robot-cell.md 1.5), against
// orocos-KDL chains built from the URDF joint table and the UR5 DH table, and
// IK round trips over random poses on every branch.

#include <gtest/gtest.h>

#include <cmath>
#include <kdl/chain.hpp>
#include <kdl/chainfksolverpos_recursive.hpp>
#include <numbers>
#include <random>

#include "fabplan/robot/kinematics.hpp"

namespace fabplan::robot {
namespace {

constexpr double kPi = std::numbers::pi;

RobotModel model(const char* type) {
  auto m = make_robot_model(type);
  EXPECT_TRUE(m.has_value()) << type;
  return *m;
}

Joints all(double v) { return {v, v, v, v, v, v}; }

TEST(RobotModels, UnknownTypeIsNothing) {
  EXPECT_FALSE(make_robot_model("kr16").has_value());
  for (const std::string& t : robot_types()) EXPECT_TRUE(make_robot_model(t).has_value()) << t;
}

TEST(ForwardKinematics, Kr6R700PublishedVector) {
  const Eigen::Isometry3d t = forward(model("kr6_r700_sixx"), all(0.2));
  EXPECT_NEAR(t.translation().x(), 0.7341169, 1e-6);
  EXPECT_NEAR(t.translation().y(), -0.1520347, 1e-6);
  EXPECT_NEAR(t.translation().z(), 0.1826390, 1e-6);
  const double r[3][3] = {
      {-0.5965793, 0.0003712, 0.8025541}, {-0.2724459, 0.9405218, -0.2029579}, {-0.7548950, -0.3397331, -0.5609947}};
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) EXPECT_NEAR(t.linear()(i, j), r[i][j], 1e-6) << i << "," << j;
  }
}

TEST(ForwardKinematics, Kr6R900Vectors) {
  const RobotModel m = model("kr6_r900_sixx");
  EXPECT_TRUE(forward(m, all(0.2)).translation().isApprox(Eigen::Vector3d(0.9182398, -0.1893582, 0.1334073), 1e-6));
  EXPECT_TRUE(forward(m, all(0)).translation().isApprox(Eigen::Vector3d(0.980, 0, 0.435), 1e-9));
  const Eigen::Isometry3d down = forward(m, {0, -kPi / 2, kPi / 2, 0, kPi / 2, 0});
  EXPECT_TRUE(down.translation().isApprox(Eigen::Vector3d(0.445, 0, 0.810), 1e-9));
  EXPECT_NEAR(down.linear().col(2).z(), -1.0, 1e-9);  // flange normal straight down
  const RobotModel r700 = model("kr6_r700_sixx");
  EXPECT_TRUE(forward(r700, all(0)).translation().isApprox(Eigen::Vector3d(0.785, 0, 0.435), 1e-9));
  EXPECT_TRUE(forward(r700, {0, -kPi / 2, kPi / 2, 0, kPi / 2, 0})
                  .translation()
                  .isApprox(Eigen::Vector3d(0.390, 0, 0.670), 1e-9));
}

TEST(ForwardKinematics, Ur5ZeroPose) {
  const Eigen::Vector3d p = forward(model("ur5"), all(0)).translation();
  EXPECT_NEAR(p.x(), -0.81725, 1e-9);
  EXPECT_NEAR(p.y(), -0.19145, 1e-9);
  EXPECT_NEAR(p.z(), -0.00549, 1e-6);
}

KDL::Chain kdl_chain_from_urdf_table(const RobotModel& m) {
  KDL::Chain chain;
  for (const UrdfJoint& j : m.joints) {
    const KDL::Frame origin(KDL::Rotation::RPY(j.origin_rpy.x(), j.origin_rpy.y(), j.origin_rpy.z()),
                            KDL::Vector(j.origin_xyz.x(), j.origin_xyz.y(), j.origin_xyz.z()));
    const KDL::Vector axis = origin.M * KDL::Vector(j.axis.x(), j.axis.y(), j.axis.z());
    chain.addSegment(KDL::Segment(j.name, KDL::Joint(j.name, origin.p, axis, KDL::Joint::RotAxis), origin));
  }
  const Eigen::Quaterniond q(m.flange.linear());
  const Eigen::Vector3d p = m.flange.translation();
  chain.addSegment(KDL::Segment(
      "tool0", KDL::Joint(KDL::Joint::Fixed),
      KDL::Frame(KDL::Rotation::Quaternion(q.x(), q.y(), q.z(), q.w()), KDL::Vector(p.x(), p.y(), p.z()))));
  return chain;
}

KDL::Chain kdl_chain_from_ur5_dh() {
  const double d[6] = {0.089159, 0, 0, 0.10915, 0.09465, 0.0823};
  const double a[6] = {0, -0.42500, -0.39225, 0, 0, 0};
  const double alpha[6] = {kPi / 2, 0, 0, kPi / 2, -kPi / 2, 0};
  KDL::Chain chain;
  for (int k = 0; k < 6; ++k) {
    chain.addSegment(KDL::Segment(KDL::Joint(KDL::Joint::RotZ), KDL::Frame::DH(a[k], alpha[k], d[k], 0)));
  }
  return chain;
}

void expect_same_as_kdl(const RobotModel& m, const KDL::Chain& chain) {
  KDL::ChainFkSolverPos_recursive fk(chain);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-kPi, kPi);
  for (int n = 0; n < 2000; ++n) {
    Joints q;
    KDL::JntArray kq(6);
    for (unsigned k = 0; k < 6; ++k) kq(k) = q[k] = u(rng);
    KDL::Frame f;
    ASSERT_GE(fk.JntToCart(kq, f), 0);
    const Eigen::Isometry3d t = forward(m, q);
    for (int i = 0; i < 3; ++i) {
      ASSERT_NEAR(t.translation()[i], f.p(static_cast<unsigned>(i)), 1e-12) << m.type;
      for (int j = 0; j < 3; ++j)
        ASSERT_NEAR(t.linear()(i, j), f.M(static_cast<unsigned>(i), static_cast<unsigned>(j)), 1e-12);
    }
  }
}

TEST(ForwardKinematics, MatchesKdlFromTheUrdfTable) {
  for (const char* type : {"kr6_r900_sixx", "kr6_r700_sixx", "ur5"}) {
    const RobotModel m = model(type);
    expect_same_as_kdl(m, kdl_chain_from_urdf_table(m));
  }
}

TEST(ForwardKinematics, Ur5MatchesKdlFromTheDhTable) { expect_same_as_kdl(model("ur5"), kdl_chain_from_ur5_dh()); }

Joints random_in_limits(const RobotModel& m, std::mt19937& rng) {
  Joints q;
  for (std::size_t k = 0; k < kJoints; ++k) {
    std::uniform_real_distribution<double> u(m.joints[k].lower, m.joints[k].upper);
    q[k] = u(rng);
  }
  return q;
}

bool same_pose(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b, double tol) {
  return (a.translation() - b.translation()).norm() < tol && (a.linear() - b.linear()).norm() < tol;
}

bool same_modulo_turns(const Joints& a, const Joints& b) {
  for (std::size_t k = 0; k < kJoints; ++k) {
    if (std::abs(std::remainder(a[k] - b[k], 2 * kPi)) > 1e-6) return false;
  }
  return true;
}

// Every returned solution reproduces the pose and respects the limits, and the
// configuration that made the pose is among them (up to 2 pi per joint).
void round_trip(const char* type, int poses, double tol) {
  const RobotModel m = model(type);
  std::mt19937 rng(11);
  int found_original = 0;
  long solutions = 0;
  for (int n = 0; n < poses; ++n) {
    const Joints q = random_in_limits(m, rng);
    const Eigen::Isometry3d pose = forward(m, q);
    IkSolutions s;
    inverse(m, pose, s);
    ASSERT_GT(s.count, 0) << type << " pose " << n;
    solutions += s.count;
    bool original = false;
    for (int k = 0; k < s.count; ++k) {
      const Joints& sol = s.q[static_cast<std::size_t>(k)];
      ASSERT_TRUE(m.within_limits(sol));
      ASSERT_TRUE(same_pose(forward(m, sol), pose, tol)) << type << " pose " << n << " solution " << k;
      original = original || same_modulo_turns(sol, q);
    }
    found_original += original;
  }
  // The closed form finds the generating configuration every time.
  EXPECT_EQ(found_original, poses) << type;
  EXPECT_GT(solutions, poses) << type << ": more than one branch on average";
}

TEST(InverseKinematics, Kr6R900RoundTripAllBranches) { round_trip("kr6_r900_sixx", 5000, 1e-9); }
TEST(InverseKinematics, Kr6R700RoundTripAllBranches) { round_trip("kr6_r700_sixx", 5000, 1e-9); }
TEST(InverseKinematics, Ur5RoundTripAllBranches) { round_trip("ur5", 5000, 1e-9); }

void expect_eight_distinct_branches(const IkBranches& b) {
  for (std::size_t i = 0; i < 8; ++i) {
    ASSERT_TRUE(b.valid[i]) << i;
    for (std::size_t j = i + 1; j < 8; ++j) EXPECT_GT(max_joint_distance(b.q[i], b.q[j]), 1e-3) << i << " " << j;
  }
}

TEST(InverseKinematics, EightBranchesAreDistinctForAGeneralPose) {
  const RobotModel m = model("kr6_r900_sixx");
  IkBranches b;
  opw_branches(*m.opw, forward(m, {0.3, -1.2, 1.1, 0.4, 0.7, 0.2}), b);
  expect_eight_distinct_branches(b);
}

TEST(InverseKinematics, Ur5HasEightDistinctBranchesForAGeneralPose) {
  const RobotModel m = model("ur5");
  IkBranches b;
  const Eigen::Isometry3d pose = forward(m, {0.3, -1.2, 1.1, 0.4, 0.7, 0.2});
  ur_branches(*m.ur, pose, b);
  expect_eight_distinct_branches(b);
  for (std::size_t k = 0; k < 8; ++k) EXPECT_TRUE(same_pose(forward(m, b.q[k]), pose, 1e-9)) << k;
}

// A UR5 wrist at 3 rad reaches a pose whose listed solution has it at -3 rad by turning on to
// 3.28 rad (the same pose, 0.28 rad away), not back through 0; the KUKA arms list their turned
// variants already, so nothing changes for them.
TEST(InverseKinematics, ClosestTurnedKeepsTheWristTurningOn) {
  const RobotModel ur = model("ur5");
  const Joints near{0.3, -1.2, 1.1, 0.4, 0.7, 3.0};
  Joints target = near;
  target[5] = -3.0;
  IkSolutions s;
  inverse(ur, forward(ur, target), s);
  ASSERT_GT(s.count, 0);
  const auto plain = closest(s, near);
  const auto turned = closest_turned(ur, s, near);
  ASSERT_TRUE(plain && turned);
  EXPECT_NEAR((*turned)[5], -3.0 + 2 * kPi, 1e-6);
  EXPECT_LT(max_joint_distance(*turned, near), 0.3);
  EXPECT_GT(max_joint_distance(*plain, near), 0.3);  // what closest alone would have done
  EXPECT_TRUE(same_pose(forward(ur, *turned), forward(ur, target), 1e-9));
  EXPECT_TRUE(ur.within_limits(*turned));

  const RobotModel kr = model("kr6_r900_sixx");
  std::mt19937 rng(9);
  for (int n = 0; n < 200; ++n) {
    const Joints a = random_in_limits(kr, rng);
    const Joints b = random_in_limits(kr, rng);
    IkSolutions k;
    inverse(kr, forward(kr, b), k);
    const auto x = closest(k, a);
    const auto y = closest_turned(kr, k, a);
    ASSERT_EQ(x.has_value(), y.has_value());
    if (x) {
      EXPECT_DOUBLE_EQ(max_joint_distance(*x, a), max_joint_distance(*y, a)) << n;
    }
  }
}

// Inside the cylinder of radius d4 about the base axis the wrist cannot be put:
// the shoulder's offset keeps it out.
TEST(InverseKinematics, Ur5CannotPutItsWristOnItsBaseAxis) {
  const RobotModel m = model("ur5");
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.translation() = Eigen::Vector3d(0.02, 0.01, 0.5 + m.ur->d6);  // flange z up: the wrist 2 cm off the axis
  IkSolutions s;
  inverse(m, pose, s);
  EXPECT_EQ(s.count, 0);
  EXPECT_FALSE(reachable(m, pose));
}

// The UR5's wrist is straight at q5 = 0: q4 and q6 then turn about one axis and
// the solver picks q6 = 0, still reproducing the pose.
TEST(InverseKinematics, Ur5WithAStraightWristStillReproducesThePose) {
  const RobotModel m = model("ur5");
  const Eigen::Isometry3d pose = forward(m, {0.4, -1.0, 1.2, -0.3, 0.0, 0.9});
  IkSolutions s;
  inverse(m, pose, s);
  ASSERT_GT(s.count, 0);
  for (int k = 0; k < s.count; ++k) {
    EXPECT_TRUE(same_pose(forward(m, s.q[static_cast<std::size_t>(k)]), pose, 1e-9)) << k;
  }
}

TEST(InverseKinematics, OutOfReachHasNoSolution) {
  const RobotModel m = model("kr6_r900_sixx");
  Eigen::Isometry3d far = Eigen::Isometry3d::Identity();
  far.translation() = Eigen::Vector3d(1.5, 0, 0.4);
  IkSolutions s;
  inverse(m, far, s);
  EXPECT_EQ(s.count, 0);
}

TEST(InverseKinematics, JointLimitsRemoveSolutions) {
  // Straight down just in front of the base: A1 turned back (theta1_ii) needs A2 beyond -190 or +45.
  const RobotModel m = model("kr6_r900_sixx");
  IkBranches b;
  const Eigen::Isometry3d pose = forward(m, {0, -kPi / 2, kPi / 2, 0, kPi / 2, 0});
  opw_branches(*m.opw, pose, b);
  int in_limits = 0;
  for (std::size_t k = 0; k < 8; ++k) in_limits += b.valid[k] && m.within_limits(b.q[k]);
  EXPECT_LT(in_limits, 8);
  IkSolutions s;
  inverse(m, pose, s);
  for (int k = 0; k < s.count; ++k) EXPECT_TRUE(m.within_limits(s.q[static_cast<std::size_t>(k)]));
}

// reachable() says what inverse() finds, on poses in reach, at its edge and beyond it.
TEST(InverseKinematics, ReachableAgreesWithTheFullSolution) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> coord(-1.2, 1.2);
  std::uniform_real_distribution<double> angle(-kPi, kPi);
  for (const char* type : {"kr6_r900_sixx", "kr6_r700_sixx"}) {
    const RobotModel m = model(type);
    int reached = 0;
    int not_reached = 0;
    for (int n = 0; n < 4000; ++n) {
      Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
      if (n % 2 == 0) {
        pose = forward(m, random_in_limits(m, rng));  // in reach
      } else {
        pose.translation() = Eigen::Vector3d(coord(rng), coord(rng), coord(rng));
        pose.rotate(Eigen::AngleAxisd(angle(rng), Eigen::Vector3d(coord(rng), coord(rng), coord(rng)).normalized()));
      }
      IkSolutions s;
      inverse(m, pose, s);
      ASSERT_EQ(reachable(m, pose), s.count > 0) << type << " pose " << n;
      (s.count > 0 ? reached : not_reached) += 1;
    }
    EXPECT_GT(reached, 2000) << type;
    EXPECT_GT(not_reached, 200) << type;  // the random half reaches beyond the arm or its limits
  }
}

}  // namespace
}  // namespace fabplan::robot
