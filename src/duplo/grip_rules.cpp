#include "duplo/grip_rules.hpp"

namespace fabplan::duplo {

bool fingers_fit(const OccupancyGrid& grid, const FingerGeometry& fingers, const Box& box, int axis) {
  const int span = axis == 0 ? box.ex : box.ez;
  return fingers.can_span(span) && grid.finger_strips_free(box, axis, fingers.strip_cells);
}

namespace {

bool is_square(const PartShape& shape) { return shape.symmetry_period() == 1; }

std::optional<int> free_axis(const OccupancyGrid& grid, const FingerGeometry& fingers, const PartShape& shape,
                             const Box& box, int local_axis, int rot) {
  if (is_square(shape)) {
    for (int axis = 0; axis < 2; ++axis) {
      if (fingers_fit(grid, fingers, box, axis)) return axis;
    }
    return std::nullopt;
  }
  const int axis = scene_axis(local_axis, rot);
  if (fingers_fit(grid, fingers, box, axis)) return axis;
  return std::nullopt;
}

}  // namespace

std::optional<int> pick_axis(const DuploWorld& world, const FingerGeometry& fingers, PartIndex p, int local_axis) {
  if (world.state(p) != PartState::kStanding || p == kPlatePart) return std::nullopt;
  const Box box = world.box(p);
  if (world.grid().any_at_or_above(box, box.top())) return std::nullopt;  // something on top
  const auto axis = free_axis(world.grid(), fingers, *world.parts().parts[p].shape, box, local_axis, world.pose(p).rot);
  if (!axis || !world.rest_stays_grounded(p)) return std::nullopt;
  return axis;
}

std::optional<int> place_axis(const DuploWorld& world, const FingerGeometry& fingers, PartIndex p, int local_axis,
                              const GridPose& pose) {
  const PartShape& shape = *world.parts().parts[p].shape;
  const Box box = box_of(shape, pose);
  const OccupancyGrid& grid = world.grid();
  if (!grid.contains(box)) return std::nullopt;
  if (grid.any_at_or_above(box, box.level)) return std::nullopt;                      // taken, or no way down
  if (!world.on_plate_studs(box) && !world.any_part_below(box)) return std::nullopt;  // nothing to plug onto
  return free_axis(grid, fingers, shape, box, local_axis, pose.rot);
}

}  // namespace fabplan::duplo
