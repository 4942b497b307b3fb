#pragma once
// What the stud-grid modules of one problem share: the parts, the attribute table
// and types, the world model they read, the gripper geometry, and the goal's
// placements per part (where a held part may go).

#include <vector>

#include "fabplan/core/attribute.hpp"
#include "fabplan/core/manipulator.hpp"
#include "fabplan/studgrid/action_parameters.hpp"
#include "fabplan/studgrid/attributes.hpp"
#include "fabplan/studgrid/finger_geometry.hpp"
#include "fabplan/studgrid/parts.hpp"
#include "fabplan/studgrid/set_aside.hpp"
#include "fabplan/studgrid/world.hpp"

namespace fabplan::studgrid {

// A goal placement of a part on a support, as data for computing targets.
struct GoalSupport {
  PartIndex support = kPlatePart;
  int di = 0;  // offset of the part's minimum cell from the support's
  int dj = 0;
  int rot = 0;          // the part's canonical turn in the goal
  int support_rot = 0;  // the support's canonical turn in the goal
};

struct StudGridContext {
  const StudGridParts* parts = nullptr;
  AttributeTable* table = nullptr;
  StudGridAttributeTypes types{};
  StudGridWorld* world = nullptr;  // read by the modules; the pick hint lifts a part out of it for a moment
  const std::vector<Manipulator>* manipulators = nullptr;
  FingerGeometry fingers;
  bool hints = false;                                   // skip actions that provably lead nowhere (single gripper)
  bool multi_grasp = false;                             // a pick lifts all that comes up with the gripped part
  std::vector<std::vector<GoalSupport>> goal_supports;  // per part
  const SetAside* set_aside = nullptr;
  int aside_places = 2;  // free places offered to a held part that cannot go to its goal

  [[nodiscard]] int gripper_count() const;
  [[nodiscard]] ManipulatorId gripper_of(const ManipulatorSet& set) const;

  // Poses the goal asks for a held part, relative to where its supports stand
  // now (its goal pose when the supports are in place; a goal-shaped
  // sub-assembly elsewhere otherwise). Appends distinct poses.
  void goal_targets(PartIndex p, std::vector<GridPose>& out) const;

  // Interns Placement(upper on lower) with the traits the cost model needs.
  [[nodiscard]] AttributeId placement(PartIndex upper, const GridPose& upper_pose, PartIndex lower,
                                      const GridPose& lower_pose) const;
};

}  // namespace fabplan::studgrid
