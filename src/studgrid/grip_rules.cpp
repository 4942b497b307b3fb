#include "studgrid/grip_rules.hpp"

#include <algorithm>

namespace fabplan::studgrid {

namespace {
// Floor and ceiling without a call into the maths library.
int floor_int(double x) {
  const int i = static_cast<int>(x);
  return i - (x < i ? 1 : 0);
}
int ceil_int(double x) {
  const int i = static_cast<int>(x);
  return i + (x > i ? 1 : 0);
}
}  // namespace

Box housing_region(const FingerGeometry& fingers, const Box& box, int axis) {
  const double cell_mm = fingers.family->pitch_mm();
  const double level_mm = fingers.family->level_mm();
  // The tool grips half the part's height below its top, at the footprint's centre (tool_poses.cpp).
  const double grip_mm = (box.top() - box.height / 2.0) * level_mm;
  const double half_i = (axis == 0 ? fingers.body_along_mm : fingers.body_across_mm) / 2 / cell_mm;
  const double half_j = (axis == 0 ? fingers.body_across_mm : fingers.body_along_mm) / 2 / cell_mm;
  const double ci = box.i + box.ex / 2.0;
  const double cj = box.j + box.ez / 2.0;
  Box h;
  h.i = floor_int(ci - half_i);
  h.j = floor_int(cj - half_j);
  h.ex = ceil_int(ci + half_i) - h.i;
  h.ez = ceil_int(cj + half_j) - h.j;
  h.level = floor_int((grip_mm + fingers.body_above_grip_mm) / level_mm);
  h.height = kMaxLevels - h.level;
  return h;
}

bool housing_clear(const OccupancyGrid& grid, const FingerGeometry& fingers, const Box& box, int axis) {
  if (fingers.top_press()) return true;  // no housing beside the part
  const Box h = housing_region(fingers, box, axis);
  return !grid.rect_any_at_or_above(h.i, h.j, h.ex, h.ez, h.level);
}

Box press_band(const FingerGeometry& tool, const Box& box, int end) {
  Box band = box;
  const int axis = long_axis(box);
  int& start = axis == 0 ? band.i : band.j;
  int& length = axis == 0 ? band.ex : band.ez;
  const int rows = std::min(tool.band_cells, length);
  if (end == 1) start += length - rows;
  length = rows;
  return band;
}

std::optional<int> supported_press_end(const StudGridWorld& world, const FingerGeometry& tool, const Box& box) {
  return first_press_end(tool, box, [&](int i, int j) {
    const Box stud{i, j, 1, 1, box.level, box.height};
    return box.level == 0 ? world.on_plate_studs(stud) : world.any_part_below(stud);
  });
}

bool fingers_fit(const OccupancyGrid& grid, const FingerGeometry& fingers, const Box& box, int axis) {
  // The top tool's body stands over the band, inside the footprint: the pick and place rules'
  // "nothing above the part" is its room.
  if (fingers.top_press()) return axis == long_axis(box);
  const int span = axis == 0 ? box.ex : box.ez;
  return fingers.can_span(span) && grid.finger_strips_free(box, axis, fingers.strip_cells) &&
         housing_clear(grid, fingers, box, axis);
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

std::optional<int> pick_axis(const StudGridWorld& world, const FingerGeometry& fingers, PartIndex p, int local_axis) {
  if (world.state(p) != PartState::kStanding || p == kPlatePart) return std::nullopt;
  const Box box = world.box(p);
  if (world.grid().any_at_or_above(box, box.top())) return std::nullopt;  // something on top
  const auto axis = free_axis(world.grid(), fingers, *world.parts().parts[p].shape, box, local_axis, world.pose(p).rot);
  if (!axis || !world.rest_stays_grounded(p)) return std::nullopt;
  return axis;
}

bool place_cells_fit(const StudGridWorld& world, const Box& box) {
  const OccupancyGrid& grid = world.grid();
  if (!grid.contains(box)) return false;
  if (grid.any_at_or_above(box, box.level)) return false;         // taken, or no way down
  return world.on_plate_studs(box) || world.any_part_below(box);  // something to plug onto
}

std::optional<int> place_fingers_axis(const StudGridWorld& world, const FingerGeometry& fingers, PartIndex p,
                                      int local_axis, const GridPose& pose) {
  const PartShape& shape = *world.parts().parts[p].shape;
  return free_axis(world.grid(), fingers, shape, box_of(shape, pose), local_axis, pose.rot);
}

std::optional<int> place_axis(const StudGridWorld& world, const FingerGeometry& fingers, PartIndex p, int local_axis,
                              const GridPose& pose) {
  const PartShape& shape = *world.parts().parts[p].shape;
  const Box box = box_of(shape, pose);
  if (!place_cells_fit(world, box)) return std::nullopt;
  if (fingers.top_press() && !supported_press_end(world, fingers, box)) return std::nullopt;
  return free_axis(world.grid(), fingers, shape, box, local_axis, pose.rot);
}

std::optional<int> lift_axis(StudGridWorld& world, const FingerGeometry& fingers, PartIndex p, int local_axis,
                             std::vector<PartIndex>& lifted) {
  lifted.clear();
  if (world.state(p) != PartState::kStanding || p == kPlatePart) return std::nullopt;
  if (!world.lifted_with(p, lifted)) return std::nullopt;  // it would tear parts off the plate
  if (lifted.size() == 1) return pick_axis(world, fingers, p, local_axis);
  if (fingers.top_press()) return std::nullopt;  // it twists one part off what it stands on
  // The fingers close beside p with the whole set still standing.
  const Box box = world.box(p);
  const auto axis = free_axis(world.grid(), fingers, *world.parts().parts[p].shape, box, local_axis, world.pose(p).rot);
  if (!axis) return std::nullopt;
  // The way up: with the set out of the grid, nothing may remain over its cells.
  OccupancyGrid& grid = world.grid();
  for (PartIndex m : lifted) grid.remove(world.box(m));
  bool blocked = false;
  for (PartIndex m : lifted) {
    const Box b = world.box(m);
    blocked = blocked || grid.any_at_or_above(b, b.level);
  }
  for (PartIndex m : lifted) grid.add(world.box(m));
  if (blocked) return std::nullopt;
  std::vector<char> removed(world.part_count(), 0);
  for (PartIndex m : lifted) removed[static_cast<std::size_t>(m)] = 1;
  if (!world.rest_stays_grounded(removed)) return std::nullopt;
  return axis;
}

std::optional<int> place_set_axis(StudGridWorld& world, const FingerGeometry& fingers, PartIndex h, int local_axis,
                                  const GridPose& target) {
  const auto set = world.carried(h);
  if (set.size() == 1) return place_axis(world, fingers, h, local_axis, target);
  if (target.rot != world.pose(h).rot) return std::nullopt;
  OccupancyGrid& grid = world.grid();
  bool plugs = false;
  for (PartIndex m : set) {
    const Box b = box_of(*world.parts().parts[m].shape, carried_pose(world, h, m, target));
    if (!grid.contains(b) || grid.any_at_or_above(b, b.level)) return std::nullopt;
    plugs = plugs || world.on_plate_studs(b) || world.any_part_below(b);
  }
  if (!plugs) return std::nullopt;
  // The fingers need their strips free of the set's other parts too.
  for (PartIndex m : set.subspan(1)) grid.add(box_of(*world.parts().parts[m].shape, carried_pose(world, h, m, target)));
  const PartShape& shape = *world.parts().parts[h].shape;
  const auto axis = free_axis(grid, fingers, shape, box_of(shape, target), local_axis, target.rot);
  for (PartIndex m : set.subspan(1)) {
    grid.remove(box_of(*world.parts().parts[m].shape, carried_pose(world, h, m, target)));
  }
  return axis;
}

}  // namespace fabplan::studgrid
