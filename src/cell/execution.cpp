#include "cell/execution.hpp"

#include <algorithm>
#include <cmath>
#include <optional>
#include <sstream>
#include <tuple>

#include "robot/motion.hpp"

namespace fabplan::cell {
namespace {

using robot::Joints;

struct Sample {
  double t = 0;  // from the start of the step
  Joints q{};
  double opening = 0;
  bool boundary = false;  // first or last sample of a motion
};

struct StepMotion {
  std::vector<Sample> samples;
  double duration = 0;
  double grip = 0;  // from the start of the step
  Joints end{};
  double end_opening = 0;
  int candidate = -1;  // chosen contact pose, -1 when the step could not run
  Waypoints waypoints;
  Eigen::AlignedBox2d zone;
  double zone_until = 0;  // from the start of the step: when the robot has left its zone (before parking)
};

std::string where(const Eigen::Vector3d& p) {
  std::ostringstream s;
  s.precision(3);
  s << std::fixed << "(" << p.x() << ", " << p.y() << ", " << p.z() << ") m in the plate frame";
  return s.str();
}

class Runner {
 public:
  Runner(const CellDescription& cell, const Eigen::Isometry3d& cell_from_plate, const ExecutionOptions& options,
         std::vector<Issue>& issues)
      : cell_(cell), options_(options), issues_(issues) {
    for (const RobotSpec& r : cell.robots) {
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

  // Flange pose in the robot's base frame for a TCP pose in the plate frame.
  [[nodiscard]] Eigen::Isometry3d flange_for(std::size_t r, const Eigen::Isometry3d& tcp) const {
    return plate_from_base_[r].inverse() * tcp * cell_.grippers[r].tcp().inverse();
  }
  [[nodiscard]] Eigen::Isometry3d tcp_of(std::size_t r, const Joints& q) const {
    return plate_from_base_[r] * robot::forward(cell_.robots[r].model, q) * cell_.grippers[r].tcp();
  }
  [[nodiscard]] std::optional<Joints> solve(std::size_t r, const Eigen::Isometry3d& tcp, const Joints& near) const {
    robot::IkSolutions s;
    robot::inverse(cell_.robots[r].model, flange_for(r, tcp), s);
    return robot::closest(s, near);
  }

  // The motions of a job from q0: the first contact candidate that is reachable and free of
  // collisions, else the first reachable one with its collision reported.
  // With `park`, the step ends back at the robot's home, clear of the plate for the other robots.
  [[nodiscard]] StepMotion plan_step(const Job& job, const Joints& q0, double opening0, bool park) {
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
        const auto hit = first_collision(job, job.held[c], tried.samples);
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
    why << cell_.robots[r].name << " cannot reach the " << job.action << " of part "
        << (job.parts.empty() ? std::string("?") : job.parts.front()) << " at "
        << where(job.tcp_candidates.empty() ? Eigen::Vector3d(Eigen::Vector3d::Zero())
                                            : Eigen::Vector3d(job.tcp_candidates.front().translation()))
        << " (no inverse kinematics solution within the joint limits above it or on the way down)";
    issues_.push_back({job.index, why.str()});
    return m;
  }

  // The motions of a job through contact candidate c, travelling `lift` higher than needed.
  bool build(const Job& job, std::size_t c, const Joints& q0, double opening0, double lift, bool park, StepMotion& m) {
    const std::size_t r = job.robot;
    const bool pick = job.action == "pick";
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
    // 2. straight down.
    for (Sample s : lin) {
      s.t += t;
      s.opening = before;
      m.samples.push_back(s);
    }
    t += down.duration();
    // 3. the jaws close on the parts (pick) or let them go (place).
    const GripperSpec& g = cell_.grippers[r];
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
    m.zone_until = t;
    if (park) {
      append_ptp(robot::PtpMotion(m.end, cell_.robots[r].home, velocity_[r], acceleration_[r]), after, after, t,
                 m.samples);
      m.end = cell_.robots[r].home;
    }
    m.duration = t;
    m.end_opening = after;
    m.zone = zone_of(job, held, contact, std::max(before, after));
    m.waypoints = Waypoints{true, *q_above, lin.back().q, above, contact, jaws};
    return true;
  }

  [[nodiscard]] StepMotion home(std::size_t r, const Joints& q0, double opening) const {
    StepMotion m;
    const robot::PtpMotion ptp(q0, cell_.robots[r].home, velocity_[r], acceleration_[r]);
    double t = 0;
    append_ptp(ptp, opening, opening, t, m.samples);
    m.duration = t;
    m.end = cell_.robots[r].home;
    m.end_opening = opening;
    return m;
  }

 private:
  // The pose above a contact pose: at least `approach` higher, and with the fingers and held parts
  // `clearance` above everything standing, so that the point-to-point moves between such poses
  // pass over the work.
  [[nodiscard]] Eigen::Isometry3d above_of(const Job& job, const std::vector<Box>& held,
                                           const Eigen::Isometry3d& contact) const {
    const GripperSpec& g = cell_.grippers[job.robot];
    double depth = g.fingers.grip_depth;  // how far the moving things reach below the TCP
    for (const Box& b : held) {
      const Box in_plate{contact * b.pose, b.half};
      const double low = in_plate.pose.translation().z() - (in_plate.pose.linear().cwiseAbs() * b.half).z();
      depth = std::max(depth, contact.translation().z() - low);
    }
    double top = 0;
    for (const Box& b : job.standing) {
      top = std::max(top, b.pose.translation().z() + (b.pose.linear().cwiseAbs() * b.half).z());
    }
    Eigen::Isometry3d above = contact;
    above.translation().z() =
        std::max(contact.translation().z() + cell_.motion.approach, top + cell_.motion.clearance + depth);
    return above;
  }

  bool follow_line(const Job& job, const robot::LinMotion& line, const Joints& start, std::vector<Sample>& out) {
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
            << job.action << " move, above its limit " << cell_.robots[r].model.joints[j].max_velocity;
          issues_.push_back({job.index, s.str()});
        }
      }
      q = *next;
      out.push_back(Sample{t, q, 0, k == n});
    }
    return true;
  }

