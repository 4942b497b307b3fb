// Reachability in the manipulator module: IK per contact pose, cached, and the
// assignment that leaves out robots that cannot reach.

#include <gtest/gtest.h>

#include "fabplan/cell/reachability.hpp"
#include "fabplan/cell/robot_gripper_module.hpp"

namespace fabplan::cell {
namespace {

ContactPoses down_at(double x, double y, double z) {
  ContactPoses p;
  p.count = 1;
  p.pose[0] = Eigen::Isometry3d::Identity();
  p.pose[0].linear() = Eigen::Vector3d(1, -1, -1).asDiagonal();
  p.pose[0].translation() = Eigen::Vector3d(x, y, z);
  return p;
}

TEST(Reachability, PlateInReachFarPointNotAndCached) {
  const CellDescription cell = default_cell_description(2);
  const Reachability reach(cell, cell.plate);
  // Every corner stud of the 24x24 plate, for both robots (the plate frame is centred on the plate).
  for (double x : {-0.184, 0.184}) {
    for (double y : {-0.184, 0.184}) {
      EXPECT_TRUE(reach.reaches(0, down_at(x, y, 0.01))) << x << "," << y;
      EXPECT_TRUE(reach.reaches(1, down_at(x, y, 0.01))) << x << "," << y;
    }
  }
  const std::size_t cached = reach.cache_size();
  EXPECT_EQ(cached, 8u);
  EXPECT_TRUE(reach.reaches(0, down_at(0.184, 0.184, 0.01)));
  EXPECT_EQ(reach.cache_size(), cached);  // asked again: from the cache
  // 0.5 m beyond the plate's far edge: out of the first robot's reach, near the second's base.
  EXPECT_FALSE(reach.reaches(0, down_at(0.7, 0, 0.01)));
}

class FixedGeometry final : public ActionGeometry {
 public:
  explicit FixedGeometry(ContactPoses poses) : poses_(poses) {}
  bool contact_poses(const ProcessAction&, const Situation&, ContactPoses& out) const override {
    out = poses_;
    return true;
  }

 private:
  ContactPoses poses_;
};

TEST(Reachability, ManipulatorModuleLeavesOutRobotsThatCannotReach) {
  // Robot 1 at the origin, robot 2 moved 2 m away: only robot 1 reaches the plate.
  CellDescription cell = default_cell_description(2);
  cell.robots[1].base.translation() = Eigen::Vector3d(3.0, 0, 0);
  const Reachability reach(cell, cell.plate);
  const FixedGeometry near(down_at(0, 0, 0.01));
  const RobotGripperModule module(cell.manipulators, &reach, &near);
  ProcessAction pick;
  pick.behaviours = kBehaviourMove | kBehaviourGrasp;
  std::vector<ManipulatorSet> out;
  module.assign(pick, Situation(), 0, out);
  ASSERT_EQ(out.size(), 1u);
  EXPECT_TRUE(out[0].contains(0));  // robot1 with gripper1
  EXPECT_TRUE(out[0].contains(1));
  // A place by the second robot's gripper: nothing, it cannot reach.
  ProcessAction place;
  place.behaviours = kBehaviourMove | kBehaviourRelease;
  place.holder = 3;
  out.clear();
  module.assign(place, Situation(), 0, out);
  EXPECT_TRUE(out.empty());
  // Without reachability both robots are offered.
  const RobotGripperModule blind(cell.manipulators);
  out.clear();
  blind.assign(pick, Situation(), 0, out);
  EXPECT_EQ(out.size(), 2u);
}

}  // namespace
}  // namespace fabplan::cell
