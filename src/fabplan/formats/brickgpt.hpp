#pragma once
// BrickGPT / StableText2Brick structures (github.com/AvaLovelace1/BrickGPT, MIT licence): one
// brick a line, "HxW (x,y,z)". As their Brick class defines it (src/brickgpt/data/
// brick_structure.py, read at commit 83ca526; re-implemented, not copied): H studs along x, W
// along y, (x, y) the corner stud with the lowest coordinates, z the brick layer, 0 on the
// ground; every brick is a 1-unit-tall System brick. Blank lines are skipped.
//
// Written as LDraw on the smallest base plate (16, 32, 48 studs) that holds the structure,
// centred on it: the text has no plate of its own.

#include <string>
#include <string_view>
#include <vector>

#include "fabplan/formats/stud_structure.hpp"

namespace fabplan::formats {

struct BrickGptBrick {
  int line = 0;
  int h = 0;  // studs along x
  int w = 0;  // studs along y
  int x = 0;
  int y = 0;
  int z = 0;  // layer: 0 on the ground
};

// Every bad line is named (file, line, reason), all at once, as one InputError.
[[nodiscard]] std::vector<BrickGptBrick> parse_brickgpt(std::string_view text, const std::string& file);
// Whether a line has the form "HxW (x,y,z)" (what detection looks at).
[[nodiscard]] bool is_brickgpt_line(std::string_view line);

// The bricks on a base plate: layer z at level z + 1, the footprints' bounding box centred.
// Throws InputError when the structure is wider than the 48x48 plate.
[[nodiscard]] StudStructure brickgpt_structure(const std::vector<BrickGptBrick>& bricks, const std::string& file);
[[nodiscard]] std::string brickgpt_ldraw(std::string_view text, const std::string& path);

}  // namespace fabplan::formats
