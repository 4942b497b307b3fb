#include "fabplan/studgrid/occupancy.hpp"

#include <algorithm>
#include <array>

namespace fabplan::studgrid {
namespace {

// Bits [from, to) of a 128-bit mask split into two words.
constexpr std::uint64_t word_bits(int from, int to, int word) {
  const int lo = std::max(from, word * 64);
  const int hi = std::min(to, word * 64 + 64);
  if (lo >= hi) return 0;
  const int n = hi - lo;
  const std::uint64_t ones = n == 64 ? ~std::uint64_t{0} : ((std::uint64_t{1} << n) - 1);
  return ones << (lo - word * 64);
}

// Per level: the bits of that level and all above it (the rules' most frequent question).
struct LevelMask {
  std::uint64_t lo = 0, hi = 0;
};
constexpr std::array<LevelMask, kMaxLevels> at_or_above_masks() {
  std::array<LevelMask, kMaxLevels> out{};
  for (int l = 0; l < kMaxLevels; ++l) {
    out[static_cast<std::size_t>(l)] = {word_bits(l, kMaxLevels, 0), word_bits(l, kMaxLevels, 1)};
  }
  return out;
}
constexpr std::array<LevelMask, kMaxLevels> kAtOrAbove = at_or_above_masks();

}  // namespace

Box box_of(const PartShape& shape, const GridPose& pose) {
  const Extent e = footprint_extent(shape, pose.rot);
  return Box{pose.i, pose.j, e.x, e.z, pose.level, shape.height_levels};
}

bool plugs_into_plate(const Plate& plate, const Box& box) {
  if (box.level != 0) return false;
  for (int j = box.j; j < box.j + box.ez; ++j) {
    for (int i = box.i; i < box.i + box.ex; ++i) {
      if (plate.has_stud(i, j)) return true;
    }
  }
  return false;
}

OccupancyGrid::OccupancyGrid(int nx, int nz)
    : OccupancyGrid(-kGridMargin, -kGridMargin, nx + 2 * kGridMargin, nz + 2 * kGridMargin) {}

OccupancyGrid::OccupancyGrid(int i0, int j0, int width, int depth)
    : i0_(i0), j0_(j0), i1_(i0 + width), j1_(j0 + depth), width_(static_cast<std::size_t>(width)) {
  columns_.assign(width_ * static_cast<std::size_t>(depth), Column{});
}

bool OccupancyGrid::contains(const Box& b) const {
  return in_grid(b.i, b.j) && in_grid(b.i + b.ex - 1, b.j + b.ez - 1) && b.level >= 0 && b.top() <= kMaxLevels;
}

void OccupancyGrid::clear() {
  std::fill(columns_.begin(), columns_.end(), Column{});
  level_cells_.fill(0);
  used_ = Column{};
}

void OccupancyGrid::count_levels(const Box& b, int sign) {
  for (int l = std::max(b.level, 0); l < std::min(b.top(), kMaxLevels); ++l) {
    int& n = level_cells_[static_cast<std::size_t>(l)];
    n += sign * b.ex * b.ez;
    std::uint64_t& word = l < 64 ? used_.lo : used_.hi;
    const std::uint64_t bit = std::uint64_t{1} << (l % 64);
    word = n > 0 ? (word | bit) : (word & ~bit);
  }
}

void OccupancyGrid::add(const Box& b) {
  count_levels(b, +1);
  const std::uint64_t lo = word_bits(b.level, b.top(), 0);
  const std::uint64_t hi = word_bits(b.level, b.top(), 1);
  for (int j = b.j; j < b.j + b.ez; ++j) {
    for (int i = b.i; i < b.i + b.ex; ++i) {
      Column& c = columns_[index(i, j)];
      c.lo |= lo;
      c.hi |= hi;
    }
  }
}

void OccupancyGrid::remove(const Box& b) {
  count_levels(b, -1);
  const std::uint64_t lo = ~word_bits(b.level, b.top(), 0);
  const std::uint64_t hi = ~word_bits(b.level, b.top(), 1);
  for (int j = b.j; j < b.j + b.ez; ++j) {
    for (int i = b.i; i < b.i + b.ex; ++i) {
      Column& c = columns_[index(i, j)];
      c.lo &= lo;
      c.hi &= hi;
    }
  }
}

bool OccupancyGrid::rect_any_at_or_above(int i0, int j0, int ex, int ez, int level) const {
  if (level >= kMaxLevels) return false;
  const LevelMask& at_or_above = kAtOrAbove[static_cast<std::size_t>(std::max(level, 0))];
  const std::uint64_t lo = at_or_above.lo;
  const std::uint64_t hi = at_or_above.hi;
  if (((used_.lo & lo) | (used_.hi & hi)) == 0) return false;  // nothing that high anywhere
  // Cells outside the grid hold nothing: clip the rectangle.
  const int ia = std::max(i0, i0_);
  const int ib = std::min(i0 + ex, i1_);
  const int ja = std::max(j0, j0_);
  const int jb = std::min(j0 + ez, j1_);
  for (int j = ja; j < jb; ++j) {
    for (int i = ia; i < ib; ++i) {
      const Column& c = columns_[index(i, j)];
      if ((c.lo & lo) | (c.hi & hi)) return true;
    }
  }
  return false;
}

bool OccupancyGrid::any_at_or_above(const Box& b, int level) const {
  return rect_any_at_or_above(b.i, b.j, b.ex, b.ez, level);
}

bool OccupancyGrid::finger_strips_free(const Box& b, int axis, int strip) const {
  if (axis == 0) {
    return !rect_any_at_or_above(b.i - strip, b.j, strip, b.ez, b.level) &&
           !rect_any_at_or_above(b.i + b.ex, b.j, strip, b.ez, b.level);
  }
  return !rect_any_at_or_above(b.i, b.j - strip, b.ex, strip, b.level) &&
         !rect_any_at_or_above(b.i, b.j + b.ez, b.ex, strip, b.level);
}

}  // namespace fabplan::studgrid
