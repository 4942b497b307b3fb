#pragma once
// Internal to the execution of a plan (exec/scheduler.cpp, with exec/clearance.cpp): the
// motions of one step, sampled, and the Runner that plans them for a job and gives the robot's
// shape along them.

#include <Eigen/Geometry>
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "fabplan/cell/cell_file.hpp"
#include "fabplan/exec/collision_boxes.hpp"
#include "fabplan/exec/schedule_types.hpp"
#include "fabplan/robot/kinematics.hpp"
#include "fabplan/robot/motion.hpp"

namespace fabplan::exec::detail {

using robot::Joints;

constexpr double kStartOpening = 0.05;  // m, the jaws at the start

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
  double descend = 0;  // from the start of the step: the straight move down begins
  // With several robots: the robot's shape per sample (holding what it holds then), and where
  // the step leaves it; the schedule checks every later step against them.
  std::vector<RobotShape> shapes;
  RobotShape after;
};

class Runner {
 public:
  Runner(const cell::CellDescription& cell, const Eigen::Isometry3d& cell_from_plate, const ExecutionOptions& options,
         std::vector<Issue>& issues);

  // Flange pose in the robot's base frame for a TCP pose in the plate frame.
  [[nodiscard]] Eigen::Isometry3d flange_for(std::size_t r, const Eigen::Isometry3d& tcp) const;
  [[nodiscard]] Eigen::Isometry3d tcp_of(std::size_t r, const Joints& q) const;
  [[nodiscard]] std::optional<Joints> solve(std::size_t r, const Eigen::Isometry3d& tcp, const Joints& near) const;

  // The motions of a job from q0: the first contact candidate that is reachable and free of
  // collisions, else the first reachable one with its collision reported.
  // With `park`, the step ends there (home, or aside_of), clear of the plate for the other robots.
  [[nodiscard]] StepMotion plan_step(const Job& job, const Joints& q0, double opening0,
                                     const std::optional<Joints>& park);

  [[nodiscard]] StepMotion home(std::size_t r, const Joints& q0, double opening) const;

  // The robot's shape at sample k of a step's motion, with the parts while it holds them.
  void shape_at(const Job& job, std::size_t r, const StepMotion& m, std::size_t k, RobotShape& out) const;
  // The robot's shape where a step leaves it, holding what a pick lifted.
  void shape_after(const Job& job, std::size_t r, const StepMotion& m, RobotShape& out) const;
  void shape_resting(std::size_t r, const Joints& q, double opening, RobotShape& out) const;
  [[nodiscard]] const Joints& home_of(std::size_t r) const { return cell_.robots[r].home; }
  // Where robot r waits while it holds parts for a later step: its home turned a quarter turn
  // about the first axis, away over its side (the home itself when the limits forbid both turns).
  // Its home is at the plate's edge in the built-in cell, where a held brick would hang over the
  // other robots' work for as long as it waits.
  [[nodiscard]] Joints aside_of(std::size_t r) const;
  // Robot r's joints above the first contact pose of a job (where its motion goes down), if it reaches there.
  [[nodiscard]] std::optional<Joints> above_contact(const Job& job, std::size_t r, const Joints& near) const;

 private:
  [[nodiscard]] StepMotion choose_step(const Job& job, const Joints& q0, double opening0,
                                       const std::optional<Joints>& park);

  // The motions of a job through contact candidate c, travelling `lift` higher than needed.
  bool build(const Job& job, std::size_t c, const Joints& q0, double opening0, double lift,
             const std::optional<Joints>& park, StepMotion& m);

  // The pose above a contact pose: at least `approach` higher, and with the fingers and held parts
  // `clearance` above everything standing, so that the point-to-point moves between such poses
  // pass over the work.
  [[nodiscard]] Eigen::Isometry3d above_of(const Job& job, const std::vector<Box>& held,
                                           const Eigen::Isometry3d& contact) const;

  bool follow_line(const Job& job, const robot::LinMotion& line, const Joints& start, std::vector<Sample>& out);

  void append_ptp(const robot::PtpMotion& ptp, double from_opening, double to_opening, double& t,
                  std::vector<Sample>& out) const;

  // With several robots, the robot's shapes along the motion and after it.
  void occupy(const Job& job, StepMotion& m) const;

  // What the first sample of m that leaves the joint limits or hits a standing part does, if any (the
  // held parts count while the jaws hold them: from a pick's close, until a place's open).
  [[nodiscard]] std::optional<std::string> first_collision(const Job& job, const std::vector<Box>& held,
                                                           const StepMotion& m, const std::vector<Box>& obstacles,
                                                           bool limits) const;

  const cell::CellDescription& cell_;
  const ExecutionOptions& options_;
  std::vector<Issue>& issues_;
  std::vector<Eigen::Isometry3d> plate_from_base_;
  std::vector<Joints> velocity_;
  std::vector<Joints> acceleration_;
};

void append_track(Track& track, const StepMotion& m, double start, double period);

void hold_until(Track& track, double t);

}  // namespace fabplan::exec::detail
