#pragma once
// Robot arm models and their kinematics: the serial chain in URDF form (what
// the timeline file and the viewer use), forward kinematics along it, and
// inverse kinematics — closed form for arms with an ortho-parallel basis and a
// spherical wrist (OPW, Brandstötter et al. 2014: the KUKA KR 6 sixx arms),
// damped least squares from several seeds for the UR5 (standard DH).
//
// Frames: the robot base frame (KUKA $ROBROOT, URDF `base_link`), the flange
// (`tool0`, z = flange normal). Units: metres, radians, seconds.

#include <Eigen/Geometry>
#include <array>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace fabplan::robot {

inline constexpr int kJoints = 6;
using Joints = std::array<double, kJoints>;

// One revolute joint as a URDF <joint>: the joint frame is the parent frame
// times Translation(origin_xyz) * RPY(origin_rpy), then a turn about `axis`.
struct UrdfJoint {
  std::string name;
  Eigen::Vector3d origin_xyz = Eigen::Vector3d::Zero();
  Eigen::Vector3d origin_rpy = Eigen::Vector3d::Zero();
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();
  double lower = 0;         // rad
  double upper = 0;         // rad
  double max_velocity = 0;  // rad/s
};

// Brandstötter's parameters; robot joint q = (theta + offset) * sign.
struct OpwParameters {
  double a1 = 0, a2 = 0, b = 0, c1 = 0, c2 = 0, c3 = 0, c4 = 0;
  Joints offsets{};
  Joints signs{1, 1, 1, 1, 1, 1};
};

struct RobotModel {
  std::string type;  // "kr6_r900_sixx", "kr6_r700_sixx", "ur5"
  std::array<UrdfJoint, kJoints> joints;
  Eigen::Isometry3d flange = Eigen::Isometry3d::Identity();  // last joint frame -> tool0
  std::optional<OpwParameters> opw;                          // closed-form IK when set
  Joints home{};                                             // the maker's usual home pose
  // Not published by the makers: assumed as max_velocity / 0.25 s (robot-cell.md, 4.3).
  Joints max_acceleration{};
  // The wrist speeds and joint ranges can exceed 2 pi: joints whose range holds q + 2 pi k.
  [[nodiscard]] bool within_limits(const Joints& q) const;
};

// Known types, for messages: "kr6_r900_sixx, kr6_r700_sixx, ur5".
[[nodiscard]] std::vector<std::string> robot_types();
// Nothing for an unknown type.
[[nodiscard]] std::optional<RobotModel> make_robot_model(std::string_view type);

// The flange pose in the base frame.
[[nodiscard]] Eigen::Isometry3d forward(const RobotModel& model, const Joints& q);
// Every joint frame in the base frame (for collision boxes along the links).
void joint_frames(const RobotModel& model, const Joints& q, std::array<Eigen::Isometry3d, kJoints>& out);

// All inverse kinematics solutions within the joint limits, including the
// +-2 pi variants of joints whose range allows them.
struct IkSolutions {
  static constexpr int kCapacity = 64;
  std::array<Joints, kCapacity> q;
  int count = 0;
  void add(const Joints& s) {
    if (count < kCapacity) q[static_cast<std::size_t>(count++)] = s;
  }
};
void inverse(const RobotModel& model, const Eigen::Isometry3d& flange_pose, IkSolutions& out);
// Whether inverse() would find a solution, without finding them all.
[[nodiscard]] bool reachable(const RobotModel& model, const Eigen::Isometry3d& flange_pose);

// The eight OPW branches (theta1 x shoulder x wrist flip) in robot joint
// values wrapped to (-pi, pi], before limits; `valid[k]` is false where the
// pose is out of reach for that branch.
struct OpwBranches {
  std::array<Joints, 8> q;
  std::array<bool, 8> valid{};
};
void opw_branches(const OpwParameters& p, const Eigen::Isometry3d& flange_pose, OpwBranches& out);

// The solution closest to `near` (max joint difference), if any.
[[nodiscard]] std::optional<Joints> closest(const IkSolutions& solutions, const Joints& near);
[[nodiscard]] double max_joint_distance(const Joints& a, const Joints& b);

}  // namespace fabplan::robot
