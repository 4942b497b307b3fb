#include "fabplan/exec/step_motion.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <sstream>

namespace fabplan::exec::detail {
namespace {

const std::vector<Box> kNothing;
constexpr double kAround = 0.12;  // m around a place whose standing parts set the height above it

// The jaws hold the step's parts at time t into its motion: after a pick closes, until a place opens.
bool holding(const Job& job, const StepMotion& m, double t) {
  return job.action == StepAction::kPick ? t >= m.grip : t < m.grip;
}

std::string where(const Eigen::Vector3d& p) {
  std::ostringstream s;
  s.precision(3);
  s << std::fixed << "(" << p.x() << ", " << p.y() << ", " << p.z() << ") m in the plate frame";
  return s.str();
}

}  // namespace

Runner::Runner(const cell::CellDescription& cell, const Eigen::Isometry3d& cell_from_plate,
               const ExecutionOptions& options, std::vector<Issue>& issues)
    : cell_(cell), options_(options), issues_(issues) {
  for (const cell::RobotSpec& r : cell.robots) {
    plate_from_base_.push_back(cell_from_plate.inverse() * r.base);
    Joints v;
    Joints a;
    for (std::size_t k = 0; k < robot::kJoints; ++k) {
      v[k] = r.model.joints[k].max_velocity * r.speed;
      a[k] = r.model.max_acceleration[k] * r.acceleration;
    }
    velocity_.push_back(v);
    acceleration_.push_back(a);
  }
}

Eigen::Isometry3d Runner::flange_for(std::size_t r, const Eigen::Isometry3d& tcp) const {
  return plate_from_base_[r].inverse() * tcp * cell_.grippers[r].tcp().inverse();
}

Eigen::Isometry3d Runner::tcp_of(std::size_t r, const Joints& q) const {
  return plate_from_base_[r] * robot::forward(cell_.robots[r].model, q) * cell_.grippers[r].tcp();
}

std::optional<Joints> Runner::solve(std::size_t r, const Eigen::Isometry3d& tcp, const Joints& near) const {
  robot::IkSolutions s;
  robot::inverse(cell_.robots[r].model, flange_for(r, tcp), s);
  return robot::closest_turned(cell_.robots[r].model, s, near);
}

StepMotion Runner::plan_step(const Job& job, const Joints& q0, double opening0, const std::optional<Joints>& park) {
  StepMotion m = choose_step(job, q0, opening0, park);
  occupy(job, m);
  return m;
}

Joints Runner::aside_of(std::size_t r) const {
  const robot::RobotModel& model = cell_.robots[r].model;
  for (double turn : {std::numbers::pi / 2, -std::numbers::pi / 2}) {
    Joints q = cell_.robots[r].home;
    q[0] += turn;
    if (model.within_limits(q)) return q;
  }
  return cell_.robots[r].home;
}

std::optional<Joints> Runner::above_contact(const Job& job, std::size_t r, const Joints& near) const {
  if (job.tcp_candidates.empty()) return std::nullopt;
  Job on = job;
  on.robot = r;
  return solve(r, above_of(on, job.held.front(), job.tcp_candidates.front()), near);
}

StepMotion Runner::home(std::size_t r, const Joints& q0, double opening) const {
  StepMotion m;
  const robot::PtpMotion ptp(q0, cell_.robots[r].home, velocity_[r], acceleration_[r]);
  double t = 0;
  append_ptp(ptp, opening, opening, t, m.samples);
  m.duration = t;
  m.end = cell_.robots[r].home;
  m.end_opening = opening;
  return m;
}

void Runner::shape_at(const Job& job, std::size_t r, const StepMotion& m, std::size_t k, RobotShape& out) const {
  const Sample& s = m.samples[k];
  const bool held = m.candidate >= 0 && holding(job, m, s.t);
  robot_shape(cell_.robots[r], cell_.grippers[r], plate_from_base_[r], s.q, s.opening,
              held ? job.held[static_cast<std::size_t>(m.candidate)] : kNothing, out);
}

void Runner::shape_after(const Job& job, std::size_t r, const StepMotion& m, RobotShape& out) const {
  const bool held = m.candidate >= 0 && job.action == StepAction::kPick;
  robot_shape(cell_.robots[r], cell_.grippers[r], plate_from_base_[r], m.end, m.end_opening,
              held ? job.held[static_cast<std::size_t>(m.candidate)] : kNothing, out);
}

void Runner::shape_resting(std::size_t r, const Joints& q, double opening, RobotShape& out) const {
  robot_shape(cell_.robots[r], cell_.grippers[r], plate_from_base_[r], q, opening, kNothing, out);
}

StepMotion Runner::choose_step(const Job& job, const Joints& q0, double opening0, const std::optional<Joints>& park) {
  StepMotion m;
  m.end = q0;
  m.end_opening = opening0;
  const std::size_t r = job.robot;
  std::optional<StepMotion> colliding;
  std::string collision;
  for (std::size_t c = 0; c < job.tcp_candidates.size(); ++c) {
    // A point-to-point move bows out of the straight line between its ends: when it
    // clips what stands, travel higher.
    for (double lift : {0.0, 0.04, 0.08, 0.12}) {
      StepMotion tried = m;
      if (!build(job, c, q0, opening0, lift, park, tried)) break;
      const auto hit = first_collision(job, job.held[c], tried, job.standing, true);
      if (!hit) return tried;
      if (!colliding) {
        colliding = std::move(tried);
        collision = *hit;
      }
    }
  }
  if (colliding) {
    issues_.push_back({job.index, collision});
    return *colliding;
  }
  std::ostringstream why;
  why << cell_.robots[r].name << " cannot reach the " << action_name(job.action) << " of part "
      << (job.parts.empty() ? std::string("?") : job.parts.front()) << " at "
      << where(job.tcp_candidates.empty() ? Eigen::Vector3d(Eigen::Vector3d::Zero())
                                          : Eigen::Vector3d(job.tcp_candidates.front().translation()))
      << " (no inverse kinematics solution within the joint limits above it or on the way down)";
  issues_.push_back({job.index, why.str()});
  return m;
}

bool Runner::build(const Job& job, std::size_t c, const Joints& q0, double opening0, double lift,
                   const std::optional<Joints>& park, StepMotion& m) {
  const std::size_t r = job.robot;
  const bool pick = job.action == StepAction::kPick;
  const double open = job.grip_width + options_.pre_open;
  const Eigen::Isometry3d& contact = job.tcp_candidates[c];
  const std::vector<Box>& held = job.held[c];
  Eigen::Isometry3d above = above_of(job, held, contact);
  above.translation().z() += lift;
  const auto q_above = solve(r, above, q0);
  if (!q_above) return false;
  // The straight move down, solved along the way from the pose above.
  const robot::LinMotion down(above, contact, cell_.motion.lin_speed, cell_.motion.lin_acceleration);
  std::vector<Sample> lin;
  if (!follow_line(job, down, *q_above, lin)) return false;
  m.samples.clear();
  m.candidate = static_cast<int>(c);
  const double before = pick ? open : job.grip_width;
  const double after = pick ? job.grip_width : open;
  // 1. point to point above the contact pose, the jaws pre-positioning meanwhile.
  const robot::PtpMotion ptp(q0, *q_above, velocity_[r], acceleration_[r]);
  double t = 0;
  append_ptp(ptp, opening0, before, t, m.samples);
  m.descend = t;
  // 2. straight down.
  for (Sample s : lin) {
    s.t += t;
    s.opening = before;
    m.samples.push_back(s);
  }
  t += down.duration();
  // 3. the jaws close on the parts (pick) or let them go (place).
  const cell::GripperSpec& g = cell_.grippers[r];
  const double jaws = robot::gripper_duration(after - before, g.speed, g.acceleration, pick ? g.settle : 0.05);
  const int steps = std::max(1, static_cast<int>(std::ceil(jaws / options_.check_period)));
  for (int k = 1; k <= steps; ++k) {
    const double f = static_cast<double>(k) / steps;
    m.samples.push_back(Sample{t + f * jaws, lin.back().q, before + f * (after - before), k == steps});
  }
  t += jaws;
  m.grip = pick ? t : t - jaws;
  // 4. straight up the same way.
  for (auto it = lin.rbegin(); it != lin.rend(); ++it) {
    Sample s = *it;
    s.t = t + down.duration() - it->t;
    s.opening = after;
    m.samples.push_back(s);
  }
  t += down.duration();
  m.end = lin.front().q;
  if (park) {
    append_ptp(robot::PtpMotion(m.end, *park, velocity_[r], acceleration_[r]), after, after, t, m.samples);
    m.end = *park;
  }
  m.duration = t;
  m.end_opening = after;
  m.waypoints = Waypoints{};
  m.waypoints.reached = true;
  m.waypoints.above_q = *q_above;
  m.waypoints.contact_q = lin.back().q;
  m.waypoints.above = above;
  m.waypoints.contact = contact;
  m.waypoints.jaw_seconds = jaws;
  m.waypoints.parks = park.has_value();
  m.waypoints.park_q = park.value_or(Joints{});
  m.waypoints.held = held;
  return true;
}

Eigen::Isometry3d Runner::above_of(const Job& job, const std::vector<Box>& held,
                                   const Eigen::Isometry3d& contact) const {
  const cell::GripperSpec& g = cell_.grippers[job.robot];
  double depth = g.reach_below_tcp();  // how far the moving things reach below the TCP
  for (const Box& b : held) {
    const Box in_plate{contact * b.pose, b.half};
    const double low = in_plate.pose.translation().z() - (in_plate.pose.linear().cwiseAbs() * b.half).z();
    depth = std::max(depth, contact.translation().z() - low);
  }
  // What stands around the contact sets the height. Around a place, all within reach of the
  // housing: the robot leaves it over the work it builds, and a point-to-point move away from
  // lower down clipped the walls beside it. Around a pick, only what stands under the tool's
  // column (its boxes at the contact, `clearance` wider): a brick lying beside a wall is fetched
  // without climbing over the wall. The moves there and away are checked, and travel higher
  // where they clip something.
  const bool pick = job.action == StepAction::kPick;
  std::vector<Eigen::AlignedBox2d> column;
  if (pick) {
    std::vector<Box> tool;
    tool_boxes(g, contact, job.grip_width + options_.pre_open, held, tool);
    const Eigen::Vector2d margin = Eigen::Vector2d::Constant(cell_.motion.clearance);
    for (const Box& b : tool) {
      const Eigen::AlignedBox3d e = bounds(b);
      column.emplace_back(Eigen::Vector2d(e.min().head<2>() - margin), Eigen::Vector2d(e.max().head<2>() + margin));
    }
  }
  double top = 0;
  const Eigen::Vector2d at = contact.translation().head<2>();
  for (const Box& b : job.standing) {
    const Eigen::AlignedBox3d e = bounds(b);
    const Eigen::AlignedBox2d footprint(e.min().head<2>(), e.max().head<2>());
    const bool beside = pick ? std::any_of(column.begin(), column.end(),
                                           [&](const Eigen::AlignedBox2d& c) { return c.intersects(footprint); })
                             : footprint.exteriorDistance(at) <= kAround;
    if (beside) top = std::max(top, e.max().z());
  }
  Eigen::Isometry3d above = contact;
  above.translation().z() =
      std::max(contact.translation().z() + cell_.motion.approach, top + cell_.motion.clearance + depth);
  return above;
}

bool Runner::follow_line(const Job& job, const robot::LinMotion& line, const Joints& start, std::vector<Sample>& out) {
  const std::size_t r = job.robot;
  const double duration = line.duration();
  const int n = std::max(1, static_cast<int>(std::ceil(duration / options_.check_period)));
  Joints q = start;
  out.push_back(Sample{0, q, 0, true});
  for (int k = 1; k <= n; ++k) {
    const double t = duration * k / n;
    const auto next = solve(r, line.at(t), q);
    if (!next) return false;
    const double dt = duration / n;
    for (std::size_t j = 0; j < robot::kJoints; ++j) {
      const double speed = std::abs((*next)[j] - q[j]) / dt;
      if (speed > cell_.robots[r].model.joints[j].max_velocity) {
        if (robot::max_joint_distance(*next, q) > 0.5) return false;  // another branch: not one straight move
        std::ostringstream s;
        s << cell_.robots[r].name << " joint " << j + 1 << " would turn at " << speed << " rad/s on the straight "
          << action_name(job.action) << " move, above its limit " << cell_.robots[r].model.joints[j].max_velocity;
        issues_.push_back({job.index, s.str()});
      }
    }
    q = *next;
    out.push_back(Sample{t, q, 0, k == n});
  }
  return true;
}

void Runner::append_ptp(const robot::PtpMotion& ptp, double from_opening, double to_opening, double& t,
                        std::vector<Sample>& out) const {
  const double duration = ptp.duration();
  const int n = std::max(1, static_cast<int>(std::ceil(duration / options_.check_period)));
  for (int k = 0; k <= n; ++k) {
    const double s = duration * k / n;
    const double f = duration > 0 ? s / duration : 1.0;
    out.push_back(Sample{t + s, ptp.at(s), from_opening + f * (to_opening - from_opening), k == 0 || k == n});
  }
  t += duration;
}

void Runner::occupy(const Job& job, StepMotion& m) const {
  m.shapes.clear();
  if (cell_.robots.size() < 2) return;
  m.shapes.resize(m.samples.size());
  for (std::size_t k = 0; k < m.samples.size(); ++k) shape_at(job, job.robot, m, k, m.shapes[k]);
  shape_after(job, job.robot, m, m.after);
}

std::optional<std::string> Runner::first_collision(const Job& job, const std::vector<Box>& held, const StepMotion& m,
                                                   const std::vector<Box>& obstacles, bool limits) const {
  const std::size_t r = job.robot;
  // Boxes whose bounds (grown by far more than the box test's tolerance) are apart do not
  // overlap: the exact test runs only where they meet.
  constexpr double kSlack = 1e-6;
  std::vector<Eigen::AlignedBox3d> obstacle_bounds;
  obstacle_bounds.reserve(obstacles.size());
  for (const Box& b : obstacles) {
    const Eigen::AlignedBox3d e = bounds(b);
    obstacle_bounds.emplace_back(e.min().array() - kSlack, e.max().array() + kSlack);
  }
  std::vector<Box> moving;
  for (const Sample& s : m.samples) {
    if (limits && !cell_.robots[r].model.within_limits(s.q)) return cell_.robots[r].name + " leaves its joint limits";
    const Eigen::Isometry3d tcp = tcp_of(r, s.q);
    const std::vector<Box>& carried = holding(job, m, s.t) ? held : kNothing;  // the parts move with the jaws
    moving.clear();
    tool_boxes(cell_.grippers[r], tcp, s.opening, carried, moving);
    const std::size_t gripper_count = moving.size() - carried.size();
    for (std::size_t k = 0; k < moving.size(); ++k) {
      const Eigen::AlignedBox3d moving_bound = bounds(moving[k]);
      for (std::size_t o = 0; o < obstacles.size(); ++o) {
        const Box& standing = obstacles[o];
        if (!moving_bound.intersects(obstacle_bounds[o]) || !overlap(moving[k], standing)) continue;
        std::ostringstream why;
        why.precision(2);
        why << std::fixed << "at " << s.t << " s into the step, "
            << (k >= gripper_count             ? "a held part"
                : cell_.grippers[r].top_tool() ? "the top tool"
                : k < 2                        ? "a finger"
                                               : "the gripper body")
            << " of " << cell_.robots[r].name << " hits a standing part at " << where(standing.pose.translation());
        return why.str();
      }
    }
  }
  return std::nullopt;
}

void append_track(Track& track, const StepMotion& m, double start, double period) {
  // Keep motion boundaries, and enough samples in between that none is more than `period` from the last.
  for (std::size_t k = 0; k < m.samples.size(); ++k) {
    const Sample& s = m.samples[k];
    const double t = start + s.t;
    const bool last = k + 1 == m.samples.size();
    const bool needed =
        s.boundary || last || track.t.empty() || start + m.samples[k + 1].t - track.t.back() > period + 1e-9;
    if (!needed) continue;
    if (!track.t.empty() && t <= track.t.back()) {
      track.q.back() = s.q;
      track.opening.back() = s.opening;
      continue;
    }
    track.t.push_back(t);
    track.q.push_back(s.q);
    track.opening.push_back(s.opening);
  }
}

void hold_until(Track& track, double t) {
  if (!track.t.empty() && t > track.t.back()) {
    track.t.push_back(t);
    track.q.push_back(track.q.back());
    track.opening.push_back(track.opening.back());
  }
}

}  // namespace fabplan::exec::detail
