#include "fabplan/studgrid/structure_generators.hpp"

#include <algorithm>
#include <stdexcept>

#include "fabplan/core/enum_names.hpp"
#include "fabplan/studgrid/scatter.hpp"
#include "fabplan/studgrid/stud_grid_family.hpp"

namespace fabplan::studgrid {
namespace {

constexpr int kPlate = 24;
constexpr int kRows = 6;        // rows of structure along X, at j = 1, 5, 9, ...: two studs deep, two apart
constexpr int kMaxLevel = 100;  // keep well below the 128 levels of the occupancy masks

struct Placed {
  bool wide;  // 2x4 along X, else 2x2
  int i;
  int j;
  int level;
};

LdrawPart to_part(const Placed& b, int colour) {
  LdrawPart p;
  p.part = b.wide ? "3011.dat" : "3437.dat";
  p.colour = colour;
  // DUPLO bricks on the 24x24 plate 4268, whose centre is the origin.
  const StudGridFamily& grid = duplo_family();
  const double half = grid.half_pitch_ldu();
  const double corner = -half * kPlate;
  const int ex = b.wide ? 4 : 2;
  p.position = {corner + grid.pitch_ldu * b.i + half * ex, -grid.level_ldu * (b.level + grid.brick_levels()),
                corner + grid.pitch_ldu * b.j + half * 2};
  p.matrix = {1, 0, 0, 0, 1, 0, 0, 0, 1};
  return p;
}

int row_j(int row) { return 1 + 4 * row; }

// Running bond in one row: courses of 2x4 offset by two studs, 2x2 at the ends.
void bond_course(int row, int course, std::vector<Placed>& out) {
  const int level = 2 * course;
  if (course % 2 == 0) {
    for (int i = 2; i + 4 <= 22; i += 4) out.push_back({true, i, row_j(row), level});
  } else {
    out.push_back({false, 2, row_j(row), level});
    for (int i = 4; i + 4 <= 20; i += 4) out.push_back({true, i, row_j(row), level});
    out.push_back({false, 20, row_j(row), level});
  }
}

void walls(int n, std::vector<Placed>& out) {
  for (int row = 0; row < kRows; ++row) {
    for (int course = 0; 2 * course <= kMaxLevel && static_cast<int>(out.size()) < n; ++course) {
      bond_course(row, course, out);
    }
  }
}

// 2x2 columns two studs apart along each row.
void towers(int n, std::vector<Placed>& out) {
  const int per_row = 5;  // i = 2, 6, 10, 14, 18
  const int columns = kRows * per_row;
  const int height = std::max(1, (n + columns - 1) / columns);
  for (int c = 0; c < columns && static_cast<int>(out.size()) < n; ++c) {
    for (int k = 0; k < height && static_cast<int>(out.size()) < n; ++k) {
      out.push_back({false, 2 + 4 * (c % per_row), row_j(c / per_row), 2 * k});
    }
  }
}

// In each row a stepped triangle (5 bricks, then 4 offset by two studs, ...,
// then 1) on a plinth of running bond as high as the brick count needs.
void pyramids(int n, std::vector<Placed>& out) {
  const int per_row = (n + kRows - 1) / kRows;
  int plinth = std::max(0, (per_row - 15 + 4) / 5);  // running-bond courses hold five bricks each
  plinth += plinth % 2;                              // an even number: the triangle's base course lies on a full course
  for (int row = 0; row < kRows && static_cast<int>(out.size()) < n; ++row) {
    for (int course = 0; course < plinth; ++course) bond_course(row, course, out);
    for (int course = 0; course < 5; ++course) {
      for (int k = 0; k < 5 - course; ++k) {
        out.push_back({true, 2 + 2 * course + 4 * k, row_j(row), 2 * plinth + 2 * course});
      }
    }
  }
}

// Bricks dropped at random places of the rows, each landing on whatever is highest under it.
void random_stable(int n, std::uint64_t seed, std::vector<Placed>& out) {
  SplitMix64 rng(seed);
  std::vector<std::vector<int>> top(kRows, std::vector<int>(kPlate, 0));  // per row, per stud column
  int attempts = 0;
  while (static_cast<int>(out.size()) < n && ++attempts < 100 * n + 1000) {
    const int row = static_cast<int>(rng.below(kRows));
    const bool wide = rng.below(2) != 0;
    const int ex = wide ? 4 : 2;
    const int i = 1 + static_cast<int>(rng.below(static_cast<std::uint64_t>(kPlate - 2 - ex)));
    int level = 0;
    for (int c = i; c < i + ex; ++c)
      level = std::max(level, top[static_cast<std::size_t>(row)][static_cast<std::size_t>(c)]);
    if (level + 2 > kMaxLevel) continue;
    for (int c = i; c < i + ex; ++c) top[static_cast<std::size_t>(row)][static_cast<std::size_t>(c)] = level + 2;
    out.push_back({wide, i, row_j(row), level});
  }
}

}  // namespace

constexpr std::array kStructureKindNames{"walls", "towers", "pyramids", "random"};
static_assert(names_cover(kStructureKindNames, StructureKind::kRandom));

const char* to_string(StructureKind kind) { return enum_name(kind, kStructureKindNames); }

const std::vector<StructureKind>& all_structure_kinds() {
  static const std::vector<StructureKind> kinds = {StructureKind::kWalls, StructureKind::kTowers,
                                                   StructureKind::kPyramids, StructureKind::kRandom};
  return kinds;
}

std::vector<LdrawPart> generate_structure(StructureKind kind, int bricks, std::uint64_t seed) {
  std::vector<Placed> placed;
  switch (kind) {
    case StructureKind::kWalls:
      walls(bricks, placed);
      break;
    case StructureKind::kTowers:
      towers(bricks, placed);
      break;
    case StructureKind::kPyramids:
      pyramids(bricks, placed);
      break;
    case StructureKind::kRandom:
      random_stable(bricks, seed, placed);
      break;
  }
  if (static_cast<int>(placed.size()) < bricks) {
    throw std::invalid_argument(std::string(to_string(kind)) + ": " + std::to_string(bricks) +
                                " bricks do not fit on the plate");
  }
  placed.resize(static_cast<std::size_t>(bricks));
  std::vector<LdrawPart> parts;
  LdrawPart plate;
  plate.part = "4268.dat";
  plate.colour = 71;
  plate.matrix = {1, 0, 0, 0, 1, 0, 0, 0, 1};
  parts.push_back(plate);
  const int colours[] = {4, 14, 1, 2};
  for (std::size_t k = 0; k < placed.size(); ++k) parts.push_back(to_part(placed[k], colours[k % 4]));
  return parts;
}

}  // namespace fabplan::studgrid
