#include "fabplan/robot/motion.hpp"

#include <algorithm>
#include <cmath>

namespace fabplan::robot {

double Trapezoid::duration() const {
  if (distance <= 0) return 0;
  if (distance >= velocity * velocity / acceleration) return distance / velocity + velocity / acceleration;
  return 2.0 * std::sqrt(distance / acceleration);
}

double Trapezoid::position(double t) const {
  const double total = duration();
  if (t <= 0 || total <= 0) return 0;
  if (t >= total) return distance;
  // Peak speed: the limit, or lower for a triangle.
  const double peak = std::min(velocity, std::sqrt(distance * acceleration));
  const double ramp = peak / acceleration;
  if (t < ramp) return 0.5 * acceleration * t * t;
  if (t > total - ramp) {
    const double left = total - t;
    return distance - 0.5 * acceleration * left * left;
  }
  return 0.5 * acceleration * ramp * ramp + peak * (t - ramp);
}

PtpMotion::PtpMotion(const Joints& start, const Joints& goal, const Joints& velocity, const Joints& acceleration)
    : from(start), to(goal) {
  double longest = -1;
  for (std::size_t k = 0; k < kJoints; ++k) {
    const Trapezoid axis{std::abs(goal[k] - start[k]), velocity[k], acceleration[k]};
    if (axis.duration() > longest) {
      longest = axis.duration();
      lead = axis;
    }
  }
  lead_distance = lead.distance;
}

Joints PtpMotion::at(double t) const {
  if (lead_distance <= 0) return to;
  const double s = lead.position(t) / lead_distance;
  Joints q;
  for (std::size_t k = 0; k < kJoints; ++k) q[k] = from[k] + s * (to[k] - from[k]);
  return q;
}

LinMotion::LinMotion(const Eigen::Isometry3d& start, const Eigen::Isometry3d& goal, double velocity,
                     double acceleration)
    : from(start), to(goal), profile{(goal.translation() - start.translation()).norm(), velocity, acceleration} {}

Eigen::Isometry3d LinMotion::at(double t) const {
  const double s = profile.distance > 0 ? profile.position(t) / profile.distance : 1.0;
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.translation() = from.translation() + s * (to.translation() - from.translation());
  const Eigen::Quaterniond a(from.linear());
  const Eigen::Quaterniond b(to.linear());
  pose.linear() = a.slerp(s, b).toRotationMatrix();
  return pose;
}

double gripper_duration(double delta, double velocity, double acceleration, double settle) {
  const Trapezoid jaws{std::abs(delta), velocity, acceleration};
  return jaws.duration() + settle;
}

}  // namespace fabplan::robot
