#pragma once
// Robot arm models and their kinematics: the serial chain in URDF form (what
// the timeline file and the viewer use), forward kinematics along it, and
// inverse kinematics in closed form — for arms with an ortho-parallel basis and a
// spherical wrist (OPW, Brandstötter et al. 2014: the KUKA KR 6 sixx arms) and
// for the UR arms through their standard DH table (Hawkins 2013).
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

// The UR arms' standard DH table, T_i = Rz(q_i) Tz(d_i) Tx(a_i) Rx(alpha_i), with
// alpha = (pi/2, 0, 0, pi/2, -pi/2, 0) and the a and d not listed here zero.
struct UrParameters {
  double d1 = 0, a2 = 0, a3 = 0, d4 = 0, d5 = 0, d6 = 0;
};

struct RobotModel {
  std::string type;  // "kr6_r900_sixx", "kr6_r700_sixx", "ur5"
  std::array<UrdfJoint, kJoints> joints;
  Eigen::Isometry3d flange = Eigen::Isometry3d::Identity();  // last joint frame -> tool0
  std::optional<OpwParameters> opw;                          // a KUKA arm: OPW closed form
  std::optional<UrParameters> ur;                            // a UR arm: DH closed form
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

// All inverse kinematics solutions within the joint limits. For the KUKA arms
// they include the +-2 pi variants of joints whose range allows them; the UR
// arms' joints all turn +-2 pi, so each of their values has a twin 2 pi away
// and only the eight branches' values in (-pi, pi] are listed.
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

// The eight closed-form branches in robot joint values wrapped to (-pi, pi],
// before limits; `valid[k]` is false where the pose is out of reach for that
// branch.
struct IkBranches {
  std::array<Joints, 8> q;
  std::array<bool, 8> valid{};
};
// OPW: theta1 x shoulder x wrist flip.
void opw_branches(const OpwParameters& p, const Eigen::Isometry3d& flange_pose, IkBranches& out);
// UR: shoulder left/right x wrist up/down x elbow up/down. Where the wrist is
// straight (q5 = 0 or pi) q4 and q6 turn about one axis; q6 = 0 is chosen.
void ur_branches(const UrParameters& p, const Eigen::Isometry3d& flange_pose, IkBranches& out);

// The solution closest to `near` (max joint difference), if any.
[[nodiscard]] std::optional<Joints> closest(const IkSolutions& solutions, const Joints& near);
// The same, with each joint of each solution first turned by 2 pi where its
// range holds that and it comes nearer: the UR arms' solutions are listed in
// (-pi, pi] only, and a wrist at 3 rad should not turn back through 0 to reach
// -3 rad when 3.28 rad is the same pose.
[[nodiscard]] std::optional<Joints> closest_turned(const RobotModel& model, const IkSolutions& solutions,
                                                   const Joints& near);
[[nodiscard]] double max_joint_distance(const Joints& a, const Joints& b);

}  // namespace fabplan::robot
