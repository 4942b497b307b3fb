#pragma once
// Timing of robot motions (robot-cell.md, 4.2): rest-to-rest trapezoidal
// velocity profiles, a triangle when the distance is too short to reach full
// speed; synchronous point-to-point moves (every joint starts and stops with
// the leading joint, on a straight line in joint space, like KUKA PTP and UR
// movej); straight tool moves with a trapezoid along the path (KUKA LIN, UR movel).

#include <Eigen/Geometry>

#include "fabplan/robot/kinematics.hpp"

namespace fabplan::robot {

struct Trapezoid {
  double distance = 0;      // >= 0
  double velocity = 1;      // > 0
  double acceleration = 1;  // > 0

  [[nodiscard]] double duration() const;
  // Distance covered after t seconds (0 before, `distance` after the end).
  [[nodiscard]] double position(double t) const;
};

// A synchronous joint move; `velocity`/`acceleration` are the per-joint limits already scaled by overrides.
struct PtpMotion {
  Joints from{};
  Joints to{};
  Trapezoid lead;  // the leading joint's profile
  double lead_distance = 0;

  PtpMotion(const Joints& start, const Joints& goal, const Joints& velocity, const Joints& acceleration);
  [[nodiscard]] double duration() const { return lead.duration(); }
  [[nodiscard]] Joints at(double t) const;
};

// A straight tool move with fixed orientation (approach, retreat).
struct LinMotion {
  Eigen::Isometry3d from = Eigen::Isometry3d::Identity();
  Eigen::Isometry3d to = Eigen::Isometry3d::Identity();
  Trapezoid profile;

  LinMotion(const Eigen::Isometry3d& start, const Eigen::Isometry3d& goal, double velocity, double acceleration);
  [[nodiscard]] double duration() const { return profile.duration(); }
  [[nodiscard]] Eigen::Isometry3d at(double t) const;
};

// The WSG 50 moving its jaws by `delta` metres: |delta|/v + v/a (+ settle when it grips).
[[nodiscard]] double gripper_duration(double delta, double velocity, double acceleration, double settle);

}  // namespace fabplan::robot
