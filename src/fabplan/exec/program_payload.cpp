#include "fabplan/exec/program_payload.hpp"

namespace fabplan::exec {

Payload payload_of(const cell::GripperSpec& gripper, const std::vector<Box>& held) {
  const Eigen::Isometry3d tcp = gripper.tcp();
  Payload out;
  out.mass = gripper.mass;
  Eigen::Vector3d moment = gripper.mass * (tcp.translation() / 2);
  for (const Box& b : held) {
    const double mass = kPartEnvelopeDensity * 8 * b.half.x() * b.half.y() * b.half.z();
    out.mass += mass;
    moment += mass * (tcp * b.pose.translation());
  }
  out.centre = moment / out.mass;
  return out;
}

}  // namespace fabplan::exec
