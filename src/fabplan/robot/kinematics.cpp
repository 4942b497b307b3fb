#include "fabplan/robot/kinematics.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace fabplan::robot {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kDeg = kPi / 180.0;

Eigen::Matrix3d rpy(const Eigen::Vector3d& v) {
  return (Eigen::AngleAxisd(v.z(), Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(v.y(), Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(v.x(), Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}

// Into (-pi, pi], for angles a few turns from it (cheaper than std::remainder).
double wrap(double a) {
  while (a > kPi) a -= 2 * kPi;
  while (a <= -kPi) a += 2 * kPi;
  return a;
}

UrdfJoint joint(const char* name, const Eigen::Vector3d& xyz, const Eigen::Vector3d& axis, double lower_deg,
                double upper_deg, double velocity_deg) {
  UrdfJoint j;
  j.name = name;
  j.origin_xyz = xyz;
  j.axis = axis;
  j.lower = lower_deg * kDeg;
  j.upper = upper_deg * kDeg;
  j.max_velocity = velocity_deg * kDeg;
  return j;
}

void assume_accelerations(RobotModel& m) {
  for (int k = 0; k < kJoints; ++k) {
    m.max_acceleration[static_cast<std::size_t>(k)] = m.joints[static_cast<std::size_t>(k)].max_velocity / 0.25;
  }
}

// kuka_experimental kr6r900sixx_macro.xacro / kr6r700sixx_macro.xacro (robot-cell.md 1.1, 1.2).
RobotModel kr6_sixx(const char* type, double a3_x, double a5_x) {
  RobotModel m;
  m.type = type;
  m.joints = {joint("joint_a1", {0, 0, 0.400}, {0, 0, -1}, -170, 170, 360),
              joint("joint_a2", {0.025, 0, 0}, {0, 1, 0}, -190, 45, 300),
              joint("joint_a3", {a3_x, 0, 0}, {0, 1, 0}, -120, 156, 360),
              joint("joint_a4", {0, 0, 0.035}, {-1, 0, 0}, -185, 185, 381),
              joint("joint_a5", {a5_x, 0, 0}, {0, 1, 0}, -120, 120, 388),
              joint("joint_a6", {0.080, 0, 0}, {-1, 0, 0}, -350, 350, 615)};
  m.flange = Eigen::Isometry3d::Identity();
  m.flange.linear() = rpy({0, kPi / 2, 0});
  OpwParameters p;
  p.a1 = 0.025;
  p.a2 = -0.035;
  p.b = 0;
  p.c1 = 0.400;
  p.c2 = a3_x;
  p.c3 = a5_x;
  p.c4 = 0.080;
  p.offsets = {0, -kPi / 2, 0, 0, 0, 0};
  p.signs = {-1, 1, 1, -1, 1, -1};
  m.opw = p;
  m.home = {0, -kPi / 2, kPi / 2, 0, 0, 0};
  assume_accelerations(m);
  return m;
}

// UR5 (CB3) standard DH, T_i = Rz(q_i) Tz(d_i) Tx(a_i) Rx(alpha_i) (robot-cell.md 1.7), as a
// URDF chain: joint i+1 sits at the constant part of link i.
RobotModel ur5() {
  const std::array<double, 6> d{0.089159, 0, 0, 0.10915, 0.09465, 0.0823};
  const std::array<double, 6> a{0, -0.42500, -0.39225, 0, 0, 0};
  const std::array<double, 6> alpha{kPi / 2, 0, 0, kPi / 2, -kPi / 2, 0};
  static constexpr std::array<const char*, 6> kNames{"shoulder_pan_joint", "shoulder_lift_joint", "elbow_joint",
                                                     "wrist_1_joint",      "wrist_2_joint",       "wrist_3_joint"};
  RobotModel m;
  m.type = "ur5";
  for (std::size_t k = 0; k < 6; ++k) {
    UrdfJoint j = joint(kNames[k], Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitZ(), -360, 360, 180);
    if (k > 0) {
      j.origin_xyz = {a[k - 1], 0, d[k - 1]};
      j.origin_rpy = {alpha[k - 1], 0, 0};
    }
    m.joints[k] = j;
  }
  m.flange = Eigen::Translation3d(a[5], 0, d[5]) * Eigen::AngleAxisd(alpha[5], Eigen::Vector3d::UnitX());
  m.home = {0, -kPi / 2, kPi / 2, -kPi / 2, -kPi / 2, 0};
  m.ur = UrParameters{d[0], a[1], a[2], d[3], d[4], d[5]};
  assume_accelerations(m);
  return m;
}

// The values each joint may take for q: q, q + 2 pi or q - 2 pi where its range holds them.
// False when some joint has none (q is out of the limits however turned).
bool joint_variants(const RobotModel& model, const Joints& q, std::array<std::array<double, 3>, kJoints>& values,
                    std::array<int, kJoints>& counts) {
  counts.fill(0);
  for (std::size_t k = 0; k < kJoints; ++k) {
    for (double v : {q[k], q[k] + 2 * kPi, q[k] - 2 * kPi}) {
      if (v >= model.joints[k].lower && v <= model.joints[k].upper) {
        values[k][static_cast<std::size_t>(counts[k]++)] = v;
      }
    }
    if (counts[k] == 0) return false;
  }
  return true;
}

void add_variants(const RobotModel& model, const Joints& q, IkSolutions& out) {
  std::array<std::array<double, 3>, kJoints> values;
  std::array<int, kJoints> counts{};
  if (!joint_variants(model, q, values, counts)) return;
  std::array<int, kJoints> pick{};
  while (true) {
    Joints s;
    for (std::size_t k = 0; k < kJoints; ++k) s[k] = values[k][static_cast<std::size_t>(pick[k])];
    out.add(s);
    std::size_t k = 0;
    while (k < kJoints && ++pick[k] == counts[k]) pick[k++] = 0;
    if (k == kJoints) return;
  }
}

}  // namespace

bool RobotModel::within_limits(const Joints& q) const {
  for (std::size_t k = 0; k < kJoints; ++k) {
    if (!(q[k] >= joints[k].lower && q[k] <= joints[k].upper)) return false;
  }
  return true;
}

std::vector<std::string> robot_types() { return {"kr6_r900_sixx", "kr6_r700_sixx", "ur5"}; }

std::optional<RobotModel> make_robot_model(std::string_view type) {
  if (type == "kr6_r900_sixx") return kr6_sixx("kr6_r900_sixx", 0.455, 0.420);
  if (type == "kr6_r700_sixx") return kr6_sixx("kr6_r700_sixx", 0.315, 0.365);
  if (type == "ur5") return ur5();
  return std::nullopt;
}

void joint_frames(const RobotModel& model, const Joints& q, std::array<Eigen::Isometry3d, kJoints>& out) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  for (std::size_t k = 0; k < kJoints; ++k) {
    const UrdfJoint& j = model.joints[k];
    t.translate(j.origin_xyz);
    if (!j.origin_rpy.isZero()) t.rotate(rpy(j.origin_rpy));
    t.rotate(Eigen::AngleAxisd(q[k], j.axis));
    out[k] = t;
  }
}

Eigen::Isometry3d forward(const RobotModel& model, const Joints& q) {
  std::array<Eigen::Isometry3d, kJoints> frames;
  joint_frames(model, q, frames);
  return frames[kJoints - 1] * model.flange;
}

namespace {

// The four arm solutions (theta1 x shoulder) of the OPW closed form, and where each reaches.
struct OpwArm {
  std::array<double, 4> theta1{}, theta2{}, theta3{};
  std::array<bool, 4> reach{};
};

OpwArm opw_arm(const OpwParameters& p, const Eigen::Isometry3d& flange_pose) {
  const Eigen::Matrix3d& r = flange_pose.linear();
  const Eigen::Vector3d c = flange_pose.translation() - p.c4 * r.col(2);  // wrist centre

  const double nx1 = std::sqrt(c.x() * c.x() + c.y() * c.y() - p.b * p.b) - p.a1;
  const double tmp1 = std::atan2(c.y(), c.x());
  const double tmp2 = std::atan2(p.b, nx1 + p.a1);
  const double theta1_i = tmp1 - tmp2;
  const double theta1_ii = tmp1 + tmp2 - kPi;

  const double tmp3 = c.z() - p.c1;
  const double s1_2 = nx1 * nx1 + tmp3 * tmp3;
  const double tmp4 = nx1 + 2.0 * p.a1;
  const double s2_2 = tmp4 * tmp4 + tmp3 * tmp3;
  const double kappa_2 = p.a2 * p.a2 + p.c3 * p.c3;
  const double c2_2 = p.c2 * p.c2;
  const double s1 = std::sqrt(s1_2);
  const double s2 = std::sqrt(s2_2);

  const double u1 = (s1_2 + c2_2 - kappa_2) / (2.0 * s1 * p.c2);
  const double u2 = (s2_2 + c2_2 - kappa_2) / (2.0 * s2 * p.c2);
  const double k9 = 2.0 * p.c2 * std::sqrt(kappa_2);
  const double v1 = (s1_2 - c2_2 - kappa_2) / k9;
  const double v2 = (s2_2 - c2_2 - kappa_2) / k9;
  const bool reach_i = std::abs(u1) <= 1.0 && std::abs(v1) <= 1.0;
  const bool reach_ii = std::abs(u2) <= 1.0 && std::abs(v2) <= 1.0;
  const double acos_u1 = reach_i ? std::acos(u1) : 0.0;
  const double acos_u2 = reach_ii ? std::acos(u2) : 0.0;
  const double acos_v1 = reach_i ? std::acos(v1) : 0.0;
  const double acos_v2 = reach_ii ? std::acos(v2) : 0.0;
  const double at1 = std::atan2(nx1, tmp3);
  const double at2 = std::atan2(tmp4, tmp3);
  const double at3 = std::atan2(p.a2, p.c3);

  OpwArm arm;
  arm.theta1 = {theta1_i, theta1_i, theta1_ii, theta1_ii};
  arm.theta2 = {-acos_u1 + at1, acos_u1 + at1, -acos_u2 - at2, acos_u2 - at2};
  arm.theta3 = {acos_v1 - at3, -acos_v1 - at3, acos_v2 - at3, -acos_v2 - at3};
  arm.reach = {reach_i, reach_i, reach_ii, reach_ii};
  return arm;
}

// The two wrist solutions (flip 0 and 1) of arm solution k, in robot joint values wrapped to (-pi, pi].
void opw_wrist(const OpwParameters& p, const Eigen::Matrix3d& r, const OpwArm& arm, std::size_t k,
               std::array<Joints, 2>& out) {
  const double sin1 = std::sin(arm.theta1[k]);
  const double cos1 = std::cos(arm.theta1[k]);
  const double s23 = std::sin(arm.theta2[k] + arm.theta3[k]);
  const double c23 = std::cos(arm.theta2[k] + arm.theta3[k]);
  const double m = r(0, 2) * s23 * cos1 + r(1, 2) * s23 * sin1 + r(2, 2) * c23;
  const double theta5 = std::atan2(std::sqrt(std::max(0.0, 1.0 - m * m)), m);
  const double theta4 =
      std::atan2(r(1, 2) * cos1 - r(0, 2) * sin1, r(0, 2) * c23 * cos1 + r(1, 2) * c23 * sin1 - r(2, 2) * s23);
  const double theta6 = std::atan2(r(0, 1) * s23 * cos1 + r(1, 1) * s23 * sin1 + r(2, 1) * c23,
                                   -r(0, 0) * s23 * cos1 - r(1, 0) * s23 * sin1 - r(2, 0) * c23);
  const Joints a{arm.theta1[k], arm.theta2[k], arm.theta3[k], theta4, theta5, theta6};
  const Joints b{arm.theta1[k], arm.theta2[k], arm.theta3[k], theta4 + kPi, -theta5, theta6 - kPi};
  for (std::size_t flip = 0; flip < 2; ++flip) {
    const Joints& t = flip == 0 ? a : b;
    for (std::size_t j = 0; j < kJoints; ++j) out[flip][j] = wrap((t[j] + p.offsets[j]) * p.signs[j]);
  }
}

// Whether q, or q with some joints 2 pi further either way, is within the limits.
bool some_variant_within_limits(const RobotModel& model, const Joints& q) {
  std::array<std::array<double, 3>, kJoints> values;
  std::array<int, kJoints> counts{};
  return joint_variants(model, q, values, counts);
}

}  // namespace

void opw_branches(const OpwParameters& p, const Eigen::Isometry3d& flange_pose, IkBranches& out) {
  const OpwArm arm = opw_arm(p, flange_pose);
  std::array<Joints, 2> wrist;
  for (std::size_t k = 0; k < 4; ++k) {
    opw_wrist(p, flange_pose.linear(), arm, k, wrist);
    for (std::size_t flip = 0; flip < 2; ++flip) {
      out.q[k + 4 * flip] = wrist[flip];
      out.valid[k + 4 * flip] = arm.reach[k];
    }
  }
}

// Hawkins 2013 in our own derivation. With n = z1 = z2 = z3 = (sin q1, -cos q1, 0),
// the three parallel shoulder, elbow and wrist-1 axes: frame 5's origin lies d4
// along n (gives q1), the flange's d4 + d6 cos q5 (gives q5), n in flange axes is
// (sin q5 cos q6, -sin q5 sin q6, cos q5) (gives q6), and what is left is a
// planar two-link arm in frame 1 (q2, q3) with q2 + q3 + q4 its end's turn.
void ur_branches(const UrParameters& p, const Eigen::Isometry3d& flange_pose, IkBranches& out) {
  const Eigen::Matrix3d& r = flange_pose.linear();
  const Eigen::Vector3d p06 = flange_pose.translation();
  const Eigen::Vector3d p05 = p06 - p.d6 * r.col(2);
  const double radius = std::hypot(p05.x(), p05.y());
  out.valid.fill(false);
  if (radius < std::abs(p.d4)) return;  // the wrist inside the shoulder's offset cylinder
  const double phi = std::atan2(p05.y(), p05.x());
  const double shoulder = std::asin(p.d4 / radius);
  for (std::size_t left = 0; left < 2; ++left) {
    const double q1 = left == 0 ? phi + shoulder : phi + kPi - shoulder;
    const double s1 = std::sin(q1);
    const double c1 = std::cos(q1);
    const double cos5 = (p06.x() * s1 - p06.y() * c1 - p.d4) / p.d6;
    if (std::abs(cos5) > 1.0 + 1e-12) continue;
    const double c5 = std::clamp(cos5, -1.0, 1.0);
    const double wrist = std::acos(c5);
    // Frame 1 is Tz(d1) Rz(q1) Rx(pi/2); the flange seen from it:
    Eigen::Matrix3d r01;
    r01 << c1, 0, s1, s1, 0, -c1, 0, 1, 0;
    const Eigen::Matrix3d r16 = r01.transpose() * r;
    const Eigen::Vector3d p16 = r01.transpose() * (p06 - Eigen::Vector3d(0, 0, p.d1));
    const double nx = r(0, 0) * s1 - r(1, 0) * c1;  // n along the flange's x: sin q5 cos q6
    const double ny = r(0, 1) * s1 - r(1, 1) * c1;  // and y: -sin q5 sin q6
    for (std::size_t up = 0; up < 2; ++up) {
      const double s5 = (up == 0 ? 1.0 : -1.0) * std::sqrt(1.0 - c5 * c5);
      const bool straight = std::abs(s5) < 1e-12;
      const double c6 = straight ? 1.0 : nx / s5;
      const double s6 = straight ? 0.0 : -ny / s5;
      // Frame 4 seen from frame 1: strip T46 = Rz(q5) Tz(d5) Rx(-pi/2) Rz(q6) Tz(d6) off the flange.
      Eigen::Matrix3d r46;
      r46 << c5 * c6, -c5 * s6, -s5, s5 * c6, -s5 * s6, c5, -s6, -c6, 0;
      const Eigen::Vector3d p46(-p.d6 * s5, p.d6 * c5, p.d5);
      const Eigen::Matrix3d r14 = r16 * r46.transpose();
      const Eigen::Vector3d p14 = p16 - r14 * p46;
      const double x = p14.x();
      const double y = p14.y();
      const double cos3 = (x * x + y * y - p.a2 * p.a2 - p.a3 * p.a3) / (2 * p.a2 * p.a3);
      if (std::abs(cos3) > 1.0 + 1e-12) continue;
      const double c3 = std::clamp(cos3, -1.0, 1.0);
      const double elbow = std::acos(c3);
      const double q234 = std::atan2(r14(1, 0), r14(0, 0));
      const double reach_angle = std::atan2(y, x);
      const double q5 = up == 0 ? wrist : -wrist;
      const double q6 = straight ? 0.0 : std::atan2(s6, c6);
      for (std::size_t bent = 0; bent < 2; ++bent) {
        const double s3 = (bent == 0 ? 1.0 : -1.0) * std::sqrt(1.0 - c3 * c3);
        const double q3 = bent == 0 ? elbow : -elbow;
        const double q2 = reach_angle - std::atan2(p.a3 * s3, p.a2 + p.a3 * c3);
        const std::size_t k = left * 4 + up * 2 + bent;
        out.q[k] = {wrap(q1), wrap(q2), q3, wrap(q234 - q2 - q3), q5, q6};
        out.valid[k] = true;
      }
    }
  }
}

bool reachable(const RobotModel& model, const Eigen::Isometry3d& flange_pose) {
  if (!model.opw) {
    IkSolutions s;
    inverse(model, flange_pose, s);
    return s.count > 0;
  }
  // Branch by branch, done at the first that holds: most poses are reached by the first.
  const OpwArm arm = opw_arm(*model.opw, flange_pose);
  std::array<Joints, 2> wrist;
  for (std::size_t k = 0; k < 4; ++k) {
    if (!arm.reach[k]) continue;
    opw_wrist(*model.opw, flange_pose.linear(), arm, k, wrist);
    if (some_variant_within_limits(model, wrist[0]) || some_variant_within_limits(model, wrist[1])) return true;
  }
  return false;
}

void inverse(const RobotModel& model, const Eigen::Isometry3d& flange_pose, IkSolutions& out) {
  out.count = 0;
  IkBranches branches;
  if (model.opw) {
    opw_branches(*model.opw, flange_pose, branches);
    for (std::size_t k = 0; k < 8; ++k) {
      if (branches.valid[k]) add_variants(model, branches.q[k], out);
    }
  } else if (model.ur) {
    ur_branches(*model.ur, flange_pose, branches);
    for (std::size_t k = 0; k < 8; ++k) {
      if (branches.valid[k] && model.within_limits(branches.q[k])) out.add(branches.q[k]);
    }
  }
}

double max_joint_distance(const Joints& a, const Joints& b) {
  double d = 0;
  for (std::size_t k = 0; k < kJoints; ++k) d = std::max(d, std::abs(a[k] - b[k]));
  return d;
}

std::optional<Joints> closest(const IkSolutions& solutions, const Joints& near) {
  std::optional<Joints> best;
  double best_d = 0;
  for (int k = 0; k < solutions.count; ++k) {
    const Joints& s = solutions.q[static_cast<std::size_t>(k)];
    const double d = max_joint_distance(s, near);
    if (!best || d < best_d) {
      best = s;
      best_d = d;
    }
  }
  return best;
}

std::optional<Joints> closest_turned(const RobotModel& model, const IkSolutions& solutions, const Joints& near) {
  if (model.opw) return closest(solutions, near);  // inverse() lists the turned variants already
  IkSolutions turned;
  for (int k = 0; k < solutions.count; ++k) {
    Joints q = solutions.q[static_cast<std::size_t>(k)];
    for (std::size_t j = 0; j < kJoints; ++j) {
      for (double v : {q[j] + 2 * kPi, q[j] - 2 * kPi}) {
        if (v >= model.joints[j].lower && v <= model.joints[j].upper &&
            std::abs(v - near[j]) < std::abs(q[j] - near[j]))
          q[j] = v;
      }
    }
    turned.add(q);
  }
  return closest(turned, near);
}

}  // namespace fabplan::robot
