#include "fabplan/studgrid/attributes.hpp"

namespace fabplan::studgrid {

StudGridAttributeTypes StudGridAttributeTypes::register_in(AttributeTable& table) {
  return StudGridAttributeTypes{table.register_type("Fixpoint"), table.register_type("Placement"),
                                table.register_type("Grasp")};
}

AttributeKey StudGridAttributeTypes::fixpoint_key(PartIndex plate) const {
  AttributeKey k;
  k.type = fixpoint;
  k.part_a = plate;
  return k;
}

AttributeKey StudGridAttributeTypes::placement_key(PartIndex upper, const GridPose& upper_pose, PartIndex lower,
                                                   const GridPose& lower_pose) const {
  AttributeKey k;
  k.type = placement;
  k.part_a = upper;
  k.part_b = lower;
  k.data = {upper_pose.i - lower_pose.i, upper_pose.j - lower_pose.j, upper_pose.rot, lower_pose.rot};
  return k;
}

AttributeKey StudGridAttributeTypes::grasp_key(PartIndex part, ManipulatorId gripper, int local_axis) const {
  AttributeKey k;
  k.type = grasp;
  k.part_a = part;
  k.data = {gripper, local_axis, 0, 0};
  return k;
}

}  // namespace fabplan::studgrid