  void append_ptp(const robot::PtpMotion& ptp, double from_opening, double to_opening, double& t,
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

  [[nodiscard]] Eigen::AlignedBox2d zone_of(const Job& job, const std::vector<Box>& held,
                                            const Eigen::Isometry3d& contact, double opening) const {
    std::vector<Box> boxes;
    gripper_boxes(cell_.grippers[job.robot], contact, opening, boxes);
    for (const Box& b : held) boxes.push_back(Box{contact * b.pose, b.half});
    Eigen::AlignedBox2d zone;
    for (const Box& b : boxes) {
      const Eigen::Vector2d e = (b.pose.linear().cwiseAbs() * b.half).head<2>();
      zone.extend(b.pose.translation().head<2>() - e);
      zone.extend(b.pose.translation().head<2>() + e);
    }
    return zone;
  }

  // What the first sample that leaves the joint limits or hits a standing part does, if any.
  [[nodiscard]] std::optional<std::string> first_collision(const Job& job, const std::vector<Box>& held,
                                                           const std::vector<Sample>& samples) const {
    const std::size_t r = job.robot;
    std::vector<Box> moving;
    for (const Sample& s : samples) {
      if (!cell_.robots[r].model.within_limits(s.q)) return cell_.robots[r].name + " leaves its joint limits";
      const Eigen::Isometry3d tcp = tcp_of(r, s.q);
      moving.clear();
      gripper_boxes(cell_.grippers[r], tcp, s.opening, moving);
      const std::size_t gripper_count = moving.size();
      for (const Box& b : held) moving.push_back(Box{tcp * b.pose, b.half});
      for (std::size_t k = 0; k < moving.size(); ++k) {
        for (const Box& standing : job.standing) {
          if (!overlap(moving[k], standing)) continue;
          std::ostringstream why;
          why.precision(2);
          why << std::fixed << "at " << s.t << " s into the step, "
              << (k < gripper_count ? (k < 2 ? "a finger" : "the gripper body") : "a held part") << " of "
              << cell_.robots[r].name << " hits a standing part at " << where(standing.pose.translation());
          return why.str();
        }
      }
    }
    return std::nullopt;
  }

  const CellDescription& cell_;
  const ExecutionOptions& options_;
  std::vector<Issue>& issues_;
  std::vector<Eigen::Isometry3d> plate_from_base_;
  std::vector<Joints> velocity_;
  std::vector<Joints> acceleration_;
};

constexpr double kStartOpening = 0.05;  // m, the jaws at the start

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

void gripper_boxes(const GripperSpec& g, const Eigen::Isometry3d& tcp, double opening, std::vector<Box>& out) {
  // TCP frame: x along the jaws, z out of the flange (down onto the work).
  const FingerSpec& f = g.fingers;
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

Execution execute(const CellDescription& cell, const Eigen::Isometry3d& cell_from_plate, const std::vector<Job>& jobs,
                  const ExecutionOptions& options) {
  Execution out;
  Runner runner(cell, cell_from_plate, options, out.issues);
  const std::size_t robots = cell.robots.size();
  std::vector<Joints> q(robots);
  std::vector<double> opening(robots, kStartOpening);
  for (std::size_t r = 0; r < robots; ++r) q[r] = cell.robots[r].home;
  std::vector<StepMotion> motions;
  motions.reserve(jobs.size());
  out.robot_of.resize(jobs.size());

  // In parallel: a step starts when its robot is free and every earlier step of
  // another robot whose zone of the plate overlaps its own has ended (this also
  // keeps a brick after what it stands on). With reassignment, a pick (and the
  // place of what it lifts) goes to the free robot that would finish it first.
  std::vector<double> free(robots, 0.0);
  std::vector<char> holding(robots, 0);
  auto earliest = [&](std::size_t k, std::size_t r, const StepMotion& m) {
    double start = free[r];
    for (std::size_t u = 0; u < k; ++u) {
      if (out.robot_of[u] == r || motions[u].candidate < 0 || m.candidate < 0) continue;
      if (motions[u].zone.intersects(m.zone)) start = std::max(start, out.parallel[u].start + motions[u].zone_until);
    }
    return start;
  };
  for (std::size_t k = 0; k < jobs.size(); ++k) {
    Job job = jobs[k];
    std::vector<std::size_t> choices;
    if (job.pick_job >= 0) {
      choices.push_back(out.robot_of[static_cast<std::size_t>(job.pick_job)]);
    } else if (options.reassign && job.action == "pick") {
      for (std::size_t r = 0; r < robots; ++r) {
        if (!holding[r]) choices.push_back(r);
      }
    }
    if (choices.empty()) choices.push_back(job.robot);
    std::optional<StepMotion> best;
    std::vector<Issue> best_issues;
    double best_start = 0;
    std::size_t best_robot = 0;
    for (std::size_t r : choices) {
      const std::size_t mark = out.issues.size();
      job.robot = r;
      // With several robots, a robot that has let go of its parts leaves the plate to the others.
      StepMotion m = runner.plan_step(job, q[r], opening[r], robots > 1 && job.action == "place");
      std::vector<Issue> issues(out.issues.begin() + static_cast<std::ptrdiff_t>(mark), out.issues.end());
      out.issues.resize(mark);
      const double start = earliest(k, r, m);
      // Reached before not reached, then clean before colliding, then the earliest end.
      auto rank = [](const StepMotion& s, const std::vector<Issue>& i, double begin) {
        return std::tuple(s.candidate < 0, !i.empty(), begin + s.duration);
      };
      if (!best || rank(m, issues, start) < rank(*best, best_issues, best_start)) {
        best = std::move(m);
        best_issues = std::move(issues);
        best_start = start;
        best_robot = r;
      }
    }
    out.issues.insert(out.issues.end(), best_issues.begin(), best_issues.end());
    const std::size_t r = best_robot;
    out.robot_of[k] = r;
    q[r] = best->end;
    opening[r] = best->end_opening;
    holding[r] = job.action == "pick" ? 1 : 0;
    out.parallel.push_back(
        {job.index, job.action, r, job.parts, best_start, best_start + best->grip, best_start + best->duration});
    free[r] = best_start + best->duration;
    out.waypoints.push_back(best->waypoints);
    motions.push_back(std::move(*best));
  }
  std::vector<StepMotion> homes;
  for (std::size_t r = 0; r < robots; ++r) homes.push_back(runner.home(r, q[r], opening[r]));
  out.makespan = 0;
  for (std::size_t r = 0; r < robots; ++r) out.makespan = std::max(out.makespan, free[r] + homes[r].duration);

  // One after the other.
  double t = 0;
  for (std::size_t k = 0; k < jobs.size(); ++k) {
    const Job& j = jobs[k];
    out.sequential.push_back(
        {j.index, j.action, out.robot_of[k], j.parts, t, t + motions[k].grip, t + motions[k].duration});
    t += motions[k].duration;
  }
  double home_time = 0;
  for (const StepMotion& h : homes) home_time = std::max(home_time, h.duration);
  out.cycle_time = t + home_time;

  // Tracks along the parallel schedule, each robot waiting in place between its steps.
  for (std::size_t r = 0; r < robots; ++r) {
    Track track;
    track.robot = r;
    track.t.push_back(0);
    track.q.push_back(cell.robots[r].home);
    track.opening.push_back(kStartOpening);
    for (std::size_t k = 0; k < jobs.size(); ++k) {
      if (out.robot_of[k] != r) continue;
      hold_until(track, out.parallel[k].start);
      append_track(track, motions[k], out.parallel[k].start, options.sample_period);
    }
    append_track(track, homes[r], free[r], options.sample_period);
    hold_until(track, out.makespan);
    out.tracks.push_back(std::move(track));
  }
  return out;
}

}  // namespace fabplan::cell
