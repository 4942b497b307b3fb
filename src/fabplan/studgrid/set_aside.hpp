#pragma once
// Clearing the site: parts that lie where the goal will stand (or where its
// fingers will need room) have to be moved out of the way, and a held part
// that cannot go to its goal yet needs somewhere to wait. The skill proposes a
// small set of good free places for that, not every cell: on the plate, off
// the goal's footprint and finger room, with a free stud around them so they
// block no other pick, nearest first to where the part lay in the scene.

#include <vector>

#include "fabplan/studgrid/finger_geometry.hpp"
#include "fabplan/studgrid/world.hpp"

namespace fabplan::studgrid {

class SetAside {
 public:
  SetAside(const StudGridParts& parts, const FingerGeometry& fingers);

  // Standing part p, not built, lying on the goal's footprint: it must move.
  [[nodiscard]] bool in_the_way(const StudGridWorld& world, PartIndex p) const;
  // ... or beside it, where the fingers of a goal brick may need room: it may have to move.
  [[nodiscard]] bool maybe_in_the_way(const StudGridWorld& world, PartIndex p) const;

  // Up to `count` free level-0 poses for part p (held, so not in the grid).
  void places(const StudGridWorld& world, PartIndex p, int count, std::vector<GridPose>& out) const;

 private:
  [[nodiscard]] static bool touches(const std::vector<char>& mask, const Plate& plate, const Box& box);
  // Keep-out cells in a rectangle on the plate (summed-area table).
  [[nodiscard]] int keep_out_count(int i0, int j0, int ex, int ez) const;
  // maybe_in_the_way's answer for a box.
  [[nodiscard]] bool on_keep_out(const Box& box) const;

  const StudGridParts* parts_;
  FingerGeometry fingers_;
  std::vector<char> footprint_;            // plate cells under the goal
  std::vector<char> keep_out_;             // ... and its finger strips
  mutable std::vector<int> keep_out_sat_;  // summed-area table of keep_out_, built on first use
  // Per part, where it lay in the scene: on the keep-out (1), not (0), not yet asked (-1). Most
  // parts still lie there, and the search asks about every part in every situation.
  mutable std::vector<signed char> scene_on_keep_out_;
};

}  // namespace fabplan::studgrid
