#include "cell/execution.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <sstream>
#include <tuple>

#include "robot/motion.hpp"

namespace fabplan::cell {
namespace {

using robot::Joints;

constexpr double kStartOpening = 0.05;  // m, the jaws at the start
const std::vector<Box> kNothing;
constexpr double kAround = 0.12;       // m around a contact whose standing parts set the height above it
constexpr double kClearance = 0.01;    // m that two robots keep between their shapes
constexpr double kRetry = 0.05;        // s between the start times tried for a step that would clash
constexpr std::size_t kLookahead = 4;  // units of the plan weighed at once for the parallel schedule
constexpr double kGiveUp = 30;         // s of waiting after which a clash is reported instead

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
  double descend = 0;                      // from the start of the step: the straight move down begins
  std::vector<Eigen::AlignedBox3d> bound;  // per sample, with several robots: around the robot's shape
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
    StepMotion m = choose_step(job, q0, opening0, park);
    if (m.candidate >= 0) occupy(job, m);
    return m;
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

  // The robot's shape at sample k of a step's motion, with the parts while it holds them.
  void shape_at(const Job& job, std::size_t r, const StepMotion& m, std::size_t k, RobotShape& out) const {
    const Sample& s = m.samples[k];
    const bool held = m.candidate >= 0 && (job.action == "pick" ? s.t >= m.grip : s.t < m.grip);
    robot_shape(cell_.robots[r], cell_.grippers[r], plate_from_base_[r], s.q, s.opening,
                held ? job.held[static_cast<std::size_t>(m.candidate)] : kNothing, out);
  }
  // The robot's shape where a step leaves it, holding what a pick lifted.
  void shape_after(const Job& job, std::size_t r, const StepMotion& m, RobotShape& out) const {
    const bool held = m.candidate >= 0 && job.action == "pick";
    robot_shape(cell_.robots[r], cell_.grippers[r], plate_from_base_[r], m.end, m.end_opening,
                held ? job.held[static_cast<std::size_t>(m.candidate)] : kNothing, out);
  }
  void shape_resting(std::size_t r, const Joints& q, double opening, RobotShape& out) const {
    robot_shape(cell_.robots[r], cell_.grippers[r], plate_from_base_[r], q, opening, kNothing, out);
  }
  [[nodiscard]] const Joints& home_of(std::size_t r) const { return cell_.robots[r].home; }

