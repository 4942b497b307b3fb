#pragma once
// Which parts of an LDraw library fabplan can build with, measured from the part files for one
// stud-grid family (DUPLO, LEGO System): a part is a brick, plate or base plate when its box is a
// whole number of the family's stud cells, its studs fill every cell on top, its body is a whole
// number of the family's levels high (or a base plate's height), nothing sticks out and its
// underside is open to take studs. Aliases and moved parts resolve to their target; every other
// part of the family is listed as known but not buildable, with its title and the reason.

#include <string>
#include <vector>

#include "fabplan/ldraw/geometry.hpp"
#include "fabplan/ldraw/library.hpp"
#include "fabplan/ldraw/measure.hpp"
#include "fabplan/studgrid/stud_grid_family.hpp"

namespace fabplan::studgrid {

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

// The kind a part measured with the family's primitives has on the family's stud grid, or
// kNotBuildable with the reason in `row`.
[[nodiscard]] CatalogueRow classify_part(const ldraw::PartMeasurement& part, const StudGridFamily& family);

struct MeasuredCatalogue {
  int parts_read = 0;              // files of parts/ whose header was read
  std::string newest_update;       // the latest !LDRAW_ORG update among them, "2024-05": the library's version
  std::vector<CatalogueRow> rows;  // by kind, larger footprints first, then by file
  [[nodiscard]] int count(RowKind kind) const;
};

// Measures every part the family selects (StudGridFamily::selects), the moved parts that lead to
// one, and the family's foreign parts, so that each gets a row. Throws InputError on a bad library.
[[nodiscard]] MeasuredCatalogue measure_catalogue(const ldraw::PartLibrary& library, const StudGridFamily& family);

// The rows as TSV in the format of data/duplo/duplo_parts.tsv and data/system/system_parts.tsv, after `comment` lines
// (each written with a leading "# ").
[[nodiscard]] std::string catalogue_tsv(const MeasuredCatalogue& catalogue, const std::vector<std::string>& comment);

}  // namespace fabplan::studgrid
