#pragma once
// The stud-grid domain's three attribute types (paper, section 6) and how their
// fields are laid out in the core's AttributeKey:
//  - Fixpoint(plate): the base plate is fixed in the world.
//  - Placement(upper on lower): upper is plugged on lower; data = the offset of
//    upper's minimum stud cell from lower's (plate axes), upper's and lower's
//    canonical quarter turns. For the plate as lower, the offset is upper's cell.
//  - Grasp(part): gripper data[0] holds the part, jaws closing along the part's
//    local axis data[1] (0 = local X, 1 = local Z; always 0 for square parts,
//    which can be turned in the jaws' frame freely).

#include "fabplan/core/attribute.hpp"
#include "fabplan/core/manipulator.hpp"
#include "fabplan/studgrid/layout.hpp"

namespace fabplan::studgrid {

struct StudGridAttributeTypes {
  AttributeType fixpoint;
  AttributeType placement;
  AttributeType grasp;

  static StudGridAttributeTypes register_in(AttributeTable& table);

  [[nodiscard]] AttributeKey fixpoint_key(PartIndex plate) const;
  [[nodiscard]] AttributeKey placement_key(PartIndex upper, const GridPose& upper_pose, PartIndex lower,
                                           const GridPose& lower_pose) const;
  [[nodiscard]] AttributeKey grasp_key(PartIndex part, ManipulatorId gripper, int local_axis) const;
};

}  // namespace fabplan::studgrid
