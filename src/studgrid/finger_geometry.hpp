#pragma once
// The gripper as the stud-grid rules see it. Side jaws (the paper's parallel gripper): how far
// the jaws open, how wide a free strip each finger needs beside the gripped face, and the
// housing over the fingers, which must pass above what stands around the grip. Default:
// Schunk WSG 50-110 (110 mm stroke, housing 146 x 50 mm) with 100 mm fingers one stud cell
// wide, gripping 8 mm above their tips.
// Top tool (insert and twist, Liu et al. 2023, as on APEX-MR's arms): it engages a band of
// the part's top studs at one end, so it needs those studs free and room above for its body,
// but no strip beside the part; it twists a part off and presses it down, so the studs it
// presses must stand over support.

#include <cstdint>

#include "studgrid/stud_grid_family.hpp"

namespace fabplan::studgrid {

enum class GripTool : std::uint8_t { kSideJaws, kTopPress };

struct FingerGeometry {
  GripTool tool = GripTool::kSideJaws;
  int band_cells = 2;                // top tool: rows of studs it engages at one end of the part's long side
  double max_opening_mm = 110.0;     // WSG 50-110 stroke
  int strip_cells = 1;               // free stud cells each finger needs beside the face
  double body_along_mm = 146.0;      // housing length along the jaw axis, centred on the grip
  double body_across_mm = 50.0;      // ... and across it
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

}  // namespace fabplan::studgrid
