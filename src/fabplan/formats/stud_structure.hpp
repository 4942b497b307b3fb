#pragma once
// A structure of LEGO System bricks on one square base plate, as the outside formats describe it
// (APEX-MR task files, BrickGPT text): stud cells and brick levels, no geometry. Written as LDraw
// with the library's own conventions (read from the part files, see docs/formats.md): a brick's
// origin is the centre of its top face, studs up toward -y; a part's long side lies along x;
// the base plate's top face is y = 0 with its centre at the origin; pitch 20 LDU, brick 24 LDU.

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace fabplan::formats {

inline constexpr int kSystemPitchLdu = 20;
inline constexpr int kSystemBrickHeightLdu = 24;

// One brick: its footprint's corner stud cell (the lowest x and y) on the plate's grid, cell
// (0, 0) at the plate's corner, and its level (1 = standing on the plate).
struct StudBrick {
  int x = 0;
  int y = 0;
  int level = 1;
  int size_x = 1;    // studs along x
  int size_y = 1;    // studs along y
  int colour = 4;    // LDraw colour code
  std::string note;  // where the brick comes from, written as an LDraw comment before it

  [[nodiscard]] bool covers(int cell_x, int cell_y) const {
    return cell_x >= x && cell_x < x + size_x && cell_y >= y && cell_y < y + size_y;
  }
};

struct StudStructure {
  int plate_studs = 48;  // the square base plate's side, in studs
  std::vector<StudBrick> bricks;
};

// The LDraw part of a System brick of a x b studs (either order), e.g. 2x4 -> "3001.dat"; none
// for sizes LEGO does not make as a plain brick.
[[nodiscard]] std::optional<std::string_view> system_brick_part(int a, int b);
// "1x1, 1x2, ... 2x10": the sizes system_brick_part knows, for messages.
[[nodiscard]] std::string system_brick_sizes();
// The LDraw base plate of that many studs a side (16, 32, 48); none for other sizes.
[[nodiscard]] std::optional<std::string_view> system_baseplate_part(int studs);
// The smallest base plate that holds `studs` a side; none when even the 48x48 does not.
[[nodiscard]] std::optional<int> smallest_baseplate_for(int studs);
// A default colour per brick size, so sizes tell apart in an editor.
[[nodiscard]] int colour_for_size(int a, int b);

// The structure as an LDraw model: `header` lines first (as "0 " comments; the first is the
// title), then the base plate, then each brick, after its note. Bricks must have parts
// (system_brick_part) and lie on the plate: the readers check both.
[[nodiscard]] std::string structure_ldraw(const StudStructure& structure, const std::vector<std::string>& header);

}  // namespace fabplan::formats
