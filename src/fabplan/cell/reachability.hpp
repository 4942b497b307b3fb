#pragma once
// Reachability for the manipulator module: which robots of a cell can reach the
// tool poses an action needs. The domain says where the jaws go (ActionGeometry,
// in the plate frame); the cell answers with inverse kinematics, cached per
// robot and pose so that the search asks each pose once.

#include <Eigen/Geometry>
#include <array>
#include <mutex>
#include <unordered_map>

#include "fabplan/cell/cell_file.hpp"
#include "fabplan/core/process_action.hpp"
#include "fabplan/core/situation.hpp"

namespace fabplan::cell {

// The contact poses of an action (plate frame, tool z down onto the work): one
// or two equivalent ones (a parallel gripper turned half round).
struct ContactPoses {
  std::array<Eigen::Isometry3d, 2> pose;
  int count = 0;
};

class ActionGeometry {
 public:
  virtual ~ActionGeometry() = default;
  // Called with the situation's model loaded; false when the action has no pose to check (a feeder pick).
  virtual bool contact_poses(const ProcessAction& action, const Situation& situation, ContactPoses& out) const = 0;
};

class Reachability {
 public:
  // `travel_height`: the height above the plate (m) the tool must also reach above every contact pose.
  Reachability(const CellDescription& cell, const Eigen::Isometry3d& cell_from_plate, double travel_height = 0.25);

  [[nodiscard]] std::size_t robots() const { return robots_.size(); }
  // True when robot r reaches one of the poses with its approach and retreat (straight above it by
  // the cell's approach distance) and the travel pose above it.
  [[nodiscard]] bool reaches(std::size_t robot, const ContactPoses& poses) const;
  [[nodiscard]] bool reaches(std::size_t robot, const Eigen::Isometry3d& contact) const;
  [[nodiscard]] std::size_t cache_size() const;

 private:
  struct Robot {
    const RobotSpec* spec = nullptr;
    Eigen::Isometry3d base_from_plate = Eigen::Isometry3d::Identity();
    Eigen::Isometry3d tcp_inverse = Eigen::Isometry3d::Identity();
  };
  [[nodiscard]] bool solvable(const Robot& r, const Eigen::Isometry3d& tcp) const;

  std::vector<Robot> robots_;
  double approach_ = 0.03;
  double travel_height_ = 0.25;
  mutable std::mutex mutex_;
  mutable std::unordered_map<std::uint64_t, bool> cache_;
};

}  // namespace fabplan::cell
