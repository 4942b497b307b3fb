#pragma once
// The pick and place rules of plan-format.md on the world model, shared by the
// skills, the skill hints and deadlock prediction.

#include <algorithm>
#include <optional>
#include <vector>

#include "fabplan/studgrid/finger_geometry.hpp"
#include "fabplan/studgrid/world.hpp"

namespace fabplan::studgrid {

// Scene axis of the jaws for a part gripped along local axis `local_axis` and
// turned by `rot` quarter turns.
[[nodiscard]] inline int scene_axis(int local_axis, int rot) { return (local_axis + rot) % 2; }

[[nodiscard]] int strip_length(const FingerGeometry& tool, const Box& box, int axis);  // studs it covers
[[nodiscard]] Box strip_cells(const FingerGeometry& tool, const Box& box, int axis, PressStrip strip);
// The cells under the tool's body over that strip (it reaches past the part's edge).
[[nodiscard]] Box tool_body_region(const FingerGeometry& tool, const Box& box, int axis, PressStrip strip);
// The strips along `axis` in the order the planner tries them: the low edge, then the high one
// (a part one stud across has one); along each, the two ends first, then the studs between.
// None along a side shorter than the strip where the other side is not (a 1x4's short side).
template <typename Visit>
void for_each_strip(const FingerGeometry& tool, const Box& box, int axis, Visit visit) {
  const int length = strip_length(tool, box, axis);
  if (length < std::min(tool.band_cells, std::max(box.ex, box.ez))) return;
  const int last = (axis == 0 ? box.ex : box.ez) - length;
  const int edges = (axis == 0 ? box.ez : box.ex) > 1 ? 2 : 1;
  for (int edge = 0; edge < edges; ++edge) {
    if (visit(PressStrip{edge, 0}) || (last > 0 && visit(PressStrip{edge, last}))) return;
    for (int offset = 1; offset < last; ++offset)
      if (visit(PressStrip{edge, offset})) return;
  }
}
// The strip along `axis` to press `box` by, where `clear(strip)`: the first wholly over support
// (`supported(i, j)` for each stud cell), else the one with most of its studs over support, else
// nothing (pressing a strip over nothing would bend the part off its connection).
template <typename CellSupported, typename BodyClear>
[[nodiscard]] std::optional<PressStrip> best_press_strip(const FingerGeometry& tool, const Box& box, int axis,
                                                         CellSupported supported, BodyClear clear) {
  std::optional<PressStrip> best;
  int best_count = 0;
  for_each_strip(tool, box, axis, [&](PressStrip strip) {
    const Box cells = strip_cells(tool, box, axis, strip);
    int count = 0;
    for (int j = cells.j; j < cells.j + cells.ez; ++j) {
      for (int i = cells.i; i < cells.i + cells.ex; ++i) count += supported(i, j) ? 1 : 0;
    }
    if (count > best_count && clear(strip)) {
      best = strip;
      best_count = count;
    }
    return best_count == cells.ex * cells.ez;
  });
  return best;
}
// Whether the tool's body over `strip` passes above everything standing around the part.
[[nodiscard]] bool tool_body_clear(const OccupancyGrid& grid, const FingerGeometry& tool, const Box& box, int axis,
                                   PressStrip strip);
// The strip to press `box`, put down where it is, along `axis`, with room for the body, or nothing.
[[nodiscard]] std::optional<PressStrip> press_strip(const StudGridWorld& world, const FingerGeometry& tool,
                                                    const Box& box, int axis);

// The jaws fit and both finger strips are free for this box and scene axis.
// Where the gripper's housing is over the fingers gripping `box` along `axis`: cells, and the
// lowest level it reaches down to. Whether it passes above everything standing around there
// (a planning rule of ours, stricter than the plan's validity rules).
[[nodiscard]] Box housing_region(const FingerGeometry& fingers, const Box& box, int axis);
[[nodiscard]] bool housing_clear(const OccupancyGrid& grid, const FingerGeometry& fingers, const Box& box, int axis);
[[nodiscard]] bool fingers_fit(const OccupancyGrid& grid, const FingerGeometry& fingers, const Box& box, int axis);

// The scene axis to close the jaws along when picking standing part p with
// grasp `local_axis` (square parts: any free axis, local_axis ignored), or
// nothing when the part is covered, the fingers do not fit, or lifting it
// would leave parts without a connection to the plate.
[[nodiscard]] std::optional<int> pick_axis(const StudGridWorld& world, const FingerGeometry& fingers, PartIndex p,
                                           int local_axis);

// The first half of place_axis, the same for every grasp: the cells of `box`
// are free with nothing above, and it plugs onto the plate or a part.
[[nodiscard]] bool place_cells_fit(const StudGridWorld& world, const Box& box);

// The second half: the scene axis along which the fingers (and housing) fit for
// part p placed at `pose` with its grasp, for a caller that knows the cells fit.
[[nodiscard]] std::optional<int> place_fingers_axis(const StudGridWorld& world, const FingerGeometry& fingers,
                                                    PartIndex p, int local_axis, const GridPose& pose);

// The scene axis to place held part p at `pose` with its grasp, or nothing when
// the cells are taken or covered, nothing holds it up, or the fingers do not fit.
[[nodiscard]] std::optional<int> place_axis(const StudGridWorld& world, const FingerGeometry& fingers, PartIndex p,
                                            int local_axis, const GridPose& pose);

// Multi grasp: the scene axis to lift standing part p with all that comes up
// with it (`lifted`, p first), or nothing when that set reaches the plate, a
// part that stays lies above it, the fingers do not fit, or the parts that
// stay would lose their connection to the plate. The world's grid is restored.
[[nodiscard]] std::optional<int> lift_axis(StudGridWorld& world, const FingerGeometry& fingers, PartIndex p,
                                           int local_axis, std::vector<PartIndex>& lifted);

// Where carried part m lands when the set gripped by h is put down with h at
// `target` (sets move without turning).
[[nodiscard]] inline GridPose carried_pose(const StudGridWorld& world, PartIndex h, PartIndex m,
                                           const GridPose& target) {
  if (m == h) return target;
  const GridPose& ph = world.pose(h);
  const GridPose& pm = world.pose(m);
  return GridPose{target.i + pm.i - ph.i, target.j + pm.j - ph.j, target.level + pm.level - ph.level, pm.rot};
}

// place_axis for the whole set held with gripped part h: every part's cells
// free with nothing above, one of them plugging onto the plate or a standing
// part, and the fingers free beside h with the set in place.
[[nodiscard]] std::optional<int> place_set_axis(StudGridWorld& world, const FingerGeometry& fingers, PartIndex h,
                                                int local_axis, const GridPose& target);

}  // namespace fabplan::studgrid
