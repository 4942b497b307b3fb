#pragma once
// Stud-cell occupancy: one 128-bit level mask per stud column, over the plate
// and a margin around it (parts may hang over the edge). The questions the
// rules ask ("anything at or above this level here?") are a few mask tests.

#include <array>
#include <cstdint>
#include <vector>

#include "fabplan/studgrid/catalogue.hpp"
#include "fabplan/studgrid/layout.hpp"

namespace fabplan::studgrid {

inline constexpr int kMaxLevels = 128;
inline constexpr int kGridMargin = 10;  // cells around the plate where parts may hang

// The cells a part takes: footprint [i, i+ex) x [j, j+ez), levels [level, level+height).
struct Box {
  int i = 0;
  int j = 0;
  int ex = 0;
  int ez = 0;
  int level = 0;
  int height = 0;
  [[nodiscard]] int top() const { return level + height; }
  [[nodiscard]] bool overlaps_footprint(const Box& o) const {
    return i < o.i + o.ex && o.i < i + ex && j < o.j + o.ez && o.j < j + ez;
  }
};

[[nodiscard]] Box box_of(const PartShape& shape, const GridPose& pose);
// Whether a part with this box plugs into the plate: its bottom at level 0
// over at least one of the plate's studs.
[[nodiscard]] bool plugs_into_plate(const Plate& plate, const Box& box);

class OccupancyGrid {
 public:
  OccupancyGrid() = default;
  // The plate's nx-by-nz cells with kGridMargin cells around them.
  OccupancyGrid(int nx, int nz);
  // Any window of cells: [i0, i0+width) x [j0, j0+depth).
  OccupancyGrid(int i0, int j0, int width, int depth);

  [[nodiscard]] bool contains(const Box& box) const;  // inside plate + margin, below kMaxLevels
  void clear();
  void add(const Box& box);
  void remove(const Box& box);
  // Any cell occupied in the footprint of `box` at `level` or higher.
  [[nodiscard]] bool any_at_or_above(const Box& box, int level) const;
  // The jaws close along scene X (axis 0) or Z (axis 1): the strips of `strip`
  // cells beside the two faces perpendicular to that axis, along the whole
  // face, must be empty at the box's levels and above.
  [[nodiscard]] bool finger_strips_free(const Box& box, int axis, int strip) const;
  // Any cell occupied in the rectangle [i0, i0+ex) x [j0, j0+ez) at `level` or higher.
  [[nodiscard]] bool rect_any_at_or_above(int i0, int j0, int ex, int ez, int level) const;
  // Whether anything occupies the column at (i, j).
  bool operator==(const OccupancyGrid&) const = default;
  [[nodiscard]] bool column_used(int i, int j) const {
    if (!in_grid(i, j)) return false;
    const Column& c = columns_[index(i, j)];
    return (c.lo | c.hi) != 0;
  }

 private:
  struct Column {
    std::uint64_t lo = 0;  // levels 0..63
    std::uint64_t hi = 0;  // levels 64..127
    bool operator==(const Column&) const = default;
  };
  [[nodiscard]] bool in_grid(int i, int j) const { return i >= i0_ && j >= j0_ && i < i1_ && j < j1_; }
  [[nodiscard]] std::size_t index(int i, int j) const {
    return static_cast<std::size_t>(i - i0_) + static_cast<std::size_t>(j - j0_) * width_;
  }
  void count_levels(const Box& box, int sign);

  int i0_ = 0;  // window [i0_, i1_) x [j0_, j1_)
  int j0_ = 0;
  int i1_ = 0;
  int j1_ = 0;
  std::size_t width_ = 0;
  std::vector<Column> columns_;
  std::array<int, kMaxLevels> level_cells_{};  // occupied cells per level, for a quick "nothing that high"
  Column used_;                                // the levels with any cell occupied
};

}  // namespace fabplan::studgrid
