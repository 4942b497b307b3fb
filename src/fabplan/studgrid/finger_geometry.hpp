#pragma once
// The gripper as the stud-grid rules see it. Side jaws (the paper's parallel gripper): how far
// the jaws open, how wide a free strip each finger needs beside the gripped face, and the
// housing over the fingers, which must pass above what stands around the grip. Default:
// Schunk WSG 50-110 (110 mm stroke, housing 146 x 50 mm) with 100 mm fingers one stud cell
// wide, gripping 8 mm above their tips.
// Top tool (insert and twist, Liu et al. 2023, as on APEX-MR's arms): it engages a strip of
// studs along an edge of the part's top, so it needs those studs free and room for its body
// over them, but no strip beside the part for fingers; it twists a part off and presses it
// down, so the strip it presses must have studs over support.

#include <cstdint>

#include "fabplan/studgrid/stud_grid_family.hpp"

namespace fabplan::studgrid {

enum class GripTool : std::uint8_t { kSideJaws, kTopPress };

struct FingerGeometry {
  GripTool tool = GripTool::kSideJaws;
  int band_cells = 2;                // top tool: studs in the strip it engages along a part's edge
  double max_opening_mm = 110.0;     // WSG 50-110 stroke
  int strip_cells = 1;               // free stud cells each finger needs beside the face
  double body_along_mm = 146.0;      // housing length along the jaw axis, centred on the grip
  double body_across_mm = 50.0;      // ... and across it (the top tool: its body's, over the strip)
  double body_above_grip_mm = 92.0;  // the housing's underside above the grip point
  // The grid the fingers work on (its pitch sizes the jaws' span and the housing in cells); the
  // problem sets it to its plate's family.
  const StudGridFamily* family = &duplo_family();

  // Whether the jaws can close on a part `cells` studs long along the jaw axis.
  // (The top tool holds any part by its studs.)
  [[nodiscard]] bool can_span(int cells) const {
    return tool == GripTool::kTopPress || cells * family->pitch_ldu * kMillimetresPerLdu <= max_opening_mm;
  }
  [[nodiscard]] bool top_press() const { return tool == GripTool::kTopPress; }
};

// The top tool holds a part by a strip of `band_cells` studs along one edge of its top (APEX-MR's
// press side and offset): the strip runs along a scene axis, lies on the part's low or high edge
// across it, and starts `offset` studs from the part's low end along it.
struct PressStrip {
  int edge = 0;    // 0: the low edge across the strip's axis, 1: the high one
  int offset = 0;  // studs from the part's low end along the axis
  friend bool operator==(const PressStrip&, const PressStrip&) = default;
};

}  // namespace fabplan::studgrid
