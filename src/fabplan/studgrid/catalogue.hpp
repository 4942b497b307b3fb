#pragma once
// The stud-grid part catalogue (every family's tables): which LDraw part files fabplan knows and their grid
// geometry. Loaded from a TSV table (data/duplo/duplo_parts.tsv, measured from the LDraw
// library by `fabplan catalogue` and compiled in), extensible at run time with more rows.

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

#include "fabplan/ldraw/model_file.hpp"
#include "fabplan/studgrid/stud_grid_family.hpp"

namespace fabplan::studgrid {

enum class PartKind { kBrick, kPlate, kBaseplate };

// Geometry of one part in stud cells and levels of its family (DUPLO: pitch 40 LDU, level 24 LDU;
// LEGO System: pitch 20 LDU, level 8 LDU, a plate).
struct PartShape {
  std::string file;       // normalised name, e.g. "3437.dat"
  std::string title;      // "Duplo Brick  2 x  2"
  std::string canonical;  // file of the part it is an alias of ("31460.dat" -> "3437.dat"), else == file
  PartKind kind = PartKind::kBrick;
  int studs_x = 0;        // footprint along the part's local X
  int studs_z = 0;        // footprint along the part's local Z
  int height_levels = 0;  // body height in levels: DUPLO brick 2 (4 for x2), System brick 3; plate 1; base plate 0
  bool studless_corners = false;  // base plate without studs on its four corner cells (4268)
  int brick_levels = 2;           // the family's standard brick in levels (DUPLO 2, System 3), to name heights
  const StudGridFamily* family = &duplo_family();  // the grid of its cells and levels (from_tsv's family)

  // Quarter turns about the vertical that map the footprint onto itself:
  // 1 for a square footprint (any turn), 2 for a rectangle (half turn), used to
  // canonicalise rotations.
  [[nodiscard]] int symmetry_period() const { return studs_x == studs_z ? 1 : 2; }
};

using ldraw::normalise_part_name;

class PartCatalogue {
 public:
  // The table compiled into the program.
  [[nodiscard]] static PartCatalogue builtin();
  // Every family's table compiled in: DUPLO, then LEGO System (whose rows win for the System parts
  // the DUPLO table names as foreign). A model's family is then chosen from its parts.
  [[nodiscard]] static PartCatalogue builtin_families();
  // Parses TSV text in the format of duplo_parts.tsv (header row first) for `family`'s grid. With
  // a `kind` column (brick, plate, baseplate, alias, not-buildable; `target` names an alias's part)
  // only rows of a buildable kind become shapes. Without one (the 11-column format), rows whose
  // studs are not on the family's pitch (LEGO System parts in a DUPLO table) are skipped and titles
  // "=T" alias the row titled T. Every row is known by title; every shape points at `family` (one
  // of the static families). Throws InputError(source_name, line, reason) on a malformed row.
  [[nodiscard]] static PartCatalogue from_tsv(std::string_view text, const std::string& source_name,
                                              const StudGridFamily& family = duplo_family());

  // Adds or replaces rows from another table (same format).
  void merge(const PartCatalogue& other);

  // nullptr when unknown. Accepts any spelling normalise_part_name accepts, and a name without
  // ".dat" ("3011"); not a subpart ("s/3437s01.dat"). A printed, patterned or stickered variant
  // the table lacks ("3437pe1", "3011p01", "3011d01", "4066bp0a") gets its base part's shape.
  [[nodiscard]] const PartShape* find(std::string_view name) const;
  [[nodiscard]] const std::vector<PartShape>& shapes() const { return shapes_; }
  // The display names of the families of its shapes, in table order: "DUPLO", "DUPLO or LEGO System".
  [[nodiscard]] std::string family_names() const;
  // The LDraw title of any part the table lists, buildable or not ("3001.dat" -> "Brick  2 x  4"),
  // so that a part that is not a brick on the stud grid is named for what it is. A variant the
  // table lacks gets its base part's title.
  [[nodiscard]] std::optional<std::string> known_title(std::string_view name) const;
  // The name a part is planned and shown under: an alias's target ("31460.dat" -> "3437.dat"),
  // else the part's own catalogue key, so a printed variant keeps its print ("3437pe1" ->
  // "3437pe1.dat"). Parts of one name and colour are interchangeable.
  [[nodiscard]] std::string part_name(std::string_view name) const;

 private:
  struct AliasRow {  // a row that is planned as another part, resolved once that part is known
    std::string file;
    std::string title;
    std::string target;
  };
  void add_shape(PartShape shape);
  void resolve_aliases();
  [[nodiscard]] const PartShape* find_exact(const std::string& key) const;

  std::vector<PartShape> shapes_;
  std::unordered_map<std::string, std::size_t> index_;  // file -> shapes_ position
  std::unordered_map<std::string, std::string> known_;  // file -> title, every row (a later table's wins)
  std::vector<AliasRow> aliases_;
};

// The catalogue key of a name: normalised, with ".dat" when it has no extension; empty for a
// subpart ("parts/s/3437s01.dat"), which no model places.
[[nodiscard]] std::string part_lookup_key(std::string_view name);

// The part a printed, patterned or stickered variant is made from, by LDraw's suffixes:
// "3437pe1.dat" -> "3437.dat", "3011p01d01.dat" -> "3011p01.dat"; empty when there is no suffix.
[[nodiscard]] std::string variant_base(std::string_view key);

// A short human description: "2x4 brick", "2x2x2 brick", "2x4 plate", "24x24 base plate"; heights
// in standard bricks of the part's family ("2x4x1.5" DUPLO, "1x1x0.667" System).
[[nodiscard]] std::string describe_shape(const PartShape& shape);

}  // namespace fabplan::studgrid
