#pragma once
// The pick and place rules of plan-format.md on the world model, shared by the
// skills, the skill hints and deadlock prediction.

#include <optional>

#include "duplo/duplo_world.hpp"
#include "duplo/finger_geometry.hpp"

namespace fabplan::duplo {

// Scene axis of the jaws for a part gripped along local axis `local_axis` and
// turned by `rot` quarter turns.
[[nodiscard]] inline int scene_axis(int local_axis, int rot) { return (local_axis + rot) % 2; }

// The jaws fit and both finger strips are free for this box and scene axis.
[[nodiscard]] bool fingers_fit(const OccupancyGrid& grid, const FingerGeometry& fingers, const Box& box, int axis);

// The scene axis to close the jaws along when picking standing part p with
// grasp `local_axis` (square parts: any free axis, local_axis ignored), or
// nothing when the part is covered, the fingers do not fit, or lifting it
// would leave parts without a connection to the plate.
[[nodiscard]] std::optional<int> pick_axis(const DuploWorld& world, const FingerGeometry& fingers, PartIndex p,
                                           int local_axis);

// The scene axis to place held part p at `pose` with its grasp, or nothing when
// the cells are taken or covered, nothing holds it up, or the fingers do not fit.
[[nodiscard]] std::optional<int> place_axis(const DuploWorld& world, const FingerGeometry& fingers, PartIndex p,
                                            int local_axis, const GridPose& pose);

}  // namespace fabplan::duplo
