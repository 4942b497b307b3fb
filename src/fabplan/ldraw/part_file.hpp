#pragma once
// One LDraw file as the measurer needs it: its header, the points of its own geometry and its
// subfile references. Colours, BFC and the control points of conditional lines are not kept.

#include <string>
#include <string_view>
#include <vector>

#include "fabplan/ldraw/geometry.hpp"

namespace fabplan::ldraw {

struct PartHeader {
  std::string title;      // the first line's text, "Duplo Brick  2 x  2"
  std::string category;   // !CATEGORY, else the title's first word (the LDraw rule for older files)
  std::string ldraw_org;  // !LDRAW_ORG type and qualifiers without the update: "Part", "Part Alias", "Primitive"
};

struct SubfileRef {
  std::string name;  // as written, "s\\3437s01.dat"
  Transform transform;
  int line = 0;
};

struct PartFile {
  PartHeader header;
  std::vector<Vec3> points;    // vertices of lines 2-5 (lines 5: the two end points only)
  std::vector<Segment> edges;  // lines 2 and 5, and the sides of triangles and quads
  std::vector<SubfileRef> subfiles;
};

// What the header says without the geometry: the title (first line), the update the file was
// released in ("2020-03" from "0 !LDRAW_ORG Part UPDATE 2020-03"; empty for ORIGINAL or none) and
// the category as PartHeader has it.
struct PartSummary {
  std::string title;
  std::string update;
  std::string category;
};
[[nodiscard]] PartSummary parse_summary(std::string_view text);

// Parses the text of one file; throws InputError(source, line, reason) on a malformed line.
[[nodiscard]] PartFile parse_part_file(std::string_view text, const std::string& source);

}  // namespace fabplan::ldraw
