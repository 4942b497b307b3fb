#pragma once
// Jobs for the engine's tests: DUPLO 2x2 bricks picked and placed in the default cell.

#include <Eigen/Geometry>
#include <vector>

#include "fabplan/exec/schedule_types.hpp"

namespace fabplan::exec::fixtures {

inline Box box_at(const Eigen::Vector3d& centre, const Eigen::Vector3d& half, double yaw = 0) {
  Box b;
  b.pose = Eigen::Translation3d(centre) * Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ());
  b.half = half;
  return b;
}

// Steps 1 and 2 for robot 0: a pick at `from` (tool z down, jaws along x) and the place of its
// brick at `to`, on the plate; the place does not name its pick (append_pair does).
inline std::vector<Job> pick_and_place(const Eigen::Vector3d& from, const Eigen::Vector3d& to) {
  std::vector<Job> jobs(2);
  for (std::size_t k = 0; k < 2; ++k) {
    Job& j = jobs[k];
    j.index = static_cast<int>(k) + 1;
    j.action = k == 0 ? StepAction::kPick : StepAction::kPlace;
    j.parts = {"7"};
    Eigen::Isometry3d tcp = Eigen::Isometry3d::Identity();
    tcp.linear() = Eigen::Vector3d(1, -1, -1).asDiagonal();  // tool z down, jaws along x
    tcp.translation() = (k == 0 ? from : to);
    j.tcp_candidates = {tcp};
    j.grip_width = 0.0318;
    j.held = {{box_at({0, 0, 0}, {0.0159, 0.0159, 0.0096})}};
    j.standing = {box_at({0, 0, -0.0055}, {0.19, 0.19, 0.005})};  // the plate
  }
  return jobs;
}

// Appends a pick at `from` and the place of the same part at `to`, numbered after the jobs before them.
inline void append_pair(std::vector<Job>& jobs, const Eigen::Vector3d& from, const Eigen::Vector3d& to) {
  auto pair = pick_and_place(from, to);
  for (Job& j : pair) j.index += static_cast<int>(jobs.size());
  pair[1].pick_job = static_cast<int>(jobs.size());
  jobs.insert(jobs.end(), pair.begin(), pair.end());
}

// `count` pairs, pair n picked at pick(n, side) and placed at place(n, side), the side (-1, +1)
// alternating from one pair to the next.
template <typename Pick, typename Place>
std::vector<Job> pairs_from_both_sides(int count, Pick pick, Place place) {
  std::vector<Job> jobs;
  for (int n = 0; n < count; ++n) {
    const double side = n % 2 == 0 ? -1 : 1;
    append_pair(jobs, pick(n, side), place(n, side));
  }
  return jobs;
}

// Six pairs, picks on both sides, all placed in a row across the middle: the robots'
// arms would cross if both went for the middle at once.
// Robot 2 lifts a brick first and places it last; robot 1 does two pairs far from it between.
inline std::vector<Job> a_pick_long_before_its_place() {
  std::vector<Job> jobs = pick_and_place({0.1, 0.15, 0.0096}, {0.1, 0.05, 0.0096});
  Job held_place = jobs[1];
  jobs.pop_back();
  append_pair(jobs, {-0.12, -0.15, 0.0096}, {-0.12, -0.05, 0.0096});
  append_pair(jobs, {-0.05, -0.15, 0.0096}, {-0.05, -0.05, 0.0096});
  held_place.index = static_cast<int>(jobs.size()) + 1;
  held_place.pick_job = 0;
  jobs.push_back(held_place);
  for (std::size_t k = 0; k < jobs.size(); ++k) jobs[k].robot = k == 0 || k + 1 == jobs.size() ? 1 : 0;
  return jobs;
}

inline std::vector<Job> pairs_across_the_middle() {
  return pairs_from_both_sides(
      6, [](int n, double side) { return Eigen::Vector3d(side * 0.15, -0.15 + 0.06 * n, 0.0096); },
      [](int n, double) { return Eigen::Vector3d(-0.08 + 0.032 * n, 0.0, 0.0096); });
}

}  // namespace fabplan::exec::fixtures
