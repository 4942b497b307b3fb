#pragma once
// Internal to the execution of a plan (exec/scheduler.cpp): where the robots are during the
// parallel schedule, and whether a new step keeps clear of them.

#include <Eigen/Geometry>
#include <cstddef>
#include <optional>
#include <utility>
#include <vector>

#include "fabplan/cell/cell_file.hpp"
#include "fabplan/exec/collision_boxes.hpp"
#include "fabplan/exec/schedule_types.hpp"
#include "fabplan/exec/step_motion.hpp"

namespace fabplan::exec::detail {

// Where every robot is at any time of the parallel schedule built so far (resting at the end
// pose of its latest step until its next one), and whether a new step keeps clear of the others.
class Clearance {
 public:
  Clearance(const Runner& runner, const cell::CellDescription& cell, const std::vector<StepMotion>& motions);

  // Job `job` (its motion already in `motions`) runs on robot r from `start`.
  void add(std::size_t job, std::size_t r, double start);

  // The first time into the motion (or after it, where the robot then rests) at which robot r
  // running `m` (its shapes filled in) from `start` would come closer than kClearance to another robot.
  [[nodiscard]] std::optional<double> clash(std::size_t r, const StepMotion& m, double start) const;

 private:
  struct Step {
    double start = 0;
    std::size_t job = 0;
    Eigen::AlignedBox3d rest_bound;  // around the robot where the step leaves it
  };

  static bool near(const Eigen::AlignedBox3d& a, const Eigen::AlignedBox3d& b);

  // Robot o's latest step begun by time t, if any, and the sample of its motion at t (size() once it is over).
  [[nodiscard]] std::optional<std::pair<const Step*, std::size_t>> at(std::size_t o, double t) const;

  [[nodiscard]] Eigen::AlignedBox3d bound_at(std::size_t o, double t) const;

  [[nodiscard]] const RobotShape& shape_at(std::size_t o, double t) const;
  // Sample k's shape; the schedule lets a motion's shapes go once no later step can meet it.
  [[nodiscard]] static const RobotShape& sample_shape(const StepMotion& m, std::size_t k);

  const std::vector<StepMotion>& motions_;  // per job
  std::vector<std::vector<Step>> steps_;    // per robot, in time order
  std::vector<RobotShape> start_shape_;     // per robot, resting at its home before its first step
};

}  // namespace fabplan::exec::detail
