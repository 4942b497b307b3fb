#pragma once
// The pick and place rules of plan-format.md on the world model, shared by the
// skills, the skill hints and deadlock prediction.

#include <optional>
#include <vector>

#include "studgrid/finger_geometry.hpp"
#include "studgrid/world.hpp"

namespace fabplan::studgrid {

// Scene axis of the jaws for a part gripped along local axis `local_axis` and
// turned by `rot` quarter turns.
[[nodiscard]] inline int scene_axis(int local_axis, int rot) { return (local_axis + rot) % 2; }

// The top tool: the scene axis of a footprint's long side (the band runs across it; a square's: X),
// and the band of cells it presses at end `end` (0: the low end along that axis, 1: the high end).
[[nodiscard]] inline int long_axis(const Box& box) { return box.ex >= box.ez ? 0 : 1; }
[[nodiscard]] Box press_band(const FingerGeometry& tool, const Box& box, int end);
// The first end of `box` whose band cells all pass `supported(i, j)`, or nothing.
template <typename CellSupported>
[[nodiscard]] std::optional<int> first_press_end(const FingerGeometry& tool, const Box& box, CellSupported supported) {
  for (int end = 0; end < 2; ++end) {
    const Box band = press_band(tool, box, end);
    bool all = true;
    for (int j = band.j; j < band.j + band.ez && all; ++j) {
      for (int i = band.i; i < band.i + band.ex && all; ++i) all = supported(i, j);
    }
    if (all) return end;
  }
  return std::nullopt;
}
// The first end whose pressed studs all stand over support (the plate's studs or a part's top)
// for `box` put down where it is, or nothing: pressing there would push the part off.
[[nodiscard]] std::optional<int> supported_press_end(const StudGridWorld& world, const FingerGeometry& tool,
                                                     const Box& box);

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
