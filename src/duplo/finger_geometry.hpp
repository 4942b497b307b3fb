#pragma once
// The parallel gripper as the DUPLO rules see it: how far the jaws open and
// how wide a free strip each finger needs beside the gripped face.
// Default: Schunk WSG 50-110 (110 mm stroke) with fingers one stud cell wide.

namespace fabplan::duplo {

inline constexpr double kMillimetresPerLdu = 0.4;
inline constexpr int kLduPerStud = 40;

struct FingerGeometry {
  double max_opening_mm = 110.0;  // WSG 50-110 stroke
  int strip_cells = 1;            // free stud cells each finger needs beside the face

  // Whether the jaws can close on a part `cells` studs long along the jaw axis.
  [[nodiscard]] bool can_span(int cells) const { return cells * kLduPerStud * kMillimetresPerLdu <= max_opening_mm; }
};

}  // namespace fabplan::duplo
