#include "fabplan/cell/reachability.hpp"

#include <cmath>

namespace fabplan::cell {

Reachability::Reachability(const CellDescription& cell, const Eigen::Isometry3d& cell_from_plate, double travel_height)
    : approach_(cell.motion.approach), travel_height_(travel_height) {
  for (std::size_t r = 0; r < cell.robots.size(); ++r) {
    robots_.push_back(
        Robot{&cell.robots[r], cell.robots[r].base.inverse() * cell_from_plate, cell.grippers[r].tcp().inverse()});
  }
}

bool Reachability::solvable(const Robot& r, const Eigen::Isometry3d& tcp) const {
  return robot::reachable(r.spec->model, r.base_from_plate * tcp * r.tcp_inverse);
}

bool Reachability::reaches(std::size_t robot, const Eigen::Isometry3d& contact) const {
  // Key: the robot, the position in 0.1 mm steps and the jaw direction in degrees.
  const Eigen::Vector3d p = contact.translation() * 1e4;
  const double yaw = std::atan2(contact.linear()(1, 0), contact.linear()(0, 0)) * 180.0 / 3.141592653589793;
  auto field = [](double v) { return static_cast<std::uint64_t>(static_cast<std::int64_t>(std::lround(v)) & 0xffff); };
  const std::uint64_t key = (static_cast<std::uint64_t>(robot) << 60) ^ (field(p.x()) << 44) ^ (field(p.y()) << 28) ^
                            (field(p.z()) << 12) ^ (field(yaw) & 0xfff);
  {
    const std::lock_guard<std::mutex> lock(mutex_);
    const auto it = cache_.find(key);
    if (it != cache_.end()) return it->second;
  }
  const Robot& r = robots_[robot];
  Eigen::Isometry3d above = contact;
  above.translation().z() += approach_;
  Eigen::Isometry3d travel = contact;
  travel.translation().z() = std::max(contact.translation().z() + approach_, travel_height_);
  const bool ok = solvable(r, contact) && solvable(r, above) && solvable(r, travel);
  const std::lock_guard<std::mutex> lock(mutex_);
  cache_.emplace(key, ok);
  return ok;
}

bool Reachability::reaches(std::size_t robot, const ContactPoses& poses) const {
  for (int k = 0; k < poses.count; ++k) {
    if (reaches(robot, poses.pose[static_cast<std::size_t>(k)])) return true;
  }
  return false;
}

std::size_t Reachability::cache_size() const {
  const std::lock_guard<std::mutex> lock(mutex_);
  return cache_.size();
}

}  // namespace fabplan::cell
