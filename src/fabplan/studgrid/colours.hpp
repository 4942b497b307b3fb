#pragma once
// LDraw colour codes and names (data/duplo/ldraw_colours.tsv, compiled in).

#include <string>

namespace fabplan::studgrid {

struct LdrawColour {
  int code = 0;
  std::string name;  // "Yellow", "Light_Grey"
  std::string rgb;   // "#FAC80A"
};

// The colour for an LDraw code; unknown codes get name "colour N" and rgb "#808080".
[[nodiscard]] const LdrawColour& ldraw_colour(int code);
// Lower-case name with spaces: "yellow", "light grey".
[[nodiscard]] std::string colour_name(int code);

}  // namespace fabplan::studgrid
