#include "fabplan/exec/collision_boxes.hpp"

#include <array>
#include <cmath>

namespace fabplan::exec {
namespace {

// Half widths of the link envelopes: base column, shoulder, upper arm, elbow, forearm, wrist, flange.
constexpr std::array<double, 7> kLinkHalfWidth{0.10, 0.08, 0.065, 0.06, 0.055, 0.045, 0.045};

// A box around the segment from a to b, `w` thick on every side and past both ends.
Box segment_box(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double w) {
  Box box;
  const Eigen::Vector3d d = b - a;
  const double length = d.norm();
  box.pose.translation() = (a + b) / 2;
  if (length > 1e-9) {
    const Eigen::Vector3d x = d / length;
    const Eigen::Vector3d helper = std::abs(x.z()) < 0.9 ? Eigen::Vector3d::UnitZ() : Eigen::Vector3d::UnitX();
    const Eigen::Vector3d y = helper.cross(x).normalized();
    box.pose.linear() << x, y, x.cross(y);
  }
  box.half = Eigen::Vector3d(length / 2 + w, w, w);
  return box;
}

Box grown(const Box& b, double by) { return Box{b.pose, b.half + Eigen::Vector3d::Constant(by)}; }

}  // namespace

bool overlap(const Box& a, const Box& b) {
  // Separating axis test of two oriented boxes (Gottschalk et al. 1996).
  const Eigen::Matrix3d& ra = a.pose.linear();
  const Eigen::Matrix3d& rb = b.pose.linear();
  const Eigen::Matrix3d rot = ra.transpose() * rb;
  const Eigen::Matrix3d abs_rot = rot.cwiseAbs().array() + 1e-9;
  const Eigen::Vector3d t = ra.transpose() * (b.pose.translation() - a.pose.translation());
  for (int i = 0; i < 3; ++i) {
    if (std::abs(t[i]) > a.half[i] + abs_rot.row(i).dot(b.half)) return false;
  }
  for (int j = 0; j < 3; ++j) {
    if (std::abs(t.dot(rot.col(j))) > abs_rot.col(j).dot(a.half) + b.half[j]) return false;
  }
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) {
      const int i1 = (i + 1) % 3, i2 = (i + 2) % 3, j1 = (j + 1) % 3, j2 = (j + 2) % 3;
      const double ra_ij = a.half[i1] * abs_rot(i2, j) + a.half[i2] * abs_rot(i1, j);
      const double rb_ij = b.half[j1] * abs_rot(i, j2) + b.half[j2] * abs_rot(i, j1);
      if (std::abs(t[i2] * rot(i1, j) - t[i1] * rot(i2, j)) > ra_ij + rb_ij) return false;
    }
  }
  return true;
}

Eigen::AlignedBox3d bounds(const Box& b) {
  const Eigen::Vector3d e = b.pose.linear().cwiseAbs() * b.half;
  return {b.pose.translation() - e, b.pose.translation() + e};
}

void gripper_boxes(const cell::GripperSpec& g, const Eigen::Isometry3d& tcp, double opening, std::vector<Box>& out) {
  // TCP frame: x along the jaws, z out of the flange (down onto the work).
  if (g.top_tool()) {  // one narrow body up from the tip
    Box body;
    body.pose = tcp * Eigen::Translation3d(0, 0, -g.top.body.z() / 2);
    body.half = g.top.body / 2;
    out.push_back(body);
    return;
  }
  const cell::FingerSpec& f = g.fingers;
  const double finger_z = f.grip_depth - f.length / 2;
  for (double side : {-1.0, 1.0}) {
    Box finger;
    finger.pose = tcp * Eigen::Translation3d(side * (opening / 2 + f.thickness / 2), 0, finger_z);
    finger.half = Eigen::Vector3d(f.thickness / 2, f.width / 2, f.length / 2);
    out.push_back(finger);
  }
  Box body;
  body.pose = tcp * Eigen::Translation3d(0, 0, f.grip_depth - f.length - g.jaw_height / 2);
  body.half = Eigen::Vector3d(g.body.x() / 2, g.body.y() / 2, g.jaw_height / 2);
  out.push_back(body);
}

void tool_boxes(const cell::GripperSpec& gripper, const Eigen::Isometry3d& tcp, double opening,
                const std::vector<Box>& held, std::vector<Box>& out) {
  gripper_boxes(gripper, tcp, opening, out);
  for (const Box& b : held) out.push_back(Box{tcp * b.pose, b.half});
}

void robot_shape(const cell::RobotSpec& robot, const cell::GripperSpec& gripper,
                 const Eigen::Isometry3d& frame_from_base, const robot::Joints& q, double opening,
                 const std::vector<Box>& held, RobotShape& out) {
  // Links, two fingers and the body, the held parts: one allocation each (shapes are kept per sample).
  const std::size_t count = robot::kJoints + 1 + 3 + held.size();
  out.boxes.clear();
  out.boxes.reserve(count);
  out.box_bounds.reserve(count);
  std::array<Eigen::Isometry3d, robot::kJoints> frames;
  robot::joint_frames(robot.model, q, frames);
  const Eigen::Isometry3d flange = frames[robot::kJoints - 1] * robot.model.flange;  // as robot::forward has it
  Eigen::Vector3d from = frame_from_base.translation();
  for (std::size_t k = 0; k <= robot::kJoints; ++k) {
    const Eigen::Vector3d to = frame_from_base * (k < robot::kJoints ? frames[k] : flange).translation();
    if ((to - from).norm() > 1e-6) out.boxes.push_back(segment_box(from, to, kLinkHalfWidth[k]));
    from = to;
  }
  const Eigen::Isometry3d tcp = frame_from_base * flange * gripper.tcp();
  tool_boxes(gripper, tcp, opening, held, out.boxes);
  out.box_bounds.clear();
  out.bound.setEmpty();
  for (const Box& b : out.boxes) {
    out.box_bounds.push_back(bounds(b));
    out.bound.extend(out.box_bounds.back());
  }
}

bool touch(const RobotShape& a, const RobotShape& b, double margin) {
  const Eigen::Vector3d m = Eigen::Vector3d::Constant(margin);
  const Eigen::AlignedBox3d a_bound(a.bound.min() - m, a.bound.max() + m);
  if (!a_bound.intersects(b.bound)) return false;
  for (std::size_t i = 0; i < a.boxes.size(); ++i) {
    const Eigen::AlignedBox3d ai(a.box_bounds[i].min() - m, a.box_bounds[i].max() + m);
    if (!ai.intersects(b.bound)) continue;
    for (std::size_t j = 0; j < b.boxes.size(); ++j) {
      if (ai.intersects(b.box_bounds[j]) && overlap(grown(a.boxes[i], margin / 2), grown(b.boxes[j], margin / 2)))
        return true;
    }
  }
  return false;
}

}  // namespace fabplan::exec