 private:
  [[nodiscard]] StepMotion choose_step(const Job& job, const Joints& q0, double opening0, bool park) {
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
        const auto hit = first_collision(job, job.held[c], tried.samples, job.standing, true);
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
    m.descend = t;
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
    if (park) {
      append_ptp(robot::PtpMotion(m.end, cell_.robots[r].home, velocity_[r], acceleration_[r]), after, after, t,
                 m.samples);
      m.end = cell_.robots[r].home;
    }
    m.duration = t;
    m.end_opening = after;
    m.waypoints = Waypoints{true, *q_above, lin.back().q, above, contact, jaws, park};
    return true;
  }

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
    // What stands around the contact, within reach of the housing; the moves there from
    // farther away are checked and travel higher where they clip something.
    double top = 0;
    const Eigen::Vector2d at = contact.translation().head<2>();
    for (const Box& b : job.standing) {
      const Eigen::AlignedBox3d e = bounds(b);
      const Eigen::AlignedBox2d footprint(e.min().head<2>(), e.max().head<2>());
      if (footprint.exteriorDistance(at) <= kAround) top = std::max(top, e.max().z());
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

  // With several robots, the bounds of the robot's shape along the motion.
  void occupy(const Job& job, StepMotion& m) const {
    m.bound.clear();
    if (cell_.robots.size() < 2) return;
    RobotShape shape;
    for (std::size_t k = 0; k < m.samples.size(); ++k) {
      shape_at(job, job.robot, m, k, shape);
      m.bound.push_back(shape.bound);
    }
  }

  // What the first sample that leaves the joint limits or hits a standing part does, if any.
  [[nodiscard]] std::optional<std::string> first_collision(const Job& job, const std::vector<Box>& held,
                                                           const std::vector<Sample>& samples,
                                                           const std::vector<Box>& obstacles, bool limits) const {
    const std::size_t r = job.robot;
    std::vector<Box> moving;
    for (const Sample& s : samples) {
      if (limits && !cell_.robots[r].model.within_limits(s.q)) return cell_.robots[r].name + " leaves its joint limits";
      const Eigen::Isometry3d tcp = tcp_of(r, s.q);
      moving.clear();
      gripper_boxes(cell_.grippers[r], tcp, s.opening, moving);
      const std::size_t gripper_count = moving.size();
      for (const Box& b : held) moving.push_back(Box{tcp * b.pose, b.half});
      for (std::size_t k = 0; k < moving.size(); ++k) {
        for (const Box& standing : obstacles) {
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

// Where every robot is at any time of the parallel schedule built so far (resting at the end
// pose of its latest step until its next one), and whether a new step keeps clear of the others.
class Clearance {
 public:
  Clearance(const Runner& runner, const CellDescription& cell, const std::vector<Job>& jobs,
            const std::vector<StepMotion>& motions)
      : runner_(runner), jobs_(jobs), motions_(motions), steps_(cell.robots.size()) {
    for (std::size_t r = 0; r < cell.robots.size(); ++r) {
      RobotShape shape;
      runner_.shape_resting(r, cell.robots[r].home, kStartOpening, shape);
      start_bound_.push_back(shape.bound);
    }
  }

  // Job `job` (its motion already in `motions`) runs on robot r from `start`.
  void add(std::size_t job, std::size_t r, double start) {
    RobotShape shape;
    runner_.shape_after(jobs_[job], r, motions_[job], shape);
    steps_[r].push_back({start, job, shape.bound});
  }

  // The first time into the motion (or after it, where the robot then rests) at which robot r
  // running `m` from `start` would come closer than kClearance to another robot.
  [[nodiscard]] std::optional<double> clash(std::size_t r, const StepMotion& m, const std::vector<RobotShape>& shapes,
                                            const RobotShape& after, double start) const {
    RobotShape other;
    for (std::size_t k = 0; k < m.samples.size(); ++k) {
      const double t = start + m.samples[k].t;
      for (std::size_t o = 0; o < steps_.size(); ++o) {
        if (o != r && near(shapes[k].bound, bound_at(o, t)) && touch(shapes[k], shape_at(o, t, other), kClearance))
          return m.samples[k].t;
      }
    }
    // Resting after the motion, against what the others were scheduled to do meanwhile.
    const double end = start + m.duration;
    for (std::size_t o = 0; o < steps_.size(); ++o) {
      if (o == r) continue;
      // A robot's steps follow one another: skip those over by then.
      const auto running = std::partition_point(
          steps_[o].begin(), steps_[o].end(), [&](const Step& s) { return s.start + motions_[s.job].duration <= end; });
      for (auto it = running; it != steps_[o].end(); ++it) {
        const Step& s = *it;
        const StepMotion& om = motions_[s.job];
        for (std::size_t k = 0; k < om.samples.size(); ++k) {
          if (s.start + om.samples[k].t < end || !near(after.bound, om.bound[k])) continue;
          runner_.shape_at(jobs_[s.job], o, om, k, other);
          if (touch(after, other, kClearance)) return s.start + om.samples[k].t - start;
        }
      }
    }
    return std::nullopt;
  }

 private:
  struct Step {
    double start = 0;
    std::size_t job = 0;
    Eigen::AlignedBox3d rest_bound;  // around the robot where the step leaves it
  };

  static bool near(const Eigen::AlignedBox3d& a, const Eigen::AlignedBox3d& b) {
    const Eigen::Vector3d m = Eigen::Vector3d::Constant(kClearance);
    return Eigen::AlignedBox3d(a.min() - m, a.max() + m).intersects(b);
  }

  // Robot o's latest step begun by time t, if any, and the sample of its motion at t (size() once it is over).
  [[nodiscard]] std::optional<std::pair<const Step*, std::size_t>> at(std::size_t o, double t) const {
    const auto& mine = steps_[o];
    const auto it =
        std::upper_bound(mine.begin(), mine.end(), t, [](double time, const Step& s) { return time < s.start; });
    if (it == mine.begin()) return std::nullopt;
    const Step& s = *std::prev(it);
    const auto& samples = motions_[s.job].samples;
    const double tau = t - s.start;
    if (tau >= motions_[s.job].duration) return std::pair(&s, samples.size());
    const auto k =
        std::upper_bound(samples.begin(), samples.end(), tau, [](double time, const Sample& x) { return time < x.t; });
    return std::pair(&s, static_cast<std::size_t>(std::max<std::ptrdiff_t>(0, k - samples.begin() - 1)));
  }

  [[nodiscard]] Eigen::AlignedBox3d bound_at(std::size_t o, double t) const {
    const auto a = at(o, t);
    if (!a) return start_bound_[o];
    const StepMotion& m = motions_[a->first->job];
    return a->second < m.samples.size() ? m.bound[a->second] : a->first->rest_bound;
  }

  const RobotShape& shape_at(std::size_t o, double t, RobotShape& out) const {
    const auto a = at(o, t);
    if (!a) {
      runner_.shape_resting(o, runner_.home_of(o), kStartOpening, out);
    } else {
      const std::size_t job = a->first->job;
      const StepMotion& m = motions_[job];
      if (a->second < m.samples.size()) {
        runner_.shape_at(jobs_[job], o, m, a->second, out);
      } else {
        runner_.shape_after(jobs_[job], o, m, out);
      }
    }
    return out;
  }
  const Runner& runner_;
  const std::vector<Job>& jobs_;
  const std::vector<StepMotion>& motions_;  // per job
  std::vector<std::vector<Step>> steps_;    // per robot, in time order
  std::vector<Eigen::AlignedBox3d> start_bound_;
};

}  // namespace

Execution execute(const CellDescription& cell, const Eigen::Isometry3d& cell_from_plate, const std::vector<Job>& jobs,
                  const ExecutionOptions& options) {
  Execution out;
  Runner runner(cell, cell_from_plate, options, out.issues);
  const std::size_t robots = cell.robots.size();
  std::vector<Joints> q(robots);
  std::vector<double> opening(robots, kStartOpening);
  for (std::size_t r = 0; r < robots; ++r) q[r] = cell.robots[r].home;
  std::vector<StepMotion> motions;
  out.robot_of.resize(jobs.size());

  // In parallel. Steps go into the schedule one unit at a time (a pick with the place of what it
  // lifts, or a step alone): of the next kLookahead units in plan order, the one that ends first,
  // among those that commute with the earlier ones still waiting (see `conflict`) and whose
  // motions clear what then really stands. A step starts when its robot is free, once the
  // contacts of the scheduled steps it does not commute with are done (so a brick goes in after
  // what it stands on), at the first time, tried in kRetry steps, from which its robot keeps
  // kClearance from the others along its motion and after.
  motions.resize(jobs.size());
  out.parallel.resize(jobs.size());
  out.waypoints.resize(jobs.size());
  Clearance clearance(runner, cell, jobs, motions);
  // The units.
  struct Unit {
    std::size_t first = 0, count = 1;
  };
  auto place_follows = [&](std::size_t k) {
    return k + 1 < jobs.size() && jobs[k + 1].pick_job == static_cast<int>(k);
  };
  std::vector<Unit> units;
  for (std::size_t k = 0; k < jobs.size(); ++k) {
    const bool paired = place_follows(k);
    units.push_back({k, paired ? 2u : 1u});
    k += paired ? 1 : 0;
  }
  // Two steps commute unless one's tool, on its way down to the contact and at it, meets the
  // other's parts, or their parts stand one above the other.
  std::vector<std::vector<Eigen::AlignedBox3d>> sweep(jobs.size());  // tool boxes at contact, up to the sky
  std::vector<std::vector<Eigen::AlignedBox3d>> parts(jobs.size());  // the parts it lifts or sets down
  std::vector<std::vector<Box>> parts_at_contact(jobs.size());
  // Job k's parts (in P) where contact candidate c has them.
  auto at_contact = [&](std::size_t k, std::size_t c, std::vector<Box>& out_boxes) {
    for (const Box& b : jobs[k].held[c]) out_boxes.push_back(Box{jobs[k].tcp_candidates[c] * b.pose, b.half});
  };
  for (std::size_t k = 0; k < jobs.size(); ++k) {
    const Job& job = jobs[k];
    for (std::size_t c = 0; c < job.tcp_candidates.size(); ++c) {
      std::vector<Box> tool;
      gripper_boxes(cell.grippers[job.robot], job.tcp_candidates[c], job.grip_width + options.pre_open, tool);
      at_contact(k, c, tool);
      for (const Box& b : tool) {
        Eigen::AlignedBox3d e = bounds(b);
        e.max().z() = std::numeric_limits<double>::infinity();
        sweep[k].push_back(e);
      }
    }
    if (job.tcp_candidates.empty()) continue;
    at_contact(k, 0, parts_at_contact[k]);
    for (const Box& b : parts_at_contact[k]) parts[k].push_back(bounds(b));
  }
  auto meet = [](const std::vector<Eigen::AlignedBox3d>& a, const std::vector<Eigen::AlignedBox3d>& b, bool column) {
    for (const auto& x : a) {
      for (const auto& y : b) {
        if (column ? Eigen::AlignedBox2d(x.min().head<2>(), x.max().head<2>())
                         .intersects(Eigen::AlignedBox2d(y.min().head<2>(), y.max().head<2>()))
                   : x.intersects(y))
          return true;
      }
    }
    return false;
  };
  auto conflict = [&](std::size_t a, std::size_t b) {
    return meet(sweep[a], parts[b], false) || meet(sweep[b], parts[a], false) || meet(parts[a], parts[b], true);
  };
  auto depends = [&](const Unit& later, const Unit& earlier) {
    for (std::size_t b = later.first; b < later.first + later.count; ++b) {
      for (std::size_t a = earlier.first; a < earlier.first + earlier.count; ++a) {
        if (jobs[b].pick_job == static_cast<int>(a) || conflict(a, b)) return true;
      }
    }
    return false;
  };
  std::vector<double> free(robots, 0.0);
  std::vector<char> holding(robots, 0);
  std::vector<char> done(jobs.size(), 0);
  struct Attempt {
    StepMotion motion;
    std::vector<Issue> issues;
    std::vector<RobotShape> shapes;  // per sample, with several robots
    RobotShape after;
    double start = 0;
  };
  auto attempt = [&](std::size_t k, std::size_t r, const Joints& q0, double opening0, const std::vector<Box>& extra) {
    Job on = jobs[k];
    on.robot = r;
    on.standing.insert(on.standing.end(), extra.begin(), extra.end());
    const std::size_t mark = out.issues.size();
    // With several robots, a robot that has let go of its parts, or that holds them for a later
    // step, leaves the plate to the others.
    const bool holds_on = on.action == "pick" && !place_follows(k);
    Attempt a{runner.plan_step(on, q0, opening0, robots > 1 && (on.action == "place" || holds_on)), {}, {}, {}, 0};
    a.issues.assign(out.issues.begin() + static_cast<std::ptrdiff_t>(mark), out.issues.end());
    out.issues.resize(mark);
    if (robots > 1 && a.motion.candidate >= 0) {
      a.shapes.resize(a.motion.samples.size());
      for (std::size_t s = 0; s < a.shapes.size(); ++s) runner.shape_at(on, r, a.motion, s, a.shapes[s]);
      runner.shape_after(on, r, a.motion, a.after);
    }
    return a;
  };
  // The earliest start from `from` that keeps the contact order and the clearance.
  auto earliest = [&](std::size_t k, std::size_t r, Attempt& a, double from) {
    const StepMotion& m = a.motion;
    if (m.candidate < 0 || robots < 2) return from;
    for (std::size_t u = 0; u < jobs.size(); ++u) {
      if (done[u] && out.robot_of[u] != r && motions[u].candidate >= 0 && conflict(u, k))
        from = std::max(from, out.parallel[u].grip - m.descend);
    }
    for (double start = from; start <= from + kGiveUp; start += kRetry) {
      if (!clearance.clash(r, m, a.shapes, a.after, start)) return start;
    }
    std::ostringstream why;
    why << cell.robots[r].name << " would wait more than " << kGiveUp << " s for the other robots to clear its way";
    a.issues.push_back({jobs[k].index, why.str()});
    return from;
  };
  auto commit = [&](std::size_t k, std::size_t r, Attempt& a) {
    const Job& job = jobs[k];
    out.issues.insert(out.issues.end(), a.issues.begin(), a.issues.end());
    out.robot_of[k] = r;
    q[r] = a.motion.end;
    opening[r] = a.motion.end_opening;
    holding[r] = job.action == "pick" ? 1 : 0;
    out.parallel[k] = {
        job.index, job.action, r, job.parts, a.start, a.start + a.motion.grip, a.start + a.motion.duration};
    free[r] = a.start + a.motion.duration;
    out.waypoints[k] = a.motion.waypoints;
    motions[k] = std::move(a.motion);
    done[k] = 1;
    out.order.push_back(k);
    clearance.add(k, r, a.start);
  };

  // What stands when a unit runs out of plan order, beyond what the plan had standing: parts set
  // down by later steps already scheduled, parts not yet lifted by earlier steps still waiting.
  auto out_of_order = [&](const Unit& u) {
    std::vector<Box> extra;
    for (std::size_t k = 0; k < jobs.size(); ++k) {
      const bool later_done = k > u.first && done[k] && jobs[k].action == "place";
      const bool earlier_waiting = k < u.first && !done[k] && jobs[k].action == "pick";
      if (!later_done && !earlier_waiting) continue;
      if (later_done && motions[k].candidate >= 0) {
        at_contact(k, static_cast<std::size_t>(motions[k].candidate), extra);
      } else if (earlier_waiting) {
        extra.insert(extra.end(), parts_at_contact[k].begin(), parts_at_contact[k].end());
      }
    }
    return extra;
  };
  struct Option {
    std::size_t unit = 0, robot = 0;
    Attempt first;
    std::optional<Attempt> second;
  };
  std::vector<std::size_t> pending(units.size());
  for (std::size_t u = 0; u < units.size(); ++u) pending[u] = u;
  const std::size_t lookahead = robots > 1 ? kLookahead : 1;
  while (!pending.empty()) {
    std::optional<Option> best;
    // Reached before not reached, then clean before colliding, then the earliest end.
    auto rank = [](const Option& o) {
      const Attempt& end = o.second ? *o.second : o.first;
      return std::tuple(o.first.motion.candidate < 0 || (o.second && o.second->motion.candidate < 0),
                        !o.first.issues.empty() || (o.second && !o.second->issues.empty()),
                        end.start + end.motion.duration);
    };
    for (std::size_t i = 0; i < std::min(lookahead, pending.size()); ++i) {
      const Unit& unit = units[pending[i]];
      bool ready = true;
      for (std::size_t j = 0; j < i && ready; ++j) ready = !depends(unit, units[pending[j]]);
      if (!ready) continue;
      const Job& job = jobs[unit.first];
      std::vector<std::size_t> choices;
      if (job.pick_job >= 0) {
        choices.push_back(out.robot_of[static_cast<std::size_t>(job.pick_job)]);
      } else if (options.reassign && job.action == "pick") {
        for (std::size_t r = 0; r < robots; ++r) {
          if (!holding[r]) choices.push_back(r);
        }
      } else if (job.action == "place" || !holding[job.robot]) {
        choices.push_back(job.robot);
      }
      if (choices.empty() && i > 0) continue;
      if (choices.empty()) choices.push_back(job.robot);
      const std::vector<Box> extra = out_of_order(unit);
      for (std::size_t r : choices) {
        Option o{pending[i], r, attempt(unit.first, r, q[r], opening[r], extra), std::nullopt};
        if (unit.count == 2)
          o.second = attempt(unit.first + 1, r, o.first.motion.end, o.first.motion.end_opening, extra);
        // Out of the plan's order only where the motions stay clean.
        if (i > 0 && (!o.first.issues.empty() || (o.second && !o.second->issues.empty()))) continue;
        o.first.start = earliest(unit.first, r, o.first, free[r]);
        if (o.second) o.second->start = earliest(unit.first + 1, r, *o.second, o.first.start + o.first.motion.duration);
        if (!best || rank(o) < rank(*best)) best = std::move(o);
      }
    }
    const Unit& unit = units[best->unit];
    commit(unit.first, best->robot, best->first);
    if (best->second) commit(unit.first + 1, best->robot, *best->second);
    pending.erase(std::find(pending.begin(), pending.end(), best->unit));
  }
  // Execution order: by start time. Steps that do not commute keep their order.
  std::stable_sort(out.order.begin(), out.order.end(),
                   [&](std::size_t a, std::size_t b) { return out.parallel[a].start < out.parallel[b].start; });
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
    for (std::size_t k : out.order) {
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
