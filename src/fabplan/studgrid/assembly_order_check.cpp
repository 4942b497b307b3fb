#include "fabplan/studgrid/assembly_order_check.hpp"

#include <algorithm>
#include <cstdint>

#include "fabplan/studgrid/grip_rules.hpp"

namespace fabplan::studgrid {

namespace {

// The goal's footprint with room for the finger strips around it: the only
// cells the check looks at.
OccupancyGrid goal_window(const StudGridParts& parts, int strip) {
  int i0 = 0, j0 = 0, i1 = 1, j1 = 1;
  bool first = true;
  for (std::size_t p = 1; p < parts.parts.size(); ++p) {
    if (!parts.parts[p].goal_pose) continue;
    const Box b = parts.goal_box(static_cast<PartIndex>(p));
    if (first) {
      i0 = b.i, j0 = b.j, i1 = b.i + b.ex, j1 = b.j + b.ez;
      first = false;
    }
    i0 = std::min(i0, b.i), j0 = std::min(j0, b.j);
    i1 = std::max(i1, b.i + b.ex), j1 = std::max(j1, b.j + b.ez);
  }
  return OccupancyGrid(i0 - strip, j0 - strip, i1 - i0 + 2 * strip, j1 - j0 + 2 * strip);
}

// Whether `blocker` lies over any cell of `box` (goal boxes never intersect).
bool covers(const Box& blocker, const Box& box) { return blocker.overlaps_footprint(box) && blocker.top() > box.top(); }

// Whether `blocker` sits in a finger strip of `box` for `axis`, at the box's
// levels or above.
bool in_strip(const Box& blocker, const Box& box, int axis, int strip) {
  if (blocker.top() <= box.level) return false;
  Box a = box, b = box;
  if (axis == 0) {
    a.i = box.i - strip, a.ex = strip;
    b.i = box.i + box.ex, b.ex = strip;
  } else {
    a.j = box.j - strip, a.ez = strip;
    b.j = box.j + box.ez, b.ez = strip;
  }
  return blocker.overlaps_footprint(a) || blocker.overlaps_footprint(b);
}

}  // namespace

AssemblyOrderCheck::AssemblyOrderCheck(const StudGridParts& parts, const FingerGeometry& fingers)
    : parts_(&parts), fingers_(fingers), full_goal_(goal_window(parts, fingers.strip_cells)) {
  const std::size_t n = parts.parts.size();
  below_.assign(n, {});
  above_.assign(n, {});
  covered_by_.assign(n, {});
  held_from_below_.assign(n, 0);
  goal_boxes_.assign(n, Box{});
  for (PartIndex p = 1; p < static_cast<PartIndex>(n); ++p) {
    if (!parts.parts[p].goal_pose) continue;
    goal_parts_.push_back(p);
    goal_boxes_[static_cast<std::size_t>(p)] = parts.goal_box(p);
  }
  std::stable_sort(goal_parts_.begin(), goal_parts_.end(), [&](PartIndex a, PartIndex b) {
    return parts.parts[a].goal_pose->level < parts.parts[b].goal_pose->level;
  });
  // Parts meet only where they share a stud column: index the columns (compressed rows over
  // the goal's cells, each column's parts in goal order).
  int ci0 = 0, cj0 = 0, ci1 = 0, cj1 = 0;  // the goal's cells [ci0, ci1) x [cj0, cj1); none without goal parts
  for (std::size_t k = 0; k < goal_parts_.size(); ++k) {
    const Box& b = goal_box(goal_parts_[k]);
    ci0 = k == 0 ? b.i : std::min(ci0, b.i), cj0 = k == 0 ? b.j : std::min(cj0, b.j);
    ci1 = k == 0 ? b.i + b.ex : std::max(ci1, b.i + b.ex), cj1 = k == 0 ? b.j + b.ez : std::max(cj1, b.j + b.ez);
  }
  const int width = ci1 - ci0;
  auto column = [&](int i, int j) { return static_cast<std::size_t>((j - cj0) * width + (i - ci0)); };
  std::vector<std::uint32_t> column_start(static_cast<std::size_t>(width * (cj1 - cj0)) + 1, 0);
  auto for_cells = [](const Box& b, auto&& f) {
    for (int j = b.j; j < b.j + b.ez; ++j) {
      for (int i = b.i; i < b.i + b.ex; ++i) f(i, j);
    }
  };
  for (PartIndex p : goal_parts_) for_cells(goal_box(p), [&](int i, int j) { ++column_start[column(i, j) + 1]; });
  for (std::size_t c = 1; c < column_start.size(); ++c) column_start[c] += column_start[c - 1];
  std::vector<PartIndex> column_parts(column_start.back());
  std::vector<std::uint32_t> fill(column_start.begin(), column_start.end() - 1);
  for (PartIndex p : goal_parts_) for_cells(goal_box(p), [&](int i, int j) { column_parts[fill[column(i, j)]++] = p; });
  // A column's parts are in goal order, so those before p lie under it: all of them are
  // covered by p, and the last one is a support when its top meets p's bottom.
  std::vector<PartIndex> seen_under(n, kPlatePart);
  std::vector<PartIndex> seen_support(n, kPlatePart);
  for (PartIndex p : goal_parts_) {
    const Box b = goal_box(p);
    full_goal_.add(b);
    if (plugs_into_plate(parts.plate, b)) {
      below_[p].push_back(kPlatePart);
      held_from_below_[p] = 1;
    }
    for_cells(b, [&](int i, int j) {
      const std::size_t c = column(i, j);
      std::uint32_t k = column_start[c];
      for (; column_parts[k] != p; ++k) {
        const PartIndex q = column_parts[k];
        if (seen_under[static_cast<std::size_t>(q)] == p) continue;
        seen_under[static_cast<std::size_t>(q)] = p;
        covered_by_[p].push_back(q);
      }
      if (k == column_start[c]) return;
      const PartIndex q = column_parts[k - 1];
      if (goal_box(q).top() != b.level || seen_support[static_cast<std::size_t>(q)] == p) return;
      seen_support[static_cast<std::size_t>(q)] = p;
      below_[p].push_back(q);
      above_[q].push_back(p);
      if (held_from_below_[q]) held_from_below_[p] = 1;  // q is lower, so already decided
    });
  }
}

bool AssemblyOrderCheck::connected_without(PartIndex r, const std::vector<char>& present) const {
  std::vector<char> seen(parts_->parts.size(), 0);
  std::vector<PartIndex> queue;
  for (PartIndex p : goal_parts_) {
    if (present[p] && p != r && !below_[p].empty() && below_[p][0] == kPlatePart) {
      seen[p] = 1;
      queue.push_back(p);
    }
  }
  for (std::size_t q = 0; q < queue.size(); ++q) {
    auto visit = [&](PartIndex o) {
      if (o != kPlatePart && o != r && present[o] && !seen[o]) {
        seen[o] = 1;
        queue.push_back(o);
      }
    };
    for (PartIndex o : below_[queue[q]]) visit(o);
    for (PartIndex o : above_[queue[q]]) visit(o);
  }
  for (PartIndex p : goal_parts_) {
    if (present[p] && p != r && !seen[p]) return false;
  }
  return true;
}

std::uint8_t AssemblyOrderCheck::removable_axes(PartIndex r, const OccupancyGrid& grid,
                                                const std::vector<char>& present) const {
  const Box& b = goal_box(r);
  if (grid.any_at_or_above(b, b.top())) return 0;
  const auto axes = static_cast<std::uint8_t>((fingers_fit(grid, fingers_, b, 0) ? 1 : 0) |
                                              (fingers_fit(grid, fingers_, b, 1) ? 2 : 0));
  if (!axes) return 0;
  // Nothing stands on r, so only its supports can lose their way to the plate,
  // and those held up from below cannot (removing parts from the top never
  // changes that).
  for (PartIndex s : below_[r]) {
    if (s != kPlatePart && !held_from_below_[s]) return connected_without(r, present) ? axes : 0;
  }
  return axes;
}

bool AssemblyOrderCheck::covers_a_missing_part(const std::vector<char>& built, PartIndex p) const {
  for (PartIndex q : covered_by_[static_cast<std::size_t>(p)]) {
    if (!built[static_cast<std::size_t>(q)]) return true;
  }
  return false;
}

bool AssemblyOrderCheck::in_housing(const Box& blocker, const Box& box, int axis) const {
  if (fingers_.top_press()) return false;  // no housing beside the part
  const Box h = housing_region(fingers_, box, axis);
  return blocker.top() > h.level && blocker.overlaps_footprint(h);
}

bool AssemblyOrderCheck::near_tool_body(const Box& blocker, const Box& box, int axis) const {
  if (!fingers_.top_press() || blocker.top() <= box.top()) return false;
  // Every strip's body lies within the bounds of the first and the last strip's.
  const Box a = tool_body_region(fingers_, box, axis, PressStrip{});
  const Box b = tool_body_region(fingers_, box, axis,
                                 PressStrip{1, (axis == 0 ? box.ex : box.ez) - strip_length(fingers_, box, axis)});
  Box reach = a;
  reach.ex = std::max(a.i + a.ex, b.i + b.ex) - a.i;
  reach.ez = std::max(a.j + a.ez, b.j + b.ez) - a.j;
  return blocker.overlaps_footprint(reach);
}

bool AssemblyOrderCheck::after_inserting_first(const InsertionOrder& order, PartIndex p, InsertionOrder* after) const {
  const Box& pb = goal_box(p);
  if (after) after->free_axes.clear();
  for (std::size_t k = 0; k < order.parts.size(); ++k) {
    const PartIndex r = order.parts[k];
    if (r == p) {  // the parts after p saw it in place already
      if (after) {
        after->parts.assign(order.parts.begin(), order.parts.end());
        after->parts.erase(after->parts.begin() + static_cast<std::ptrdiff_t>(k));
        after->free_axes.insert(after->free_axes.end(), order.free_axes.begin() + static_cast<std::ptrdiff_t>(k) + 1,
                                order.free_axes.end());
      }
      return true;
    }
    const Box& rb = goal_box(r);
    if (covers(pb, rb)) return false;
    std::uint8_t axes = order.free_axes[k];
    for (int axis = 0; axis < 2; ++axis) {
      // Which of the top tool's strips p leaves room for needs the grid: nothing known.
      if ((axes >> axis & 1) && near_tool_body(pb, rb, axis)) return false;
      if ((axes >> axis & 1) && (in_strip(pb, rb, axis, fingers_.strip_cells) || in_housing(pb, rb, axis)))
        axes &= static_cast<std::uint8_t>(~(1 << axis));
    }
    if (!axes) return false;
    if (after) after->free_axes.push_back(axes);
  }
  return false;  // p was not missing: nothing known
}

std::vector<PartIndex> AssemblyOrderCheck::stuck_parts(const std::vector<char>& built, InsertionOrder* order) const {
  std::vector<char> present(parts_->parts.size(), 0);
  std::vector<PartIndex> missing;
  for (PartIndex p : goal_parts_) {
    present[p] = 1;
    if (!built[p]) missing.push_back(p);
  }
  OccupancyGrid grid = full_goal_;
  std::vector<PartIndex> removed;
  std::vector<std::uint8_t> axes_of_removed;
  // Taking a part out only frees space, so repeated sweeps find every part that
  // can come out; top parts come out first, so sweep from the top.
  bool progress = true;
  while (progress && !missing.empty()) {
    progress = false;
    for (std::size_t k = missing.size(); k-- > 0;) {
      const PartIndex r = missing[k];
      const std::uint8_t axes = removable_axes(r, grid, present);
      if (!axes) continue;
      grid.remove(goal_box(r));
      present[r] = 0;
      removed.push_back(r);
      axes_of_removed.push_back(axes);
      missing.erase(missing.begin() + static_cast<std::ptrdiff_t>(k));
      progress = true;
    }
  }
  if (order) {
    order->parts.assign(removed.rbegin(), removed.rend());
    order->free_axes.assign(axes_of_removed.rbegin(), axes_of_removed.rend());
  }
  return missing;
}

}  // namespace fabplan::studgrid
