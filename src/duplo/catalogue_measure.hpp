#pragma once
// Which parts of an LDraw library fabplan can build with, measured from the part files: a part
// is a brick, plate or base plate when its box is a whole number of stud cells, studs fill every
// cell on top, its body is a whole number of levels high (a base plate 4 LDU) and nothing sticks
// out. Aliases and moved parts resolve to their target; every other DUPLO part is listed as
// known but not buildable, with its title.

#include <string>
#include <vector>

#include "ldraw/geometry.hpp"
#include "ldraw/library.hpp"
#include "ldraw/measure.hpp"

namespace fabplan::duplo {

enum class RowKind { kBrick, kPlate, kBaseplate, kAlias, kNotBuildable };

[[nodiscard]] const char* to_string(RowKind kind);

struct CatalogueRow {
  std::string file;  // "3437.dat"
  std::string title;
  std::string category;
  RowKind kind = RowKind::kNotBuildable;
  std::string target;  // an alias's buildable part, "3437.dat"; else empty
  std::string reason;  // why a part is not buildable ("studs do not fill the top"), for the report
  ldraw::Box bbox;     // empty for a part without geometry
  std::vector<ldraw::Vec3> top_studs;
  int anti_studs = 0;  // tubes and sockets below
};

// The DUPLO stud and anti-stud primitives (stud7, stud7a, stud20 on top; stud8, stud8a, stud11 below).
[[nodiscard]] ldraw::StudPrimitives duplo_stud_primitives();

// The kind a measured part has on the stud grid, or kNotBuildable with the reason in `row`.
[[nodiscard]] CatalogueRow classify_part(const ldraw::PartMeasurement& part);

struct MeasuredCatalogue {
  int parts_read = 0;              // files of parts/ whose header was read
  std::string newest_update;       // the latest !LDRAW_ORG update among them, "2024-05": the library's version
  std::vector<CatalogueRow> rows;  // by kind, larger footprints first, then by file
  [[nodiscard]] int count(RowKind kind) const;
};

// Measures every part whose title names DUPLO, the moved parts that lead to one, and the LEGO
// System parts fabplan used to list, so that each gets a row. Throws InputError on a bad library.
[[nodiscard]] MeasuredCatalogue measure_duplo_catalogue(const ldraw::PartLibrary& library);

// The rows as TSV in the format of data/duplo/duplo_parts.tsv, after `comment` lines (each written
// with a leading "# ").
[[nodiscard]] std::string catalogue_tsv(const MeasuredCatalogue& catalogue, const std::vector<std::string>& comment);

}  // namespace fabplan::duplo
