#include "fabplan/studgrid/set_aside.hpp"

#include <algorithm>
#include <cstdlib>

namespace fabplan::studgrid {

SetAside::SetAside(const StudGridParts& parts, const FingerGeometry& fingers)
    : parts_(&parts),
      fingers_(fingers),
      footprint_(static_cast<std::size_t>(parts.plate.nx * parts.plate.nz), 0),
      keep_out_(footprint_.size(), 0) {
  const Plate& plate = parts.plate;
  auto mark = [&](std::vector<char>& mask, const Box& b, int grow) {
    for (int j = std::max(0, b.j - grow); j < std::min(plate.nz, b.j + b.ez + grow); ++j) {
      for (int i = std::max(0, b.i - grow); i < std::min(plate.nx, b.i + b.ex + grow); ++i) {
        mask[static_cast<std::size_t>(i + j * plate.nx)] = 1;
      }
    }
  };
  for (std::size_t p = 1; p < parts.parts.size(); ++p) {
    if (!parts.parts[p].goal_pose) continue;
    const Box b = parts.goal_box(static_cast<PartIndex>(p));
    mark(footprint_, b, 0);
    mark(keep_out_, b, fingers.strip_cells);
  }
}

int SetAside::keep_out_count(int i0, int j0, int ex, int ez) const {
  const Plate& plate = parts_->plate;
  const int w = plate.nx;
  if (keep_out_sat_.empty()) {  // built on first use: most plans never set anything aside
    keep_out_sat_.assign(static_cast<std::size_t>((plate.nx + 1) * (plate.nz + 1)), 0);
    for (int j = 1; j <= plate.nz; ++j) {
      for (int i = 1; i <= plate.nx; ++i) {
        keep_out_sat_[static_cast<std::size_t>(i + j * (w + 1))] =
            keep_out_sat_[static_cast<std::size_t>(i - 1 + j * (w + 1))] +
            keep_out_sat_[static_cast<std::size_t>(i + (j - 1) * (w + 1))] -
            keep_out_sat_[static_cast<std::size_t>(i - 1 + (j - 1) * (w + 1))] +
            keep_out_[static_cast<std::size_t>(i - 1 + (j - 1) * w)];
      }
    }
  }
  auto at = [&](int a, int b) { return keep_out_sat_[static_cast<std::size_t>(a + b * (w + 1))]; };
  return at(i0 + ex, j0 + ez) - at(i0, j0 + ez) - at(i0 + ex, j0) + at(i0, j0);
}

bool SetAside::touches(const std::vector<char>& mask, const Plate& plate, const Box& b) {
  for (int j = std::max(0, b.j); j < std::min(plate.nz, b.j + b.ez); ++j) {
    for (int i = std::max(0, b.i); i < std::min(plate.nx, b.i + b.ex); ++i) {
      if (mask[static_cast<std::size_t>(i + j * plate.nx)]) return true;
    }
  }
  return false;
}

bool SetAside::in_the_way(const StudGridWorld& world, PartIndex p) const {
  return world.state(p) == PartState::kStanding && !world.built(p) && touches(footprint_, parts_->plate, world.box(p));
}

bool SetAside::maybe_in_the_way(const StudGridWorld& world, PartIndex p) const {
  if (world.state(p) != PartState::kStanding || world.built(p)) return false;
  if (world.pose(p) != parts_->parts[static_cast<std::size_t>(p)].scene_pose) return on_keep_out(world.box(p));
  if (scene_on_keep_out_.size() != world.part_count()) scene_on_keep_out_.assign(world.part_count(), -1);
  signed char& known = scene_on_keep_out_[static_cast<std::size_t>(p)];
  if (known < 0) known = on_keep_out(world.box(p)) ? 1 : 0;
  return known == 1;
}

bool SetAside::on_keep_out(const Box& b) const {
  // The part's cells on the plate, counted in the summed-area table.
  const Plate& plate = parts_->plate;
  const int i0 = std::max(0, b.i);
  const int j0 = std::max(0, b.j);
  const int i1 = std::min(plate.nx, b.i + b.ex);
  const int j1 = std::min(plate.nz, b.j + b.ez);
  return i0 < i1 && j0 < j1 && keep_out_count(i0, j0, i1 - i0, j1 - j0) > 0;
}

void SetAside::places(const StudGridWorld& world, PartIndex p, int count, std::vector<GridPose>& out) const {
  const StudGridPart& part = parts_->parts[static_cast<std::size_t>(p)];
  const PartShape& shape = *part.shape;
  const Plate& plate = parts_->plate;
  struct Candidate {
    int cost;  // distance from where the part lay in the scene, +1 for a turn
    GridPose pose;
  };
  std::vector<Candidate> found;
  auto try_at = [&](int i, int j, int rot, int cost) {
    const Extent e = footprint_extent(shape, rot);
    if (i < 0 || j < 0 || i + e.x > plate.nx || j + e.z > plate.nz) return;
    if (keep_out_count(i, j, e.x, e.z) > 0) return;
    // Free with a stud of room all round: it then blocks no finger strip of its neighbours.
    const Box box{i, j, e.x, e.z, 0, shape.height_levels};
    if (world.used_columns(i - 1, j - 1, e.x + 2, e.z + 2) > 0 || !world.on_plate_studs(box)) return;
    found.push_back(Candidate{cost, GridPose{i, j, 0, rot}});
  };
  // Rings of growing distance around the scene pose; a candidate of cost c is
  // final once every ring up to c has been searched.
  const GridPose& home = part.scene_pose;
  const int max_distance = plate.nx + plate.nz;
  for (int d = 0; d <= max_distance; ++d) {
    for (int di = -d; di <= d; ++di) {
      const int dj = d - std::abs(di);
      for (int sign : {1, -1}) {
        if (dj == 0 && sign < 0) continue;
        for (int rot = 0; rot < shape.symmetry_period(); ++rot) {
          try_at(home.i + di, home.j + sign * dj, rot, d + (rot != home.rot ? 1 : 0));
        }
      }
    }
    const auto settled = std::count_if(found.begin(), found.end(), [&](const Candidate& c) { return c.cost <= d; });
    if (settled >= count) break;
  }
  std::stable_sort(found.begin(), found.end(), [](const Candidate& a, const Candidate& b) { return a.cost < b.cost; });
  for (std::size_t k = 0; k < found.size() && k < static_cast<std::size_t>(count); ++k) out.push_back(found[k].pose);
}

}  // namespace fabplan::studgrid
