#include "fabplan/studgrid/grip_rules.hpp"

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

// The cells under a body `body_along_mm` long along `axis` and `body_across_mm` across it,
// centred over the footprint of `over` (the housing over a grip, the top tool over its strip).
Box body_footprint(const FingerGeometry& fingers, const Box& over, int axis) {
  const double cell_mm = fingers.family->pitch_mm();
  const double half_i = (axis == 0 ? fingers.body_along_mm : fingers.body_across_mm) / 2 / cell_mm;
  const double half_j = (axis == 0 ? fingers.body_across_mm : fingers.body_along_mm) / 2 / cell_mm;
  const double ci = over.i + over.ex / 2.0;
  const double cj = over.j + over.ez / 2.0;
  Box b;
  b.i = floor_int(ci - half_i);
  b.j = floor_int(cj - half_j);
  b.ex = ceil_int(ci + half_i) - b.i;
  b.ez = ceil_int(cj + half_j) - b.j;
  return b;
}

}  // namespace

Box housing_region(const FingerGeometry& fingers, const Box& box, int axis) {
  const double level_mm = fingers.family->level_mm();
  // The tool grips half the part's height below its top, at the footprint's centre (tool_poses.cpp).
  const double grip_mm = (box.top() - box.height / 2.0) * level_mm;
  Box h = body_footprint(fingers, box, axis);
  h.level = floor_int((grip_mm + fingers.body_above_grip_mm) / level_mm);
  h.height = kMaxLevels - h.level;
  return h;
}

bool housing_clear(const OccupancyGrid& grid, const FingerGeometry& fingers, const Box& box, int axis) {
  if (fingers.top_press()) return true;  // no housing beside the part
  const Box h = housing_region(fingers, box, axis);
  return !grid.rect_any_at_or_above(h.i, h.j, h.ex, h.ez, h.level);
}

int strip_length(const FingerGeometry& tool, const Box& box, int axis) {
  return std::min(tool.band_cells, axis == 0 ? box.ex : box.ez);
}

Box strip_cells(const FingerGeometry& tool, const Box& box, int axis, PressStrip strip) {
  Box cells = box;
  const int length = strip_length(tool, box, axis);
  if (axis == 0) {
    cells.i += strip.offset;
    cells.ex = length;
    cells.j += strip.edge == 0 ? 0 : box.ez - 1;
    cells.ez = 1;
  } else {
    cells.j += strip.offset;
    cells.ez = length;
    cells.i += strip.edge == 0 ? 0 : box.ex - 1;
    cells.ex = 1;
  }
  return cells;
}

Box tool_body_region(const FingerGeometry& tool, const Box& box, int axis, PressStrip strip) {
  Box region = body_footprint(tool, strip_cells(tool, box, axis, strip), axis);
  region.level = box.top();
  region.height = kMaxLevels - region.level;
  return region;
}

bool tool_body_clear(const OccupancyGrid& grid, const FingerGeometry& tool, const Box& box, int axis,
                     PressStrip strip) {
  const Box r = tool_body_region(tool, box, axis, strip);
  return !grid.rect_any_at_or_above(r.i, r.j, r.ex, r.ez, r.level);
}

std::optional<PressStrip> press_strip(const StudGridWorld& world, const FingerGeometry& tool, const Box& box,
                                      int axis) {
  return best_press_strip(
      tool, box, axis,
      [&](int i, int j) {
        const Box stud{i, j, 1, 1, box.level, box.height};
        return box.level == 0 ? world.on_plate_studs(stud) : world.any_part_below(stud);
      },
      [&](PressStrip strip) { return tool_body_clear(world.grid(), tool, box, axis, strip); });
}

bool fingers_fit(const OccupancyGrid& grid, const FingerGeometry& fingers, const Box& box, int axis) {
  // The top tool needs a strip along `axis` with room for its body.
  if (fingers.top_press()) {
    bool room = false;
    for_each_strip(fingers, box, axis, [&](PressStrip strip) {
      room = tool_body_clear(grid, fingers, box, axis, strip);
      return room;
    });
    return room;
  }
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

// The top tool: the axis (as free_axis chooses it) along which a strip can be pressed.
std::optional<int> press_axis(const StudGridWorld& world, const FingerGeometry& tool, const PartShape& shape,
                              const Box& box, int local_axis, int rot) {
  for (int k = 0; k < 2; ++k) {
    const int axis = is_square(shape) ? k : scene_axis(local_axis, rot);
    if (press_strip(world, tool, box, axis)) return axis;
    if (!is_square(shape)) break;
  }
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
  if (fingers.top_press()) return press_axis(world, fingers, shape, box, local_axis, pose.rot);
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
