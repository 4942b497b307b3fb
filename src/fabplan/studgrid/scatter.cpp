#include "fabplan/studgrid/scatter.hpp"

#include "fabplan/core/input_error.hpp"
#include "fabplan/studgrid/occupancy.hpp"

namespace fabplan::studgrid {

std::uint64_t SplitMix64::next() {
  std::uint64_t z = (state_ += 0x9e3779b97f4a7c15ull);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
  return z ^ (z >> 31);
}

std::uint64_t SplitMix64::below(std::uint64_t n) {
  const std::uint64_t limit = ~std::uint64_t{0} - (~std::uint64_t{0} % n);
  std::uint64_t v;
  do {
    v = next();
  } while (v >= limit);
  return v % n;
}

namespace {

constexpr int kAttemptsPerBrick = 4000;
constexpr int kRestarts = 64;

struct Cells {
  int nx, nz;
  std::vector<char> taken;  // per plate cell
  [[nodiscard]] bool at(int i, int j) const {
    return i >= 0 && j >= 0 && i < nx && j < nz && taken[static_cast<std::size_t>(i + j * nx)];
  }
  void mark(int i, int j) {
    if (i >= 0 && j >= 0 && i < nx && j < nz) taken[static_cast<std::size_t>(i + j * nx)] = 1;
  }
};

bool try_scatter(const Layout& goal, SplitMix64& rng, bool anywhere, std::vector<GridPose>& poses) {
  const Plate& plate = goal.plate;
  Cells cells{plate.nx, plate.nz, std::vector<char>(static_cast<std::size_t>(plate.nx * plate.nz), 0)};
  if (!anywhere) {
    for (const Brick& b : goal.bricks) {
      const Box box = box_of(*b.shape, b.pose);
      for (int j = box.j; j < box.j + box.ez; ++j) {
        for (int i = box.i; i < box.i + box.ex; ++i) cells.mark(i, j);
      }
    }
  }
  poses.clear();
  for (const Brick& b : goal.bricks) {
    bool placed = false;
    for (int attempt = 0; attempt < kAttemptsPerBrick && !placed; ++attempt) {
      const int rot = static_cast<int>(rng.below(4)) % b.shape->symmetry_period();
      const Extent e = footprint_extent(*b.shape, rot);
      if (e.x > plate.nx || e.z > plate.nz) return false;
      const int i0 = static_cast<int>(rng.below(static_cast<std::uint64_t>(plate.nx - e.x + 1)));
      const int j0 = static_cast<int>(rng.below(static_cast<std::uint64_t>(plate.nz - e.z + 1)));
      bool ok = true;
      for (int j = j0 - 1; j <= j0 + e.z && ok; ++j) {
        for (int i = i0 - 1; i <= i0 + e.x && ok; ++i) ok = !cells.at(i, j);
      }
      for (int j = j0; j < j0 + e.z && ok; ++j) {
        for (int i = i0; i < i0 + e.x && ok; ++i) ok = plate.has_stud(i, j);
      }
      if (!ok) continue;
      for (int j = j0; j < j0 + e.z; ++j) {
        for (int i = i0; i < i0 + e.x; ++i) cells.mark(i, j);
      }
      poses.push_back(GridPose{i0, j0, 0, rot});
      placed = true;
    }
    if (!placed) return false;
  }
  return true;
}

}  // namespace

std::vector<LdrawPart> scatter_scene(const Layout& goal, std::uint64_t seed, bool anywhere) {
  SplitMix64 rng(seed);
  std::vector<GridPose> poses;
  bool done = false;
  for (int restart = 0; restart < kRestarts && !done; ++restart) done = try_scatter(goal, rng, anywhere, poses);
  if (!done) {
    throw InputError(goal.path, 0,
                     "--scatter: the goal's " + std::to_string(goal.bricks.size()) +
                         " bricks do not fit flat on the plate with a free stud between them" +
                         (anywhere ? "" : " and off the goal's footprint"));
  }
  std::vector<LdrawPart> parts = region_plates(goal.plate);  // the region centred on the origin
  Plate origin = goal.plate;
  origin.position = {0, 0, 0};
  origin.matrix = {1, 0, 0, 0, 1, 0, 0, 0, 1};
  for (std::size_t k = 0; k < goal.bricks.size(); ++k) {
    const Brick& b = goal.bricks[k];
    const LdrawPose pose = to_ldraw_pose(origin, *b.shape, poses[k]);
    LdrawPart part;
    part.part = b.part;
    part.colour = b.colour;
    part.position = pose.position;
    part.matrix = pose.matrix;
    parts.push_back(part);
  }
  return parts;
}

}  // namespace fabplan::studgrid
